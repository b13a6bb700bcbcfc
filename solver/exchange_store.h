#pragma once
// Where assembled exchange areas S_ij and their error estimates go, one per
// result storage. Both receive the upper rows from assemble() (concurrently,
// each row once) and then offer S as a matrix the enclosure rules work on.
//
// Dense: S as its packed upper triangle (solver/packed_symmetric.h; the
// result keeps it, F is formed from it where read: io/packed_view_factors.h)
// and the error estimates as the packed upper triangle in 16-bit codes
// rounded up (solver/estimate_code.h), so the peak stays near
// (0.5 + 0.0625) × 8N² bytes, and fresh memory (which this machine zeroes
// slowly on first touch) is that much less.
// Sparse: the upper rows as they come, then S and the error estimates as CSR
// with the same structure: memory O(nnz + N), never N².
#include <memory>
#include <vector>

#include <omp.h>

#include "io/packed_view_factors.h"
#include "io/result.h"
#include "solver/assemble.h"
#include "solver/estimate_code.h"
#include "solver/packed_symmetric.h"
#include "solver/triangle_row_blocks.h"

namespace vfs {

class DenseExchange {
 public:
  using Matrix = PackedSymmetric;
  // A stored estimate is below this factor times the computed one (16-bit codes).
  static constexpr double kStoredAbove = 1.0 + 1.0 / 128;
  explicit DenseExchange(int64_t n);
  UpperRowSink sink();  // writes the packed upper triangle (contiguous rows)
  void finish_assembly() {}  // nothing to mirror: S stays packed
  Matrix& exchange() { return S_; }
  // f(i, j, err S_ij) for every i <= j with a non-zero estimate.
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  // The same, f(thread, i, j, e) called from several threads at once (fixed
  // blocks of rows over threads; `thread` is the caller's OpenMP thread
  // number, for per-thread results), returning Σ_j err S_ij over each whole row (the mirror
  // included), summed in the same order for any thread count.
  template <class Fn> std::vector<double> error_row_sums(Fn&& f) const;
  void add_error(int64_t i, int64_t j, double e);  // i <= j
  // The estimates of F_ij = S_ij / A_i, for the result (row by row).
  // `F` and `widen`: closure scaled F to F by at most `widen` × F_ij (from
  // the estimated raw value), which each estimate then includes.
  RowSource error_view_factors(const std::vector<double>& area, const PackedViewFactors& F,
                               double widen) const;
  // No-op: dense zeros stay in place.
  void drop_zeros() {}

 private:
  int64_t index(int64_t i, int64_t j) const { return packed_base(n_, i) + j; }
  int64_t n_;
  PackedSymmetric S_;
  std::shared_ptr<EstimateCode[]> err_;  // packed upper triangle, row by row
};

class SparseExchange {
 public:
  using Matrix = SparseRowMatrix;
  static constexpr double kStoredAbove = 1.0;  // estimates kept as computed
  explicit SparseExchange(int64_t n) : rows_(n) {}
  UpperRowSink sink();
  // Mirrors the upper rows into full symmetric CSR (S and its estimates).
  void finish_assembly();
  Matrix& exchange() { return S_; }
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  template <class Fn> std::vector<double> error_row_sums(Fn&& f) const;  // serially here
  void add_error(int64_t i, int64_t j, double e);
  // The same widening, from F as exchange() holds it after closure.
  SparseRowMatrix error_view_factors(const std::vector<double>& area, double widen) const;
  // Removes entries whose S became exactly zero (dropped), keeping their
  // estimates.
  void drop_zeros();
  SparseRowMatrix take_view_factors() { return std::move(S_); }

 private:
  std::vector<std::vector<UpperEntry>> rows_;
  SparseRowMatrix S_, E_;  // same structure until drop_zeros
};

template <class Fn>
void DenseExchange::for_each_upper_error(Fn&& f) const {
  for (int64_t i = 0; i < n_; ++i) {
    const EstimateCode* row = err_.get() + index(i, i);
    for (int64_t j = i; j < n_; ++j)
      if (row[j - i] != 0) f(i, j, decode_estimate(row[j - i]));
  }
}

template <class Fn>
std::vector<double> DenseExchange::error_row_sums(Fn&& f) const {
  // Blocks of about equal triangle area; each sums its rows' mirrored
  // entries into its own column partials, added in block order at the end.
  const auto start = triangle_row_blocks(n_);
  std::vector<double> own(size_t(n_), 0.0), part(size_t(kTriangleBlocks) * size_t(n_), 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < kTriangleBlocks; ++b) {
    const int thread = omp_get_thread_num();
    double* col = part.data() + size_t(b) * size_t(n_);
    for (int64_t r = start[b]; r < start[b + 1]; ++r) {
      const EstimateCode* row = err_.get() + index(r, r);
      double s = 0.0;
      for (int64_t j = r; j < n_; ++j) {
        if (row[j - r] == 0) continue;
        const double e = decode_estimate(row[j - r]);
        s += e;
        if (j != r) col[j] += e;
        f(thread, r, j, e);
      }
      own[size_t(r)] = s;
    }
  }
  add_block_partials(part, n_, own.data());
  return own;
}

template <class Fn>
std::vector<double> SparseExchange::error_row_sums(Fn&& f) const {
  std::vector<double> sums(size_t(E_.rows()), 0.0);
  for_each_upper_error([&](int64_t i, int64_t j, double e) {
    sums[size_t(i)] += e;
    if (j != i) sums[size_t(j)] += e;
    f(0, i, j, e);
  });
  return sums;
}

template <class Fn>
void SparseExchange::for_each_upper_error(Fn&& f) const {
  for (int64_t i = 0; i < E_.rows(); ++i)
    for (SparseRowMatrix::InnerIterator it(E_, i); it; ++it)
      if (it.col() >= i && it.value() != 0.0) f(i, int64_t(it.col()), it.value());
}

}  // namespace vfs
