#pragma once
// View factors of a dense run held as what the solver computes, without an
// N × N matrix: the symmetric exchange areas S packed (upper triangle,
// io/packed_rows.h), the closure scaling d and the areas A. Then
//   F_ij = S_ij (d_i d_j) / A_i,
// formed where they are read (the writer, row block by row block). This
// halves the memory a large result holds, and the pass that mirrored S and
// the one that turned it into F in place are gone.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "io/packed_rows.h"

namespace vfs {

class PackedViewFactors {
 public:
  PackedViewFactors() = default;
  // `upper`: packed_size(n) values; d and area n each (d all 1: no scaling).
  PackedViewFactors(int64_t n, std::shared_ptr<const double[]> upper, std::vector<double> d,
                    const std::vector<double>& area);

  int64_t size() const { return n_; }  // N (0: none)
  explicit operator bool() const { return n_ > 0; }

  double operator()(int64_t i, int64_t j) const {
    return i <= j ? value(i, j, packed_base(n_, i) + j) : value(i, j, packed_base(n_, j) + i);
  }
  // Rows [i0, i1) into out, n values a row.
  void rows(int64_t i0, int64_t i1, double* out) const {
    expand_packed_rows(n_, i0, i1, out, s_.get(),
                       [this](int64_t i, int64_t j, int64_t k) { return value(i, j, k); });
  }
  // The whole matrix (small scenes; N² doubles).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense() const;

  const double* upper() const { return s_.get(); }
  const std::vector<double>& scaling() const { return d_; }  // d (all 1: no scaling)
  // F_ij from the stored S_ij = v. The same expression, in the same order,
  // as the in-place S → F pass it replaces (closure: v (d_i d_j) / A_i;
  // without: d = 1), so F is bit-identical to what that pass wrote.
  double from_exchange(int64_t i, int64_t j, double v) const {
    return v == 0 ? v : v * (d_[size_t(i)] * d_[size_t(j)]) * inv_[size_t(i)];
  }

 private:
  double value(int64_t i, int64_t j, int64_t k) const { return from_exchange(i, j, s_[k]); }
  int64_t n_ = 0;
  std::shared_ptr<const double[]> s_;
  std::vector<double> d_, inv_;  // inv_ = 1 / A
};

}  // namespace vfs
