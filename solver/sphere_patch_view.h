#pragma once
// The exact inner integral for a piece of a sphere seen from outside, when
// the piece lies wholly in front of the point's tangent plane but does not
// all face the point (a refined sphere's patch seen from a plate below it):
// the part of the (θ, φ) box that faces p is the box cut by p's silhouette
// circle, and Stokes' theorem (contour_view.h) runs around that part —
// the box edges where they face p (each facing interval exact: along a
// latitude or a meridian (x − c)·(p − c) − R² is A cos w + B sin w + C),
// and the silhouette arcs inside the box, whose integral is closed-form
// (|R| is constant along the silhouette, the tangent length √(d² − R²)).
#include <cstdint>

#include "solver/region.h"

namespace vfs {

// Whether q is a piece of a sphere (its θ, φ parametrisation) whose outside
// radiates.
bool is_sphere_piece_outside(const Region& q);

// |m|·F(p → q) for such a q lying wholly in front of p's tangent plane, p
// outside the ball, to the absolute tolerance `tol`. `layout`, if given,
// gets a code of how the silhouette cuts the box (the outer integrand has
// kinks where it changes).
double point_to_sphere_piece(const Vec3& p, const Vec3& m, const Region& q, double tol,
                             int64_t& evaluations, int* layout = nullptr);

}  // namespace vfs
