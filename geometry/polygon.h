#pragma once
// A simple planar polygon (convex or not) is split into triangles by ear
// clipping; each triangle becomes one Triangle piece of the surface.
#include <array>
#include <vector>

#include "geometry/vec3.h"

namespace vfs {

// Vertices in order; front side by the right-hand rule. Returns triangles
// whose winding matches the polygon's. Throws std::invalid_argument with a
// plain-words reason (fewer than 3 vertices, not coplanar within 1e-9 of its
// size, zero area, self-intersecting, repeated vertices).
std::vector<std::array<Vec3, 3>> triangulate_polygon(const std::vector<Vec3>& vertices);

// Exact area of a planar polygon (vector shoelace).
double polygon_area(const std::vector<Vec3>& vertices);

}  // namespace vfs
