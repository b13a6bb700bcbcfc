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
// out[(i − i0) n + j] = value(i, j, k), k the packed index of (min, max);
// `packed` is the array value() reads (for prefetching only).
template <class T, class Value>
void expand_packed_rows(int64_t n, int64_t i0, int64_t i1, double* out, const T* packed, Value&& value) {
  // Below the diagonal, (i, j) with j < i is (j, i) of packed row j: one run
  // of the block's rows per j. Eight such runs at a time, each out row
  // getting eight neighbouring columns, and the next eight runs prefetched:
  // a run is a few cache lines far from the last, so one at a time waits
  // on memory for each (measured 1.5–2 × slower).
  constexpr int64_t kRuns = 8;
  const int64_t last = i1 - 1;  // packed rows j < last have entries below the diagonal here
  int64_t at[kRuns];
  for (int64_t j0 = 0; j0 < last; j0 += kRuns) {
    const int64_t j1 = std::min(j0 + kRuns, last);
    for (int64_t j = j0; j < j1; ++j) at[j - j0] = packed_base(n, j);
    for (int64_t j = j1; j < std::min(j1 + kRuns, last); ++j)
      for (int64_t i = std::max(i0, j + 1); i < i1; i += int64_t(64 / sizeof(T)))
        __builtin_prefetch(packed + packed_base(n, j) + i);
    for (int64_t i = std::max(i0, j0 + 1); i < i1; ++i) {
      double* o = out + (i - i0) * n;
      for (int64_t j = j0; j < std::min(j1, i); ++j) o[j] = value(i, j, at[j - j0] + i);
    }
  }
  for (int64_t i = i0; i < i1; ++i) {
    const int64_t at_i = packed_base(n, i);
    double* o = out + (i - i0) * n;
    for (int64_t j = i; j < n; ++j) o[j] = value(i, j, at_i + j);
  }
}

}  // namespace vfs
