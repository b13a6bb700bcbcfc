#include "solver/blocked_annulus_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "solver/line_arc_edges.h"
#include "solver/min_sinusoid.h"

namespace vfs {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct P2 {
  double x, y;  // (ψ, φ)
};
using Poly = std::array<P2, 12>;

// Keeps the part of the convex polygon (n vertices) where a x + b y ≥ c.
int clip(const Poly& in, int n, double a, double b, double c, Poly& out) {
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const P2& p = in[i];
    const P2& q = in[(i + 1) % n];
    const double dp = a * p.x + b * p.y - c, dq = a * q.x + b * q.y - c;
    if (dp >= 0) out[k++] = p;
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      out[k++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
    }
  }
  return k;
}

}  // namespace

bool coaxial_annulus_target(const Region& q, const CylinderBlocker& b, AnnulusTarget& t) {
  if (!q.planar || !q.shape->planar()) return false;
  const Vec3 n = q.cone.axis.normalized();
  if (n.cross(b.axis).norm() > 1e-12) return false;
  const ParamBox& box = q.box;
  if (!(box.u0 >= b.radius * (1 - 1e-12) && box.u1 > box.u0)) return false;
  // The parametrisation: centre, and the unit radial directions at φ = 0, π/2.
  const Vec3 c = q.shape->eval(0, 0).x;
  const Vec3 e1 = q.shape->eval(1, 0).x - c, e2 = q.shape->eval(1, 0.5 * std::numbers::pi).x - c;
  const double scale = b.radius + b.height + box.u1 + (c - b.base).norm();
  if (std::abs(e1.norm() - 1) > 1e-12 || std::abs(e2.norm() - 1) > 1e-12 || std::abs(e1.dot(e2)) > 1e-12 ||
      std::abs(e1.dot(b.axis)) > 1e-12 || std::abs(e2.dot(b.axis)) > 1e-12)
    return false;
  for (const auto& [u, v] : {std::pair{box.u1, 1.0}, std::pair{box.u0, 2.5}}) {
    const Vec3 model = c + u * (std::cos(v) * e1 + std::sin(v) * e2);
    if ((q.shape->eval(u, v).x - model).norm() > 1e-12 * scale) return false;
  }
  // Centred on the axis, inside the slab (as blocked_cylinder_view.cpp).
  const Vec3 off = c - b.base;
  const double h = off.dot(b.axis), slack = 1e-12 * b.height;
  if ((off - h * b.axis).norm() > 1e-12 * scale || h < -slack || h > b.height + slack) return false;
  t = {c, n, e1, e2};
  return true;
}

bool cylinder_hidden_view_of_annulus(const Vec3& p, const Vec3& m, const Region& q, const AnnulusTarget& t,
                                     const CylinderBlocker& b, double /*tol: closed form*/, int64_t& evaluations,
                                     double& out) {
  const double hp = b.axis.dot(p - b.base), slack = 1e-12 * b.height;
  if (hp < -slack || hp > b.height + slack) return false;
  const Vec3 rel = p - t.c;
  const double z = t.n.dot(rel);
  const Vec3 pp = rel - z * t.n;  // the target's plane is across the axis
  const double d = pp.norm(), r = b.radius;
  if (!(d > r * (1 + 1e-9)) || !(z > 0)) return false;
  const ParamBox& box = q.box;
  // Every point of the target in front of p's tangent plane: m·(x − p) is
  // linear in ρ and a sinusoid in φ, its minimum over the box exact.
  const double base = m.dot(t.c - p), m1 = m.dot(t.e1), m2 = m.dot(t.e2);
  const double lowest = base + std::min(box.u0 * min_sinusoid(m1, m2, box.v0, box.v1),
                                        box.u1 * min_sinusoid(m1, m2, box.v0, box.v1));
  if (lowest < -1e-12 * m.norm() * (box.u1 + d + std::abs(z))) return false;
  const double psi0 = std::acos(std::min(1.0, r / box.u0)), psi1 = std::acos(r / box.u1);
  const double theta = std::atan2(std::sqrt((d - r) * (d + r)), r);  // tangent points
  const double phip = std::atan2(t.e2.dot(pp), t.e1.dot(pp));
  // Hidden: φ − φ_p − 2πk ∈ [θ + ψ, 2π − θ − ψ]. Over ψ ∈ [ψ0, ψ1] that
  // spans at most [θ + ψ0, 2π − θ − ψ0] + φ_p + 2πk.
  const Poly boxp{P2{psi0, box.v0}, P2{psi1, box.v0}, P2{psi1, box.v1}, P2{psi0, box.v1}};
  double sum = 0;
  int pieces = 0;
  std::array<Poly, 4> polys;
  std::array<int, 4> sizes{};
  for (double k = std::floor((box.v0 - (phip + kTwoPi - theta - psi0)) / kTwoPi);
       phip + theta + psi0 + k * kTwoPi < box.v1 && pieces < 4; ++k) {
    Poly a;
    const double lo = phip + theta + k * kTwoPi, hi = phip + kTwoPi - theta + k * kTwoPi;
    const int na = clip(boxp, 4, -1, 1, lo, a);          // φ − ψ ≥ lo
    if (na < 3) continue;
    const int nb = clip(a, na, -1, -1, -hi, polys[pieces]);  // φ + ψ ≤ hi
    if (nb < 3) continue;
    sizes[pieces++] = nb;
  }
  // Each hidden polygon's contour in closed form: its edges in (ψ, φ) are
  // arcs (ψ constant), radial segments (φ constant) or pieces of the
  // tangent lines (φ ∓ ψ constant), all straight or circular in space.
  // Counter-clockwise in (ψ, φ) is counter-clockwise around e1 × e2.
  const double turn = t.n.dot(t.e1.cross(t.e2)) > 0 ? 1.0 : -1.0;
  const auto at = [&](const P2& v) {
    return t.c + r / std::cos(v.x) * (std::cos(v.y) * t.e1 + std::sin(v.y) * t.e2);
  };
  for (int k = 0; k < pieces; ++k)
    for (int i = 0; i < sizes[k]; ++i) {
      const P2& a = polys[k][i];
      const P2& c = polys[k][(i + 1) % sizes[k]];
      double term;
      const bool ok = a.x == c.x ? arc_term(t.c, t.e1, t.e2, r / std::cos(a.x), a.y, c.y, p, m, term, evaluations)
                                 : segment_term(at(a), at(c), p, m, term);
      if (!ok) return false;  // p on an edge's line or circle
      sum += term;
    }
  sum *= -turn / kTwoPi;
  out = sum;
  return true;
}

}  // namespace vfs
