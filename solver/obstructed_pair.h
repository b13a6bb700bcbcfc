#pragma once
// The exchange area that third surfaces hide from a pair: ΔS = S_unobstructed
// − S_obstructed = ∫_A ∫_B V_facing · (1 − V_blocked) · kernel. It is
// integrated separately from the unobstructed value (pair_integrator.h) —
// the hidden set lies away from the pair's own touching edges and coincident
// points, so none of their difficulties come back here — and ΔS ≥ 0 makes
// "obstructed ≤ unobstructed" hold by construction.
//
// Outer Gauss over one side with nested orders (n, n + 2) and adaptive
// halving, exact or transition-resolved inner integrals over the other:
// blocked_polygon_view.h when the inner side and every candidate blocker are
// convex planar polygons (or the blocker a whole ball), blocked_cylinder_view.h
// and blocked_annulus_view.h behind one whole cylinder, blocked_region_view.h
// otherwise.
#include "solver/blocked_region_view.h"
#include "solver/occluders.h"
#include "solver/pair_integrator.h"

namespace vfs {

// `a` and `b` may be the same region (a self-view).
PairEstimate hidden_exchange(const Region& a, const Region& b, const Occluders& occ,
                             const std::vector<int>& candidates, double budget, RayCount& count);

// Fixed-order counterpart (the seed method with shadow rays): order × order
// Gauss points on each side, one shadow ray per facing point pair.
double hidden_exchange_fixed(const Region& a, const Region& b, const Occluders& occ,
                             const std::vector<int>& candidates, int order, RayCount& count);

}  // namespace vfs
