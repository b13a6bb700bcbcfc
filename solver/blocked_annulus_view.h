#pragma once
// The exact-geometry inner integral for a planar disk, annulus or sector
// target across the axis of one whole cylinder blocker (lateral surface,
// 360°, axial range [0, H]), centred on that axis at an axial position in
// [0, H] and not reaching inside the blocker's radius r (the end annuli of
// two coaxial cylinders). For p in the slab [0, H] every segment p → x stays
// in it, so it meets the finite blocker iff its projection across the axis
// meets the blocker's disk (as in blocked_cylinder_view.h).
//
// With p' the projection of p at distance d > r, the ring of radius ρ ≥ r
// is hidden over the φ-interval φ_p + [θ_t + ψ, 2π − θ_t − ψ], where
// θ_t = acos(r/d) is the angle of the tangent points and ρ = r / cos ψ: a
// point of a tangent line at distance S = √(ρ² − r²) past its tangent point
// lies atan(S/r) further round. In (ψ, φ) the hidden set is therefore the
// target's parameter box clipped by two straight lines — convex polygons —
// whose edges are arcs (ψ constant), radial segments (φ constant) or pieces
// of the tangent lines: the view of each is its contour integral
// (contour_view.h) in closed form (line_arc_edges.h). No ray, no sampling,
// no quadrature.
#include <cstdint>

#include "solver/blocked_cylinder_view.h"
#include "solver/region.h"

namespace vfs {

// A planar target x(ρ, φ) = c + ρ (cos φ e1 + sin φ e2) with front normal n.
struct AnnulusTarget {
  Vec3 c, n, e1, e2;
};

// Whether region q is such a target for blocker b (certain: its plane across
// the axis to round-off, its centre on the axis, its axial position inside
// [0, H] with the 1e-12 H slack of blocked_cylinder_view.h, ρ0 ≥ r, and its
// parametrisation the one assumed).
bool coaxial_annulus_target(const Region& q, const CylinderBlocker& b, AnnulusTarget& t);

// |m| · F(p → part of q hidden by b), exact to round-off (`tol` is not
// needed); false (out untouched) when p fails a condition: outside the
// slab, within r (1 + 1e-9) of the axis, not strictly in front of the
// target's plane, some point of q behind p's tangent plane, or on an edge
// of the hidden part.
bool cylinder_hidden_view_of_annulus(const Vec3& p, const Vec3& m, const Region& q, const AnnulusTarget& t,
                                     const CylinderBlocker& b, double tol, int64_t& evaluations, double& out);

}  // namespace vfs
