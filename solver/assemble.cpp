#include "solver/assemble.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "solver/far_field.h"
#include "solver/obstructed_pair.h"
#include "solver/pair_integrator.h"
#include "solver/progress.h"

namespace vfs {

namespace {
// Share of the tolerance given to the integration of each pair: the estimate
// is conservative, the rest is margin.
constexpr double kBudgetShare = 0.25;
// What the far pairs of one row may add up to in Σ_j F_ij, as a share of
// the tolerance. Closure scaling moves F_ij by about F_ij times the rows'
// errors, and the estimates of F include the move actually made (so they
// stay honest whatever this is); with near-pair errors small and closure
// well conditioned an entry is then expected within 0.25 tol + 0.5 tol ·
// F_ij ≤ 0.75 tol — an expectation, not a bound: a run whose estimate ends
// above the tolerance says so. (0.25 cost 17 % more evaluations on the
// cube 40 at 1e-6 for the same errors.)
constexpr double kRowShare = 0.5;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
}  // namespace

AssemblyCounts assemble(const Scene& scene, const PatchLayout& layout,
                        const AssemblyOptions& options, const UpperRowSink& sink) {
  const auto& P = layout.patches;
  const int n = int(P.size());
  int64_t pairs = 0, culled = 0, hard = 0, evals = 0;
  int64_t open = 0, hidden = 0, partly = 0, rays = 0;
  // Work of row i is proportional to its pair count n − i.
  Progress progress(options.progress, double(n) * (n + 1) / 2, "pairs");
  const FarField far(scene, layout, kRowShare * options.tolerance);
  int rows_done = 0;
  // Polled once per pair: a relaxed load costs nothing next to an integration.
  auto stop = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed) != 0; };
  bool stopped = false;

#pragma omp parallel reduction(+ : pairs, culled, hard, evals, open, hidden, partly, rays) \
    reduction(|| : stopped)
  {
    std::vector<UpperEntry> row;  // reused: no allocation per row once grown
    row.reserve(n);
    FarField::Row far_row;  // the batched far pairs of the current surface run
    // Whole surface pairs facing each other wholly, unobstructed, adaptive:
    // their far pairs go through the batched sweep.
    const bool sweeps = options.order == 0 && !options.occluders;
#pragma omp for schedule(dynamic, 1)
    for (int i = 0; i < n; ++i) {
      row.clear();
      const Surface& si = scene.surfaces[P[i].surface];
      const bool self_view = surface_sees_itself(si);
      int sweep_lo = 0, sweep_hi = 0;  // the j run far_row holds
      // The swept far pairs j, j + 1, … up to the next pair of the run that
      // is not far, in one tight loop (entries in column order); returns
      // how many. The others take the steps below, one by one.
      const auto far_pairs_from = [&](int j, int lo, int hi) {
        const int8_t* order = far_row.order.data();
        int k = j - lo;
        for (; k < hi - lo && order[k] > 0; ++k) {
          const double v = far_row.value[k];
          const double err = far_row.error[k] + 64 * kEpsilon * std::abs(v);
          if (v != 0.0 || err != 0.0) row.push_back({lo + k, v, err});
        }
        return k - (j - lo);
      };
      for (int j = i; j < n; ++j) {
        if (stop()) {
          stopped = true;
          break;
        }
        if (P[j].surface == P[i].surface && !self_view) {
          // Patches of a surface that cannot see itself (flat or convex):
          // the rest of this surface's run is culled at once.
          const int t = P[i].surface, end = layout.first_patch[t] + layout.patch_count[t];
          pairs += end - j, culled += end - j;
          j = end - 1;
          continue;
        }
        ++pairs;
        if (j == i && P[i].region.planar) {  // a flat patch never sees itself
          ++culled;
          continue;
        }
        // Whole planar surfaces facing away from each other: culled by table.
        const SurfaceFacing sf = far.facing(P[i].surface, P[j].surface);
        if (sf == SurfaceFacing::none) {
          ++culled;
          continue;
        }
        if (sweeps && sf == SurfaceFacing::all) {
          if (j >= sweep_hi) {  // the first pair of this surface in the row
            const int t = P[j].surface;
            sweep_lo = j, sweep_hi = layout.first_patch[t] + layout.patch_count[t];
            evals += far.sweep(i, sweep_lo, sweep_hi, kBudgetShare * options.tolerance, far_row);
          }
          if (const int done = far_pairs_from(j, sweep_lo, sweep_hi); done > 0) {
            pairs += done - 1, open += done;  // j itself is counted above
            j += done - 1;
            continue;
          }
        }
        // Obstruction: no blocker in the shaft, certainly hidden, or partly.
        ShaftResult shaft;
        if (options.occluders && !(i != j && classify_facing(P[i].region, P[j].region) == Facing::none))
          shaft = options.occluders->classify(P[i].region, P[i].surface, P[j].region, P[j].surface);
        if (shaft.kind == Shadowing::hidden) {
          ++hidden;
          continue;
        }
        const bool partial = shaft.kind == Shadowing::partial;
        PairEstimate e;
        RayCount rc;
        if (options.order > 0) {
          e = fixed_order_pair(P[i].region, P[j].region, options.order);
          if (partial)
            e.value -= hidden_exchange_fixed(P[i].region, P[j].region, *options.occluders,
                                             shaft.candidates, options.order, rc);
        } else {
          double budget = kBudgetShare * options.tolerance * std::min(P[i].area, P[j].area);
          // A partly obstructed pair: half the budget to the unobstructed
          // value, half to what the blockers hide from it.
          if (partial) budget *= 0.5;
          if (i == j) {
            e = integrate_self(P[i].region, budget);
          } else if (far.try_pair(i, j, budget, sf == SurfaceFacing::all, e)) {
            // certified far pair at the rule's lowest order (for a partly
            // obstructed pair: its unobstructed part, which the rule bounds
            // just the same)
          } else {
            if (classify_facing(P[i].region, P[j].region) == Facing::none) {
              ++culled;
              continue;
            }
            e = integrate_pair(P[i].region, P[j].region, budget);
          }
          if (partial) {
            const PairEstimate h = hidden_exchange(P[i].region, P[j].region, *options.occluders,
                                                   shaft.candidates, budget, rc);
            e.value -= h.value, e.error += h.error, e.hard = e.hard || h.hard;
          }
        }
        (partial ? partly : open) += 1;
        // Both parts carry errors: never let their difference go negative.
        if (partial) e.value = std::max(0.0, e.value);
        e.evaluations += rc.evaluations;
        rays += rc.rays;
        evals += e.evaluations;
        // Hard: the estimate is over the pair's share of the tolerance (a
        // best-effort leaf within it, e.g. a 2⁻⁴⁸ sliver at a shared edge,
        // does not make the pair uncertified).
        if (options.order == 0 &&
            e.error > kBudgetShare * options.tolerance * std::min(P[i].area, P[j].area))
          ++hard;
        // Never below the round-off of the sum itself.
        e.error += 64 * kEpsilon * std::abs(e.value);
        if (e.value != 0.0 || e.error != 0.0) row.push_back({j, e.value, e.error});
      }
      if (stopped) continue;
      sink(i, row);
      progress.add(double(n - i));
#pragma omp atomic
      ++rows_done;
    }
  }
  progress.finish();
  if (stopped || stop()) throw Cancelled(rows_done, n, pairs);
  return {pairs, culled, hard, evals, open, hidden, partly, rays};
}

}  // namespace vfs
