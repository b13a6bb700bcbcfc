#include "solver/resource_estimate.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/available_memory.h"
#include "solver/patches.h"

namespace vfs {

namespace {

// Wall time of one unordered pair on one thread at the default tolerance,
// measured on the seed scenes (2-core CI machine, 2026-12-13). Hard pairs and
// tight tolerances cost more, far-apart pairs less: a rough figure.
constexpr double kSecondsPerPair = 20e-6;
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

ResourceEstimate estimate_resources(const Scene& scene, int threads, bool sparse) {
  ResourceEstimate e;
  e.sparse = sparse;
  for (const Surface& s : scene.surfaces) e.patches += s.patch_count();
  const double n = double(e.patches);
  e.pairs = n * (n + 1) / 2;
  e.bytes = (sparse ? 0.0 : dense_matrices_at_peak(n) * 8.0 * n * n) + kBytesPerPatch * n;
  e.seconds = e.pairs * kSecondsPerPair / std::max(threads, 1);
  return e;
}

std::string describe(const ResourceEstimate& e, int threads) {
  const std::string memory =
      e.sparse ? fmt::format("about {} of memory plus 24 bytes per non-zero (sparse storage)",
                             format_bytes(uint64_t(std::min(e.bytes, 1.8e19))))
               : fmt::format("about {} of memory ({} dense {} x {} matrices of 8-byte entries)",
                             format_bytes(uint64_t(std::min(e.bytes, 1.8e19))),
                             dense_matrices_at_peak(e.patches), e.patches, e.patches);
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
      dense_matrices_at_peak(e.patches), format_bytes(available), largest->name, largest->patch_count()));
}

}  // namespace vfs
