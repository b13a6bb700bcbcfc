#pragma once
// How far, along each parameter direction of an outer cell, the exact
// polygon inner integral F(p → polygon) (polygon_view.h) stays analytic.
// F is a sum of one term per polygon edge, and each term is singular only
// near its own edge segment (it is analytic across the rest of the edge's
// line): a point 1e-3 above the middle of a plate sees a smooth F, one
// above the plate's edge does not. Along a direction that makes the angle θ
// with an edge, the edge's singularity lies at least min(D / sin θ, distance
// to its end points) away, D the distance to the edge's line — so cells
// beside an edge may be long along it, and need grading only towards it and
// towards its corners.
#include "solver/polygon_view.h"
#include "solver/region.h"

namespace vfs {

struct EdgeReach {
  double u = 0.0, v = 0.0;  // lower bounds, physical length, along u and along v
};

// For a cell of a planar region. Where the cell's corners are not known
// (hull_size != 4) both directions get the isotropic bound from its ball.
EdgeReach polygon_edge_reach(const Region& cell, const Polygon4& poly);

// Distance from p to the polygon (exact): to the foot of p on its plane
// where that lies inside, else to the nearest edge.
double distance_to_polygon(const Polygon4& poly, const Vec3& p);

// Distance between two segments [p0, p1] and [q0, q1] (exact).
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace vfs
