#pragma once
// A region of one shape piece — a patch or a part of one during adaptive
// subdivision — with the cheap, conservative bounds that classify pairs.
#include <array>
#include <utility>

#include "geometry/shape.h"

namespace vfs {

struct Region {
  const Shape* shape = nullptr;
  double sign = 1.0;      // turns x_u × x_v into the radiating normal
  ParamBox box{};
  Bounds aabb{};
  Vec3 center;            // of the bounding sphere
  double radius = 0.0;    // of the bounding sphere
  NormalCone cone{};      // front unit normals
  double area = 0.0;      // estimate (for budgets and magnitudes)
  double len_u = 0.0, len_v = 0.0;  // physical extent along u and v
  bool planar = false;
  // Points whose convex hull contains the region: its 4 corners for affine
  // and bilinear shapes, else the 8 corners of `aabb`.
  std::array<Vec3, 8> hull;
  int hull_size = 0;
  Vec3 anchor;  // a point of the region (on its plane, when planar)
};

Region make_region(const Shape& shape, double sign, const ParamBox& box);

// Halves the region across its physically longer parameter direction.
void split_region(const Region& r, Region& first, Region& second);

// A lower bound of the distance between any point of `a` and any of `b`.
double distance_lower_bound(const Region& a, const Region& b);

// The range of n · (x − p) over the points x of `b` (n a unit normal, p a
// point of its plane): exact up to rounding (Shape::extent), where b's
// axis-aligned box would reach far across the plane of a tilted patch.
std::pair<double, double> plane_offsets(const Vec3& n, const Vec3& p, const Region& b);

// The smallest distance between points of 6 × 6 samples of each region:
// an estimate (from above) of the true distance, for choosing orders where
// the bounds cannot separate the regions (one inside the other).
double sampled_distance(const Region& a, const Region& b);

enum class Facing {
  none,     // no point pair faces each other: contributes exactly zero
  all,      // every point pair faces each other: the integrand is smooth
  partial,  // the visibility cut may pass through the pair
};

// How the front side of `a` faces `b`: `all` when b lies in front of the
// tangent plane at every point of a, `none` when nowhere, else `partial`.
// Certain: by the exact side of a's plane for a planar a, else by normal
// cones and bounding spheres.
Facing side_facing(const Region& a, const Region& b);

// Certain, touching allowed: every point of `b` lies on or in front of the
// tangent plane at every point of `a`. True for a planar `a` with `b` on its
// front side, and for a curved `a` whose front side is the inside of a convex
// body (the inside of a sphere, cylinder or cone) that holds `b`.
bool front_sees_whole(const Region& a, const Region& b);

// Both sides together: none if either side is none, all if both are all.
Facing classify_facing(const Region& a, const Region& b);

}  // namespace vfs
