#pragma once
// The exact inner integral for planar polygon targets (DESIGN.md §1, "1AI"):
// the view factor from a point p with normal m to a convex planar polygon is
//   F = (1/2π) Σ_k γ_k m̂·(R_k × R_{k+1}) / |R_k × R_{k+1}|,  R_k = v_k − p,
// γ_k the angle between R_k and R_{k+1}, valid when the polygon lies in
// front of p; so the polygon is first clipped by p's tangent plane.
#include <array>

#include "geometry/vec3.h"

namespace vfs {

struct Polygon4 {
  std::array<Vec3, 4> v;  // convex, in order (a repeated vertex is allowed)
  Vec3 normal;            // unit front normal
};

// |m| · F(p → polygon), m the weighted normal at p. Zero when p is on or
// behind the polygon's plane.
double point_to_polygon(const Vec3& p, const Vec3& m, const Polygon4& poly);

}  // namespace vfs
