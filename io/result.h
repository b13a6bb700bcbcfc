#pragma once
// What a run produces and a result file holds (SPEC §3). Plain data: the
// solver fills it, io/result_file writes and reads it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "io/packed_view_factors.h"

namespace vfs {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// Compressed sparse rows with int64 indices: exactly the SPEC §3 CSR layout
// (outerIndexPtr = indptr, innerIndexPtr = indices, valuePtr = data).
using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int64_t>;

// A dense [rows, cols] matrix too large to hold a second copy of: the writer
// asks for it a block of rows at a time (`fill(i0, i1, out)` writes rows
// i0 .. i1 − 1, cols values each, one after the other).
struct RowSource {
  int64_t rows = 0, cols = 0;
  std::function<void(int64_t i0, int64_t i1, double* out)> fill;
  explicit operator bool() const { return bool(fill); }
};

struct ViewFactorResult {
  std::string scene_text;

  // Per surface [S].
  std::vector<std::string> surface_names;
  std::vector<double> surface_area;
  std::vector<int64_t> first_patch, patch_count;

  // Per patch [N].
  std::vector<int64_t> patch_surface;
  std::vector<double> patch_area;
  RowMatrix patch_centroid;  // [N, 3]
  RowMatrix patch_normal;    // [N, 3] unit normal at the parameter centre

  // [N, N] F[i, j], after enforcement: as a matrix (files read, runs of up
  // to 64 MiB of it) or, for large dense runs, packed (never an N × N
  // matrix; the writer forms its rows). One of the two, or neither (sparse).
  // Read them through F(), rows() and dense_view_factors(), which take either.
  RowMatrix view_factors;
  PackedViewFactors view_factors_packed;
  RowMatrix surface_view_factors;  // [S, S]
  RowMatrix error_estimates;       // [N, N] estimated |error| of each F[i, j] (may be empty)
  // Large dense runs (N² doubles > 64 MiB): the error estimates row by row
  // instead (written as the same /error_estimates dataset; error_estimates
  // is then empty).
  RowSource error_rows;
  // Sparse storage (`--storage sparse`): the factors and their estimates as
  // CSR, written as /view_factors_csr and /error_estimates_csr; the dense
  // view_factors and error_estimates are then empty.
  bool sparse = false;
  SparseRowMatrix view_factors_sparse;
  SparseRowMatrix error_estimates_sparse;
  // Share going to the surroundings, 1 − Σ_j F_ij: per patch [N] and per
  // surface [S] (area-weighted). Written always; empty when a file lacks them.
  std::vector<double> ambient_view_factors;
  std::vector<double> surface_ambient_view_factors;

  // Attributes of /view_factors.
  double tolerance = 0;
  int64_t order = 0;  // 0 = adaptive
  std::string enforce = "none";
  int64_t enclosure = 0;
  double max_reciprocity_error = 0;
  double max_closure_error = 0;
  double seconds = 0;
  // Extras (also attributes): counts and the worst estimated error.
  int64_t pairs = 0;           // unordered patch pairs, a patch with itself included: N (N + 1) / 2
  int64_t pairs_hard = 0;      // estimate over the pair's tolerance share: not certified
  int64_t kernel_evaluations = 0;
  double max_error_estimate = 0;
  // Obstruction by third surfaces: the setting that ran ("auto", "on",
  // "off"), whether it was computed, pairs per class and shadow rays cast.
  std::string obstruction = "auto";
  int64_t obstruction_computed = 0;
  int64_t pairs_unobstructed = 0, pairs_hidden = 0, pairs_partly_obstructed = 0;
  int64_t shadow_rays = 0;
  // Closure enforcement: largest raw |1 − Σ_j F_ij| before it, and what it did.
  double raw_max_closure_error = 0;
  int64_t closure_iterations = 0;
  double closure_max_relative_change = 0;
  // Bits per value in which the solver held the exchange areas F was formed
  // from: 64, or 32 for dense runs whose tolerance leaves room for float's
  // rounding (which the estimates then include). F is written float64 either way.
  int64_t exchange_precision_bits = 64;
  // --drop X: factors below X removed (symmetrically in A_i F_ij) before
  // closure; how many entries and the largest one removed.
  double drop_threshold = 0;
  int64_t dropped_entries = 0;
  double dropped_max = 0;

  // F_ij, rows [i0, i1) of F (N values each) and the whole of F, from the
  // dense matrix or the packed one (dense_view_factors: N² doubles).
  double F(int64_t i, int64_t j) const {
    return view_factors_packed ? view_factors_packed(i, j) : view_factors(i, j);
  }
  void rows(int64_t i0, int64_t i1, double* out) const;
  RowMatrix dense_view_factors() const;
};

}  // namespace vfs
