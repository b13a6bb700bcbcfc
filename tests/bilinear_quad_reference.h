#pragma once
// An independent reference for patches of one non-planar bilinear quad
// x(u, v) = a + b u + c v + d u v seeing each other (a patch with itself,
// neighbours, patches apart), in long double, for
// tests/test_bilinear_self_view.cpp. None of the solver's code.
//
// From p = x(u, v) a point y of the surface lies in front of p's tangent
// plane, and p in front of y's, on two opposite quadrants of parameter
// space cut along the parameter lines through p (both cosines are
// [b, c, d] Δu Δv over their lengths); which two is decided here by the
// cosines themselves at a point inside each quadrant. Both families of
// parameter lines are straight, so the visible part of a patch is bounded
// by straight segments: |n_p| F(p → part) is Lambert's polygon formula
// (the angle each edge subtends at p, times n_p · the unit normal of the
// plane through p and the edge), plus the tangent-plane horizon arc
// (|n_p| ω / 2π) where p is a corner of the part; the edges along p's own
// parameter lines subtend nothing. The outer integral by tanh-sinh over
// the outer patch (the integrand is smooth inside, singular only at the
// patch's edges).
#include <array>
#include <cmath>
#include <numbers>

#include "tests/sphere_pair_reference.h"

namespace vfs::reference {

constexpr LD kQuadPi = std::numbers::pi_v<LD>;

struct LVec {
  LD x = 0, y = 0, z = 0;
  LVec operator+(const LVec& o) const { return {x + o.x, y + o.y, z + o.z}; }
  LVec operator-(const LVec& o) const { return {x - o.x, y - o.y, z - o.z}; }
  LVec operator*(LD s) const { return {x * s, y * s, z * s}; }
  LD dot(const LVec& o) const { return x * o.x + y * o.y + z * o.z; }
  LVec cross(const LVec& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  LD norm() const { return std::sqrt(dot(*this)); }
};

// The quad through p0, p1, p2, p3 (x(s, t) = (1−s)(1−t) p0 + s(1−t) p1 +
// s t p2 + (1−s) t p3, SPEC.md), front = sign · x_s × x_t.
struct BilinearQuad {
  std::array<LVec, 4> p;
  LD sign = 1;
  LVec at(LD s, LD t) const {
    return p[0] * ((1 - s) * (1 - t)) + p[1] * (s * (1 - t)) + p[2] * (s * t) + p[3] * ((1 - s) * t);
  }
  LVec normal(LD s, LD t) const {  // front, unnormalised
    const LVec xs = (p[1] - p[0]) * (1 - t) + (p[2] - p[3]) * t;
    const LVec xt = (p[3] - p[0]) * (1 - s) + (p[2] - p[1]) * s;
    return xs.cross(xt) * sign;
  }
};

struct Box {
  LD u0, u1, v0, v1;
};

// |n_p| F(p → the part of box q in front of p), p = x(u, v).
inline LD point_to_visible_part(const BilinearQuad& quad, LD u, LD v, const Box& q) {
  const LVec x = quad.at(u, v), n = quad.normal(u, v);
  LD sum = 0;
  for (int su : {-1, 1})
    for (int sv : {-1, 1}) {
      // The quadrant's part of q: [ua, ub] × [va, vb].
      const LD ua = su > 0 ? std::max(u, q.u0) : q.u0, ub = su > 0 ? q.u1 : std::min(u, q.u1);
      const LD va = sv > 0 ? std::max(v, q.v0) : q.v0, vb = sv > 0 ? q.v1 : std::min(v, q.v1);
      if (!(ub > ua && vb > va)) continue;
      // Visible: both cosines positive at its middle (their sign is the
      // quadrant's).
      const LD um = (ua + ub) / 2, vm = (va + vb) / 2;
      const LVec r = quad.at(um, vm) - x;
      if (!(n.dot(r) > 0 && quad.normal(um, vm).dot(r) < 0)) continue;
      // Counter-clockwise in (u, v): the edges' orientation normal is
      // x_u × x_v, towards p where the part faces it, hence the minus.
      const std::array<LVec, 4> corner{quad.at(ua, va) - x, quad.at(ub, va) - x, quad.at(ub, vb) - x,
                                       quad.at(ua, vb) - x};
      const std::array<bool, 4> at_p{ua == u && va == v, ub == u && va == v, ub == u && vb == v,
                                     ua == u && vb == v};
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        if (at_p[k] || at_p[l]) continue;
        const LVec c = corner[k].cross(corner[l]);
        const LD cn = c.norm();
        if (!(cn > 1e-30L * corner[k].norm() * corner[l].norm())) continue;  // along p's line
        sum -= std::atan2(cn, corner[k].dot(corner[l])) * n.dot(c) / cn / (2 * kQuadPi);
      }
      for (int k = 0; k < 4; ++k)
        if (at_p[k]) {  // the horizon arc between the two edges leaving p
          const LVec a = corner[(k + 3) % 4], b = corner[(k + 1) % 4];
          sum += n.norm() * std::atan2(a.cross(b).norm(), a.dot(b)) / (2 * kQuadPi);
        }
    }
  return sum;
}

// Exchange area A_P F(P → Q) of boxes P and Q of the quad.
inline LD quad_exchange(const BilinearQuad& quad, const Box& P, const Box& Q) {
  return tanh_sinh(
      [&](LD u) { return tanh_sinh([&](LD v) { return point_to_visible_part(quad, u, v, Q); }, P.v0, P.v1); },
      P.u0, P.u1);
}

// Area of box P.
inline LD quad_area(const BilinearQuad& quad, const Box& P) {
  return tanh_sinh([&](LD u) { return tanh_sinh([&](LD v) { return quad.normal(u, v).norm(); }, P.v0, P.v1); },
                   P.u0, P.u1);
}

}  // namespace vfs::reference
