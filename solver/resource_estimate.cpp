#include "solver/resource_estimate.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/available_memory.h"
#include "solver/compute.h"
#include "solver/packed_symmetric.h"
#include "solver/patches.h"

namespace vfs {

namespace {

// CPU time of one unordered pair at 1e-6 on this project's 2-core machine
// (docs/performance.md): the closed cube with 40 × 40 patches a face, 46 M
// pairs of planar patches, 2.2 s (48 ns a pair); the inside of a closed
// cylinder, 75 M pairs with curved ones, 288 s (3.8 µs a pair). Scenes of
// few patches cost more a pair (their pairs are near ones), tight
// tolerances too: a rough figure for large scenes, not a promise.
constexpr double kSecondsPerPlanarPair = 50e-9;
constexpr double kSecondsPerCurvedPair = 4e-6;
// Per patch besides the matrices: the patch itself, its region, row sums.
constexpr double kBytesPerPatch = double(sizeof(Patch)) + 256.0;

std::string duration_text(double s) {
  if (s < 1) return "under a second";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.0f} min", s / 60);
  if (s < 2 * 86400) return fmt::format("{:.0f} h", s / 3600);
  return fmt::format("{:.0f} days", s / 86400);
}

}  // namespace

StoreKind store_kind(const Scene& scene, const SolverSettings& s) {
  StoreKind k;
  k.sparse = s.storage == Storage::sparse;
  k.single = single_precision_allowed(s);
  for (const Surface& surface : scene.surfaces) {
    if (surface.patch_count() == 0) continue;
    const double mean = surface.area() / surface.patch_count();
    if (!(mean >= 0x1p10 * kSingleAreaMin && mean <= 0x1p-10 * kSingleAreaMax)) k.single = false;
  }
  return k;
}

ResourceEstimate estimate_resources(const Scene& scene, int threads, StoreKind store) {
  ResourceEstimate e;
  const bool sparse = store.sparse;
  e.sparse = sparse, e.single = store.single;
  for (const Surface& s : scene.surfaces) e.patches += s.patch_count();
  const double n = double(e.patches);
  e.pairs = n * (n + 1) / 2;
  e.bytes = (sparse ? 0.0 : dense_matrices_at_peak(n, store.single) * 8.0 * n * n) + kBytesPerPatch * n;
  // Pairs with a curved patch: curved with planar, and curved with curved.
  double curved = 0;
  for (const Surface& s : scene.surfaces)
    for (const auto& piece : s.pieces)
      if (!piece->planar() && !s.blocker) curved += double(s.nu) * double(s.nv);
  const double curved_pairs = curved * (n - curved) + curved * (curved + 1) / 2;
  e.seconds = (curved_pairs * kSecondsPerCurvedPair + (e.pairs - curved_pairs) * kSecondsPerPlanarPair) /
              std::max(threads, 1);
  return e;
}

std::string describe(const ResourceEstimate& e, int threads) {
  const std::string memory =
      e.sparse ? fmt::format("about {} of memory plus 24 bytes per non-zero (sparse storage)",
                             format_bytes(uint64_t(std::min(e.bytes, 1.8e19))))
               : fmt::format("about {} of memory ({} dense {} x {} matrices of 8-byte entries)",
                             format_bytes(uint64_t(std::min(e.bytes, 1.8e19))),
                             dense_matrices_at_peak(e.patches, e.single), e.patches, e.patches);
  return fmt::format("{} and roughly {} on {} thread{}", memory, duration_text(e.seconds), threads,
                     threads == 1 ? "" : "s");
}

void refuse_if_too_large(const Scene& scene, const ResourceEstimate& e) {
  const uint64_t available = available_memory_bytes();
  if (e.bytes <= double(available)) return;
  const Surface* largest = &scene.surfaces.front();
  for (const Surface& s : scene.surfaces)
    if (s.patch_count() > largest->patch_count()) largest = &s;
  throw InputError(fmt::format(
      "{}: too large for this machine: {} patches need about {} of memory for dense storage "
      "({} N x N matrices of 8-byte entries), {} available; the most are on surface '{}' "
      "(field 'patches': {} patches); use fewer patches or sparse storage (`--storage sparse`)",
      scene.path, e.patches, format_bytes(uint64_t(std::min(e.bytes, 1.8e19))),
      dense_matrices_at_peak(e.patches, e.single), format_bytes(available), largest->name, largest->patch_count()));
}

}  // namespace vfs
