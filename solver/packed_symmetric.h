#pragma once
// A symmetric N × N matrix stored as its packed upper triangle
// (io/packed_rows.h): the dense store's exchange areas S. Half the memory
// of the full matrix, and no mirror to write: the lower part is the upper
// one read the other way.
#include <cstdint>
#include <memory>

#include "io/packed_rows.h"

namespace vfs {

struct PackedSymmetric {
  int64_t n = 0;
  std::shared_ptr<double[]> upper;  // packed_size(n) values

  int64_t rows() const { return n; }
  // row(i)[j] = S_ij for j >= i (the packed row, offset so j indexes it).
  double* row(int64_t i) { return upper.get() + packed_base(n, i); }
  const double* row(int64_t i) const { return upper.get() + packed_base(n, i); }
  double coeff(int64_t i, int64_t j) const { return i <= j ? row(i)[j] : row(j)[i]; }
};

}  // namespace vfs
