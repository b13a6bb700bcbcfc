#pragma once
// An independent reference for two parallel cylinders of the same height
// range (touching along a line, or apart), in long double, for
// tests/test_hard_pairs.cpp. Both are extrusions along z, so the kernel's
// z integrals are closed: ∫∫ dz dz' / (d² + (z − z')²)² over [a0, a1] ×
// [b0, b1] is P(a1 − b0) − P(a0 − b0) − P(a1 − b1) + P(a0 − b1) with
// P(t) = t atan(t/d) / (2 d³), d the distance across; what is left is the
// double integral over the two circles, by tanh-sinh split where either
// cosine changes sign, at the contact and graded around the nearest point.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/sphere_pair_reference.h"

namespace vfs::reference {

// Cylinder 1 (radius r1, axis the z axis) at angles [f0, f1] and heights
// [z0, z1] → all of cylinder 2 (radius r2, axis through (D, 0), heights
// [0, L]): F.
inline LD parallel_cylinder_patch(LD r1, LD r2, LD D, LD L, LD z0, LD z1, LD f0, LD f1) {
  const LD pi = std::numbers::pi_v<LD>;
  const auto P = [](LD t, LD d) { return t * std::atan(t / d) / (2 * d * d * d); };
  const auto G = [&](LD d) { return P(z1, d) - P(z0, d) - P(z1 - L, d) + P(z0 - L, d); };
  const auto inner = [&](LD f) {
    const LD px = r1 * std::cos(f), py = r1 * std::sin(f), nx = std::cos(f), ny = std::sin(f);
    const auto k = [&](LD g) {
      const LD qx = D + r2 * std::cos(g), qy = r2 * std::sin(g);
      const LD dx = qx - px, dy = qy - py, d2 = dx * dx + dy * dy;
      const LD c1 = nx * dx + ny * dy, c2 = -(std::cos(g) * dx + std::sin(g) * dy);
      if (!(c1 > 0 && c2 > 0 && d2 > 0)) return LD(0);
      return c1 * c2 * G(std::sqrt(d2));
    };
    // Cuts: where either cosine vanishes (sinusoids in g: roots by a scan
    // and bisection) and the point of circle 2 nearest p.
    std::vector<LD> cuts{0, 2 * pi, std::fmod(std::atan2(py, px - D) + 2 * pi, 2 * pi)};
    const auto c1 = [&](LD g) { return nx * (D + r2 * std::cos(g) - px) + ny * (r2 * std::sin(g) - py); };
    const auto c2 = [&](LD g) { return -(std::cos(g) * (D - px) + std::sin(g) * (-py)) - r2; };
    constexpr int kScan = 64;
    for (int which = 0; which < 2; ++which)
      for (int s = 0; s < kScan; ++s) {
        LD lo = 2 * pi * s / kScan, hi = 2 * pi * (s + 1) / kScan;
        const auto c = [&](LD g) { return which ? c2(g) : c1(g); };
        if ((c(lo) < 0) == (c(hi) < 0)) continue;
        for (int it = 0; it < 80; ++it) {
          const LD m = (lo + hi) / 2;
          ((c(m) < 0) == (c(lo) < 0) ? lo : hi) = m;
        }
        cuts.push_back((lo + hi) / 2);
      }
    // Near a contact the integrand peaks over a width of about the gap
    // around the nearest point: cells graded from there (×4).
    const LD nearest = cuts[2], gap = std::hypot(px - D, py) - r2;
    for (LD w = std::max(gap / r2, LD(1e-24)); w < pi; w *= 4)
      for (LD c : {nearest - w, nearest + w}) cuts.push_back(c < 0 ? c + 2 * pi : c >= 2 * pi ? c - 2 * pi : c);
    return tanh_sinh_over_cuts(k, cuts) * r2;
  };
  // The outer integral split at the angle facing cylinder 2 (the contact)
  // and where p's tangent plane starts to cut circle 2 (cos f = (r1 − r2)/D).
  std::vector<LD> cuts{f0, f1};
  const LD edge = std::acos((r1 - r2) / D);
  for (LD c = -2 * pi; c <= 2 * pi; c += 2 * pi)
    for (LD at : {c, c - edge, c + edge})
      if (at > f0 && at < f1) cuts.push_back(at);
  std::sort(cuts.begin(), cuts.end());
  LD sum = 0;
  for (size_t j = 0; j + 1 < cuts.size(); ++j) sum += tanh_sinh(inner, cuts[j], cuts[j + 1]);
  return sum * r1 / (pi * r1 * (f1 - f0) * (z1 - z0));
}

}  // namespace vfs::reference
