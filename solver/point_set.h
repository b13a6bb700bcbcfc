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
  void reserve(size_t n);  // room for n points in all (one allocation per array)
  void push(const Vec3& p, const Vec3& n);
};

// Tensor Gauss–Legendre points (nu × nv) over `box` of `shape`; `sign` turns
// x_u × x_v into the radiating normal. Appends to `out`.
void sample_box(const Shape& shape, double sign, const ParamBox& box, int nu, int nv,
                PointSet& out);

// The same box's integral by the Duffy rule about one corner, (u0 or u1,
// v0 or v1) as `high_u`, `high_v` say: the box is cut along the diagonal
// from that corner and each triangle mapped from the unit square by
// (s, t) → corner + s (edge + t side), Jacobian s, n × n Gauss points each
// (2n² in all). An integrand with a direction-dependent limit at the
// corner, f ≈ f₀(direction) + r f₁(direction) (a ball touching the surface
// there), is smooth in (s, t), where tensor Gauss over the box converges
// only algebraically.
void sample_box_duffy(const Shape& shape, double sign, const ParamBox& box, bool high_u, bool high_v,
                      int n, PointSet& out);

}  // namespace vfs
