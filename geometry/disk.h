#pragma once
#include "geometry/frame.h"
#include "geometry/shape.h"

namespace vfs {
// Disk, annulus or sector: x(ρ, φ) = c + ρ (cos φ e1 + sin φ e2),
// ρ ∈ [inner, outer], φ ∈ [a0, a1] (radians); front = frame.axis.
class Disk final : public Shape {
 public:
  Disk(const Vec3& center, const Frame& frame, double radius, double inner_radius,
       double a0, double a1);
  ParamBox domain() const override;
  SurfacePoint eval(double rho, double phi) const override;
  double area() const override;
  bool planar() const override { return true; }
  Bounds bounds(const ParamBox& box) const override;
  std::pair<double, double> extent(const Vec3& dir, const ParamBox& box) const override;
  NormalCone normal_cone(const ParamBox& box) const override;
  // Exact for bodies whose axis is the disk's normal (a cylinder's or cone's
  // end disk, a hemisphere's base), where the corner test cannot succeed.
  bool inside(const ConvexBody& body, const ParamBox& box, double slack) const override;
  bool blocks_segment(const Vec3& p, const Vec3& q) const override;
 private:
  Vec3 c_;
  Frame f_;
  double r1_, r0_, a0_, a1_;
};
}  // namespace vfs
