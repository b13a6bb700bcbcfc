#include "solver/visibility.h"

#include <vector>

#include "solver/patches.h"
#include "solver/region.h"

namespace vfs {

bool nothing_can_block(const Scene& scene) {
  // With two surfaces there is no third for a pair between them; but a
  // surface that sees itself (the inside of a sphere around another) has
  // its self-pairs shadowed by the other one, and a blocker is a third.
  bool blockers = false, self_views = false;
  for (const Surface& s : scene.surfaces) {
    blockers = blockers || s.blocker;
    self_views = self_views || surface_sees_itself(s);
  }
  if (scene.surfaces.size() == 1 && !blockers) {
    // One surface alone: a chord of a sphere, cylinder or cone never crosses
    // it again, and a planar one sees nothing of itself.
    const Surface& s = scene.surfaces[0];
    const bool convex_solid = s.type == "sphere" || s.type == "cylinder" || s.type == "cone";
    if (!surface_sees_itself(s) || (convex_solid && s.pieces.size() == 1)) return true;
  }
  if (scene.surfaces.size() == 2 && !blockers && !self_views) return true;
  // Whole pieces rather than patches: as conclusive (a piece lies in one
  // plane, or on one convex body) and far fewer.
  struct Piece { int surface; Region region; };
  std::vector<Piece> pieces;
  for (size_t k = 0; k < scene.surfaces.size(); ++k)
    for (size_t p = 0; p < scene.surfaces[k].pieces.size(); ++p) {
      const Shape& shape = *scene.surfaces[k].pieces[p];
      pieces.push_back({int(k), make_region(shape, scene.surfaces[k].normal_sign(int(p)), shape.domain())});
    }
  // Every surface on or in front of every tangent plane of every other one
  // (planar faces, or the inside of a cylinder, cone or sphere holding the
  // rest — front_sees_whole is certain): all of them lie on the boundary of
  // one convex body, and a segment between two points that face each other
  // runs through its interior, where no surface is.
  // Pieces of one surface too: one mesh or polygon set can hold a facet
  // between two others.
  for (const Piece& pa : pieces)
    for (const Piece& pb : pieces)
      if (&pa != &pb && !front_sees_whole(pa.region, pb.region)) return false;
  // Blockers would have to be planar and outside too, and then block nothing.
  return true;
}

}  // namespace vfs
