#pragma once
// The 3-vector type used throughout vfsolve.
#include <Eigen/Core>

namespace vfs {
using Vec3 = Eigen::Vector3d;
}
