#pragma once
// The parameters of a surface point: Gauss–Newton on |x(u, v) − target|²
// within a parameter box (where a touching ball's contact point lies in a
// cell, to cut the cell there).
#include "geometry/shape.h"

namespace vfs {

// (u, v) in `box` with x(u, v) within `tol` of `target`; false if there is
// none near (the iteration left the box or did not converge).
bool nearest_parameters(const Shape& shape, const ParamBox& box, const Vec3& target, double tol, double& u,
                        double& v);

}  // namespace vfs
