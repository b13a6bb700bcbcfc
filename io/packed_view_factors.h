#pragma once
// View factors of a dense run held as what the solver computes, without an
// N × N matrix: the symmetric exchange areas S packed (upper triangle,
// io/packed_rows.h), the closure scaling d and the areas A. Then
//   F_ij = S_ij (d_i d_j) / A_i,
// formed where they are read (the writer, row block by row block). This
// halves the memory a large result holds, and the pass that mirrored S and
// the one that turned it into F in place are gone. S is held as the store
// kept it, double or float (solver/packed_symmetric.h); F is formed in
// double from the stored value either way.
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
  PackedViewFactors(int64_t n, std::shared_ptr<const float[]> upper, std::vector<double> d,
                    const std::vector<double>& area);

  int64_t size() const { return n_; }  // N (0: none)
  // fn(upper) with the packed S as stored (const double* or const float*):
  // passes over it are written once, for either element type.
  template <class Fn>
  decltype(auto) with_upper(Fn&& fn) const {
    return single_ ? fn(static_cast<const float*>(single_.get())) : fn(static_cast<const double*>(s_.get()));
  }
  explicit operator bool() const { return n_ > 0; }

  double operator()(int64_t i, int64_t j) const {
    return with_upper([&](const auto* s) {
      return from_exchange(i, j, double(i <= j ? s[packed_base(n_, i) + j] : s[packed_base(n_, j) + i]));
    });
  }
  // Rows [i0, i1) into out, n values a row.
  void rows(int64_t i0, int64_t i1, double* out) const {
    with_upper([&](const auto* s) {
      expand_packed_rows(n_, i0, i1, out, s,
                         [&](int64_t i, int64_t j, int64_t k) { return from_exchange(i, j, double(s[k])); });
    });
  }
  // The whole matrix (small scenes; N² doubles).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense() const;

  bool single_precision() const { return bool(single_); }  // S held as float
  const std::vector<double>& scaling() const { return d_; }  // d (all 1: no scaling)
  double inverse_area(int64_t i) const { return inv_[size_t(i)]; }  // 1 / A_i
  // F_ij from the stored S_ij = v. The same expression, in the same order,
  // as the in-place S → F pass it replaces (closure: v (d_i d_j) / A_i;
  // without: d = 1), so F is bit-identical to what that pass wrote.
  double from_exchange(int64_t i, int64_t j, double v) const {
    return v == 0 ? v : scaled_exchange(i, j, v) * inv_[size_t(i)];
  }
  // The stored S_ij = v after closure's scaling: v (d_i d_j).
  double scaled_exchange(int64_t i, int64_t j, double v) const { return v * (d_[size_t(i)] * d_[size_t(j)]); }

 private:
  // Checks the sizes (and that S is there) and sets inv_.
  void set_areas(const std::vector<double>& area, bool has_values);
  int64_t n_ = 0;
  std::shared_ptr<const double[]> s_;  // one of these two holds S
  std::shared_ptr<const float[]> single_;
  std::vector<double> d_, inv_;  // inv_ = 1 / A
};

}  // namespace vfs
