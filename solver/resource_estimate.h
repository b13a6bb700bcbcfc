#pragma once
// What a run will need, estimated from the parsed scene before any patch is
// made: dense N x N matrices dominate memory (the exchange areas and their
// error estimates from the assembly, then the view factors and their error
// estimates: four of 8 bytes per entry), and pair integrations dominate time.
#include <cstdint>
#include <string>

#include "io/scene.h"

namespace vfs {

struct ResourceEstimate {
  int64_t patches = 0;
  double pairs = 0;    // unordered patch pairs, N (N + 1) / 2
  double bytes = 0;    // peak memory, dense storage (double: N² overflows integers)
  double seconds = 0;  // rough wall time on `threads` threads
  bool sparse = false;
};

// Dense N x N matrices of 8-byte entries held at the peak of a dense run.
// Large runs: S as a packed triangle (a half), the estimates as a packed
// triangle of 16-bit codes (an eighth), and slack for the write's buffers
// (measured 0.67 × at the end of compute, 0.72 × with the write, N = 9 600).
// Results of at most kEstimateMatrixBytes also hold their estimates as a
// float64 matrix (a whole one more).
constexpr double kDenseMatricesAtPeak = 0.8;
constexpr double kSmallDenseMatricesAtPeak = 1.8;
constexpr double kEstimateMatrixBytes = 64.0 * 1024 * 1024;
// The factor for n patches.
inline double dense_matrices_at_peak(double n) {
  return 8.0 * n * n <= kEstimateMatrixBytes ? kSmallDenseMatricesAtPeak : kDenseMatricesAtPeak;
}

// `sparse`: CSR storage, whose memory grows with the non-zeros, not N²; the
// estimate then counts only what grows with N.
ResourceEstimate estimate_resources(const Scene& scene, int threads, bool sparse = false);

// Throws InputError naming the scene, the patch count, the estimate and what
// is available when the run cannot fit in memory, before anything is
// allocated; points to sparse storage and fewer patches.
void refuse_if_too_large(const Scene& scene, const ResourceEstimate& e);

// "about 1.2 GiB of memory and roughly 3 min on 2 threads".
std::string describe(const ResourceEstimate& e, int threads);

}  // namespace vfs
