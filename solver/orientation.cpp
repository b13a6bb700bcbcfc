#include "solver/orientation.h"

#include <algorithm>

#include "solver/pair_integrator.h"

namespace vfs {

namespace {
constexpr int kSampledPatches = 16;  // of the surface being checked
constexpr int kOrder = 3;            // enough to tell 0.1 from 0.9
}  // namespace

std::vector<FlipSuspect> flip_suspects(const Scene& scene, const PatchLayout& layout,
                                       const std::vector<double>& front_sums) {
  std::vector<FlipSuspect> out;
  const auto& P = layout.patches;
  for (size_t k = 0; k < scene.surfaces.size(); ++k) {
    const int first = layout.first_patch[k], count = layout.patch_count[k];
    if (count == 0 || front_sums[k] > 0.5) continue;  // sees enough already
    const int step = std::max(1, count / kSampledPatches);
    double seen = 0.0, area = 0.0;
    for (int i = first; i < first + count; i += step) {
      Region back = P[i].region;
      back.sign = -back.sign;
      back.cone.axis = -back.cone.axis;
      area += P[i].area;
      for (size_t j = 0; j < P.size(); ++j)
        if (P[j].surface != int(k)) seen += fixed_order_pair(back, P[j].region, kOrder).value;
    }
    const double back_sum = area > 0 ? seen / area : 0.0;
    if (back_sum > 2.0 * front_sums[k] && back_sum > front_sums[k] + 0.25)
      out.push_back({int(k), front_sums[k], back_sum});
  }
  return out;
}

}  // namespace vfs
