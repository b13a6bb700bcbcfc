#pragma once
// A planar cell crossed by a straight line of its plane that runs along none
// of its parameter lines: a pipe's contact chord on a disk, or the trace of
// the pipe's end plane through an end of it. Across such a line the outer
// integrand F(p → pipe) jumps or has a kink (within ~y²/2 of an end plane's
// trace at distance y from the contact), which no Gauss rule resolves inside
// a cell: cells straddling it were graded to the depth limit along it. So
// the cell is integrated in two pieces, each side of the line by its own
// Gauss rule: along each node line of one parameter the other parameter's
// interval is split at the line (a root found per node), which follows the
// line exactly wherever it runs.
#include "solver/point_set.h"
#include "solver/region.h"

namespace vfs {

// The line of `r`'s plane through `point` with in-plane unit `normal`.
// An end plane's trace carries a layer: a plate point at distance y from the
// contact line lies under the pipe's wall, at height y²/(2ρ) (ρ the pipe's
// radius there), and F changes from ~1 to ~0 within about that height of
// the end plane, smoothly (analytic off a distance ~y²/(2ρ) from it). When
// `layer_radius` is set, each node line's pieces either side of the cut are
// graded geometrically from that width at the cut: every piece then sees
// the layer's singularities at least its own length away.
struct LineCut {
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
  bool solve_u = true;  // the line runs from the v0 edge to the v1 edge (a root in u per v node)
  double layer_radius = 0;                                // ρ, or 0: no layer
  Vec3 contact = Vec3::Zero(), across = Vec3::Zero();     // a point of the contact line, its in-plane normal
};

enum class LineCrossing {
  none,   // the line misses the cell's interior (its corners all on one side)
  cut,    // it runs between two opposite edges: `cut` says which way
  split,  // it crosses two adjacent edges: c1, c2 split the cell at a parameter
          // line through one crossing, so that each half is `cut` or `none`
};

LineCrossing line_crossing(const Region& r, const Vec3& point, const Vec3& normal, LineCut& cut, Region& c1,
                           Region& c2);

// `box`'s integral (as sample_box's points and weighted normals), n × n Gauss
// points on each side of the line.
void sample_box_cut(const Shape& shape, double sign, const ParamBox& box, const LineCut& cut, int n,
                    PointSet& out);

}  // namespace vfs
