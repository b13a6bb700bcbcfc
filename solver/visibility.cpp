#include "solver/visibility.h"

#include <vector>

#include "solver/patches.h"
#include "solver/region.h"

namespace vfs {

namespace {

// Every piece lies in the front body of every other piece (front_sees_whole,
// touching allowed): the half-space in front of a planar piece, the inside
// of the sphere, cylinder or cone whose inside a curved piece radiates into
// (a closed cylinder or cone with its end disks, a sphere's inside with caps
// cut off by planes). The front bodies are convex and hold both ends of any
// segment between two pieces, so the segment stays in each of them and meets
// a piece, which lies on its body's boundary, at most at an end or along
// the boundary itself (a measure-zero set of point pairs whose kernel
// vanishes). Without this a refined closed cylinder computed the "hidden"
// exchange of every patch pair behind the others: minutes, and errors above
// 1e-6 from what is exactly zero.
bool one_convex_enclosure(const Scene& scene) {
  std::vector<Region> pieces;
  for (const Surface& s : scene.surfaces)
    for (size_t p = 0; p < s.pieces.size(); ++p)
      pieces.push_back(make_region(*s.pieces[p], s.normal_sign(int(p)), s.pieces[p]->domain()));
  for (size_t a = 0; a < pieces.size(); ++a)
    for (size_t b = 0; b < pieces.size(); ++b)
      if (a != b && !front_sees_whole(pieces[a], pieces[b])) return false;
  return true;
}

}  // namespace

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
  bool all_planar = true;
  for (const Surface& s : scene.surfaces)
    for (const auto& piece : s.pieces) all_planar = all_planar && piece->planar();
  if (!all_planar) return !blockers && one_convex_enclosure(scene);
  // Whole pieces rather than patches: as conclusive (a piece lies in one
  // plane) and far fewer.
  struct Piece { int surface; Region region; };
  std::vector<Piece> pieces;
  for (size_t k = 0; k < scene.surfaces.size(); ++k)
    for (size_t p = 0; p < scene.surfaces[k].pieces.size(); ++p) {
      const Shape& shape = *scene.surfaces[k].pieces[p];
      pieces.push_back({int(k), make_region(shape, scene.surfaces[k].normal_sign(int(p)), shape.domain())});
    }
  for (const Piece& pa : pieces)
    for (const Piece& pb : pieces) {
      if (pa.surface == pb.surface) continue;
      const Region& a = pa.region;
      const Region& b = pb.region;
      const Vec3 n = a.cone.axis.normalized();
      const double eps = 1e-9 * (a.radius + b.radius + (a.center - b.center).norm());
      for (int k = 0; k < b.hull_size; ++k)
        if (n.dot(b.hull[k] - a.anchor) < -eps) return false;
    }
  // Blockers would have to be planar and outside too, and then block nothing.
  return true;
}

}  // namespace vfs
