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
// slowly on first touch) is that much less. S is held as T: double, or
// float when the tolerance leaves room for its rounding
// (solver/packed_symmetric.h; compute.cpp picks, finish() widens each
// estimate by it): then (0.25 + 0.0625) × 8N².
// Sparse: the upper rows as they come, then S and the error estimates as CSR
// with the same structure: memory O(nnz + N), never N².
#include <memory>
#include <type_traits>
#include <vector>

#include <omp.h>

#include "io/packed_view_factors.h"
#include "io/result.h"
#include "solver/assemble.h"
#include "solver/estimate_code.h"
#include "solver/packed_symmetric.h"
#include "solver/triangle_row_blocks.h"

namespace vfs {

// What finish() needs of the estimates, row by row (i = 0 … N − 1).
struct ErrorRows {
  std::vector<double> sums;   // Σ_j err S_ij over the whole row
  std::vector<double> worst;  // max over j ≥ i of err S_ij / min(A_i, A_j)
};

template <class T>
class DenseExchangeOf {
 public:
  using Matrix = PackedSymmetricOf<T>;
  // A stored estimate is below this factor times the computed one (16-bit codes).
  static constexpr double kStoredAbove = 1.0 + 1.0 / 128;
  // |stored S_ij − assembled S_ij| ≤ this × |stored S_ij| (double: 0, as computed).
  static constexpr double kStoredRounding =
      std::is_same_v<T, float> ? kSingleRounding / (1 - kSingleRounding) : 0.0;
  // … plus this in absolute terms: a float below 2^-126 is subnormal, off by
  // up to 2^-150 (double: 0).
  static constexpr double kStoredUnderflow = std::is_same_v<T, float> ? 0x1p-150 : 0.0;
  explicit DenseExchangeOf(int64_t n);
  UpperRowSink sink();  // writes the packed upper triangle (contiguous rows)
  void finish_assembly() {}  // nothing to mirror: S stays packed
  Matrix& exchange() { return S_; }
  // f(i, j, err S_ij) for every i <= j with a non-zero estimate.
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  // f(i, j, e) for row i's upper entries with a non-zero estimate.
  template <class Fn> void for_each_upper_error_in_row(int64_t i, Fn&& f) const;
  // Per row, Σ_j err S_ij (the mirror included) and the worst upper entry's
  // err S_ij / min(A_i, A_j); one vectorised pass in fixed row blocks, so
  // the sums are the same for any thread count.
  ErrorRows error_rows(const std::vector<double>& area) const;
  void add_error(int64_t i, int64_t j, double e);  // i <= j
  // The estimates of F_ij = S_ij / A_i, for the result (row by row; the
  // areas are F's). `F` and `widen`: closure scaled F to F by at most
  // `widen` × F_ij (from the estimated raw value), which each estimate then
  // includes (finish() adds the storage rounding to `widen`: it too is
  // relative to F_ij).
  RowSource error_view_factors(const PackedViewFactors& F, double widen) const;
  // No-op: dense zeros stay in place.
  void drop_zeros() {}

 private:
  int64_t index(int64_t i, int64_t j) const { return packed_base(n_, i) + j; }
  int64_t n_;
  Matrix S_;
  std::shared_ptr<EstimateCode[]> err_;  // packed upper triangle, row by row
};

using DenseExchange = DenseExchangeOf<double>;
using DenseExchangeSingle = DenseExchangeOf<float>;

class SparseExchange {
 public:
  using Matrix = SparseRowMatrix;
  static constexpr double kStoredAbove = 1.0;  // estimates kept as computed
  static constexpr double kStoredRounding = 0.0, kStoredUnderflow = 0.0;  // S kept as computed
  explicit SparseExchange(int64_t n) : rows_(n) {}
  UpperRowSink sink();
  // Mirrors the upper rows into full symmetric CSR (S and its estimates).
  void finish_assembly();
  Matrix& exchange() { return S_; }
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  template <class Fn> void for_each_upper_error_in_row(int64_t i, Fn&& f) const;
  ErrorRows error_rows(const std::vector<double>& area) const;  // serially here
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

template <class T>
template <class Fn>
void DenseExchangeOf<T>::for_each_upper_error(Fn&& f) const {
  for (int64_t i = 0; i < n_; ++i) for_each_upper_error_in_row(i, f);
}

template <class T>
template <class Fn>
void DenseExchangeOf<T>::for_each_upper_error_in_row(int64_t i, Fn&& f) const {
  const EstimateCode* row = err_.get() + index(i, i);
  for (int64_t j = i; j < n_; ++j)
    if (row[j - i] != 0) f(i, j, decode_estimate(row[j - i]));
}

template <class Fn>
void SparseExchange::for_each_upper_error_in_row(int64_t i, Fn&& f) const {
  for (SparseRowMatrix::InnerIterator it(E_, i); it; ++it)
    if (it.col() >= i && it.value() != 0.0) f(i, int64_t(it.col()), it.value());
}

template <class Fn>
void SparseExchange::for_each_upper_error(Fn&& f) const {
  for (int64_t i = 0; i < E_.rows(); ++i) for_each_upper_error_in_row(i, f);
}

}  // namespace vfs
