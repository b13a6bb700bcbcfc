#pragma once
// Helpers for the shapes' shadow-ray tests (Shape::blocks_segment): the open
// part of a segment that counts as a hit, and angle-range membership; and
// the distance from a point to a segment.
#include <algorithm>
#include <cmath>

#include "geometry/vec3.h"

namespace vfs::segment {

// A segment p → q is blocked by hits at parameters τ ∈ (kEnd, 1 − kEnd):
// its two ends lie on the surfaces being exchanged between, and rounding
// puts their own hits within ~1e-15 of 0 and 1.
constexpr double kEnd = 1e-10;

inline bool inside(double tau) { return tau > kEnd && tau < 1.0 - kEnd; }

// Distance from x to the segment [a, b] (a point when a = b).
inline double distance_to(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((x - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (x - (a + t * d)).norm();
}

// Whether angle a lies in [a0, a1] modulo 2π (a1 − a0 ≤ 2π).
inline bool angle_in(double a, double a0, double a1) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  if (a1 - a0 >= two_pi * (1 - 1e-14)) return true;
  double d = std::fmod(a - a0, two_pi);
  if (d < 0) d += two_pi;
  return d <= a1 - a0;
}

// Real roots of A τ² + B τ + C = 0 (numerically stable form); returns how
// many (0, 1 or 2) were written to t[].
inline int quadratic_roots(double A, double B, double C, double t[2]) {
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (scale == 0) return 0;
  if (std::abs(A) <= 1e-14 * scale) {
    if (B == 0) return 0;
    t[0] = -C / B;
    return 1;
  }
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return 0;
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  t[0] = q / A;
  if (q == 0) return 1;
  t[1] = C / q;
  return 2;
}

}  // namespace vfs::segment
