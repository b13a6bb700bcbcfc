#pragma once
// The reversed-normal check: would a surface see much more with its front
// and back swapped? A cheap estimate (a few of its patches, low-order 2AI
// against every other patch), run only for surfaces that see little.
#include <vector>

#include "io/scene.h"
#include "solver/patches.h"

namespace vfs {

struct FlipSuspect {
  int surface;
  double front;  // area-weighted raw row sum of the front side
  double back;   // estimate of the same for the back side
};

// `front_sums[k]`: surface k's area-weighted raw row sum. A surface is a
// suspect when its back side would see more than twice as much as its
// front side, and at least 0.25 more.
std::vector<FlipSuspect> flip_suspects(const Scene& scene, const PatchLayout& layout,
                                       const std::vector<double>& front_sums);

}  // namespace vfs
