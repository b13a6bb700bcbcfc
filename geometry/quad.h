#pragma once
#include <array>

#include "geometry/shape.h"

namespace vfs {
// Bilinear patch through 4 points (may be non-planar):
// x(s,t) = (1−s)(1−t) p0 + s(1−t) p1 + s t p2 + (1−s) t p3; front = x_s × x_t.
class Quad final : public Shape {
 public:
  explicit Quad(const std::array<Vec3, 4>& p);
  ParamBox domain() const override;
  SurfacePoint eval(double s, double t) const override;
  double area() const override;  // exact if planar, else quadrature to ~1e-15
  bool planar() const override { return planar_; }
  bool hull_is_corners() const override { return true; }
  const BilinearMap* bilinear_map() const override { return &map_; }
  Bounds bounds(const ParamBox& box) const override;
  // Added: exact from the corner normals (x_s × x_t is affine in (s, t)).
  NormalCone normal_cone(const ParamBox& box) const override;
  bool blocks_segment(const Vec3& p, const Vec3& q) const override;
 private:
  std::array<Vec3, 4> p_;
  BilinearMap map_;  // a = p0, b = p1 − p0, c = p3 − p0, d = the twist
  bool planar_;
  double area_;
};
}  // namespace vfs
