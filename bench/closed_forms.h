#pragma once
// Exact view factors between axis-aligned rectangles by view-factor
// algebra (Ehlert & Smith's corner sums), implemented here independently
// of the solver, for the benchmarks' error columns. Long double: the
// alternating 16-term sums cancel heavily for small, distant patches.
#include <cmath>
#include <numbers>

namespace bench {

using real = long double;

inline real xlogx_safe(real a, real b) { return a == 0 ? 0 : a * std::log(b); }

// Parallel rectangles [x1,x2]×[y1,y2] on z = 0 and [ξ1,ξ2]×[η1,η2] on z = c.
inline real parallel_corner(real x, real y, real c) {
  const real ryz = std::sqrt(y * y + c * c), rxz = std::sqrt(x * x + c * c);
  real g = 0;
  if (ryz > 0) g += x * ryz * std::atan(x / ryz);
  if (rxz > 0) g += y * rxz * std::atan(y / rxz);
  g -= 0.5L * c * c * std::log(x * x + y * y + c * c);
  return g / (2 * std::numbers::pi_v<real>);
}

// A1 F12 for the parallel pair.
inline real parallel_exchange(real x1, real x2, real y1, real y2, real u1, real u2, real v1, real v2,
                              real c) {
  const real xs[2] = {x1, x2}, ys[2] = {y1, y2}, us[2] = {u1, u2}, vs[2] = {v1, v2};
  real s = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          const real sign = ((i + j + k + l) % 2) ? -1 : 1;
          s += sign * parallel_corner(xs[i] - us[k], ys[j] - vs[l], c);
        }
  return s;
}

// Perpendicular rectangles meeting along the y axis: rectangle 1 on z = 0,
// x ∈ [x1,x2] ≥ 0, y ∈ [y1,y2]; rectangle 2 on x = 0, y ∈ [η1,η2],
// z ∈ [ζ1,ζ2] ≥ 0.
inline real perpendicular_corner(real x, real y, real eta, real zeta) {
  const real d = y - eta, r2 = x * x + zeta * zeta, r = std::sqrt(r2);
  real g = 0;
  if (r > 0) g += d * r * std::atan(d / r);
  g -= 0.25L * xlogx_safe(r2 - d * d, r2 + d * d);
  return g / (2 * std::numbers::pi_v<real>);
}

inline real perpendicular_exchange(real x1, real x2, real y1, real y2, real e1, real e2, real z1,
                                   real z2) {
  const real xs[2] = {x1, x2}, ys[2] = {y1, y2}, es[2] = {e1, e2}, zs[2] = {z1, z2};
  real s = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          const real sign = ((i + j + k + l) % 2) ? -1 : 1;
          s += sign * perpendicular_corner(xs[i], ys[j], es[k], zs[l]);
        }
  return s;
}

// The exact F_ij between two axis-aligned square patches of side h on the
// faces of a box (parallel faces or perpendicular ones meeting along an
// edge), from their centroids and unit normals: the benchmarks' and tests'
// reference for the cube.
inline double cube_patch_factor(const double ci[3], const double ni[3], const double cj[3],
                                const double nj[3], double h) {
  auto axis_of = [](const double* n) {
    int a = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(n[c]) > std::abs(n[a])) a = c;
    return a;
  };
  const int ai = axis_of(ni), aj = axis_of(nj);
  const real hh = 0.5L * h, A = real(h) * h;
  auto c = [&](const double* p, int axis) { return real(p[axis]); };
  if (ai == aj) {  // parallel faces
    const int p = (ai + 1) % 3, q = (ai + 2) % 3;
    return double(parallel_exchange(c(ci, p) - hh, c(ci, p) + hh, c(ci, q) - hh, c(ci, q) + hh,
                                    c(cj, p) - hh, c(cj, p) + hh, c(cj, q) - hh, c(cj, q) + hh,
                                    std::abs(c(ci, ai) - c(cj, ai))) / A);
  }
  // Perpendicular: common axis t; distances from the line where the planes meet.
  const int t = 3 - ai - aj;
  const real x = std::abs(c(ci, aj) - c(cj, aj)), z = std::abs(c(cj, ai) - c(ci, ai));
  return double(perpendicular_exchange(x - hh, x + hh, c(ci, t) - hh, c(ci, t) + hh, c(cj, t) - hh,
                                       c(cj, t) + hh, z - hh, z + hh) / A);
}

}  // namespace bench
