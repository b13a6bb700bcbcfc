#pragma once
// A symmetric N × N matrix stored as its packed upper triangle
// (io/packed_rows.h): the dense store's exchange areas S. Half the memory
// of the full matrix, and no mirror to write: the lower part is the upper
// one read the other way.
//
// The element type T is double, or float when the tolerance leaves room
// for its rounding (dense_single_precision below): half the memory again,
// half the fresh memory to touch and half the bytes every pass over S
// reads. Whatever T is, everything computed from S (row sums, products,
// scaling, F) is computed in double from the stored values.
#include <cstdint>
#include <memory>
#include <type_traits>

#include "io/packed_rows.h"

namespace vfs {

template <class T>
struct PackedSymmetricOf {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, float>);
  using value_type = T;
  int64_t n = 0;
  std::shared_ptr<T[]> upper;  // packed_size(n) values

  int64_t rows() const { return n; }
  // row(i)[j] = S_ij for j >= i (the packed row, offset so j indexes it).
  T* row(int64_t i) { return upper.get() + packed_base(n, i); }
  const T* row(int64_t i) const { return upper.get() + packed_base(n, i); }
  double coeff(int64_t i, int64_t j) const { return i <= j ? row(i)[j] : row(j)[i]; }
};

using PackedSymmetric = PackedSymmetricOf<double>;
using PackedSymmetricSingle = PackedSymmetricOf<float>;

template <class M> inline constexpr bool is_packed_symmetric_v = false;
template <class T> inline constexpr bool is_packed_symmetric_v<PackedSymmetricOf<T>> = true;

// Storing S_ij as float rounds it to nearest: |fl(S) − S| ≤ 2^-24 |S| (S
// normal; see below). That is F_ij's relative error too (F = S d_i d_j /
// A_i in double), so at most 2^-24 in absolute terms (F ≤ 1). Float is
// used only where this is at most a sixteenth of the tolerance,
//   2^-24 ≤ tol / 16, i.e. tol ≥ 2^-20 ≈ 9.54e-7,
// and every patch area lies in [2^-60, 2^60]: S_ij ≤ ~min(A_i, A_j) stays
// far below float's largest value (~2^128), and a value so small it
// underflows (below 2^-126) is off by at most 2^-150 in S, 2^-90 in F.
// The estimates then include both (compute.cpp, finish(); exchange_store.h).
inline constexpr double kSingleRounding = 0x1p-24;  // float's unit round-off
inline constexpr double kSingleToleranceFloor = 16 * kSingleRounding;  // 2^-20
inline constexpr double kSingleAreaMin = 0x1p-60, kSingleAreaMax = 0x1p60;

}  // namespace vfs
