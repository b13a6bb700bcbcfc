#pragma once
// The exact inner integral for curved (and planar) targets seen whole, by
// Stokes' theorem (DESIGN.md §1): for a point p with normal m and a region Q
// whose every point faces p and lies in front of p's tangent plane,
//   |m| F(p → Q) = −(s/2π) ∮_{∂Q} m·(R × dR)/|R|²,  R = x − p,
// around the four edges of Q's parameter box (counter-clockwise in (u, v);
// s = ±1 turns x_u × x_v into Q's front normal). When p lies on Q itself
// (the self-view of a concave patch) the small circle cut out around p adds
// |m|: the horizon of p's tangent plane. Degenerate edges (a pole, an apex)
// contribute nothing. Segments and circle arcs (every edge of a disk,
// cylinder or cone patch) are integrated in closed form (line_arc_edges.h);
// other edges adaptively, graded towards the point of the edge nearest p, so
// touching pairs (p next to a shared edge) and self-views are as cheap as
// far ones.
#include <cstdint>
#include <utility>
#include <vector>

#include "solver/region.h"

namespace vfs {

// |m|·F(p → q) to the absolute tolerance `tol`. The caller guarantees that
// p sees q whole (front_sees_whole both ways); `p_on_q` says p lies on q.
double point_to_region_contour(const Vec3& p, const Vec3& m, const Region& q, bool p_on_q,
                               double tol, int64_t& evaluations);

// ∫ m·(R × dR)/|R|² along the straight parameter segment from (u0, v0) to
// (u0 + du, v0 + dv) of `shape`, R = x − p, to the absolute tolerance `tol`
// (graded towards the segment's point nearest p, like every box edge above;
// always adaptive: for curved edges such as a sphere's, not the closed form).
double contour_segment(const Shape& shape, double u0, double v0, double du, double dv, const Vec3& p,
                       const Vec3& m, double tol, int64_t& evaluations);

// Whether q's own cosine changes sign only along its generators (lines
// φ = const): the outside of a cylinder or cone. Then the part of q facing
// any point is a φ-interval of its box (two at most), found exactly.
bool facing_part_is_phi_interval(const Region& q);

// For such a q: where its generators face p, g(φ) = A cos φ + B sin φ + C > 0
// (the normal is constant along a generator, |n| constant in φ; three
// evaluations give A, B, C).
struct FacingSinusoid {
  double A = 0, B = 0, C = 0;
};
FacingSinusoid facing_sinusoid(const Vec3& p, const Region& q, int64_t& evaluations);

// The sub-intervals of [v0, v1] where g(φ) > 0 (over every period).
std::vector<std::pair<double, double>> positive_phi_intervals(const FacingSinusoid& g, double v0, double v1);

// Where q (a cylinder) lies in front of p's tangent plane when that plane
// runs along its generators (parallel cylinders): m·(x − p) = A cos φ +
// B sin φ + C > 0, the same at any height (taken at mid-height).
FacingSinusoid front_sinusoid(const Vec3& p, const Vec3& m, const Region& q, int64_t& evaluations);

// |m|·F(p → q) for such a q whose every point lies in front of p's tangent
// plane: the contour integral over the φ-intervals of q that face p. With
// `cut_by_tangent_plane` (q's generators along that plane, which may cut
// q), over their parts in front of the plane.
double point_to_facing_part_contour(const Vec3& p, const Vec3& m, const Region& q, double tol,
                                    int64_t& evaluations, bool cut_by_tangent_plane = false);

}  // namespace vfs
