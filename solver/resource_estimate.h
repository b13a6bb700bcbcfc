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
  bool sparse = false, single = false;
};

// Dense N x N matrices of 8-byte entries held at the peak of a dense run.
// Large runs: S as a packed triangle (a half), the estimates as a packed
// triangle of 16-bit codes (an eighth), and slack for the write's buffers
// (measured 0.67 × at the end of compute, 0.72 × with the write, N = 9 600).
// Results of at most kEstimateMatrixBytes also hold their estimates as a
// float64 matrix (a whole one more).
// With S in float32 (a quarter, not a half; measured 0.47 × with the write,
// N = 9 600), 0.25 less.
constexpr double kDenseMatricesAtPeak = 0.8;
constexpr double kSmallDenseMatricesAtPeak = 1.8;
constexpr double kSinglePrecisionSaving = 0.25;
constexpr double kEstimateMatrixBytes = 64.0 * 1024 * 1024;
// The factor for n patches (`single`: S held in float32).
inline double dense_matrices_at_peak(double n, bool single = false) {
  return (8.0 * n * n <= kEstimateMatrixBytes ? kSmallDenseMatricesAtPeak : kDenseMatricesAtPeak) -
         (single ? kSinglePrecisionSaving : 0.0);
}

// What the run will store: `sparse`: CSR, whose memory grows with the
// non-zeros, not N² (the estimate then counts only what grows with N);
// `single`: dense with S in float32 (dense_single_precision).
struct StoreKind {
  bool sparse = false, single = false;
};
// The store a run with settings `s` will use, from the scene before any
// patch exists: float32 S is predicted from the tolerance and each surface's
// mean patch area, with a margin of 2^10 on the area range so that uneven
// grids do not make the run hold double after a float32 estimate.
StoreKind store_kind(const Scene& scene, const SolverSettings& s);
ResourceEstimate estimate_resources(const Scene& scene, int threads, StoreKind store = {});

// Throws InputError naming the scene, the patch count, the estimate and what
// is available when the run cannot fit in memory, before anything is
// allocated; points to sparse storage and fewer patches.
void refuse_if_too_large(const Scene& scene, const ResourceEstimate& e);

// "about 1.2 GiB of memory and roughly 3 min on 2 threads".
std::string describe(const ResourceEstimate& e, int threads);

}  // namespace vfs
