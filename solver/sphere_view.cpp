#include "solver/sphere_view.h"

#include <cmath>
#include <numbers>

#include "solver/ball_clearance.h"

namespace vfs {

bool is_whole_sphere_outside(const Region& q) {
  const ConvexBody body = q.shape->enclosing_body();
  if (body.kind != ConvexBody::Kind::ball || q.sign * body.outward_sign < 0) return false;
  const ParamBox& b = q.box;
  constexpr double eps = 1e-12;
  return b.u0 <= eps && b.u1 >= std::numbers::pi - eps && b.dv() >= 2 * std::numbers::pi - eps;
}

double point_to_whole_sphere(const Vec3& p, const Vec3& m, const Region& q) {
  const ConvexBody body = q.shape->enclosing_body();
  const Vec3 r = body.center - p;
  const double d2 = r.squaredNorm();
  return body.radius * body.radius * m.dot(r) / (d2 * std::sqrt(d2));
}

double point_to_clipped_sphere(const Vec3& p, const Vec3& m, const Region& q, SphereInView* in_view) {
  const ConvexBody body = q.shape->enclosing_body();
  const Vec3 r = body.center - p;
  const double d = r.norm(), R = body.radius, mn = m.norm();
  auto result = [&](SphereInView v, double f) {
    if (in_view) *in_view = v;
    return f;
  };
  if (d <= R || mn == 0) return result(SphereInView::none, 0.0);
  const double sa = R / d, ca = std::sqrt((d - R) * (d + R)) / d;
  const Vec3 a = r / d, mh = m / mn;
  const double cp = mh.dot(a), sp = mh.cross(a).norm();
  // cos t0 · sin α sin φ = −cos α cos φ; compare without dividing.
  const double lhs = -ca * cp, scale = sa * sp;
  if (lhs <= -scale) return result(SphereInView::whole, mn * sa * sa * cp);
  if (lhs >= scale) return result(SphereInView::none, 0.0);
  const double c0 = lhs / scale;
  const double t0 = std::acos(c0), st = std::sqrt((1 - c0) * (1 + c0));
  const double f = (sa * sa * cp * t0 - sa * ca * sp * st + std::asin(sa * st)) * std::numbers::inv_pi;
  return result(SphereInView::part, mn * std::max(f, 0.0));
}

bool outside_ball(const Region& r, const Region& q) {
  const ConvexBody body = q.shape->enclosing_body();
  const double R = body.radius * (1 + 1e-12);
  if ((r.center - body.center).norm() - r.radius > R) return true;
  const Vec3 gap = (r.aabb.lo - body.center).cwiseMax(body.center - r.aabb.hi).cwiseMax(0.0);
  if (gap.norm() > R) return true;
  // r on a larger sphere around q's (concentric spheres, one refined): its
  // points are at least R' − |c' − c| from c, however large its box is.
  const ConvexBody own = r.shape->enclosing_body();
  if (own.kind == ConvexBody::Kind::ball && own.radius - (own.center - body.center).norm() > R) return true;
  // Touching allowed, from the carrier surfaces' geometry: a plane that
  // does not cut the open ball (a sphere resting on a plate), another
  // sphere, cylinder or cone that stays outside it (two spheres, a sphere
  // against a wall); the touching point, where the views return 0, is a set
  // of measure zero.
  const BallClearance clear = ball_clearance(r, body);
  return clear.known && clear.gap >= -1e-12 * body.radius;
}

}  // namespace vfs
