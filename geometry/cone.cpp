// Cone frustum (or cylinder) lateral surface:
// x = c + h axis + ρ(h) (cos φ e1 + sin φ e2), ρ(h) = r0 + (r1 − r0) h / H.
#include "geometry/cone.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/detail.h"
#include "geometry/segment.h"

namespace vfs {

namespace {
// Front (outward) unit normal along the generator at φ: (r̂ − k axis)/√(1 + k²),
// k = dρ/dh. It does not depend on h, and is defined at an apex too.
Vec3 outward(const Frame& f, double k, double phi) {
  const Vec3 r = std::cos(phi) * f.e1 + std::sin(phi) * f.e2;
  return (r - k * f.axis) / std::sqrt(1 + k * k);
}
}  // namespace

Cone::Cone(const Vec3& center, const Frame& frame, double height, double base_radius,
           double top_radius, double p0, double p1)
    : c_(center), f_(frame), H_(height), r0_(base_radius), r1_(top_radius), p0_(p0), p1_(p1) {
  const char* what = base_radius == top_radius ? "cylinder" : "cone";
  if (!detail::finite(center)) detail::fail(what, "center is not finite");
  detail::check_frame(what, frame);
  if (!detail::finite(height) || !(height > 0)) detail::fail(what, "height must be positive");
  if (!detail::finite(base_radius) || base_radius < 0 || !detail::finite(top_radius) ||
      top_radius < 0)
    detail::fail(what, "radii must be non-negative");
  if (!(base_radius > 0 || top_radius > 0)) detail::fail(what, "both radii are zero (zero area)");
  detail::check_angle_range(what, "phi", p0, p1);
}

ParamBox Cone::domain() const { return {0, H_, p0_, p1_}; }

SurfacePoint Cone::eval(double h, double phi) const {
  const double k = (r1_ - r0_) / H_, rho = r0_ + k * h;
  const double c = std::cos(phi), s = std::sin(phi);
  const Vec3 r = c * f_.e1 + s * f_.e2;
  return {c_ + h * f_.axis + rho * r, f_.axis + k * r, rho * (-s * f_.e1 + c * f_.e2)};
}

double Cone::area() const {
  // |x_h × x_φ| = ρ(h) √(1 + k²): integrates to Δφ · (r0 + r1)/2 · slant.
  const double slant = std::hypot(H_, r1_ - r0_);
  return 0.5 * (p1_ - p0_) * (r0_ + r1_) * slant;
}

Bounds Cone::bounds(const ParamBox& box) const {
  // Coordinate k is c_k + h a_k + ρ(h) A_k cos(φ − ψ_k): linear in h (ρ is),
  // so extreme at the h ends; over φ extreme at the φ ends or φ = ψ_k + mπ.
  const std::vector<double> phis = detail::arc_extreme_angles(f_, box.v0, box.v1);
  detail::BoxBuilder bb;
  for (double p : phis)
    for (double h : {box.u0, box.u1}) bb.add(eval(h, p).x);
  return bb.finish(c_.norm() + std::max({H_, std::abs(box.u0), std::abs(box.u1)}) +
                   std::max(r0_, r1_));
}

std::pair<double, double> Cone::extent(const Vec3& dir, const ParamBox& box) const {
  // As bounds(), along dir alone: linear in h, a sinusoid in φ.
  detail::RangeBuilder rb;
  detail::for_each_arc_extreme_along(f_, dir, box.v0, box.v1, [&](double p) {
    for (double h : {box.u0, box.u1}) rb.add(dir.dot(eval(h, p).x));
  });
  return rb.finish(dir.norm() * (c_.norm() + std::max({H_, std::abs(box.u0), std::abs(box.u1)}) +
                                 std::max(r0_, r1_)));
}

NormalCone Cone::normal_cone(const ParamBox& box) const {
  // The normal depends on φ only, and its angle to the normal at the centre
  // φc grows with |φ − φc|: (cos(φ − φc) + k²)/(1 + k²). So the φ ends are the
  // extremes, exactly.
  const double k = (r1_ - r0_) / H_, pc = 0.5 * (box.v0 + box.v1);
  const Vec3 axis = outward(f_, k, pc);
  const double half = std::max(detail::angle_between(axis, outward(f_, k, box.v0)),
                               detail::angle_between(axis, outward(f_, k, box.v1)));
  return {axis, std::min(detail::kPi, half + detail::kAngleMargin)};
}

bool Cone::blocks_segment(const Vec3& p, const Vec3& q) const {
  // |y⊥|² = ρ(h)² along y = p − c + τ d, h = y·axis: a quadratic in τ; a root
  // counts when 0 ≤ h ≤ H (which also keeps it on the right nappe) and φ is
  // in range.
  const Vec3 d = q - p, w = p - c_;
  const double k = (r1_ - r0_) / H_;
  const double wa = w.dot(f_.axis), da = d.dot(f_.axis);
  const Vec3 wp = w - wa * f_.axis, dp = d - da * f_.axis;
  const double r0 = r0_ + k * wa, dr = k * da;
  double t[2];
  const int n = segment::quadratic_roots(dp.dot(dp) - dr * dr, 2 * (wp.dot(dp) - r0 * dr),
                                         wp.dot(wp) - r0 * r0, t);
  for (int j = 0; j < n; ++j) {
    if (!segment::inside(t[j])) continue;
    const double h = wa + t[j] * da;
    if (h < 0 || h > H_) continue;
    const Vec3 x = wp + t[j] * dp;
    if (segment::angle_in(std::atan2(x.dot(f_.e2), x.dot(f_.e1)), p0_, p1_)) return true;
  }
  return false;
}

ConvexBody Cone::enclosing_body() const {
  ConvexBody b;
  b.kind = ConvexBody::Kind::cone;
  b.center = c_;
  b.axis = f_.axis;
  b.radius = r0_;
  b.slope = (r1_ - r0_) / H_;
  b.outward_sign = -1;  // x_h × x_φ points towards the axis
  return b;
}

bool Cone::inside(const ConvexBody& body, const ParamBox& box, double slack) const {
  const double k = (r1_ - r0_) / H_;
  if (body.kind == ConvexBody::Kind::cone && f_.axis.cross(body.axis).norm() <= 1e-12) {
    // Parallel axes (coaxial cylinders): at height h our points are within
    // |Δ⊥| + ρ(h) of the body's axis; both radii are linear in h.
    const Vec3 d = c_ - body.center;
    const double along = f_.axis.dot(body.axis);
    const double perp = (d - d.dot(body.axis) * body.axis).norm();
    for (double h : {box.u0, box.u1}) {
      const double hb = d.dot(body.axis) + along * h;
      if (body.radius_at(hb) < -slack || perp + r0_ + k * h > body.radius_at(hb) + slack) return false;
    }
    return true;
  }
  if (body.kind != ConvexBody::Kind::halfspace) return Shape::inside(body, box, slack);
  // n·(x − p0) = n·(c − p0) + h n·axis + ρ(h) n·r̂(φ) ≥ … − ρ(h) |n⊥|: linear
  // in h, so the bound holds everywhere once it holds at both ends.
  const double tilt = (body.axis - body.axis.dot(f_.axis) * f_.axis).norm();
  for (double h : {box.u0, box.u1})
    if (body.axis.dot(c_ + h * f_.axis - body.center) - (r0_ + k * h) * tilt < -slack) return false;
  return true;
}

}  // namespace vfs
