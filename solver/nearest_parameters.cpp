#include "solver/nearest_parameters.h"

#include <algorithm>

namespace vfs {

bool nearest_parameters(const Shape& shape, const ParamBox& box, const Vec3& target, double tol, double& u,
                        double& v) {
  u = 0.5 * (box.u0 + box.u1), v = 0.5 * (box.v0 + box.v1);
  for (int it = 0; it < 50; ++it) {
    const SurfacePoint s = shape.eval(u, v);
    const Vec3 r = target - s.x;
    if (r.norm() <= tol) return true;
    // Normal equations of the linearised fit, J = [x_u x_v].
    const double a = s.xu.dot(s.xu), b = s.xu.dot(s.xv), c = s.xv.dot(s.xv);
    const double det = a * c - b * b;
    if (!(det > 0)) return false;
    const double ru = s.xu.dot(r), rv = s.xv.dot(r);
    u = std::clamp(u + (c * ru - b * rv) / det, box.u0, box.u1);
    v = std::clamp(v + (a * rv - b * ru) / det, box.v0, box.v1);
  }
  return (target - shape.eval(u, v).x).norm() <= tol;
}

}  // namespace vfs
