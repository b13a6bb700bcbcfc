#pragma once
// Where assembled exchange areas S_ij and their error estimates go, one per
// result storage. Both receive the upper rows from assemble() (concurrently,
// each row once) and then offer S as a matrix the enclosure rules work on.
//
// Dense: S as a full N × N matrix (it becomes F in place) and the error
// estimates as the packed upper triangle in float32 — a quarter of the
// dense matrix — so the peak stays near 1.25 × 8N² bytes.
// Sparse: the upper rows as they come, then S and the error estimates as CSR
// with the same structure: memory O(nnz + N), never N².
#include <memory>
#include <vector>

#include "io/result.h"
#include "solver/assemble.h"

namespace vfs {

class DenseExchange {
 public:
  using Matrix = RowMatrix;
  explicit DenseExchange(int64_t n);
  UpperRowSink sink();  // writes the upper triangle only (contiguous rows)
  void finish_assembly();  // mirrors it into the lower triangle, in tiles
  Matrix& exchange() { return S_; }
  // f(i, j, err S_ij) for every i <= j with a non-zero estimate.
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  void add_error(int64_t i, int64_t j, double e);  // i <= j
  // The estimates of F_ij = S_ij / A_i, for the result (row by row).
  RowSource error_view_factors(const std::vector<double>& area) const;
  // No-op: dense zeros stay in place.
  void drop_zeros() {}
  RowMatrix take_view_factors() { return std::move(S_); }

 private:
  int64_t index(int64_t i, int64_t j) const { return i * n_ - i * (i - 1) / 2 + (j - i); }
  int64_t n_;
  RowMatrix S_;
  std::shared_ptr<float[]> err_;  // packed upper triangle, row by row
};

class SparseExchange {
 public:
  using Matrix = SparseRowMatrix;
  explicit SparseExchange(int64_t n) : rows_(n) {}
  UpperRowSink sink();
  // Mirrors the upper rows into full symmetric CSR (S and its estimates).
  void finish_assembly();
  Matrix& exchange() { return S_; }
  template <class Fn> void for_each_upper_error(Fn&& f) const;
  void add_error(int64_t i, int64_t j, double e);
  SparseRowMatrix error_view_factors(const std::vector<double>& area) const;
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
    const float* row = err_.get() + index(i, i);
    for (int64_t j = i; j < n_; ++j)
      if (row[j - i] != 0.0f) f(i, j, double(row[j - i]));
  }
}

template <class Fn>
void SparseExchange::for_each_upper_error(Fn&& f) const {
  for (int64_t i = 0; i < E_.rows(); ++i)
    for (SparseRowMatrix::InnerIterator it(E_, i); it; ++it)
      if (it.col() >= i && it.value() != 0.0) f(i, int64_t(it.col()), it.value());
}

}  // namespace vfs
