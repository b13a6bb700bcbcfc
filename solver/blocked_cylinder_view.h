#pragma once
// The exact inner integral for a target on the inside of a cylinder hidden by
// one whole coaxial cylinder (lateral surface, 360°, axial range [0, H]), for
// points p whose axial coordinate lies in that range, as do all of the
// target's points. Then every segment p → x stays in the slab [0, H] (it is
// convex), so it meets the finite blocker iff it meets the infinite one:
// blocking is a 2-D question in the plane across the axis. With p outside the
// blocker's disk (radius r) and the target's circle (radius R > r), what p
// cannot see of that circle is one arc, symmetric about the direction
// opposite p: the far intersections of the rays of the tangent wedge. Its
// ends are where the tangent lines leave the circle, at distance
// t = √(d² − r²) + √(R² − r²) from p' (d = |p'|, p' the projection), i.e. at
// the angle θ_e = atan2((s + S) r, r² − s S) from p' about the axis
// (s = √(d² − r²), S = √(R² − r²)): the hidden arc is φ_p + [θ_e, 2π − θ_e].
// The hidden view is the exact contour integral (contour_view.h) over the
// target's box restricted to that φ-interval; no ray, no sampling.
#include <cstdint>

#include "solver/region.h"

namespace vfs {

struct CylinderBlocker {
  Vec3 base, axis;  // axis unit; lateral surface over axial [0, height]
  double radius = 0, height = 0;
};

// A target region on the inside of a cylinder coaxial with the blocker, with
// its φ frame: x(h, φ) = c + h a + R (cos φ e1 + sin φ e2).
struct CoaxialTarget {
  Vec3 c, a, e1, e2;
  double R = 0;
};

// Whether the region is such a target for blocker `b` (certain: coaxial to
// round-off, R > r, its axial range inside the blocker's with a slack of
// 1e-12 of the height; docs/obstruction.md says why that slack is harmless).
bool coaxial_cylinder_target(const Region& q, const CylinderBlocker& b, CoaxialTarget& t);

// |m| · F(p → part of q hidden by b), to about `tol` absolute; false (out
// untouched) when p fails the conditions (outside the slab, inside or on the
// blocker's disk, outside the target's circle, or some hidden point of q
// behind p's tangent plane).
bool cylinder_hidden_view_of_coaxial(const Vec3& p, const Vec3& m, const Region& q, const CoaxialTarget& t,
                                     const CylinderBlocker& b, double tol, int64_t& evaluations, double& out);

}  // namespace vfs
