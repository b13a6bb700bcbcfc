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

namespace {
double drop_round_off(double x) { return (x < 0 && x > -1e-12) ? 0.0 : x; }
}  // namespace

std::vector<double> ambient_factors(const RowMatrix& F) {
  std::vector<double> a(F.rows());
  for (int i = 0; i < F.rows(); ++i) a[i] = drop_round_off(1.0 - F.row(i).sum());
  return a;
}

std::vector<double> surface_ambient_factors(const std::vector<double>& ambient,
                                            const std::vector<double>& area,
                                            const std::vector<int64_t>& first,
                                            const std::vector<int64_t>& count) {
  std::vector<double> out(first.size(), 0.0);
  for (size_t k = 0; k < first.size(); ++k) {
    double sa = 0, total = 0;
    for (int64_t i = first[k]; i < first[k] + count[k]; ++i) sa += area[i] * ambient[i], total += area[i];
    out[k] = total > 0 ? drop_round_off(sa / total) : 0.0;
  }
  return out;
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
