#pragma once
// An independent reference for a cylinder lying on (or just above) a plane,
// in long double, for tests/test_hard_pairs.cpp. The cylinder's axis is the
// x axis lifted to height zc ≥ R; the plane is z = 0 with its front up. A
// cylinder point p (angle φ from +y towards +z, outward normal n) sees the
// part of a floor rectangle in front of its tangent plane, which is the
// rectangle clipped by a line y = const (the tangent plane runs along the
// axis): a rectangle again, whose point-to-polygon view factor is the
// exact edge sum (1/2π) Σ θ_k n·(R_k × R_{k+1})/|R_k × R_{k+1}|. That is
// integrated over the cylinder patch (x along the axis inner, φ outer) by
// tanh-sinh, split where the integrand changes form — at the contact angle,
// where the clip line crosses the rectangle's y edges, where it leaves for
// infinity (cos φ = 0), and at the rectangle's x edges — so that every
// near-singularity sits at an interval end. Floor → cylinder by reciprocity.
// Not the solver's path: it integrates the cylinder side, with the floor's
// polygon formula inside; the solver takes floor points outside and the
// cylinder's contour inside.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/sphere_pair_reference.h"

namespace vfs::reference {

// F from the point (px, py, pz) with unit normal (0, ny, nz) to the
// rectangle [xa, xb] × [ya, yb] of z = 0, all of which lies in front of it.
inline LD point_to_floor_rectangle(LD px, LD py, LD pz, LD ny, LD nz, LD xa, LD xb, LD ya, LD yb) {
  if (!(xb > xa && yb > ya)) return 0;
  const LD vx[4] = {xa, xb, xb, xa}, vy[4] = {ya, ya, yb, yb};
  LD sum = 0;
  for (int k = 0; k < 4; ++k) {
    const int l = (k + 1) % 4;
    const LD ax = vx[k] - px, ay = vy[k] - py, az = -pz;
    const LD bx = vx[l] - px, by = vy[l] - py, bz = -pz;
    const LD cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const LD c = std::sqrt(cx * cx + cy * cy + cz * cz);
    if (!(c > 0)) continue;  // p on the edge's line: no angle
    const LD theta = std::atan2(c, ax * bx + ay * by + az * bz);
    sum += theta * (ny * cy + nz * cz) / c;
  }
  return std::abs(sum) / (2 * std::numbers::pi_v<LD>);
}

// Cylinder of radius R, axis along x at height zc, over axial x ∈ [x0, x1]
// and φ ∈ [f0, f1] (point (x, R cos φ, zc + R sin φ)) → the rectangle
// [xa, xb] × [ya, yb] of z = 0: F (cylinder patch → rectangle).
inline LD cylinder_patch_to_floor(LD R, LD zc, LD x0, LD x1, LD f0, LD f1, LD xa, LD xb, LD ya, LD yb) {
  const LD pi = std::numbers::pi_v<LD>;
  const auto over_x = [&](LD f) {
    const LD c = std::cos(f), s = std::sin(f);
    const LD py = R * c, pz = zc + R * s;
    // In front of the tangent plane: y cos φ > R + zc sin φ.
    const LD rhs = R + zc * s;
    LD lo = ya, hi = yb;
    if (c > 0) lo = std::max(lo, rhs / c);
    else if (c < 0) hi = std::min(hi, rhs / c);
    else if (!(rhs < 0)) return LD(0);
    if (!(hi > lo)) return LD(0);
    const auto g = [&](LD x) { return point_to_floor_rectangle(x, py, pz, c, s, xa, xb, lo, hi); };
    std::vector<LD> cuts{x0, x1};
    for (LD e : {xa, xb})
      if (e > x0 && e < x1) cuts.push_back(e);
    std::sort(cuts.begin(), cuts.end());
    LD sum = 0;
    for (size_t k = 0; k + 1 < cuts.size(); ++k) sum += tanh_sinh(g, cuts[k], cuts[k + 1]);
    return sum;
  };
  std::vector<LD> cuts{f0, f1};
  std::vector<LD> at{-pi / 2, pi / 2};  // the contact (for zc = R) and the top
  // Where the clip line y cos φ − zc sin φ = R passes y = ya or yb.
  for (LD y : {ya, yb}) {
    const LD rho = std::hypot(y, zc), psi = std::atan2(zc, y);
    if (rho >= R) {
      const LD a = std::acos(R / rho);
      at.push_back(-psi + a), at.push_back(-psi - a);
    }
  }
  for (LD a : at)
    for (LD k = -2; k <= 2; ++k) {
      const LD v = a + 2 * pi * k;
      if (v > f0 && v < f1) cuts.push_back(v);
    }
  std::sort(cuts.begin(), cuts.end());
  LD sum = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) sum += tanh_sinh(over_x, cuts[k], cuts[k + 1]);
  return sum * R / (R * (f1 - f0) * (x1 - x0));
}

}  // namespace vfs::reference
