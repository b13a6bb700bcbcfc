#pragma once
// The minimum of A cos φ + B sin φ over [lo, hi], exact: the value at an end
// or −√(A² + B²) where the interval holds the trough. Affine functions of a
// point on a circle (latitude, ring of a disk or cylinder) have this form.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfs {

inline double min_sinusoid(double A, double B, double lo, double hi) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double v = std::min(A * std::cos(lo) + B * std::sin(lo), A * std::cos(hi) + B * std::sin(hi));
  const double rho = std::hypot(A, B);
  if (rho == 0) return v;
  const double at = std::atan2(B, A) + std::numbers::pi;  // where it is −ρ
  const double k = std::ceil((lo - at) / kTwoPi);
  if (at + k * kTwoPi <= hi) v = -rho;
  return v;
}

}  // namespace vfs
