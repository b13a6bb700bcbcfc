#include "solver/visibility.h"

#include <vector>

#include "solver/region.h"

namespace vfs {

bool nothing_can_block(const Scene& scene) {
  // With two surfaces there is no third (each of our shapes is convex or
  // concave as a whole, so none shadows itself).
  if (scene.surfaces.size() <= 2) return true;
  for (const Surface& s : scene.surfaces)
    for (const auto& piece : s.pieces)
      if (!piece->planar()) return false;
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
