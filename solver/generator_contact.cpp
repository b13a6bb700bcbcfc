#include "solver/generator_contact.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/contour_view.h"

namespace vfs {

namespace {

// The generator of a cylinder or cone region nearest a plane of front
// normal n (where the outward normal is most against n: r̂ = −n⊥/|n⊥|),
// when it lies in the region's φ range: its r̂ (zero otherwise, or with n
// along the axis: every generator alike) and whether it is an edge of that
// range.
struct LowestGenerator {
  Vec3 rhat = Vec3::Zero();
  bool box_edge = false;
};
LowestGenerator lowest_generator(const Vec3& n, const Region& conic, const ConvexBody& body) {
  LowestGenerator out;
  const Vec3& A = body.axis;
  const Vec3 perp = n - n.dot(A) * A;
  if (!(perp.norm() > 1e-6)) return out;
  const Vec3 rhat = -perp.normalized();
  // φ from the frame the shape measures it in (r̂(0) and r̂(π/2) by
  // evaluation, off the axis).
  const double hm = 0.5 * (conic.box.u0 + conic.box.u1), rho = body.radius_at(hm);
  if (!(rho > 0)) return out;
  const Vec3 base = body.center + hm * A;
  const Vec3 e1 = (conic.shape->eval(hm, 0).x - base) / rho;
  const Vec3 e2 = (conic.shape->eval(hm, 0.5 * std::numbers::pi).x - base) / rho;
  const double period = 2 * std::numbers::pi;
  double phi = std::atan2(rhat.dot(e2), rhat.dot(e1));
  phi -= period * std::floor((phi - conic.box.v0) / period);  // into [v0, v0 + 2π)
  const double slack = 1e-12 * period;
  if (!(phi <= conic.box.v1 + slack || phi >= conic.box.v0 + period - slack)) return out;
  out.rhat = rhat;
  // A whole turn has no edge: its seam is no jump.
  out.box_edge = conic.box.v1 - conic.box.v0 < period - slack &&
                 !(phi > conic.box.v0 + slack && phi < conic.box.v1 - slack);
  return out;
}

// The point of that generator at height h.
Vec3 generator_point(const ConvexBody& body, const Vec3& rhat, double h) {
  return body.center + h * body.axis + std::max(body.radius_at(h), 0.0) * rhat;
}

}  // namespace

GeneratorContact generator_contact(const Region& plane, const Region& conic) {
  GeneratorContact out;
  if (!plane.planar || !facing_part_is_phi_interval(conic)) return out;
  const ConvexBody body = conic.shape->enclosing_body();
  const Vec3 n = plane.cone.axis.normalized();  // the plane's front normal
  const double k = body.slope;
  // The outward normal at angle φ is (r̂(φ) − k A)/√(1 + k²); the plane
  // touches where that is −n, so n·A = k/√(1 + k²) and r̂ = −n⊥/|n⊥|.
  if (std::abs(n.dot(body.axis) - k / std::sqrt(1 + k * k)) > 1e-12) return out;
  const LowestGenerator lowest = lowest_generator(n, conic, body);
  const Vec3& rhat = lowest.rhat;
  if (rhat == Vec3::Zero()) return out;
  // Touching: the generator lies in the plane (it is parallel to it), along
  // the whole surface: decided from its domain's ends, with a slack from
  // where they sit, never from the cell (a pipe tilted by 9e-13 had been
  // touching in its cells near one end and not in the others, which took
  // the smooth path: 1.05e-8 off, estimate 1.8e-9).
  const ParamBox whole = conic.shape->domain();
  const Vec3 first = generator_point(body, rhat, whole.u0), last = generator_point(body, rhat, whole.u1);
  const double gap = std::max(std::abs(n.dot(first - plane.anchor)), std::abs(n.dot(last - plane.anchor)));
  if (gap > 1e-12 * (body.radius + first.norm() + last.norm())) return out;
  out.a = generator_point(body, rhat, conic.box.u0), out.b = generator_point(body, rhat, conic.box.u1);
  const Vec3 along = out.b - out.a;
  if (!(along.norm() > 0)) return out;
  out.across = n.cross(along).normalized();
  out.patch_edge = lowest.box_edge;
  out.touching = true;
  return out;
}

RimFoot rim_foot(const Region& plane, const Region& conic) {
  RimFoot out;
  if (!plane.planar || !facing_part_is_phi_interval(conic)) return out;
  const ConvexBody body = conic.shape->enclosing_body();
  // Cylinders only: measured for them; on a tilted frustum resting on its
  // rim the split towards the foot made estimates worse (1.4e-6 off with
  // an estimate of 2.9e-7 at 1e-6, tilt 0.05), its trace on the plane
  // being what the plate's path misses there.
  if (body.slope != 0) return out;
  const Vec3 n = plane.cone.axis.normalized();
  const Vec3 rhat = lowest_generator(n, conic, body).rhat;
  if (rhat == Vec3::Zero()) return out;
  // Along the generator n · x is linear in the height (ρ is): lowest at an end.
  const Vec3 a = generator_point(body, rhat, conic.box.u0), b = generator_point(body, rhat, conic.box.u1);
  const double ga = n.dot(a - plane.anchor), gb = n.dot(b - plane.anchor);
  // Not a point where the generator is (nearly) level: lying or parallel.
  if (!(std::abs(ga - gb) > 1e-9 * (a - b).norm())) return out;
  out.foot = ga < gb ? a : b;
  out.gap = std::min(ga, gb);
  // Resting on the rim within rounding: touching (else cells would be split
  // towards a gap of 1e-17 until the depth limit).
  if (std::abs(out.gap) <= 1e-12 * (body.radius + out.foot.norm())) out.gap = 0;
  out.known = true;
  return out;
}

bool segment_meets_box(const Vec3& a, const Vec3& b, const Bounds& box, double slack) {
  // Slab clipping of the parameter t ∈ [0, 1].
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const double lo = box.lo[i] - slack, hi = box.hi[i] + slack, d = b[i] - a[i];
    if (std::abs(d) < 1e-300) {
      if (a[i] < lo || a[i] > hi) return false;
      continue;
    }
    double s0 = (lo - a[i]) / d, s1 = (hi - a[i]) / d;
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0), t1 = std::min(t1, s1);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace vfs
