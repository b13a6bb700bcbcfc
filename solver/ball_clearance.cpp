#include "solver/ball_clearance.h"

#include <algorithm>
#include <cmath>

namespace vfs {

BallClearance ball_clearance(const Region& r, const ConvexBody& ball) {
  BallClearance out;
  const Vec3& c = ball.center;
  if (r.planar) {
    const Vec3 n = r.cone.axis.normalized();
    const double s = n.dot(c - r.anchor);
    out = {true, std::abs(s) - ball.radius, c - s * n};
    return out;
  }
  const ConvexBody own = r.shape->enclosing_body();
  if (own.kind == ConvexBody::Kind::ball) {
    // Every point of the sphere is at least |Δ| − R_own from c.
    const Vec3 d = c - own.center;
    const double dn = d.norm();
    if (!(dn > 0)) return out;
    out = {true, dn - own.radius - ball.radius, own.center + (own.radius / dn) * d};
    return out;
  }
  if (own.kind == ConvexBody::Kind::cone) {
    // A point at height h (the region's u) is at ρ(h) from the axis, so at
    // least √((h − s)² + (w − ρ(h))²) from c, where c is at height s and w
    // from the axis: a quadratic in h, smallest at h* within [u0, u1].
    const Vec3 d = c - own.center;
    const double s = d.dot(own.axis);
    const Vec3 perp = d - s * own.axis;
    const double w = perp.norm(), k = own.slope;
    const double h = std::clamp((s + k * (w - own.radius)) / (1 + k * k), r.box.u0, r.box.u1);
    const double rho = std::max(own.radius_at(h), 0.0);
    const Vec3 dir = w > 0 ? Vec3(perp / w) : Vec3::Zero();
    out = {true, std::hypot(h - s, w - rho) - ball.radius, own.center + h * own.axis + rho * dir};
    return out;
  }
  return out;
}

}  // namespace vfs
