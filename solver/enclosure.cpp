#include "solver/enclosure.h"

#include <algorithm>
#include <cmath>

#include "solver/matrix_rows.h"
#include "solver/triangle_row_blocks.h"

namespace vfs {

RowMatrix view_factors_from_exchange(const RowMatrix& S, const std::vector<double>& area) {
  RowMatrix F = S;
  exchange_to_view_factors(F, area);
  return F;
}

namespace {

// Row-wise passes over S run rows over threads; each row is done in order
// by one thread, so the results do not depend on the thread count.
// Returns Σ_j F_ij per row, summed in the same pass.
template <class M>
std::vector<double> to_view_factors(M& S, const std::vector<double>& area) {
  std::vector<double> sums(size_t(S.rows()), 0.0);
#pragma omp parallel for schedule(static)
  for (int64_t i = 0; i < S.rows(); ++i) {
    const double inv = 1.0 / area[i];
    double s = 0.0;
    update_row(S, i, [inv, &s](int64_t, double v) {
      const double f = v * inv;
      s += f;
      return f;
    });
    sums[size_t(i)] = s;
  }
  return sums;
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

std::vector<double> ambient_from(std::vector<double> a) {
  for (double& x : a) x = drop_round_off(1.0 - x);
  return a;
}

template <class M>
std::vector<double> ambient(const M& F) {
  return ambient_from(sums(F));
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

// Dense S is exactly symmetric (the lower triangle is the mirror): S x from
// the upper triangle alone reads half the matrix, row i giving both
// Σ_{j≥i} S_ij x_j and S_ij x_i to every y_j, j > i. Fixed blocks of rows of
// about equal triangle area go to threads, each with its own column
// partials, added in block order: the same y for any thread count.
// `row(r)[j]` is S_rj for j >= r (a full row or a packed one, of doubles
// or floats: each value is taken to double before it is used).
// `after_row(r, row)`, when given, runs right after row r's product, while
// the row is still in cache: a second reduction over it costs no pass.
struct NothingAfterRow {
  template <class T> void operator()(int64_t, const T*) const {}
};
template <class Row, class AfterRow = NothingAfterRow>
Eigen::VectorXd upper_times(int64_t n, Row&& row_of, const Eigen::VectorXd& x,
                            AfterRow&& after_row = {}) {
  const auto start = triangle_row_blocks(n);
  Eigen::VectorXd own(n);
  std::vector<double> part(size_t(kTriangleBlocks) * size_t(n), 0.0);
  const double* __restrict xs = x.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < kTriangleBlocks; ++b) {
    double* __restrict col = part.data() + size_t(b) * size_t(n);
    for (int64_t r = start[b]; r < start[b + 1]; ++r) {
      const auto* __restrict row = row_of(r);
      const double xr = xs[r];
      double s = double(row[r]) * xr;
#pragma omp simd reduction(+ : s)
      for (int64_t j = r + 1; j < n; ++j) {
        const double v = row[j];
        s += v * xs[j];
        col[j] += v * xr;
      }
      own[r] = s;
      after_row(r, row);
    }
  }
  add_block_partials(part, n, own.data());
  return own;
}

Eigen::VectorXd times(const RowMatrix& S, const Eigen::VectorXd& x) {
  return upper_times(S.rows(), [&](int64_t r) { return S.data() + r * S.cols(); }, x);
}
template <class T>
Eigen::VectorXd times(const PackedSymmetricOf<T>& S, const Eigen::VectorXd& x) {
  return upper_times(S.n, [&](int64_t r) { return S.row(r); }, x);
}

// Full-row sums of a symmetric matrix held packed: S·1 from the upper
// triangle (upper_times: vectorised, fixed blocks, the same for any thread
// count); for F = diag(1/A) D S D, Σ_j F_ij = d_i (S d)_i / A_i.
template <class T>
std::vector<double> packed_sums(const PackedSymmetricOf<T>& S) {
  const Eigen::VectorXd s = times(S, Eigen::VectorXd::Ones(S.n));
  return {s.data(), s.data() + s.size()};
}
std::vector<double> packed_sums(const PackedViewFactors& F) {
  const int64_t n = F.size();
  const std::vector<double>& d = F.scaling();
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(d.data(), Eigen::Index(n));
  const Eigen::VectorXd Sd = F.with_upper([&](const auto* s) {
    return upper_times(n, [&](int64_t r) { return s + packed_base(n, r); }, x);
  });
  std::vector<double> f(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) f[size_t(i)] = d[size_t(i)] * Sd[i] * F.inverse_area(i);
  return f;
}

constexpr double kClosureTarget = 1e-14;  // every |d_i (S d)_i / A_i − 1| below this

// The worst row of d_i (S d)_i against A_i, over rows that see something.
double worst_row(const Eigen::VectorXd& d, const Eigen::VectorXd& Sd, const std::vector<double>& area) {
  double worst = 0.0;
  for (int64_t i = 0; i < d.size(); ++i)
    if (Sd[i] > 0) worst = std::max(worst, std::abs(d[i] * Sd[i] / area[i] - 1.0));
  return worst;
}

// One Newton step on g_i(d) = d_i (S d)_i − A_i from d = 1 (each round of
// closure() scales S by the step's d and starts again from 1), given
// S1 = S·1. The Jacobian diag(S d) + diag(d) S is symmetric and positive
// semi-definite there (S ≥ 0): the step solves (diag(S1) + S) δ = −g by
// conjugate gradients with the diagonal as preconditioner. Sinkhorn's
// iteration below halves the error per pass over S (the matrix's small
// eigenvalues); here a nearly closed S (raw rows within ~1e-8) needs one
// step of a few CG passes. Rows that see nothing stay out. Every product
// sums rows in order, every dot product in index order: deterministic.
// Returns false (d unusable) when the step leaves d > 0; `passes` counts
// the products with S.
template <class M>
bool newton_step(const M& S, const std::vector<double>& area, const Eigen::VectorXd& S1,
                 Eigen::VectorXd& d, int& passes) {
  const int64_t n = S.rows();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n), pre(n);
  for (int64_t i = 0; i < n; ++i) {
    const bool on = S1[i] > 0;
    pre[i] = on ? S1[i] + S.coeff(i, i) : 1.0;
    if (on) b[i] = area[i] - S1[i];
  }
  // CG from x = 0 until the residual is half the target: the check after the
  // step is read from the pass that applies it, and a miss costs one more round.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r = b, z(n), p(n);
  for (int64_t i = 0; i < n; ++i) z[i] = r[i] / pre[i];
  p = z;
  double rz = r.dot(z);
  const double stop = 0.5 * kClosureTarget;
  for (int k = 0; k < 200; ++k) {
    double worst = 0.0;
    for (int64_t i = 0; i < n; ++i)
      if (S1[i] > 0) worst = std::max(worst, std::abs(r[i]) / area[i]);
    if (worst < stop || rz <= 0) break;
    Eigen::VectorXd q = times(S, p);
    ++passes;
    for (int64_t i = 0; i < n; ++i) q[i] = S1[i] > 0 ? q[i] + S1[i] * p[i] : 0.0;
    const double pq = p.dot(q);
    if (!(pq > 0)) break;
    const double alpha = rz / pq;
    x += alpha * p;
    r -= alpha * q;
    for (int64_t i = 0; i < n; ++i) z[i] = S1[i] > 0 ? r[i] / pre[i] : 0.0;
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  d = Eigen::VectorXd::Ones(n) + x;
  return d.minCoeff() > 0;
}

// Symmetric Sinkhorn–Knopp, d_i ← √(d_i A_i / (S d)_i), from d = 1 with
// S1 = S·1: converges for a symmetric non-negative matrix with total
// support. The fallback when Newton does not converge.
template <class M>
Eigen::VectorXd sinkhorn_knopp(const M& S, const std::vector<double>& area, Eigen::VectorXd Sd,
                               int& passes) {
  Eigen::VectorXd d = Eigen::VectorXd::Ones(S.rows());
  for (int k = 0; k < 100000 && worst_row(d, Sd, area) >= kClosureTarget; ++k) {
    for (int64_t i = 0; i < d.size(); ++i)
      if (Sd[i] > 0) d[i] = std::sqrt(d[i] * area[i] / Sd[i]);
    Sd = times(S, d);
    ++passes;
  }
  return d;
}

// S ← D S D, and when `to_f` also F_ij = S_ij / A_i, in one pass; returns
// the new row sums (of S, or of F when `to_f`), each row summed in order.
// `total`: the product of every round's d, for the largest change of any
// non-zero entry (a max: the same whatever thread saw which row).
template <class M>
Eigen::VectorXd apply_scaling(M& S, const std::vector<double>& area, const Eigen::VectorXd& d,
                              const Eigen::VectorXd& total, bool to_f, double& change) {
  Eigen::VectorXd sums(S.rows());
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int64_t i = 0; i < S.rows(); ++i) {
    const double di = d[i], ti = total[i], inv = to_f ? 1.0 / area[i] : 1.0;
    double s = 0.0;
    update_row(S, i, [&](int64_t j, double v) {
      if (v == 0) return v;
      worst = std::max(worst, std::abs(ti * total[j] - 1.0));
      const double out = to_f ? v * (di * d[j]) * inv : v * (di * d[j]);
      s += out;
      return out;
    });
    sums[i] = s;
  }
  change = worst;
  return sums;
}

// Finds d > 0 with d_i (S d)_i = A_i for every row to kClosureTarget and
// replaces S by D S D — or, when `f_sums` is given, by F = diag(1/A) D S D
// with Σ_j F_ij in f_sums, the final check being read from that same pass
// (no product with S just to check). Rounds of one Newton step (or, if
// Newton fails, Sinkhorn–Knopp) each scale S and start again from d = 1.
template <class M>
ClosureScaling closure(M& S, const std::vector<double>& area, Eigen::VectorXd S1,
                       std::vector<double>* f_sums) {
  const int64_t n = S.rows();
  ClosureScaling out;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd total = ones, fs;
  bool holds_f = false, use_newton = true;
  for (int round = 0; round < 8; ++round) {
    if (worst_row(ones, S1, area) < kClosureTarget) {
      out.converged = true;
      break;
    }
    if (holds_f) {  // rare: one round was not enough; back to S
#pragma omp parallel for schedule(static)
      for (int64_t i = 0; i < n; ++i) update_row(S, i, [&](int64_t, double v) { return v * area[i]; });
      holds_f = false;
    }
    Eigen::VectorXd d;
    if (!(use_newton && newton_step(S, area, S1, d, out.iterations))) {
      use_newton = false;
      d = sinkhorn_knopp(S, area, S1, out.iterations);
    }
    total = total.cwiseProduct(d);
    S1 = apply_scaling(S, area, d, total, f_sums != nullptr, out.max_relative_change);
    ++out.iterations;
    if (f_sums) {
      holds_f = true;
      fs = S1;
      for (int64_t i = 0; i < n; ++i) S1[i] *= area[i];  // for the check: d_i (S d)_i
    }
  }
  if (f_sums) {
    if (!holds_f) fs = apply_scaling(S, area, ones, total, true, out.max_relative_change);
    f_sums->assign(fs.data(), fs.data() + n);
  }
  return out;
}

// Σ_j F_ij of F = diag(1/A) D S D as d_i (S d)_i / A_i, from one product
// with the upper triangle (fixed row blocks: the same for any thread count),
// not a pass forming every F_ij with its division — the sums agree with
// those of the stored F to round-off. In the same pass, the largest change
// of any non-zero entry, max |t_i t_j − 1| over the total scaling t (each
// row's max, then the max of those: the same for any thread count).
struct ScaledSums {
  std::vector<double> f_sums;
  double largest_change = 0.0;
};
template <class T>
ScaledSums view_factor_sums(const PackedSymmetricOf<T>& S, const std::vector<double>& d,
                            const Eigen::VectorXd& total, const std::vector<double>& area) {
  const int64_t n = S.n;
  const Eigen::VectorXd dv = Eigen::Map<const Eigen::VectorXd>(d.data(), Eigen::Index(n));
  std::vector<double> change(size_t(n), 0.0);
  const double* __restrict t = total.data();
  const Eigen::VectorXd Sd = upper_times(
      n, [&](int64_t r) { return S.row(r); }, dv,
      [&](int64_t r, const T* __restrict row) {
        const double tr = t[r];
        double worst = 0.0;
#pragma omp simd reduction(max : worst)
        for (int64_t j = r; j < n; ++j) {
          const double c = row[j] != 0 ? std::abs(tr * t[j] - 1.0) : 0.0;
          worst = std::max(worst, c);
        }
        change[size_t(r)] = worst;
      });
  ScaledSums out;
  out.f_sums.resize(size_t(n));
  for (int64_t i = 0; i < n; ++i) {
    out.f_sums[size_t(i)] = d[size_t(i)] * Sd[i] / area[size_t(i)];
    out.largest_change = std::max(out.largest_change, change[size_t(i)]);
  }
  return out;
}

// A float S scaled by t where it is read, t_i S_ij t_j, never in place:
// storing the scaled values would round them again, and the next round's
// S·1 (known from the last pass) would no longer be that of the stored S.
template <class T>
struct ScaledPacked {
  const PackedSymmetricOf<T>& S;
  const Eigen::VectorXd& t;
  int64_t rows() const { return S.n; }
  double coeff(int64_t i, int64_t j) const { return t[i] * S.coeff(i, j) * t[j]; }
};
template <class T>
Eigen::VectorXd times(const ScaledPacked<T>& m, const Eigen::VectorXd& x) {
  return m.t.cwiseProduct(times(m.S, Eigen::VectorXd(m.t.cwiseProduct(x))));
}

// closure() for packed S, without writing F: each round finds d (Newton,
// or Sinkhorn–Knopp) and reads the row sums of F = diag(1/A) D S D in one
// pass; when they close, d is the answer (F is formed from S and d where it
// is read). Otherwise the next round starts from d = 1 on S scaled by the
// rounds so far (rare: one round closes the cube to 1e-14): a double S is
// scaled in place, S ← D S D; a float S stays as stored and the scaling is
// kept beside it (`kept`, ScaledPacked), so it is rounded only once.
template <class T>
ClosureScaling packed_closure(PackedSymmetricOf<T>& S, const std::vector<double>& area, Eigen::VectorXd S1,
                              std::vector<double>& f_sums, std::vector<double>& d_out) {
  constexpr bool kInPlace = std::is_same_v<T, double>;
  const int64_t n = S.n;
  ClosureScaling out;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd total = ones, kept = ones;  // kept: float only, the earlier rounds' scaling
  std::vector<double> d_now(size_t(n), 1.0);  // the d (times kept) of the F that S1 sums
  bool use_newton = true, trial = false;
  for (int round = 0; round < 8; ++round) {
    if (worst_row(ones, S1, area) < kClosureTarget) {
      out.converged = true;
      break;
    }
    if (trial) {  // the last d did not close: apply it to S, start again
      if constexpr (kInPlace) {
#pragma omp parallel for schedule(dynamic, 64)
        for (int64_t i = 0; i < n; ++i) {
          T* row = S.row(i);
          for (int64_t j = i; j < n; ++j) row[j] *= d_now[size_t(i)] * d_now[size_t(j)];
        }
      } else {
        kept = total;
      }
      std::fill(d_now.begin(), d_now.end(), 1.0);
    }
    Eigen::VectorXd d;
    auto find_d = [&](const auto& M) {
      if (!(use_newton && newton_step(M, area, S1, d, out.iterations))) {
        use_newton = false;
        d = sinkhorn_knopp(M, area, S1, out.iterations);
      }
    };
    if constexpr (kInPlace) find_d(S);
    else find_d(ScaledPacked<T>{S, kept});
    total = total.cwiseProduct(d);
    if constexpr (kInPlace) d_now.assign(d.data(), d.data() + n);
    else d_now.assign(total.data(), total.data() + n);  // kept · d
    ScaledSums sums = view_factor_sums(S, d_now, total, area);
    f_sums = std::move(sums.f_sums);
    out.max_relative_change = sums.largest_change;
    ++out.iterations;
    trial = true;
    for (int64_t i = 0; i < n; ++i) S1[i] = f_sums[size_t(i)] * area[size_t(i)];  // d_i (S d)_i
  }
  if (!trial) f_sums = view_factor_sums(S, d_now, total, area).f_sums;
  d_out = std::move(d_now);
  return out;
}

template <class M>
ClosureScaling sinkhorn(M& S, const std::vector<double>& area) {
  return closure(S, area, times(S, Eigen::VectorXd::Ones(S.rows())), nullptr);
}

}  // namespace

void exchange_to_view_factors(RowMatrix& S, const std::vector<double>& area) { to_view_factors(S, area); }
void exchange_to_view_factors(SparseRowMatrix& S, const std::vector<double>& area) {
  to_view_factors(S, area);
}
std::vector<double> exchange_to_view_factors_summed(RowMatrix& S, const std::vector<double>& area) {
  return to_view_factors(S, area);
}
std::vector<double> exchange_to_view_factors_summed(SparseRowMatrix& S, const std::vector<double>& area) {
  return to_view_factors(S, area);
}

std::vector<double> row_sums(const RowMatrix& M) { return sums(M); }
std::vector<double> row_sums(const SparseRowMatrix& M) { return sums(M); }
std::vector<double> row_sums(const PackedSymmetric& S) { return packed_sums(S); }
std::vector<double> row_sums(const PackedSymmetricSingle& S) { return packed_sums(S); }
std::vector<double> row_sums(const PackedViewFactors& F) { return packed_sums(F); }

Residuals residuals(const RowMatrix& F, const std::vector<double>& area) {
  return residuals(F, area, sums(F));
}

namespace {

// Upper triangle against its mirror, in tiles so the mirror is read from
// cache rather than one row stride per entry. Tile rows go to threads;
// their worst entries are merged in tile-row order with the same strict
// comparison, so the worst pair is the one the serial scan finds.
// `pair(i, j)` is (F_ij, F_ji), i < j.
template <class Pair>
Residuals tiled_residuals(int64_t n, Pair&& pair, const std::vector<double>& area,
                          const std::vector<double>& f_sums) {
  Residuals r;
  note_closure(r, f_sums);
  constexpr int64_t kTile = 64;
  const int64_t tile_rows = (n + kTile - 1) / kTile;
  std::vector<Residuals> part(static_cast<size_t>(tile_rows));
#pragma omp parallel for schedule(dynamic, 1)
  for (int64_t t = 0; t < tile_rows; ++t) {
    const int64_t i0 = t * kTile;
    for (int64_t j0 = i0; j0 < n; j0 += kTile)
      for (int64_t i = i0; i < std::min(n, i0 + kTile); ++i)
        for (int64_t j = std::max(j0, i + 1); j < std::min(n, j0 + kTile); ++j) {
          const auto [fij, fji] = pair(i, j);
          note_reciprocity(part[size_t(t)], area, i, j, fij, fji);
        }
  }
  for (const Residuals& p : part)
    if (p.max_reciprocity > r.max_reciprocity) {
      r.max_reciprocity = p.max_reciprocity;
      r.worst_reciprocity_row = p.worst_reciprocity_row, r.worst_reciprocity_col = p.worst_reciprocity_col;
    }
  return r;
}

}  // namespace

Residuals residuals(const RowMatrix& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums) {
  return tiled_residuals(
      F.rows(), [&](int64_t i, int64_t j) { return std::pair{F(i, j), F(j, i)}; }, area, f_sums);
}

Residuals residuals(const PackedViewFactors& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums) {
  // Packed: F_ij and F_ji both from the one stored S_ij (no mirror to
  // fetch), so each row's worst is one vector reduction. The worst pair is
  // then sought in the first row holding the maximum, at its first column
  // holding that row's largest: a row-major scan's pair, for any thread
  // count (the dense path's tiled scan may name another on exact ties).
  Residuals r;
  note_closure(r, f_sums);
  const int64_t n = F.size();
  const auto error = [&](int64_t i, int64_t j, double v) {
    return std::abs(area[i] * F.from_exchange(i, j, v) - area[j] * F.from_exchange(j, i, v)) /
           std::min(area[i], area[j]);
  };
  std::vector<double> worst(size_t(n), 0.0);
  F.with_upper([&](const auto* s) {
#pragma omp parallel for schedule(dynamic, 64)
    for (int64_t i = 0; i < n; ++i) {
      const auto* __restrict row = s + packed_base(n, i);
      double w = 0.0;
#pragma omp simd reduction(max : w)
      for (int64_t j = i + 1; j < n; ++j) w = std::max(w, error(i, j, double(row[j])));
      worst[size_t(i)] = w;
    }
    int64_t at = -1;
    for (int64_t i = 0; i < n; ++i)
      if (worst[size_t(i)] > 0 && (at < 0 || worst[size_t(i)] > worst[size_t(at)])) at = i;
    if (at < 0) return;
    // One row scanned again, for its column (the largest by the same
    // expression, first if tied).
    const auto* row = s + packed_base(n, at);
    int64_t col = at + 1;
    double largest = error(at, col, double(row[col]));
    for (int64_t j = at + 2; j < n; ++j)
      if (const double e = error(at, j, double(row[j])); e > largest) largest = e, col = j;
    note_reciprocity(r, area, at, col, F.from_exchange(at, col, double(row[col])),
                     F.from_exchange(col, at, double(row[col])));
  });
  return r;
}

Residuals residuals(const SparseRowMatrix& F, const std::vector<double>& area) {
  return residuals(F, area, sums(F));
}

Residuals residuals(const SparseRowMatrix& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums) {
  Residuals r;
  note_closure(r, f_sums);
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
std::vector<double> ambient_factors(const std::vector<double>& f_sums) { return ambient_from(f_sums); }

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
ClosureScaling closure_view_factors(RowMatrix& S, const std::vector<double>& area,
                                    const std::vector<double>& s_sums, std::vector<double>& f_sums) {
  return closure(S, area, Eigen::Map<const Eigen::VectorXd>(s_sums.data(), int64_t(s_sums.size())), &f_sums);
}
ClosureScaling closure_view_factors(SparseRowMatrix& S, const std::vector<double>& area,
                                    const std::vector<double>& s_sums, std::vector<double>& f_sums) {
  return closure(S, area, Eigen::Map<const Eigen::VectorXd>(s_sums.data(), int64_t(s_sums.size())), &f_sums);
}
ClosureScaling closure_scaling(PackedSymmetric& S, const std::vector<double>& area,
                               const std::vector<double>& s_sums, std::vector<double>& f_sums,
                               std::vector<double>& d) {
  return packed_closure(S, area, Eigen::Map<const Eigen::VectorXd>(s_sums.data(), int64_t(s_sums.size())),
                        f_sums, d);
}
ClosureScaling closure_scaling(PackedSymmetricSingle& S, const std::vector<double>& area,
                               const std::vector<double>& s_sums, std::vector<double>& f_sums,
                               std::vector<double>& d) {
  return packed_closure(S, area, Eigen::Map<const Eigen::VectorXd>(s_sums.data(), int64_t(s_sums.size())),
                        f_sums, d);
}
ClosureScaling scale_to_closure(SparseRowMatrix& S, const std::vector<double>& area) {
  return sinkhorn(S, area);
}

}  // namespace vfs
