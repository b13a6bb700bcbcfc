#pragma once
// The inner integral of the 2AI kernel for one point, with the visibility cut
// resolved: F(p → Q)·|m| = ∫_Q max(0, m·r) max(0, −n_q·r) / (π |r|⁴) du dv.
// Where the cut (either cosine changing sign) crosses Q, Q's parameter box
// is split at the cut — by root finding along u = const lines and along the
// v = v0, v1 edges — so that Gauss only ever sees smooth pieces. This is the
// treatment of partly back-facing pairs (DESIGN.md §1).
#include <cstdint>

#include "solver/region.h"

namespace vfs {

double point_to_region(const Vec3& p, const Vec3& m, const Region& q, int order,
                       int64_t& evaluations);

// A whole pair by outer Gauss over `a` (order × order) and the cut-resolving
// inner integral over `b` at `inner_order`.
double partial_pair(const Region& a, const Region& b, int order, int inner_order,
                    int64_t& evaluations);

}  // namespace vfs
