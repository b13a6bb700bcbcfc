#pragma once
// The exact inner integral for a convex planar target hidden in part by
// convex planar blockers: the view factor from a point p (weighted normal m)
// to the part of the target that the blockers hide from it. The blockers are
// clipped to the pyramid from p over the target (the target itself first
// clipped by p's tangent plane), projected centrally from p onto the target's
// plane, merged into disjoint convex pieces, and each piece goes through the
// exact point-to-polygon formula (DESIGN.md §1, 1AI).
#include <vector>

#include "geometry/vec3.h"

namespace vfs {

struct ConvexOutline {
  std::vector<Vec3> v;  // convex, in order
  Vec3 normal;          // unit front normal (the target's receiving side)
};

// |m| · F(p → hidden part of `target`). Zero when p is not in front of it.
double blocked_view_of_polygon(const Vec3& p, const Vec3& m, const ConvexOutline& target,
                               const std::vector<const std::vector<Vec3>*>& blockers);

// The same for one ball (centre c, radius R) as the only blocker, exact:
// the directions from p that meet the ball form a circular cone C (axis
// c − p, half-angle asin(R/|c − p|)), those that reach the target the
// pyramid P over it, and the hidden view is (1/π) ∫_{C ∩ P} m·d dω. In polar
// coordinates (β, φ) about the cone's axis each wall of P bounds β in closed
// form, the β integral is elementary, and the φ integral is Gauss on the
// pieces between the φ where a wall meets the cone's rim or a corner of P
// lies — smooth there. Needs the ball strictly between p and the target's
// plane (every direction through it reaches the plane behind it) and p
// outside it; returns false, leaving `out` alone, otherwise.
bool ball_hidden_view_of_polygon(const Vec3& p, const Vec3& m, const ConvexOutline& target, const Vec3& c,
                                 double R, double& out);

}  // namespace vfs
