#pragma once
// The 2AI kernel summed over all point pairs of two point sets:
//   Σ_a Σ_b max(0, n_a·r) · max(0, −n_b·r) / (π |r|⁴),  r = x_b − x_a,
// i.e. the exchange area A_i F_ij by quadrature, counting only point pairs
// that face each other. Coincident points (r = 0) contribute nothing.
#include "solver/point_set.h"

namespace vfs {

double kernel_sum(const PointSet& a, const PointSet& b);

// View factor from one point `p` with weighted normal `m` to the point set
// `b`, times |m|: Σ_b max(0, m·r) · max(0, −n_b·r) / (π |r|⁴).
double kernel_sum_point(const Vec3& p, const Vec3& m, const PointSet& b);

}  // namespace vfs
