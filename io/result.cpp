#include "io/result.h"

#include <algorithm>

namespace vfs {

void ViewFactorResult::rows(int64_t i0, int64_t i1, double* out) const {
  if (view_factors_packed) return view_factors_packed.rows(i0, i1, out);
  const int64_t n = view_factors.cols();
  std::copy(view_factors.data() + i0 * n, view_factors.data() + i1 * n, out);
}

RowMatrix ViewFactorResult::dense_view_factors() const {
  return view_factors_packed ? view_factors_packed.dense() : view_factors;
}

}  // namespace vfs
