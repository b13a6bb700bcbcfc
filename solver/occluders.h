#pragma once
// The surfaces that can stand in a line of sight (every surface piece of the
// scene, `role: blocker` ones included), and the per-pair question: which of
// them could block some segment between two regions (shaft culling), and
// does one certainly block every segment (the pair is hidden).
//
// Scenes hold tens of analytic pieces, not millions of facets: a candidate
// list per pair from exact plane tests and bounding volumes is all the
// acceleration the shadow rays need (docs/obstruction.md says why not Embree).
#include <cstdint>
#include <optional>
#include <vector>

#include "io/scene.h"
#include "solver/blocked_cylinder_view.h"
#include "solver/region.h"

namespace vfs {

struct Occluder {
  const Shape* shape = nullptr;
  int surface = 0;
  Region whole;            // the piece's full domain, for bounds and planes
  bool planar = false;
  Vec3 normal;             // unit, when planar
  // Convex outline in order (rectangles, triangles, planar quads): lets a
  // blocker be projected exactly (obstructed_polygon.h).
  std::vector<Vec3> outline;
  Vec3 e1, e2;             // frame of the plane, e1 × e2 = normal (outline counter-clockwise)
  // An earlier occluder with the same outline (the other side of a two-sided
  // plate): it blocks exactly the same segments, so this one is never a
  // candidate.
  int duplicate_of = -1;
  // A whole sphere (θ over [0, π], φ over 360°): the exact ball formula of
  // blocked_polygon_view.h applies.
  bool ball = false;
  Vec3 ball_center;
  double ball_radius = 0;
  // A whole cylinder (lateral, φ over 360°): the exact coaxial formula of
  // blocked_cylinder_view.h applies.
  bool cylinder = false;
  CylinderBlocker cyl;
};

enum class Shadowing {
  unobstructed,  // no occluder can meet a segment between the two regions
  hidden,        // one convex planar occluder meets every such segment
  partial,       // some occluders may block some segments: `candidates`
};

struct ShaftResult {
  Shadowing kind = Shadowing::unobstructed;
  std::vector<int> candidates;  // indices into Occluders::items
};

class Occluders {
 public:
  explicit Occluders(const Scene& scene);

  // Pair of regions on surfaces sa and sb (sa == sb for patches of one surface).
  ShaftResult classify(const Region& a, int sa, const Region& b, int sb) const;

  // Shadow ray against the candidates: any hit, early exit.
  bool blocked(const Vec3& p, const Vec3& q, const std::vector<int>& candidates) const {
    for (int k : candidates)
      if (items_[k].shape->blocks_segment(p, q)) return true;
    return false;
  }

  const std::vector<Occluder>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<Occluder> items_;
  // Per surface: whether a segment between front-facing points of it and
  // another surface can ever cross it again (false for planar surfaces and
  // the outside of spheres, cylinders and cones: their solids are convex).
  std::vector<bool> can_shadow_own_pairs_;
  // Per surface: a single closed-convex-solid piece (sphere, cylinder, cone),
  // so a chord between two of its own points never crosses it.
  std::vector<bool> chords_never_cross_;
};

}  // namespace vfs
