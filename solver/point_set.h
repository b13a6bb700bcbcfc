#pragma once
// Quadrature points of a region of a surface, as plain arrays: what the hot
// loop sees. `n` folds together the Gauss weight, the parameter-box size and
// the front-oriented unnormalised normal x_u × x_v, so that Σ |n| ≈ area.
#include <vector>

#include "geometry/shape.h"

namespace vfs {

struct PointSet {
  std::vector<double> x, y, z;     // positions
  std::vector<double> nx, ny, nz;  // weighted front normals
  int size() const { return int(x.size()); }
  void clear();
  void push(const Vec3& p, const Vec3& n);
};

// Tensor Gauss–Legendre points (nu × nv) over `box` of `shape`; `sign` turns
// x_u × x_v into the radiating normal. Appends to `out`.
void sample_box(const Shape& shape, double sign, const ParamBox& box, int nu, int nv,
                PointSet& out);

}  // namespace vfs
