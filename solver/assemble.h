#pragma once
// The exchange areas S = A_i F_ij of every unordered patch pair, integrated
// once each (so S is symmetric: reciprocity holds by construction), in an
// OpenMP loop over rows with dynamic scheduling. Row i computes the pairs
// j >= i and hands them to a sink, so the caller decides the storage (dense,
// or sparse with memory O(nnz + N)). Every pair is computed by the same code
// whatever thread runs it, so results do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <span>

#include "io/scene.h"
#include "solver/cancellation.h"
#include "solver/occluders.h"
#include "solver/patches.h"

namespace vfs {

struct AssemblyOptions {
  double tolerance = 1e-6;  // absolute, per view factor
  int order = 0;            // 0: adaptive to `tolerance`; N: plain N-point Gauss
  bool progress = false;    // a progress line on stderr
  const CancelFlag* cancel = nullptr;  // set: stop soon and throw Cancelled
  // Third surfaces that may block lines of sight; null: obstruction not
  // computed (`obstruction: off`, or nothing in the scene can block).
  const Occluders* occluders = nullptr;
};

// One computed entry of the upper triangle of row i.
struct UpperEntry {
  int64_t j;
  double exchange;  // S_ij
  double error;     // estimated |error| of S_ij (zero in fixed-order mode)
};

// Called once per row, concurrently for different rows (each row only once):
// the non-zero pairs (i, j >= i) of row i, j increasing.
using UpperRowSink = std::function<void(int64_t i, std::span<const UpperEntry> upper)>;

struct AssemblyCounts {
  int64_t pairs = 0;           // unordered pairs (i, j >= i): all N (N + 1) / 2
  int64_t pairs_culled = 0;    // found unable to see each other before any point was evaluated
  int64_t pairs_hard = 0;      // estimate over the pair's share of the tolerance
  int64_t evaluations = 0;     // kernel evaluations
  // Obstruction classes of the pairs that face each other (all unobstructed
  // when no occluders were given), and the shadow rays cast.
  int64_t pairs_unobstructed = 0, pairs_hidden = 0, pairs_partly_obstructed = 0;
  int64_t rays = 0;
};

// Throws Cancelled when options.cancel is set before every pair is done.
AssemblyCounts assemble(const Scene& scene, const PatchLayout& layout,
                        const AssemblyOptions& options, const UpperRowSink& sink);

}  // namespace vfs
