#pragma once
// The 3-vector type used throughout vfsolve.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace vfs {
using Vec3 = Eigen::Vector3d;
}
