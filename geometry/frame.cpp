// make_frame: the (e1, e2, axis) frame that angle parameters are measured in.
#include "geometry/frame.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace vfs {

namespace {
// A ref whose component perpendicular to the axis is below this fraction of
// its length (sine of the angle between them) gives an ill-defined angle 0.
constexpr double kParallelTol = 1e-6;
}  // namespace

Frame make_frame(const Vec3& axis, const std::optional<Vec3>& ref) {
  if (!axis.allFinite()) throw std::invalid_argument("axis is not finite");
  const double an = axis.norm();
  if (!(an > 0)) throw std::invalid_argument("axis is zero");
  const Vec3 a = axis / an;

  Vec3 r;
  if (ref) {
    if (!ref->allFinite()) throw std::invalid_argument("ref is not finite");
    const double rn = ref->norm();
    if (!(rn > 0)) throw std::invalid_argument("ref is zero");
    r = *ref / rn;
    if ((r - r.dot(a) * a).norm() <= kParallelTol)
      throw std::invalid_argument("ref is parallel to the axis");
  } else {
    // Deterministic default: the world axis least aligned with `axis` (lowest
    // index on ties). For axis = z this gives e1 = x, e2 = y, i.e. the usual
    // spherical/cylindrical angles; it is always at least 54.7° from the axis.
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(a[i]) < std::abs(a[k])) k = i;
    r = Vec3::Unit(k);
  }
  // Gram–Schmidt twice: the second pass removes the residue the first leaves
  // when r is close to the axis.
  Vec3 e1 = r - r.dot(a) * a;
  e1 -= e1.dot(a) * a;
  e1.normalize();
  const Vec3 e2 = a.cross(e1);  // so that e1 × e2 = axis
  return Frame{e1, e2, a};
}

}  // namespace vfs
