#pragma once
// The patches of a scene: each surface's pieces split on their parameter
// grids (SPEC §3 order: surfaces in scene order, pieces in order, u fastest).
#include <vector>

#include "io/scene.h"
#include "solver/region.h"

namespace vfs {

struct Patch {
  int surface = 0;
  int piece = 0;
  Region region;
  double area = 0.0;  // accurate (high-order quadrature; exact for affine maps)
  Vec3 centroid;      // area-weighted
  Vec3 normal;        // unit front normal at the parameter centre
};

struct PatchLayout {
  std::vector<Patch> patches;
  std::vector<int> first_patch, patch_count;  // per surface
};

PatchLayout make_patches(const Scene& scene);

// Whether two patches of the same surface can see each other at all
// (planar surfaces and the outside of convex ones cannot).
bool surface_sees_itself(const Surface& s);

}  // namespace vfs
