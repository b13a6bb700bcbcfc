#pragma once
// The exact inner integral for a whole sphere seen from outside: a point p
// with normal m whose tangent plane has the whole sphere (centre c, radius R)
// in front of it sees F(p → sphere) = (R/d)² m̂·(c − p)/d, d = |c − p| — the
// sphere's silhouette is a circle, whatever the sphere's parametrisation.
#include "solver/region.h"

namespace vfs {

// Whether `q` is a whole sphere (its full θ and φ ranges) with the outside
// radiating.
bool is_whole_sphere_outside(const Region& q);

// |m|·F(p → q) for such a q lying wholly in front of p's tangent plane.
double point_to_whole_sphere(const Vec3& p, const Vec3& m, const Region& q);

// How much of the sphere p's tangent plane leaves in front of it.
enum class SphereInView { none, part, whole };

// |m|·F(p → q) for such a q and any p outside its ball, the sphere's part
// behind p's tangent plane cut off — exact, in direction space: p sees the
// sphere as a cone of half-angle α (sin α = R/d) around a = (c − p)/d, and
// with φ the angle between m and a the half-space m·ω > 0 keeps the arc
// |t| < t0 of the cone's rim circle, cos t0 = −cot α cot φ. The contour
// integral around that arc and the chord closing it in the tangent plane is
//   F = [sin²α cos φ t0 − sin α cos α sin φ sin t0 + asin(sin α sin t0)] / π,
// and sin²α cos φ (the whole sphere) when t0 = π. `in_view`, if given, says
// which case p is in (the outer integrand has kinks where it changes).
double point_to_clipped_sphere(const Vec3& p, const Vec3& m, const Region& q,
                               SphereInView* in_view = nullptr);

// Whether every point of `r` lies outside the open ball of the sphere `q`
// (certain: by r's bounding box and ball, by r on a sphere enclosing that
// ball, or by the distance from r's plane, sphere, cylinder or cone to the
// ball, touching allowed).
bool outside_ball(const Region& r, const Region& q);

}  // namespace vfs
