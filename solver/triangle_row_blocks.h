#pragma once
// Fixed blocks of the rows of an n × n upper triangle, of about equal area
// (row i holds n − i entries), for the symmetric passes over it: each block
// sums into its own column partials, which are then added in block order.
// The blocks do not depend on the thread count, so neither do the sums.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vfs {

constexpr int kTriangleBlocks = 16;

// Block b holds rows [start[b], start[b + 1]).
inline std::array<int64_t, kTriangleBlocks + 1> triangle_row_blocks(int64_t n) {
  std::array<int64_t, kTriangleBlocks + 1> start;
  start.fill(n);
  const double total = double(n) * double(n + 1) / 2;
  int64_t i = 0;
  double done = 0;
  for (int b = 0; b < kTriangleBlocks; ++b) {
    start[b] = i;
    while (i < n && done < total * (b + 1) / kTriangleBlocks) done += double(n - i), ++i;
  }
  return start;
}

// own[j] += part[b n + j] for every block b, in block order.
inline void add_block_partials(const std::vector<double>& part, int64_t n, double* own) {
  for (int b = 0; b < kTriangleBlocks; ++b)
    for (int64_t j = 0; j < n; ++j) own[j] += part[size_t(b) * size_t(n) + size_t(j)];
}

}  // namespace vfs
