#pragma once
// Row-wise access that reads the same for dense and CSR matrices: the
// enclosure rules and the driver are written once for both storages.
#include <cstdint>

#include "io/result.h"
#include "solver/packed_symmetric.h"

namespace vfs {

// f(j, value) for every entry of row i (dense: all of them; CSR: stored ones).
template <class Fn>
void for_each_in_row(const RowMatrix& m, int64_t i, Fn&& f) {
  const double* row = m.data() + i * m.cols();
  for (int64_t j = 0; j < m.cols(); ++j) f(j, row[j]);
}
template <class Fn>
void for_each_in_row(const SparseRowMatrix& m, int64_t i, Fn&& f) {
  const int64_t* idx = m.innerIndexPtr();
  const double* val = m.valuePtr();
  for (int64_t k = m.outerIndexPtr()[i]; k < m.outerIndexPtr()[i + 1]; ++k) f(idx[k], val[k]);
}

// value ← f(j, value) for every entry of row i.
template <class Fn>
void update_row(RowMatrix& m, int64_t i, Fn&& f) {
  double* row = m.data() + i * m.cols();
  for (int64_t j = 0; j < m.cols(); ++j) row[j] = f(j, row[j]);
}
template <class Fn>
void update_row(SparseRowMatrix& m, int64_t i, Fn&& f) {
  const int64_t* idx = m.innerIndexPtr();
  double* val = m.valuePtr();
  for (int64_t k = m.outerIndexPtr()[i]; k < m.outerIndexPtr()[i + 1]; ++k) val[k] = f(idx[k], val[k]);
}
// Packed symmetric: only j >= i (the entries below the diagonal are the
// same storage, reached from row j). f sees the stored value in double;
// what it returns is stored back as T (float storage rounds it again).
template <class T, class Fn>
void update_row(PackedSymmetricOf<T>& m, int64_t i, Fn&& f) {
  T* row = m.row(i);
  for (int64_t j = i; j < m.n; ++j) row[j] = T(f(j, double(row[j])));
}

}  // namespace vfs
