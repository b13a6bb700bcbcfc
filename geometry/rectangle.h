#pragma once
#include "geometry/shape.h"

namespace vfs {
// Parallelogram origin + s·u + t·v, (s, t) ∈ [0,1]²; front = u × v.
class Rectangle final : public Shape {
 public:
  Rectangle(const Vec3& origin, const Vec3& u, const Vec3& v);
  ParamBox domain() const override;
  SurfacePoint eval(double s, double t) const override;
  double area() const override;
  bool planar() const override { return true; }
  bool hull_is_corners() const override { return true; }
  bool affine() const override { return true; }
  Bounds bounds(const ParamBox& box) const override;
  NormalCone normal_cone(const ParamBox& box) const override;
  bool blocks_segment(const Vec3& p, const Vec3& q) const override;
 private:
  Vec3 origin_, u_, v_;
};
}  // namespace vfs
