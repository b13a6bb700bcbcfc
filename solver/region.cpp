#include "solver/region.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace vfs {
namespace {

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// plane_offsets for a planar `a`: its front unit normal and a point of it.
std::pair<double, double> plane_offsets(const Region& a, const Region& b) {
  return plane_offsets(a.cone.axis.normalized(), a.anchor, b);
}

// How far every point of `b` lies from the plane of a planar `a`, at least
// (≤ 0 when this says nothing): parallel plates get their separation
// however they are turned, where the boxes of tilted ones overlap (coaxial
// disks at a thin gap, tilted, had been taken for touching; so had a pipe
// just above a tilted plate). Less a relative slack for round-off:
// touching surfaces must stay at ≤ 0.
double off_plane_lower_bound(const Region& a, const Region& b) {
  if (!a.planar) return 0.0;
  const auto [lo, hi] = plane_offsets(a, b);
  const double slack = 1e-12 * (a.anchor.norm() + a.radius + b.center.norm() + b.radius);
  return std::max(lo, -hi) - slack;
}

}  // namespace

std::pair<double, double> plane_offsets(const Vec3& n, const Vec3& p, const Region& b) {
  const auto [lo, hi] = b.shape->extent(n, b.box);
  const double at = n.dot(p);
  return {lo - at, hi - at};
}

Region make_region(const Shape& shape, double sign, const ParamBox& box) {
  Region r;
  r.shape = &shape;
  r.sign = sign;
  r.box = box;
  r.planar = shape.planar();
  r.aabb = shape.bounds(box);
  std::tie(r.center, r.radius) = shape.bounding_ball(box);
  // The shape's cone already holds its orientation; only `flip` remains.
  r.cone = shape.normal_cone(box);
  if (sign * shape.orientation() < 0) r.cone.axis = -r.cone.axis;
  // Area and extents from a 2×2 Gauss sample: estimates only.
  const double g = 0.5 / std::sqrt(3.0);
  double area = 0, lu = 0, lv = 0;
  for (double a : {0.5 - g, 0.5 + g})
    for (double b : {0.5 - g, 0.5 + g}) {
      const SurfacePoint s = shape.eval(box.u0 + a * box.du(), box.v0 + b * box.dv());
      area += 0.25 * s.xu.cross(s.xv).norm();
      lu += 0.25 * s.xu.norm();
      lv += 0.25 * s.xv.norm();
    }
  r.area = area * box.du() * box.dv();
  r.len_u = lu * box.du();
  r.len_v = lv * box.dv();
  r.anchor = shape.eval(box.u0 + 0.5 * box.du(), box.v0 + 0.5 * box.dv()).x;
  if (shape.hull_is_corners()) {
    r.hull_size = 4;
    int k = 0;
    for (double u : {box.u0, box.u1})
      for (double v : {box.v0, box.v1}) r.hull[k++] = shape.eval(u, v).x;
    // The corners' own bounding sphere is tighter than the box's.
    const Vec3 c = 0.25 * (r.hull[0] + r.hull[1] + r.hull[2] + r.hull[3]);
    double rad = 0;
    for (int j = 0; j < 4; ++j) rad = std::max(rad, (r.hull[j] - c).norm());
    if (rad < r.radius) r.center = c, r.radius = rad;
  } else {
    r.hull_size = 8;
    for (int c = 0; c < 8; ++c)
      r.hull[c] = Vec3((c & 1) ? r.aabb.hi.x() : r.aabb.lo.x(), (c & 2) ? r.aabb.hi.y() : r.aabb.lo.y(),
                       (c & 4) ? r.aabb.hi.z() : r.aabb.lo.z());
  }
  return r;
}

void split_region(const Region& r, Region& first, Region& second) {
  ParamBox a = r.box, b = r.box;
  if (r.len_u >= r.len_v) {
    const double m = 0.5 * (r.box.u0 + r.box.u1);
    a.u1 = m, b.u0 = m;
  } else {
    const double m = 0.5 * (r.box.v0 + r.box.v1);
    a.v1 = m, b.v0 = m;
  }
  first = make_region(*r.shape, r.sign, a);
  second = make_region(*r.shape, r.sign, b);
}

double distance_lower_bound(const Region& a, const Region& b) {
  const double spheres = (a.center - b.center).norm() - a.radius - b.radius;
  const Vec3 gap = (a.aabb.lo - b.aabb.hi).cwiseMax(b.aabb.lo - a.aabb.hi).cwiseMax(0.0);
  return std::max({spheres, gap.norm(), off_plane_lower_bound(a, b), off_plane_lower_bound(b, a)});
}

double sampled_distance(const Region& a, const Region& b) {
  constexpr int K = 6;
  Vec3 pa[K * K], pb[K * K];
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      const double s = (i + 0.5) / K, t = (j + 0.5) / K;
      pa[i * K + j] = a.shape->eval(a.box.u0 + s * a.box.du(), a.box.v0 + t * a.box.dv()).x;
      pb[i * K + j] = b.shape->eval(b.box.u0 + s * b.box.du(), b.box.v0 + t * b.box.dv()).x;
    }
  double best = 1e300;
  for (const Vec3& x : pa)
    for (const Vec3& y : pb) best = std::min(best, (x - y).squaredNorm());
  return std::sqrt(best);
}

Facing side_facing(const Region& a, const Region& b) {
  if (a.planar) {
    // Exact: which side of a's plane b lies on.
    const auto [lo, hi] = plane_offsets(a, b);
    // Tolerance: the sizes, and extent()'s padding, which grows with where
    // the regions sit (|x| · 64 ε).
    const double eps = 1e-12 * (a.radius + b.radius + (a.center - b.center).norm()) +
                       1e-13 * (a.anchor.norm() + b.center.norm() + b.radius);
    if (hi <= eps) return Facing::none;
    if (lo >= -eps) return Facing::all;
    return Facing::partial;
  }
  const Vec3 d = b.center - a.center;
  const double dist = d.norm();
  const double reach = a.radius + b.radius;
  if (dist <= reach) return Facing::partial;
  // Directions from a to b lie in a cone of half-angle beta around d; a's
  // normals within its cone's half-angle of the cone's axis.
  const double beta = std::asin(std::min(1.0, reach / dist));
  const double t = angle_between(a.cone.axis, d);
  const double spread = a.cone.half_angle + beta;
  const double half_pi = 0.5 * std::numbers::pi;
  if (t - spread >= half_pi) return Facing::none;
  if (t + spread < half_pi) return Facing::all;
  return Facing::partial;
}

bool front_sees_whole(const Region& a, const Region& b) {
  if (a.planar) {
    if (side_facing(a, b) == Facing::all) return true;
    ConvexBody front;
    front.kind = ConvexBody::Kind::halfspace;
    front.center = a.anchor;
    front.axis = a.cone.axis.normalized();
    return b.shape->inside(front, b.box, 1e-9 * (a.radius + b.radius));
  }
  const ConvexBody body = a.shape->enclosing_body();
  if (body.kind == ConvexBody::Kind::none || a.sign * body.outward_sign > 0) return false;
  if (b.shape == a.shape) return true;  // on the body's boundary
  const double slack = 1e-9 * (body.radius + a.radius + b.radius);
  return b.shape->inside(body, b.box, slack);
}

Facing classify_facing(const Region& a, const Region& b) {
  const Facing ab = side_facing(a, b);
  if (ab == Facing::none) return Facing::none;
  const Facing ba = side_facing(b, a);
  if (ba == Facing::none) return Facing::none;
  return ab == Facing::all && ba == Facing::all ? Facing::all : Facing::partial;
}

}  // namespace vfs
