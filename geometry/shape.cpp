// Shape: the front normal, and fallback bounds / normal cones for shapes that
// have no analytic ones. The fallbacks sample the box on a grid and enlarge
// the result by a margin derived from the sample spacing: conservative by
// margin (for any shape smooth at the grid scale), not by proof. Every shape
// of vfsolve overrides them with exact, certainly conservative versions.
#include "geometry/shape.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/detail.h"

namespace vfs {

namespace {
constexpr int kCells = 16;  // fallback sampling grid: kCells × kCells cells

// Unit x_u × x_v, or false where it (nearly) vanishes: a collapsed edge or a
// pole of the parametrisation. The test is relative to |x_u| + |x_v| so that
// one vanishing derivative (x_φ at a sphere pole) is caught too.
bool unit_cross(const SurfacePoint& p, Vec3& n) {
  const Vec3 c = p.xu.cross(p.xv);
  const double s = p.xu.norm() + p.xv.norm();
  const double cn = c.norm();
  if (!(cn > 1e-14 * s * s)) return false;
  n = c / cn;
  return true;
}
}  // namespace

Vec3 Shape::front_normal(double u, double v) const {
  Vec3 n;
  if (unit_cross(eval(u, v), n)) return orientation() * n;
  // Degenerate point (triangle apex, sphere pole, cone apex, disk centre):
  // the normal there is the limit from inside, taken at a point moved a tiny
  // fraction of the way to the domain centre (error ~1e-12 rad at a pole).
  const ParamBox d = domain();
  const double uc = 0.5 * (d.u0 + d.u1), vc = 0.5 * (d.v0 + d.v1);
  for (double t : {1e-12, 1e-10, 1e-8, 1e-6})
    if (unit_cross(eval(u + t * (uc - u), v + t * (vc - v)), n)) return orientation() * n;
  throw std::domain_error("front_normal: the surface normal vanishes around this point");
}

Bounds Shape::bounds(const ParamBox& box) const {
  // Any point of a grid cell is within (|x_u| hu + |x_v| hv)/2 of a sample to
  // first order; the margin is twice that, with the largest derivatives seen,
  // to leave room for the second-order term.
  const double hu = box.du() / kCells, hv = box.dv() / kCells;
  detail::BoxBuilder bb;
  double mu = 0, mv = 0, scale = 0;
  for (int i = 0; i <= kCells; ++i)
    for (int j = 0; j <= kCells; ++j) {
      const SurfacePoint p = eval(box.u0 + i * hu, box.v0 + j * hv);
      bb.add(p.x);
      mu = std::max(mu, p.xu.norm());
      mv = std::max(mv, p.xv.norm());
      scale = std::max(scale, p.x.lpNorm<Eigen::Infinity>());
    }
  Bounds b = bb.finish(scale);
  const double margin = mu * std::abs(hu) + mv * std::abs(hv);
  b.lo -= Vec3::Constant(margin);
  b.hi += Vec3::Constant(margin);
  return b;
}

NormalCone Shape::normal_cone(const ParamBox& box) const {
  // Axis: the normal at the box centre. Half-angle: the largest angle to a
  // sampled normal, plus the largest angle between neighbouring samples
  // (twice the first-order change over the half cell that separates any
  // point from its nearest sample).
  const double hu = box.du() / kCells, hv = box.dv() / kCells;
  Vec3 n[kCells + 1][kCells + 1];
  bool ok[kCells + 1][kCells + 1];
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i <= kCells; ++i)
    for (int j = 0; j <= kCells; ++j) {
      ok[i][j] = unit_cross(eval(box.u0 + i * hu, box.v0 + j * hv), n[i][j]);
      if (ok[i][j]) sum += n[i][j];
    }
  Vec3 axis;
  if (!unit_cross(eval(box.u0 + 0.5 * box.du(), box.v0 + 0.5 * box.dv()), axis)) {
    if (!(sum.norm() > 0)) return {Vec3::UnitZ(), detail::kPi};  // nothing known: all directions
    axis = sum.normalized();
  }
  double spread = 0, step = 0;
  for (int i = 0; i <= kCells; ++i)
    for (int j = 0; j <= kCells; ++j) {
      if (!ok[i][j]) continue;
      spread = std::max(spread, detail::angle_between(axis, n[i][j]));
      if (i < kCells && ok[i + 1][j]) step = std::max(step, detail::angle_between(n[i][j], n[i + 1][j]));
      if (j < kCells && ok[i][j + 1]) step = std::max(step, detail::angle_between(n[i][j], n[i][j + 1]));
    }
  const double half = std::min(detail::kPi, spread + step + detail::kAngleMargin);
  return {orientation() * axis, half};
}

bool Shape::inside(const ConvexBody& body, const ParamBox& box, double slack) const {
  if (hull_is_corners()) {
    for (double u : {box.u0, box.u1})
      for (double v : {box.v0, box.v1})
        if (!body.contains(eval(u, v).x, slack)) return false;
    return true;
  }
  const Bounds b = bounds(box);
  for (int c = 0; c < 8; ++c) {
    const Vec3 x((c & 1) ? b.hi.x() : b.lo.x(), (c & 2) ? b.hi.y() : b.lo.y(),
                 (c & 4) ? b.hi.z() : b.lo.z());
    if (!body.contains(x, slack)) return false;
  }
  return true;
}

std::pair<double, double> Shape::extent(const Vec3& dir, const ParamBox& box) const {
  detail::RangeBuilder rb;
  if (hull_is_corners()) {
    // An affine or bilinear map is linear along each parameter: its extremes
    // along any direction are at the corners (padded for the rounding of
    // points eval() computes between them).
    double scale = 0;
    for (double u : {box.u0, box.u1})
      for (double v : {box.v0, box.v1}) {
        const Vec3 x = eval(u, v).x;
        rb.add(dir.dot(x)), scale = std::max(scale, x.norm());
      }
    return rb.finish(scale * dir.norm());
  }
  const Bounds b = bounds(box);
  for (int c = 0; c < 8; ++c)
    rb.add(dir.dot(Vec3((c & 1) ? b.hi.x() : b.lo.x(), (c & 2) ? b.hi.y() : b.lo.y(), (c & 4) ? b.hi.z() : b.lo.z())));
  return rb.finish(0);
}

std::pair<Vec3, double> Shape::bounding_ball(const ParamBox& box) const {
  const Bounds b = bounds(box);
  return {0.5 * (b.lo + b.hi), 0.5 * (b.hi - b.lo).norm()};
}

}  // namespace vfs
