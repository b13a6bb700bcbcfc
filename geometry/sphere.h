#pragma once
#include "geometry/frame.h"
#include "geometry/shape.h"

namespace vfs {
// Sphere zone: x(θ, φ) = c + R (sin θ cos φ e1 + sin θ sin φ e2 + cos θ axis),
// θ ∈ [t0, t1] polar angle from the axis, φ ∈ [p0, p1] (radians);
// x_θ × x_φ = R² sin θ · outward: front = outward.
class Sphere final : public Shape {
 public:
  Sphere(const Vec3& center, const Frame& frame, double radius, double t0, double t1,
         double p0, double p1);
  ParamBox domain() const override;
  SurfacePoint eval(double theta, double phi) const override;
  double area() const override;
  Bounds bounds(const ParamBox& box) const override;
  std::pair<double, double> extent(const Vec3& dir, const ParamBox& box) const override;
  // The smaller of the sphere itself and the ball around the box bounds.
  std::pair<Vec3, double> bounding_ball(const ParamBox& box) const override;
  NormalCone normal_cone(const ParamBox& box) const override;
  ConvexBody enclosing_body() const override;
  // Exact for half-spaces normal to the axis (a hemisphere on its base); for
  // balls by the whole sphere (concentric spheres).
  bool inside(const ConvexBody& body, const ParamBox& box, double slack) const override;
  bool blocks_segment(const Vec3& p, const Vec3& q) const override;
 private:
  Vec3 c_;
  Frame f_;
  double R_, t0_, t1_, p0_, p1_;
};
}  // namespace vfs
