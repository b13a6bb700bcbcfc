#include "solver/generator_contact.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/contour_view.h"

namespace vfs {

GeneratorContact generator_contact(const Region& plane, const Region& conic) {
  GeneratorContact out;
  if (!plane.planar || !facing_part_is_phi_interval(conic)) return out;
  const ConvexBody body = conic.shape->enclosing_body();
  const Vec3 n = plane.cone.axis.normalized();  // the plane's front normal
  const Vec3& A = body.axis;
  const double k = body.slope;
  // The outward normal at angle φ is (r̂(φ) − k A)/√(1 + k²); the plane
  // touches where that is −n, so n·A = k/√(1 + k²) and r̂ = −n⊥/|n⊥|.
  const double scale = conic.radius + plane.radius;
  if (std::abs(n.dot(A) - k / std::sqrt(1 + k * k)) > 1e-12) return out;
  const Vec3 perp = n - n.dot(A) * A;
  if (!(perp.norm() > 1e-6)) return out;
  const Vec3 rhat = -perp.normalized();
  // Is that generator inside the region's φ range? φ from the frame the
  // shape measures it in (r̂(0) and r̂(π/2) by evaluation, off the axis).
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
  // Touching: the generator lies in the plane (it is parallel to it).
  const auto at = [&](double h) { return Vec3(body.center + h * A + std::max(body.radius_at(h), 0.0) * rhat); };
  out.a = at(conic.box.u0), out.b = at(conic.box.u1);
  const double gap = std::max(std::abs(n.dot(out.a - plane.anchor)), std::abs(n.dot(out.b - plane.anchor)));
  if (gap > 1e-12 * scale) return out;
  const Vec3 along = out.b - out.a;
  if (!(along.norm() > 0)) return out;
  out.across = n.cross(along).normalized();
  out.patch_edge = !(phi > conic.box.v0 + slack && phi < conic.box.v1 - slack);
  out.touching = true;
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
