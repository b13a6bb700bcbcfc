// Sphere zone: x = c + R (sin θ cos φ e1 + sin θ sin φ e2 + cos θ axis).
#include "geometry/sphere.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/detail.h"
#include "geometry/segment.h"

namespace vfs {

namespace {
// Outward unit normal at (θ, φ), from the formula rather than x_θ × x_φ so
// that it is defined at the poles too.
Vec3 radial(const Frame& f, double theta, double phi) {
  const double st = std::sin(theta);
  return st * std::cos(phi) * f.e1 + st * std::sin(phi) * f.e2 + std::cos(theta) * f.axis;
}
}  // namespace

Sphere::Sphere(const Vec3& center, const Frame& frame, double radius, double t0, double t1,
               double p0, double p1)
    : c_(center), f_(frame), R_(radius), t0_(t0), t1_(t1), p0_(p0), p1_(p1) {
  if (!detail::finite(center)) detail::fail("sphere", "center is not finite");
  detail::check_frame("sphere", frame);
  if (!detail::finite(radius) || !(radius > 0)) detail::fail("sphere", "radius must be positive");
  if (!detail::finite(t0) || !detail::finite(t1)) detail::fail("sphere", "theta is not finite");
  // θ must lie in [0, π]; a rounding-sized overshoot (180° converted to
  // radians) is clamped, anything more is an error.
  const double slack = 1e-9;
  if (t0 < -slack || t1 > detail::kPi + slack) detail::fail("sphere", "theta must lie in [0, 180] degrees");
  t0_ = std::clamp(t0, 0.0, detail::kPi);
  t1_ = std::clamp(t1, 0.0, detail::kPi);
  if (!(t0_ < t1_)) detail::fail("sphere", "theta must be increasing (t0 < t1)");
  detail::check_angle_range("sphere", "phi", p0, p1);
}

ParamBox Sphere::domain() const { return {t0_, t1_, p0_, p1_}; }

SurfacePoint Sphere::eval(double theta, double phi) const {
  const double st = std::sin(theta), ct = std::cos(theta);
  const double sp = std::sin(phi), cp = std::cos(phi);
  return {c_ + R_ * (st * cp * f_.e1 + st * sp * f_.e2 + ct * f_.axis),
          R_ * (ct * cp * f_.e1 + ct * sp * f_.e2 - st * f_.axis),
          (R_ * st) * (-sp * f_.e1 + cp * f_.e2)};
}

double Sphere::area() const { return R_ * R_ * (p1_ - p0_) * (std::cos(t0_) - std::cos(t1_)); }

Bounds Sphere::bounds(const ParamBox& box) const {
  // Coordinate k is c_k + R (sin θ B_k(φ) + cos θ a_k), B_k(φ) = A_k cos(φ − ψ_k).
  // Its extremes over the box are at corners, on an edge where the 1-D
  // sinusoid peaks, or inside where both partials vanish. All of them have
  // φ ∈ {φ ends} ∪ {ψ_k + mπ} and, for that φ, θ ∈ {θ ends} ∪ {atan2(B_k, a_k) + mπ}.
  // Evaluating every such candidate gives the exact box.
  const double ta = box.u0, tb = box.u1, pa = box.v0, pb = box.v1;
  const std::vector<double> phis = detail::arc_extreme_angles(f_, pa, pb);
  detail::BoxBuilder bb;
  for (double p : phis) {
    std::vector<double> thetas{ta, tb};
    for (int k = 0; k < 3; ++k) {
      const double b = f_.e1[k] * std::cos(p) + f_.e2[k] * std::sin(p);
      if (b != 0 || f_.axis[k] != 0)
        detail::for_each_half_turn(std::atan2(b, f_.axis[k]), ta, tb,
                                   [&](double t) { thetas.push_back(t); });
    }
    for (double t : thetas) bb.add(eval(t, p).x);
  }
  return bb.finish(c_.norm() + R_);
}

std::pair<double, double> Sphere::extent(const Vec3& dir, const ParamBox& box) const {
  // As bounds(), along dir alone: d·x = d·c + R (sin θ B(φ) + cos θ a),
  // B(φ) = d·e1 cos φ + d·e2 sin φ, a = d·axis.
  const double ta = box.u0, tb = box.u1, a = dir.dot(f_.axis);
  detail::RangeBuilder rb;
  detail::for_each_arc_extreme_along(f_, dir, box.v0, box.v1, [&](double p) {
    const auto at = [&](double t) { rb.add(dir.dot(eval(t, p).x)); };
    at(ta), at(tb);
    const double b = dir.dot(f_.e1) * std::cos(p) + dir.dot(f_.e2) * std::sin(p);
    if (b != 0 || a != 0) detail::for_each_half_turn(std::atan2(b, a), ta, tb, at);
  });
  return rb.finish(dir.norm() * (c_.norm() + R_));
}

NormalCone Sphere::normal_cone(const ParamBox& box) const {
  // Axis: the normal n_c at the box centre (θc, φc). The angle to n(θ, φ) grows
  // as n·n_c = sin θ sin θc cos(φ − φc) + cos θ cos θc falls; sin θ sin θc ≥ 0,
  // so the worst φ is an end (|φ − φc| = Δφ/2). There n·n_c = Cs sin θ + Cc cos θ,
  // a sinusoid in θ whose minimum is at a θ end or at atan2(Cs, Cc) + mπ.
  // The largest angle is taken over those candidates: exact, not sampled.
  const double ta = box.u0, tb = box.u1, pa = box.v0, pb = box.v1;
  const double tc = 0.5 * (ta + tb), pc = 0.5 * (pa + pb);
  const Vec3 axis = radial(f_, tc, pc);
  const double cs = std::sin(tc) * std::cos(0.5 * (pb - pa)), cc = std::cos(tc);
  std::vector<double> thetas{ta, tb};
  detail::for_each_half_turn(std::atan2(cs, cc), ta, tb, [&](double t) { thetas.push_back(t); });
  double half = 0;
  for (double t : thetas)
    for (double p : {pa, pb}) half = std::max(half, detail::angle_between(axis, radial(f_, t, p)));
  return {axis, std::min(detail::kPi, half + detail::kAngleMargin)};
}

std::pair<Vec3, double> Sphere::bounding_ball(const ParamBox& box) const {
  auto ball = Shape::bounding_ball(box);
  if (R_ < ball.second) ball = {c_, R_};
  return ball;
}

bool Sphere::blocks_segment(const Vec3& p, const Vec3& q) const {
  // |p + τ d − c|² = R², then whether the crossing lies in the zone.
  const Vec3 d = q - p, w = p - c_;
  double t[2];
  const int n = segment::quadratic_roots(d.dot(d), 2 * d.dot(w), w.dot(w) - R_ * R_, t);
  for (int k = 0; k < n; ++k) {
    if (!segment::inside(t[k])) continue;
    const Vec3 x = w + t[k] * d;
    const double z = x.dot(f_.axis), rx = x.dot(f_.e1), ry = x.dot(f_.e2);
    const double theta = std::atan2(std::hypot(rx, ry), z);
    if (theta < t0_ || theta > t1_) continue;
    if (segment::angle_in(std::atan2(ry, rx), p0_, p1_)) return true;
  }
  return false;
}

ConvexBody Sphere::enclosing_body() const {
  ConvexBody b;
  b.kind = ConvexBody::Kind::ball;
  b.center = c_;
  b.radius = R_;
  b.outward_sign = 1;  // x_θ × x_φ points outwards
  return b;
}

bool Sphere::inside(const ConvexBody& body, const ParamBox& box, double slack) const {
  if (body.kind == ConvexBody::Kind::ball)  // concentric or not: the whole sphere
    return (c_ - body.center).norm() + R_ <= body.radius + slack;
  // The whole sphere in front of the plane.
  if (body.kind == ConvexBody::Kind::halfspace && body.axis.dot(c_ - body.center) - R_ >= -slack)
    return true;
  const double along = body.axis.dot(f_.axis);
  if (body.kind != ConvexBody::Kind::halfspace || std::abs(std::abs(along) - 1) > 1e-12)
    return Shape::inside(body, box, slack);
  // n·(x − p0) = n·(c − p0) ± R cos θ, smallest at a θ end (cos is monotone).
  const double lowest = along > 0 ? std::cos(box.u1) : -std::cos(box.u0);
  return body.axis.dot(c_ - body.center) + R_ * lowest >= -slack;
}

}  // namespace vfs
