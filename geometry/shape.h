#pragma once
// A parametric surface piece x(u, v) on a parameter box. Every surface type
// answers these few questions; the solver only ever sees this interface (and,
// in its hot loop, arrays of points sampled from it).
#include <string>
#include <utility>

#include "geometry/convex_body.h"
#include "geometry/vec3.h"

namespace vfs {

struct ParamBox {
  double u0, u1, v0, v1;
  double du() const { return u1 - u0; }
  double dv() const { return v1 - v0; }
};

// A point on the surface and its two partial derivatives.
struct SurfacePoint {
  Vec3 x, xu, xv;
};

// x(u, v) = a + b u + c v + d u v: a bilinear map (the quad).
struct BilinearMap {
  Vec3 a, b, c, d;
};

// Axis-aligned bounding box.
struct Bounds {
  Vec3 lo, hi;
};

// All unit normals of a region lie within `half_angle` (radians) of `axis`.
struct NormalCone {
  Vec3 axis;
  double half_angle;
};

class Shape {
 public:
  virtual ~Shape() = default;
  // The full parameter box (angles in radians).
  virtual ParamBox domain() const = 0;
  // Point and partial derivatives at (u, v).
  virtual SurfacePoint eval(double u, double v) const = 0;
  // +1 or -1: the front (radiating) normal is orientation() * (x_u × x_v).
  // Shapes whose natural parameter order gives the back side return -1.
  virtual double orientation() const { return 1.0; }
  // Exact area of the whole shape (closed form where one exists).
  virtual double area() const = 0;
  // True when the shape lies in one plane (lets the solver use exact formulas).
  virtual bool planar() const { return false; }
  // True when the image of any parameter box lies in the convex hull of its
  // four corner points (affine and bilinear maps): lets the solver bound a
  // region by 4 points instead of its bounding box.
  virtual bool hull_is_corners() const { return false; }
  // The map's coefficients when it is bilinear (quads), else null: lets the
  // solver cut a non-planar patch's view of its own surface exactly.
  virtual const BilinearMap* bilinear_map() const { return nullptr; }
  // True when the map is affine (x_u and x_v constant): a patch's area and
  // centroid then follow from its box in closed form.
  virtual bool affine() const { return false; }
  // Conservative bounds of the image of `box`.
  virtual Bounds bounds(const ParamBox& box) const;
  // The range [lo, hi] of dir · x over the image of `box`, conservative:
  // bounds along one direction of the caller's choosing (a plane's normal,
  // where the axis-aligned box of a tilted patch says little). By default
  // the corners (affine and bilinear shapes: exact) or those of bounds(box);
  // cones, cylinders, disks and spheres find it exactly, up to rounding.
  virtual std::pair<double, double> extent(const Vec3& dir, const ParamBox& box) const;
  // A ball (centre, radius) containing the image of `box`; by default the
  // ball around bounds(box).
  virtual std::pair<Vec3, double> bounding_ball(const ParamBox& box) const;
  // A cone containing every front unit normal over `box`.
  virtual NormalCone normal_cone(const ParamBox& box) const;
  // The convex body whose boundary holds the whole shape, if it has one
  // (spheres, cylinders, cones); Kind::none otherwise.
  virtual ConvexBody enclosing_body() const { return {}; }
  // Whether the image of `box` certainly lies in `body` (within `slack`).
  // By default: the points whose hull contains the image (the corners for
  // affine and bilinear shapes, else the corners of bounds(box)).
  virtual bool inside(const ConvexBody& body, const ParamBox& box, double slack) const;
  // Shadow ray: true when the segment p → q crosses the shape (its whole
  // domain) strictly between its ends (segment::kEnd). Any hit, exact for
  // the analytic surface, not a faceting. Both sides block.
  virtual bool blocks_segment(const Vec3& p, const Vec3& q) const = 0;

  // Front unit normal at (u, v), orientation applied.
  Vec3 front_normal(double u, double v) const;
};

}  // namespace vfs
