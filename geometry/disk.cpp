// Disk, annulus or sector: x = c + ρ (cos φ e1 + sin φ e2).
#include "geometry/disk.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/detail.h"
#include "geometry/segment.h"

namespace vfs {

Disk::Disk(const Vec3& center, const Frame& frame, double radius, double inner_radius, double a0,
           double a1)
    : c_(center), f_(frame), r1_(radius), r0_(inner_radius), a0_(a0), a1_(a1) {
  if (!detail::finite(center)) detail::fail("disk", "center is not finite");
  detail::check_frame("disk", frame);
  if (!detail::finite(radius) || !(radius > 0)) detail::fail("disk", "radius must be positive");
  if (!detail::finite(inner_radius) || inner_radius < 0)
    detail::fail("disk", "inner_radius must be non-negative");
  if (!(inner_radius < radius)) detail::fail("disk", "inner_radius must be less than radius");
  detail::check_angle_range("disk", "angles", a0, a1);
}

ParamBox Disk::domain() const { return {r0_, r1_, a0_, a1_}; }

SurfacePoint Disk::eval(double rho, double phi) const {
  const double c = std::cos(phi), s = std::sin(phi);
  const Vec3 radial = c * f_.e1 + s * f_.e2;
  return {c_ + rho * radial, radial, rho * (-s * f_.e1 + c * f_.e2)};
}

double Disk::area() const { return 0.5 * (a1_ - a0_) * (r1_ * r1_ - r0_ * r0_); }

Bounds Disk::bounds(const ParamBox& box) const {
  // Coordinate k is c_k + ρ A_k cos(φ − ψ_k): linear in ρ, so extreme at the
  // box's ρ ends, and over φ extreme at the φ ends or where φ = ψ_k + mπ
  // (the arc's extreme points). Those candidates give the exact box.
  const std::vector<double> phis = detail::arc_extreme_angles(f_, box.v0, box.v1);
  detail::BoxBuilder bb;
  for (double p : phis)
    for (double r : {box.u0, box.u1}) bb.add(eval(r, p).x);
  return bb.finish(c_.norm() + std::max({r1_, std::abs(box.u0), std::abs(box.u1)}));
}

std::pair<double, double> Disk::extent(const Vec3& dir, const ParamBox& box) const {
  // As bounds(), along dir alone: linear in ρ, a sinusoid in φ.
  detail::RangeBuilder rb;
  detail::for_each_arc_extreme_along(f_, dir, box.v0, box.v1, [&](double p) {
    for (double r : {box.u0, box.u1}) rb.add(dir.dot(eval(r, p).x));
  });
  return rb.finish(dir.norm() * (c_.norm() + std::max({r1_, std::abs(box.u0), std::abs(box.u1)})));
}

NormalCone Disk::normal_cone(const ParamBox&) const { return {f_.axis, 0.0}; }  // planar

bool Disk::blocks_segment(const Vec3& p, const Vec3& q) const {
  const Vec3 d = q - p;
  const double dn = f_.axis.dot(d);
  if (dn == 0) return false;
  const double tau = f_.axis.dot(c_ - p) / dn;
  if (!segment::inside(tau)) return false;
  const Vec3 w = p + tau * d - c_;
  const double x = w.dot(f_.e1), y = w.dot(f_.e2), rho = std::hypot(x, y);
  if (rho < r0_ || rho > r1_) return false;
  return segment::angle_in(std::atan2(y, x), a0_, a1_);
}

bool Disk::inside(const ConvexBody& body, const ParamBox& box, double slack) const {
  // Points c + ρ r̂(φ), ρ ≤ box.u1: within |Δ⊥| + ρ of the body's axis (or
  // centre) at the disk plane's offset Δ∥ along the axis; at most ρ times the
  // tilt behind a plane through c.
  const Vec3 d = c_ - body.center;
  const double rho = std::max(std::abs(box.u0), std::abs(box.u1));
  if (body.kind == ConvexBody::Kind::halfspace) {
    const double tilt = (body.axis - body.axis.dot(f_.axis) * f_.axis).norm();
    return d.dot(body.axis) - rho * tilt >= -slack;
  }
  if (body.kind == ConvexBody::Kind::ball) {
    const double par = d.dot(f_.axis);
    const double perp = (d - par * f_.axis).norm();
    return std::hypot(par, perp + rho) <= body.radius + slack;
  }
  if (body.kind == ConvexBody::Kind::cone && f_.axis.cross(body.axis).norm() <= 1e-12) {
    const double h = d.dot(body.axis);
    const double perp = (d - h * body.axis).norm();
    return body.radius_at(h) >= -slack && perp + rho <= body.radius_at(h) + slack;
  }
  return Shape::inside(body, box, slack);
}

}  // namespace vfs
