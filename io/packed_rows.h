#pragma once
// The upper triangle of a symmetric n × n matrix packed row by row
// (N(N+1)/2 values: row i holds columns i .. n − 1), and rows of the full
// matrix formed from it block by block: the part below the diagonal is a
// tiled transpose that reads contiguous runs of packed rows, never a
// column walk with a row stride per value.
#include <algorithm>
#include <cstdint>

namespace vfs {

inline int64_t packed_size(int64_t n) { return n * (n + 1) / 2; }

// Index of (i, j), i <= j, is packed_base(n, i) + j.
inline int64_t packed_base(int64_t n, int64_t i) { return i * n - i * (i - 1) / 2 - i; }

// Rows [i0, i1) of the full matrix into out (row-major, n values a row):
// out[(i − i0) n + j] = value(i, j, k), k the packed index of (min, max).
template <class Value>
void expand_packed_rows(int64_t n, int64_t i0, int64_t i1, double* out, Value&& value) {
  // Below the diagonal, (i, j) with j < i is (j, i) of packed row j: for
  // each j one run of the block's rows; the block's out columns j stay in
  // cache from one j to the next.
  for (int64_t j = 0; j < i1 - 1; ++j) {
    const int64_t at = packed_base(n, j);
    for (int64_t i = std::max(i0, j + 1); i < i1; ++i) out[(i - i0) * n + j] = value(i, j, at + i);
  }
  for (int64_t i = i0; i < i1; ++i) {
    const int64_t at = packed_base(n, i);
    double* o = out + (i - i0) * n;
    for (int64_t j = i; j < n; ++j) o[j] = value(i, j, at + j);
  }
}

}  // namespace vfs
