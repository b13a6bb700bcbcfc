#include "solver/visibility.h"

namespace vfs {

bool nothing_can_block(const Scene& scene, const PatchLayout& layout) {
  // With two surfaces there is no third (each of our shapes is convex or
  // concave as a whole, so none shadows itself).
  if (scene.surfaces.size() <= 2) return true;
  for (const Surface& s : scene.surfaces)
    for (const auto& piece : s.pieces)
      if (!piece->planar()) return false;
  // Patches of one planar surface share its plane, so checking patches
  // against patches covers surfaces against surfaces.
  const auto& P = layout.patches;
  for (size_t i = 0; i < P.size(); ++i)
    for (size_t j = 0; j < P.size(); ++j) {
      if (P[i].surface == P[j].surface) continue;
      const Region& a = P[i].region;
      const Region& b = P[j].region;
      const Vec3 n = a.cone.axis.normalized();
      const double eps = 1e-9 * (a.radius + b.radius + (a.center - b.center).norm());
      for (int k = 0; k < b.hull_size; ++k)
        if (n.dot(b.hull[k] - a.anchor) < -eps) return false;
    }
  // Blockers would have to be planar and outside too, and then block nothing.
  return true;
}

}  // namespace vfs
