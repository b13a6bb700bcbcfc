#include "solver/enclosure.h"

#include <algorithm>
#include <cmath>

namespace vfs {

RowMatrix view_factors_from_exchange(const RowMatrix& S, const std::vector<double>& area) {
  RowMatrix F = S;
  for (int i = 0; i < F.rows(); ++i) F.row(i) /= area[i];
  return F;
}

Residuals residuals(const RowMatrix& F, const std::vector<double>& area) {
  Residuals r;
  const int n = int(F.rows());
  for (int i = 0; i < n; ++i) {
    const double c = std::abs(1.0 - F.row(i).sum());
    if (c > r.max_closure || r.worst_closure_row < 0) r.max_closure = c, r.worst_closure_row = i;
    for (int j = i + 1; j < n; ++j) {
      const double e = std::abs(area[i] * F(i, j) - area[j] * F(j, i)) / std::min(area[i], area[j]);
      if (e > r.max_reciprocity) {
        r.max_reciprocity = e;
        r.worst_reciprocity_row = i, r.worst_reciprocity_col = j;
      }
    }
  }
  return r;
}

ClosureScaling scale_to_closure(RowMatrix& S, const std::vector<double>& area) {
  const int n = int(S.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  ClosureScaling out;
  // Symmetric Sinkhorn–Knopp: d_i ← √(d_i A_i / (S d)_i), which converges
  // for a symmetric non-negative matrix with total support.
  for (out.iterations = 0; out.iterations < 100000; ++out.iterations) {
    const Eigen::VectorXd Sd = S * d;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      if (Sd[i] <= 0) continue;  // a patch that sees nothing: cannot be closed
      worst = std::max(worst, std::abs(d[i] * Sd[i] / area[i] - 1.0));
    }
    if (worst < 1e-14) {
      out.converged = true;
      break;
    }
    for (int i = 0; i < n; ++i)
      if (Sd[i] > 0) d[i] = std::sqrt(d[i] * area[i] / Sd[i]);
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (S(i, j) != 0) {
        const double f = d[i] * d[j];
        out.max_relative_change = std::max(out.max_relative_change, std::abs(f - 1.0));
        S(i, j) *= f;
      }
  return out;
}

}  // namespace vfs
