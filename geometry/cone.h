#pragma once
#include "geometry/frame.h"
#include "geometry/shape.h"

namespace vfs {
// Lateral surface of a cone frustum (a cylinder when both radii are equal):
// x(h, φ) = c + h axis + ρ(h) (cos φ e1 + sin φ e2), ρ(h) = r0 + (r1 − r0) h / H,
// h ∈ [0, H], φ ∈ [p0, p1] (radians). x_h × x_φ points towards the axis, so
// orientation() = −1: front = away from the axis.
class Cone final : public Shape {
 public:
  Cone(const Vec3& center, const Frame& frame, double height, double base_radius,
       double top_radius, double p0, double p1);
  ParamBox domain() const override;
  SurfacePoint eval(double h, double phi) const override;
  double orientation() const override { return -1.0; }
  double area() const override;
  Bounds bounds(const ParamBox& box) const override;
  std::pair<double, double> extent(const Vec3& dir, const ParamBox& box) const override;
  NormalCone normal_cone(const ParamBox& box) const override;
  ConvexBody enclosing_body() const override;
  // Exact for half-spaces (a cylinder standing on its base's plane) and for
  // cones or cylinders with a parallel axis (coaxial cylinders).
  bool inside(const ConvexBody& body, const ParamBox& box, double slack) const override;
  bool blocks_segment(const Vec3& p, const Vec3& q) const override;
 private:
  Vec3 c_;
  Frame f_;
  double H_, r0_, r1_, p0_, p1_;
};
}  // namespace vfs
