#pragma once
// Pairs of regions of one non-planar bilinear surface x = a + b u + c v +
// d u v (a quad seeing itself, its own neighbouring patches). The chord
// from p = x(u, v) to y = x(u + Δu, v + Δv) is r = x_u Δu + x_v Δv + d Δu Δv
// exactly, so n_p · r = [b, c, d] Δu Δv = −n_y · r (n = x_u × x_v): y and p
// face each other exactly where sign · [b, c, d] Δu Δv > 0 — two opposite
// quadrants of parameter space cut along p's parameter lines — and there
// the kernel is K² Δu² Δv² / (π |r|⁴), K = [b, c, d]: bounded, and smooth
// in polar-like coordinates about p.
#include <cstdint>

#include "solver/region.h"

namespace vfs {

// Both regions on the same non-planar bilinear shape, same side.
bool same_bilinear_surface(const Region& a, const Region& b);

// Exact: none when no point pair of the two boxes faces each other (their
// parameter ranges apart or touching in both directions, the wrong
// quadrants), all when every pair does, else partial.
Facing bilinear_facing(const Region& a, const Region& b);

// |n_p| F(p → the part of `q` p faces), p = x(u, v) of q's surface
// (n_p = x_u × x_v, unnormalised), to the absolute tolerance `tol`: each
// quadrant's part of q's box by inclusion–exclusion of rectangles with a
// corner at p, each the two triangles from p in Duffy coordinates (the
// kernel analytic there), by nested Gauss, bisected until two orders agree.
double point_to_bilinear_part(const Region& q, double u, double v, double tol, int64_t& evaluations);

}  // namespace vfs
