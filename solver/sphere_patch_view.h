#pragma once
// The exact inner integral for a piece of a sphere seen from any point p
// outside its ball (a refined sphere's patch seen from a plate below it, or
// from a patch of another sphere beside it): the part of the (θ, φ) box that
// p sees is the box cut by p's silhouette circle (facing p) and by p's
// tangent plane (in front of p), and Stokes' theorem (contour_view.h) runs
// around that part — the box edges where they face p and lie in front
// (each interval exact: along a latitude or a meridian any affine function
// of the point is A cos w + B sin w + C), the silhouette arcs inside (closed
// form: |R| is the tangent length √(d² − R²) there), and the arcs of the
// tangent plane's circle inside (each adds |m| times the angle it subtends
// at p, since R and dR lie in that plane).
#include <cstdint>

#include "solver/region.h"

namespace vfs {

// Whether q is a piece of a sphere (its θ, φ parametrisation) whose outside
// radiates.
bool is_sphere_piece_outside(const Region& q);

// |m|·F(p → q) for such a q and p outside its ball, to the absolute
// tolerance `tol` (the box edges' share; the rest is closed-form). `layout`, if given,
// gets a code of how the silhouette cuts the box (the outer integrand has
// kinks where it changes).
double point_to_sphere_piece(const Vec3& p, const Vec3& m, const Region& q, double tol,
                             int64_t& evaluations, int* layout = nullptr);

}  // namespace vfs
