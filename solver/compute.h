#pragma once
// A scene in, a checked view-factor result out: patches, assembly,
// enforcement, residuals and per-surface factors.
#include <stdexcept>
#include <string>
#include <vector>

#include "io/result.h"
#include "io/scene.h"
#include "solver/cancellation.h"

namespace vfs {

// Closure was asked for but no symmetric scaling closes the rows (two
// surfaces that see only each other but differ in area): no result.
class ClosureImpossible : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ComputeOptions {
  SolverSettings solver;  // the scene's, with the command line's overrides applied
  int threads = 0;        // 0: OpenMP's default
  bool progress = false;
  const CancelFlag* cancel = nullptr;  // set during the assembly: throws Cancelled
  // Dense runs whose N² doubles are at most this many bytes return F as a
  // matrix (view_factors), for callers that index it; larger ones keep it
  // packed (view_factors_packed). `vfsolve run` sets 0: its F only goes to
  // the file. (The estimates are a matrix up to 64 MiB whatever this is:
  // beyond, rows, stored in float32, docs/hdf5-layout.md.)
  int64_t matrix_up_to_bytes = int64_t(64) << 20;
};

struct ComputeReport {
  double raw_max_closure = 0.0;  // before enforcement
  bool enclosure = false;
  bool scaled = false;
  int scaling_iterations = 0;
  double scaling_max_relative_change = 0.0;
  std::string worst_closure_patch;  // "surface[k]"
  std::string worst_reciprocity_pair;
  int64_t pairs_culled = 0;
  bool obstruction_possible = true;  // some third surface could block some pair
  bool obstruction_computed = false; // shadowing by third surfaces was computed
  std::vector<std::string> hard_surface_pairs;  // "a — b" for pairs flagged hard
  // Surfaces whose raw row sum misses 1 by more than the enclosure allowance
  // (10 × (tolerance + the surface's row error estimate)): what makes the
  // scene open. Worst first.
  std::vector<std::string> open_surfaces;
  // Surfaces with a patch whose raw residual exceeds
  // closure_refusal_threshold(tolerance), worst first, with that residual:
  // a scene declared closed with any of these is refused unless forced.
  std::vector<std::pair<std::string, double>> far_from_closed;
  // Surfaces whose front side sees nothing (raw row sum < 1e-6) while other
  // surfaces see something: likely reversed normals.
  std::vector<std::string> sees_nothing;
  // Surfaces whose back side would see much more than their front side
  // (name, front row sum, back estimate): likely a missing or wrong `flip`.
  struct Flip { std::string name; double front, back; };
  std::vector<Flip> flip_suspects;
  // Wall time of the assembly (every pair integrated) and of the rest
  // (estimates, enclosure rules, residuals, surface factors), for benchmarks.
  double assembly_seconds = 0.0, finish_seconds = 0.0;
};

ViewFactorResult compute_view_factors(const Scene& scene, const ComputeOptions& options,
                                      ComputeReport* report = nullptr);

// Whether a dense run holds its exchange areas S in float32 rather than
// double (solver/packed_symmetric.h): the adaptive method (order 0), a
// tolerance of at least 2^-20 (float's rounding, 2^-24 of F_ij, is then at
// most tol / 16) and every patch area in [2^-60, 2^60]. The estimates
// include the rounding; the written F is float64 either way.
bool dense_single_precision(const SolverSettings& s, const std::vector<double>& area);
// Its part that the settings decide (dense, order 0, the tolerance).
bool single_precision_allowed(const SolverSettings& s);

}  // namespace vfs
