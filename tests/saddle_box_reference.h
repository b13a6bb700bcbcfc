#pragma once
// Independent references for the saddle z = c x y over the unit square closed
// by four vertical walls on its edges and a lid at z = 2 (docs/accuracy.md,
// acc-10w), in long double. None of the solver's code: the point-to-polygon
// formula of sphere_patch_polygon_reference.h, tanh-sinh, the patch areas of
// bilinear_quad_reference.h.
//
// Blocking, from h = z − c x y (the height over the graph): along a segment
// h(λ) = (1 − λ) h(p) + λ h(q) − κ λ (1 − λ), κ = −c Δx Δy. Every point of the
// box above the saddle has h ≥ 0 and stays over the square, so
// - a segment from a saddle point towards its front (h'(0) > 0) never meets
//   it again (h = λ (h'(0) − κ (1 − λ)) and h(1) ≥ 0): the saddle's pairs
//   with the walls and the lid are unobstructed;
// - a segment between two wall points crosses the saddle exactly when
//   κ > 0 and √h(p) + √h(q) < √κ (the least of the quadratic), so from p the
//   hidden part of a wall is, over each point of its bottom edge where
//   κ > h(p), the heights h(q) < (√κ − √h(p))² — whose kernel integral in z
//   is closed form (the walls' normals are horizontal).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/bilinear_quad_reference.h"
#include "tests/sphere_patch_polygon_reference.h"

namespace vfs::reference::saddle_box {

constexpr long double kTop = 2;  // the lid's height

// A wall over an edge of the square: bottom edge (X(u), Y(u)), u ∈ [0, 1]
// (unit length), at height c X Y, up to the lid; N its inward unit normal.
struct Wall {
  long double x0, y0, dx, dy;  // X = x0 + u dx, Y = y0 + u dy
  LDv normal;
  long double c = 1;  // the saddle's height
  long double X(long double u) const { return x0 + u * dx; }
  long double Y(long double u) const { return y0 + u * dy; }
  long double bottom(long double u) const { return c * X(u) * Y(u); }
  std::vector<LDv> polygon() const {
    return {{X(0), Y(0), bottom(0)}, {X(1), Y(1), bottom(1)}, {X(1), Y(1), kTop}, {X(0), Y(0), kTop}};
  }
};

// The scene's walls x = 0, y = 0, x = 1, y = 1 over the saddle of height c.
inline std::array<Wall, 4> walls(LD c) {
  return {Wall{0, 0, 0, 1, {1, 0, 0}, c}, Wall{0, 0, 1, 0, {0, 1, 0}, c}, Wall{1, 0, 0, 1, {-1, 0, 0}, c},
          Wall{0, 1, 1, 0, {0, -1, 0}, c}};
}
inline const std::vector<LDv> kLid{{0, 0, kTop}, {1, 0, kTop}, {1, 1, kTop}, {0, 1, kTop}};

inline BilinearQuad saddle(LD c) { return {{LVec{0, 0, 0}, LVec{1, 0, 0}, LVec{1, 1, c}, LVec{0, 1, 0}}}; }

// Every integral below is analytic inside its interval, singular at most at
// its ends (a touching edge, a square root): tanh-sinh, 129 points.
constexpr int kSteps = 16;

// A_P F(P → polygon), P = [s0, s1] × [t0, t1] of the saddle: |n| F(x → the
// polygon clipped by x's tangent plane) over the box. (Where the tangent
// plane passes a polygon vertex, n · (v − x) = 0, the integrand has a kink:
// for these walls, the lid and the [2, 2] grid only on the boxes' edges.)
inline LD saddle_patch_to_polygon(const BilinearQuad& quad, const Box& P, const std::vector<LDv>& poly) {
  return tanh_sinh(
      [&](LD s) {
        return tanh_sinh(
            [&](LD t) {
              const LVec x = quad.at(s, t), n = quad.normal(s, t);
              return point_to_clipped_polygon({x.x, x.y, x.z}, {n.x, n.y, n.z}, poly);
            },
            P.v0, P.v1, kSteps);
      },
      P.u0, P.u1, kSteps);
}

// A_a F(a → b) between two walls with nothing in between.
inline LD unobstructed_walls(const Wall& a, const Wall& b) {
  const std::vector<LDv> poly = b.polygon();
  return tanh_sinh(
      [&](LD u) {
        return tanh_sinh([&](LD z) { return point_to_clipped_polygon({a.X(u), a.Y(u), z}, a.normal, poly); },
                         a.bottom(u), kTop, kSteps);
      },
      0, 1, kSteps);
}

// ∫ dz / (ρ² + z²)² over [z0, z1].
inline LD z_kernel(LD rho2, LD z0, LD z1) {
  const LD rho = std::sqrt(rho2);
  const auto F = [&](LD z) { return z / (2 * rho2 * (rho2 + z * z)) + std::atan(z / rho) / (2 * rho2 * rho); };
  return F(z1) - F(z0);
}

// The part of A_a F(a → b) that the saddle hides. For these walls one of Δx,
// Δy is constant along b's edge, so κ is affine in b's u: the interval where
// κ > h(p) is exact. (The inner two integrals at 65 points agree with 129 to
// 1e-16 here; the outer one keeps 129.)
inline LD hidden_walls(const Wall& a, const Wall& b) {
  constexpr int kInnerSteps = 8;
  const auto kappa = [&](LD ua, LD ub) { return -a.c * (b.X(ub) - a.X(ua)) * (b.Y(ub) - a.Y(ua)); };
  // Over p = (X(ua), Y(ua), bottom + hp) and q's edge point ub: the kernel
  // over q's hidden heights.
  const auto at_edge_point = [&](LD ua, LD hp, LD ub) {
    const LD k = kappa(ua, ub);
    if (!(k > hp)) return LD(0);
    const LD dx = b.X(ub) - a.X(ua), dy = b.Y(ub) - a.Y(ua);
    const LD cp = a.normal[0] * dx + a.normal[1] * dy, cq = -(b.normal[0] * dx + b.normal[1] * dy);
    const LD zp = a.bottom(ua) + hp, zb = b.bottom(ub);
    const LD reach = std::sqrt(k) - std::sqrt(hp);
    const LD z1 = std::min(zb + reach * reach, kTop);
    return cp * cq / kQuadPi * z_kernel(dx * dx + dy * dy, zb - zp, z1 - zp);
  };
  return tanh_sinh(
      [&](LD ua) {
        const LD k0 = kappa(ua, 0), k1 = kappa(ua, 1);
        return tanh_sinh(
            [&](LD hp) {
              // ub where κ = hp (κ affine in ub), the part with κ > hp.
              LD lo = 0, hi = 1;
              if (k1 != k0) {
                const LD cut = std::clamp((hp - k0) / (k1 - k0), LD(0), LD(1));
                (k1 > k0 ? lo : hi) = cut;
              }
              return tanh_sinh([&](LD ub) { return at_edge_point(ua, hp, ub); }, lo, hi, kInnerSteps);
            },
            0, std::max({k0, k1, LD(0)}), kInnerSteps);
      },
      0, 1, kSteps);
}

// A_a F(a → b) between two walls, the saddle standing in between.
inline LD walls_exchange(const Wall& a, const Wall& b) { return unobstructed_walls(a, b) - hidden_walls(a, b); }

}  // namespace vfs::reference::saddle_box
