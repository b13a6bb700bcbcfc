#include "solver/enclosure.h"

#include <algorithm>
#include <cmath>

#include "solver/matrix_rows.h"

namespace vfs {

RowMatrix view_factors_from_exchange(const RowMatrix& S, const std::vector<double>& area) {
  RowMatrix F = S;
  exchange_to_view_factors(F, area);
  return F;
}

namespace {

// Row-wise passes over S run rows over threads; each row is done in order
// by one thread, so the results do not depend on the thread count.
template <class M>
void to_view_factors(M& S, const std::vector<double>& area) {
#pragma omp parallel for schedule(static)
  for (int64_t i = 0; i < S.rows(); ++i) {
    const double inv = 1.0 / area[i];
    update_row(S, i, [inv](int64_t, double v) { return v * inv; });
  }
}

template <class M>
std::vector<double> sums(const M& m) {
  std::vector<double> out(m.rows(), 0.0);
#pragma omp parallel for schedule(static)
  for (int64_t i = 0; i < m.rows(); ++i) {
    double s = 0.0;
    for_each_in_row(m, i, [&](int64_t, double v) { s += v; });
    out[i] = s;
  }
  return out;
}

void note_closure(Residuals& r, const std::vector<double>& sum) {
  for (size_t i = 0; i < sum.size(); ++i) {
    const double c = std::abs(1.0 - sum[i]);
    if (c > r.max_closure || r.worst_closure_row < 0) r.max_closure = c, r.worst_closure_row = int(i);
  }
}

void note_reciprocity(Residuals& r, const std::vector<double>& area, int64_t i, int64_t j, double fij,
                      double fji) {
  const double e = std::abs(area[i] * fij - area[j] * fji) / std::min(area[i], area[j]);
  if (e > r.max_reciprocity) {
    r.max_reciprocity = e;
    r.worst_reciprocity_row = int(i), r.worst_reciprocity_col = int(j);
  }
}

double drop_round_off(double x) { return (x < 0 && x > -1e-12) ? 0.0 : x; }

template <class M>
std::vector<double> ambient(const M& F) {
  std::vector<double> a = sums(F);
  for (double& x : a) x = drop_round_off(1.0 - x);
  return a;
}

// S d with rows over threads (each row summed in order: deterministic).
template <class M>
Eigen::VectorXd times(const M& S, const Eigen::VectorXd& d) {
  Eigen::VectorXd out(S.rows());
#pragma omp parallel for schedule(static)
  for (int64_t i = 0; i < S.rows(); ++i) {
    double s = 0.0;
    for_each_in_row(S, i, [&](int64_t j, double v) { s += v * d[j]; });
    out[i] = s;
  }
  return out;
}

constexpr double kClosureTarget = 1e-14;  // every |d_i (S d)_i / A_i − 1| below this

// The worst row of d_i (S d)_i against A_i, over rows that see something.
double worst_row(const Eigen::VectorXd& d, const Eigen::VectorXd& Sd, const std::vector<double>& area) {
  double worst = 0.0;
  for (int64_t i = 0; i < d.size(); ++i)
    if (Sd[i] > 0) worst = std::max(worst, std::abs(d[i] * Sd[i] / area[i] - 1.0));
  return worst;
}

// Newton's method on g_i(d) = d_i (S d)_i − A_i. Its Jacobian diag(S d) +
// diag(d) S is symmetric after dividing row i by d_i, and positive
// semi-definite (S ≥ 0): each step solves (diag(Sd/d) + S) δ = −g/d by
// conjugate gradients with the diagonal as preconditioner. Sinkhorn's
// iteration below halves the error per pass over S (the matrix's small
// eigenvalues); here a nearly closed S (raw rows within ~1e-8) needs one
// step of a few CG passes. Rows that see nothing stay out. Every product
// sums rows in order, every dot product in index order: deterministic.
// Returns false (d unusable) when it does not converge; `passes` counts the
// products with S.
template <class M>
bool newton(const M& S, const std::vector<double>& area, Eigen::VectorXd& d, int& passes) {
  const int64_t n = S.rows();
  Eigen::VectorXd diag_S(n);
  for (int64_t i = 0; i < n; ++i) diag_S[i] = S.coeff(i, i);
  for (int step = 0; step < 8; ++step) {
    const Eigen::VectorXd Sd = times(S, d);
    ++passes;
    if (worst_row(d, Sd, area) < kClosureTarget) return true;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n), shift(n), pre(n);
    for (int64_t i = 0; i < n; ++i) {
      const bool on = Sd[i] > 0;
      shift[i] = on ? Sd[i] / d[i] : 0.0;
      pre[i] = on ? shift[i] + diag_S[i] : 1.0;
      if (on) b[i] = (area[i] - d[i] * Sd[i]) / d[i];
    }
    // CG from x = 0 until the residual is far below what the target needs.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r = b, z(n), p(n);
    for (int64_t i = 0; i < n; ++i) z[i] = r[i] / pre[i];
    p = z;
    double rz = r.dot(z);
    const double stop = 0.05 * kClosureTarget;
    for (int k = 0; k < 200; ++k) {
      double worst = 0.0;
      for (int64_t i = 0; i < n; ++i)
        if (Sd[i] > 0) worst = std::max(worst, std::abs(r[i]) * d[i] / area[i]);
      if (worst < stop || rz <= 0) break;
      Eigen::VectorXd q = times(S, p);
      ++passes;
      for (int64_t i = 0; i < n; ++i) q[i] = Sd[i] > 0 ? q[i] + shift[i] * p[i] : 0.0;
      const double pq = p.dot(q);
      if (!(pq > 0)) break;
      const double alpha = rz / pq;
      x += alpha * p;
      r -= alpha * q;
      for (int64_t i = 0; i < n; ++i) z[i] = Sd[i] > 0 ? r[i] / pre[i] : 0.0;
      const double rz_next = r.dot(z);
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    d += x;
    if (!(d.minCoeff() > 0)) return false;
  }
  return false;
}

// Finds d with d_i (S d)_i = A_i — Newton (above), or if it fails symmetric
// Sinkhorn–Knopp, d_i ← √(d_i A_i / (S d)_i), which converges for a
// symmetric non-negative matrix with total support — then S ← D S D.
template <class M>
ClosureScaling sinkhorn(M& S, const std::vector<double>& area) {
  const int64_t n = S.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  ClosureScaling out;
  int passes = 0;
  if (newton(S, area, d, passes)) {
    out.converged = true;
    out.iterations = passes - 1;  // products with S after the first check
  } else {
    d = Eigen::VectorXd::Ones(n);
    for (; out.iterations < 100000; ++out.iterations) {
      const Eigen::VectorXd Sd = times(S, d);
      if (worst_row(d, Sd, area) < kClosureTarget) {
        out.converged = true;
        break;
      }
      for (int64_t i = 0; i < n; ++i)
        if (Sd[i] > 0) d[i] = std::sqrt(d[i] * area[i] / Sd[i]);
    }
  }
  // The largest change is a max: the same whatever thread saw which row.
  double change = 0.0;
#pragma omp parallel for schedule(static) reduction(max : change)
  for (int64_t i = 0; i < n; ++i)
    update_row(S, i, [&](int64_t j, double v) {
      if (v == 0) return v;
      const double f = d[i] * d[j];
      change = std::max(change, std::abs(f - 1.0));
      return v * f;
    });
  out.max_relative_change = change;
  return out;
}

}  // namespace

void exchange_to_view_factors(RowMatrix& S, const std::vector<double>& area) { to_view_factors(S, area); }
void exchange_to_view_factors(SparseRowMatrix& S, const std::vector<double>& area) {
  to_view_factors(S, area);
}

std::vector<double> row_sums(const RowMatrix& M) { return sums(M); }
std::vector<double> row_sums(const SparseRowMatrix& M) { return sums(M); }

Residuals residuals(const RowMatrix& F, const std::vector<double>& area) {
  Residuals r;
  note_closure(r, sums(F));
  // Upper triangle against its mirror, in tiles so the mirror is read from
  // cache rather than one row stride per entry. Tile rows go to threads;
  // their worst entries are merged in tile-row order with the same strict
  // comparison, so the worst pair is the one the serial scan finds.
  const int64_t n = F.rows();
  constexpr int64_t kTile = 64;
  const int64_t tile_rows = (n + kTile - 1) / kTile;
  std::vector<Residuals> part(static_cast<size_t>(tile_rows));
#pragma omp parallel for schedule(dynamic, 1)
  for (int64_t t = 0; t < tile_rows; ++t) {
    const int64_t i0 = t * kTile;
    for (int64_t j0 = i0; j0 < n; j0 += kTile)
      for (int64_t i = i0; i < std::min(n, i0 + kTile); ++i)
        for (int64_t j = std::max(j0, i + 1); j < std::min(n, j0 + kTile); ++j)
          note_reciprocity(part[size_t(t)], area, i, j, F(i, j), F(j, i));
  }
  for (const Residuals& p : part)
    if (p.max_reciprocity > r.max_reciprocity) {
      r.max_reciprocity = p.max_reciprocity;
      r.worst_reciprocity_row = p.worst_reciprocity_row, r.worst_reciprocity_col = p.worst_reciprocity_col;
    }
  return r;
}

Residuals residuals(const SparseRowMatrix& F, const std::vector<double>& area) {
  Residuals r;
  note_closure(r, sums(F));
  // Every stored entry against its mirror (binary search in row j): pairs
  // stored on one side only are caught from that side.
  for (int64_t i = 0; i < F.rows(); ++i)
    for_each_in_row(F, i, [&](int64_t j, double f) {
      if (j == i) return;
      const double m = F.coeff(j, i);
      if (j > i || m == 0.0) note_reciprocity(r, area, std::min(i, j), std::max(i, j),
                                              j > i ? f : m, j > i ? m : f);
    });
  return r;
}

std::vector<double> ambient_factors(const RowMatrix& F) { return ambient(F); }
std::vector<double> ambient_factors(const SparseRowMatrix& F) { return ambient(F); }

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

ClosureScaling scale_to_closure(RowMatrix& S, const std::vector<double>& area) { return sinkhorn(S, area); }
ClosureScaling scale_to_closure(SparseRowMatrix& S, const std::vector<double>& area) {
  return sinkhorn(S, area);
}

}  // namespace vfs
