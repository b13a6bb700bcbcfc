#pragma once
// Where a plane touches the outside of a cylinder or cone along a generator
// (a pipe lying on a plate). Seen from the plate, the outer integrand
// F(p → pipe) is singular on that line: at its two end points it depends
// on the direction from them only (F → 1 beside the line, → 0 beyond its
// ends), and when the pipe's patch ends at the contact generator it jumps
// across the whole line. The contact is found from the two surfaces'
// geometry, not from bounding boxes (every plate cell under the pipe has a
// box that meets the pipe's).
#include "solver/region.h"

namespace vfs {

struct GeneratorContact {
  bool touching = false;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // the contact segment, over the conic region's heights
  Vec3 across = Vec3::Zero();               // unit, in the plane, perpendicular to the segment
  bool patch_edge = false;  // the generator is an edge of the conic region's φ range: F jumps across the line
};

// `plane` planar, `conic` the outside of a cylinder or cone: the generator of
// `conic` (within its parameter box, edges included) that lies in the plane,
// if the plane is tangent to the body there.
GeneratorContact generator_contact(const Region& plane, const Region& conic);

// Where a cylinder region (outside) comes nearest a plane at one
// point, an end of its lowest generator (a pipe tilted a little over a
// plate rests, or nearly, on its rim there): that point and its height over
// the plane (negative: below it). Not known where the lowest generator is
// level (a lying or parallel pipe) or outside the region's φ range.
struct RimFoot {
  bool known = false;
  double gap = 0;
  Vec3 foot = Vec3::Zero();
};
RimFoot rim_foot(const Region& plane, const Region& conic);

// Whether the segment a–b meets `box` (widened by `slack`).
bool segment_meets_box(const Vec3& a, const Vec3& b, const Bounds& box, double slack);

}  // namespace vfs
