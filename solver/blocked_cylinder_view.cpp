#include "solver/blocked_cylinder_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "solver/contour_view.h"
#include "solver/min_sinusoid.h"

namespace vfs {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

}  // namespace

bool coaxial_cylinder_target(const Region& q, const CylinderBlocker& b, CoaxialTarget& t) {
  const ConvexBody body = q.shape->enclosing_body();
  // A cylinder (not a cone) whose front is its inside.
  if (body.kind != ConvexBody::Kind::cone || body.slope != 0 || !(q.sign * body.outward_sign < 0)) return false;
  const double R = body.radius, scale = R + b.height + b.radius;
  if (!(R > b.radius * (1 + 1e-9))) return false;
  // Coaxial: parallel axes, the target's centre on the blocker's axis line.
  if (body.axis.cross(b.axis).norm() > 1e-12) return false;
  const Vec3 off = body.center - b.base;
  if ((off - off.dot(b.axis) * b.axis).norm() > 1e-12 * scale) return false;
  // Its axial range inside the blocker's.
  const double h0 = off.dot(b.axis), k = body.axis.dot(b.axis), slack = 1e-12 * b.height;
  const double ha = h0 + k * q.box.u0, hb = h0 + k * q.box.u1;
  if (std::min(ha, hb) < -slack || std::max(ha, hb) > b.height + slack) return false;
  // The φ frame, from the shape itself (x − axis point at φ = 0 and π/2).
  const double h = q.box.u0;
  const Vec3 axis_point = body.center + h * body.axis;
  t.c = body.center, t.a = body.axis, t.R = R;
  t.e1 = (q.shape->eval(h, 0).x - axis_point) / R;
  t.e2 = (q.shape->eval(h, 0.5 * std::numbers::pi).x - axis_point) / R;
  // Guard against a parametrisation other than the one assumed.
  const Vec3 check = q.shape->eval(q.box.u1, 1.0).x;
  const Vec3 model = t.c + q.box.u1 * t.a + R * (std::cos(1.0) * t.e1 + std::sin(1.0) * t.e2);
  return (check - model).norm() <= 1e-12 * scale;
}

bool cylinder_hidden_view_of_coaxial(const Vec3& p, const Vec3& m, const Region& q, const CoaxialTarget& t,
                                     const CylinderBlocker& b, double tol, int64_t& evaluations, double& out) {
  // p in the slab (same slack as for the target).
  const double hp = b.axis.dot(p - b.base), slack = 1e-12 * b.height;
  if (hp < -slack || hp > b.height + slack) return false;
  // Its projection, about the (common) axis.
  const Vec3 rel = p - t.c;
  const Vec3 pp = rel - rel.dot(t.a) * t.a;
  const double d = pp.norm(), r = b.radius, R = t.R;
  // Outside the blocker's disk with a margin (on its rim the wedge is the
  // whole half-plane and the 2-D argument needs p strictly outside), inside
  // the target's circle (where the inside of the target faces p).
  if (!(d > r * (1 + 1e-9)) || d > R * (1 + 1e-12)) return false;
  const double s = std::sqrt((d - r) * (d + r)), S = std::sqrt((R - r) * (R + r));
  const double theta = std::atan2((s + S) * r, r * r - s * S);  // in (0, π)
  const double phip = std::atan2(t.e2.dot(pp), t.e1.dot(pp));
  const double lo = phip + theta, hi = phip + kTwoPi - theta;
  // The hidden arc intersected with the box's φ range, over every period.
  const ParamBox& box = q.box;
  std::pair<double, double> parts[4];
  int np = 0;
  for (double k = std::floor((box.v0 - hi) / kTwoPi); lo + k * kTwoPi < box.v1 && np < 4; ++k) {
    const double a = std::max(box.v0, lo + k * kTwoPi), c = std::min(box.v1, hi + k * kTwoPi);
    if (c > a) parts[np++] = {a, c};
  }
  // Every hidden point in front of p's tangent plane (touching allowed): the
  // contour integral counts the whole part. m·(x − p) is linear in h and a
  // sinusoid in φ: its minimum over each part is exact.
  const double ma = m.dot(t.a), m1 = R * m.dot(t.e1), m2 = R * m.dot(t.e2);
  const double base = m.dot(t.c - p) + std::min(ma * box.u0, ma * box.u1);
  const double floor = -1e-12 * m.norm() * (R + std::abs(box.du()) + d);
  for (int k = 0; k < np; ++k)
    if (base + min_sinusoid(m1, m2, parts[k].first, parts[k].second) < floor) return false;
  double sum = 0;
  for (int k = 0; k < np; ++k) {
    Region part = q;
    part.box.v0 = parts[k].first, part.box.v1 = parts[k].second;
    sum += point_to_region_contour(p, m, part, false, tol / np, evaluations);
  }
  out = sum;
  return true;
}

}  // namespace vfs
