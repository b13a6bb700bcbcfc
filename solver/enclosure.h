#pragma once
// Reciprocity and closure: residuals, the enclosure decision, and symmetric
// multiplicative scaling of the exchange areas (DESIGN.md §3).
#include <vector>

#include "io/result.h"

namespace vfs {

struct Residuals {
  double max_reciprocity = 0.0;  // max |A_i F_ij − A_j F_ji| / min(A_i, A_j)
  double max_closure = 0.0;      // max |1 − Σ_j F_ij|
  int worst_reciprocity_row = -1, worst_reciprocity_col = -1;
  int worst_closure_row = -1;
};

// F from exchange areas: F_ij = S_ij / A_i.
RowMatrix view_factors_from_exchange(const RowMatrix& S, const std::vector<double>& area);

Residuals residuals(const RowMatrix& F, const std::vector<double>& area);

struct ClosureScaling {
  int iterations = 0;
  double max_relative_change = 0.0;  // of any non-zero entry
  bool converged = false;
};

// Finds d > 0 with Σ_j d_i S_ij d_j = A_i and replaces S by D S D: stays
// symmetric and non-negative, and its zeros stay zero.
ClosureScaling scale_to_closure(RowMatrix& S, const std::vector<double>& area);

}  // namespace vfs
