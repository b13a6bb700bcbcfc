#include "solver/compute.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "solver/assemble.h"
#include "solver/enclosure.h"
#include "solver/exchange_store.h"
#include "solver/matrix_rows.h"
#include "solver/occluders.h"
#include "solver/orientation.h"
#include "solver/patches.h"
#include "solver/resource_estimate.h"
#include "solver/triangle_row_blocks.h"
#include "solver/visibility.h"

namespace vfs {

namespace {

std::string patch_label(const Scene& scene, const PatchLayout& layout, int i) {
  const int s = layout.patches[i].surface;
  return fmt::format("{}[{}]", scene.surfaces[s].name, i - layout.first_patch[s]);
}

// The scene is closed when every raw row sum is 1 within what the integration
// itself may be off by (ten times the tolerance plus the row's error estimate).
bool looks_closed(const std::vector<double>& row, const std::vector<double>& err_row,
                  double tolerance) {
  for (size_t i = 0; i < row.size(); ++i) {
    const double allowed = 10.0 * (tolerance + err_row[i]);
    if (std::abs(1.0 - row[i]) > allowed) return false;
  }
  return !row.empty();
}

// Which surfaces keep the raw rows from summing to 1 (worst first), which
// miss it by more than the refusal threshold, and which see nothing at all
// (the classic reversed normal). `row` and `err_row`: raw Σ_j F_ij and its
// estimated error per patch.
void diagnose_surfaces(const Scene& scene, const PatchLayout& layout, const std::vector<double>& row,
                       const std::vector<double>& err_row, const std::vector<double>& area,
                       int worst_raw_row, const SolverSettings& s, bool raw_closed,
                       ComputeReport& rep) {
  const int n = int(row.size());
  // Per surface: raw row sum and row error estimate (area-weighted), and the
  // worst raw patch residual.
  const int S = int(scene.surfaces.size());
  std::vector<double> sum(S, 0.0), err(S, 0.0), total(S, 0.0), worst(S, 0.0);
  for (int i = 0; i < n; ++i) {
    const int k = layout.patches[i].surface;
    sum[k] += area[i] * row[i];
    err[k] += area[i] * err_row[i];
    total[k] += area[i];
    worst[k] = std::max(worst[k], std::abs(1.0 - row[i]));
  }
  std::vector<std::pair<double, int>> open, far;
  const double refuse = closure_refusal_threshold(s.tolerance);
  bool some_see = false;
  for (int k = 0; k < S; ++k) {
    if (total[k] <= 0) continue;
    sum[k] /= total[k], err[k] /= total[k];
    const double miss = std::abs(1.0 - sum[k]);
    if (miss > 10.0 * (s.tolerance + err[k])) open.push_back({miss, k});
    if (worst[k] > refuse) far.push_back({worst[k], k});
    some_see = some_see || sum[k] >= 1e-6;
  }
  std::sort(open.rbegin(), open.rend());
  std::sort(far.rbegin(), far.rend());
  for (auto [m, k] : open) rep.open_surfaces.push_back(scene.surfaces[k].name);
  for (auto [m, k] : far) rep.far_from_closed.push_back({scene.surfaces[k].name, m});
  if (!raw_closed && rep.open_surfaces.empty() && worst_raw_row >= 0)
    rep.open_surfaces.push_back(scene.surfaces[layout.patches[worst_raw_row].surface].name);
  for (int k = 0; k < S; ++k)
    if (total[k] > 0 && sum[k] < 1e-6 && some_see) rep.sees_nothing.push_back(scene.surfaces[k].name);
  for (const FlipSuspect& f : flip_suspects(scene, layout, sum))
    rep.flip_suspects.push_back({scene.surfaces[f.surface].name, f.front, f.back});
}

// --drop X: removes S_ij where both F_ij and F_ji are below X (so S stays
// symmetric: reciprocity holds), adding what was removed to the estimate.
template <class Store>
void drop_small(Store& store, const std::vector<double>& area, double threshold,
                ViewFactorResult& r) {
  auto& S = store.exchange();
  struct Dropped { int64_t i, j; double s; };
  std::vector<Dropped> dropped;
  for (int64_t i = 0; i < S.rows(); ++i)
    update_row(S, i, [&](int64_t j, double v) {
      if (v == 0.0 || j < i) return v;
      if (v / area[i] >= threshold || v / area[j] >= threshold) return v;
      dropped.push_back({i, j, v});
      r.dropped_max = std::max({r.dropped_max, v / area[i], v / area[j]});
      return 0.0;
    });
  for (int64_t i = 0; i < S.rows(); ++i)  // the mirrors (packed: none, the same storage)
    update_row(S, i, [&](int64_t j, double v) {
      return (j < i && v != 0.0 && v / area[i] < threshold && v / area[j] < threshold) ? 0.0 : v;
    });
  // A dropped entry's error is its stored value, which a float store holds
  // to within its rounding of the assembled one.
  for (const Dropped& d : dropped)
    store.add_error(d.i, d.j, d.s * (1 + Store::kStoredRounding) + Store::kStoredUnderflow);
  r.dropped_entries = int64_t(dropped.size()) * 2;
  for (const Dropped& d : dropped) r.dropped_entries -= d.i == d.j ? 1 : 0;
  r.drop_threshold = threshold;
  store.drop_zeros();
}

// Surface factors: area-weighted over the emitting surface's patches.
// Dense (packed), up to kPackedSurfaces surfaces: A_i F_ij = d_i S_ij d_j,
// so each surface pair's exchange is summed from the upper triangle once
// (a term j > i counts for (k, t) and (t, k)), in the fixed row blocks of
// triangle_row_blocks with one S × S partial each, added in block order (the
// same for any thread count). More surfaces (16 S × S partials would be
// large): Σ_j over each receiving surface's (contiguous) patch range, rows
// of one emitting surface per thread, formed in blocks, each out(k, ·)
// summed in row order.
constexpr int kPackedSurfaces = 256;

void add_surface_exchange(const PackedViewFactors& F, const PatchLayout& layout, RowMatrix& out) {
  const int S = int(out.rows());
  const int64_t n = F.size();
  const double* d = F.scaling().data();
  const auto start = triangle_row_blocks(n);
  std::vector<RowMatrix> part(kTriangleBlocks, RowMatrix::Zero(S, S));
  F.with_upper([&](const auto* upper) {
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < kTriangleBlocks; ++b) {
    RowMatrix& p = part[size_t(b)];
    for (int64_t i = start[b]; i < start[b + 1]; ++i) {
      const auto* row = upper + packed_base(n, i);  // row[j], j >= i (double or float)
      const int k = layout.patches[i].surface;
      p(k, k) += d[i] * double(row[i]) * d[i];
      for (int t = 0; t < S; ++t) {
        const int64_t j0 = std::max(int64_t(layout.first_patch[t]), i + 1);
        const int64_t j1 = layout.first_patch[t] + layout.patch_count[t];
        if (j0 >= j1) continue;
        double s = 0.0;
        for (int64_t j = j0; j < j1; ++j) s += double(row[j]) * d[j];
        p(k, t) += d[i] * s;
        p(t, k) += d[i] * s;
      }
    }
  }
  });
  for (const RowMatrix& p : part) out += p;
}

void add_surface_rows(const PackedViewFactors& F, const PatchLayout& layout,
                      const std::vector<double>& area, RowMatrix& out) {
  const int S = int(out.rows());
  if (S <= kPackedSurfaces) return add_surface_exchange(F, layout, out);
  const int64_t n = F.size();
  constexpr int64_t kBlock = 32;
#pragma omp parallel
  {
    std::vector<double> rows(size_t(kBlock * n));
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < S; ++k) {
      const int64_t first = layout.first_patch[k], end = first + layout.patch_count[k];
      for (int64_t i0 = first; i0 < end; i0 += kBlock) {
        const int64_t i1 = std::min(end, i0 + kBlock);
        F.rows(i0, i1, rows.data());
        for (int64_t i = i0; i < i1; ++i) {
          const double* row = rows.data() + (i - i0) * n;
          for (int t = 0; t < S; ++t) {
            double s = 0.0;
            for (int64_t j = layout.first_patch[t]; j < layout.first_patch[t] + layout.patch_count[t]; ++j)
              s += row[j];
            out(k, t) += area[i] * s;
          }
        }
      }
    }
  }
}
void add_surface_rows(const SparseRowMatrix& F, const PatchLayout& layout,
                      const std::vector<double>& area, RowMatrix& out) {
  for (int64_t i = 0; i < F.rows(); ++i) {
    const int si = layout.patches[i].surface;
    for_each_in_row(F, i, [&](int64_t j, double f) {
      if (f != 0.0) out(si, layout.patches[j].surface) += area[i] * f;
    });
  }
}

template <class M>
RowMatrix surface_factors(const M& F, const PatchLayout& layout, const std::vector<double>& area,
                          int S) {
  RowMatrix out = RowMatrix::Zero(S, S);
  std::vector<double> surface_patch_area(S, 0.0);
  const int64_t n = int64_t(area.size());
  for (int64_t i = 0; i < n; ++i) surface_patch_area[layout.patches[i].surface] += area[i];
  add_surface_rows(F, layout, area, out);
  for (int k = 0; k < S; ++k)
    if (surface_patch_area[k] > 0) out.row(k) /= surface_patch_area[k];
  return out;
}

// The view factors as finish() holds them: by value (packed) or a
// reference to the store's matrix turned into F in place (sparse).
template <class T> const T& unwrap(const T& x) { return x; }
template <class T> const T& unwrap(const std::reference_wrapper<T>& x) { return x.get(); }

template <class Store>
ViewFactorResult finish(const Scene& scene, const PatchLayout& layout,
                        const std::vector<double>& area, const AssemblyCounts& counts,
                        Store& store, const ComputeOptions& options, ComputeReport& rep) {
  const SolverSettings& s = options.solver;
  const int n = int(area.size());
  ViewFactorResult r;
  auto& S = store.exchange();

  // Raw row sums and their error estimates, from S without forming F.
  std::vector<double> row = row_sums(S);
  std::vector<double> s_sums = row;  // Σ_j S_ij: closure scaling's first product
  // One pass over the estimates: their row sums and each row's worst. The
  // surface pairs with an entry above its budget (before dropping adds to
  // them; above what the store's rounding up can make of an estimate
  // within it) are then looked for only in rows whose worst is above it.
  ErrorRows err = store.error_rows(area);
  std::vector<double> err_row = std::move(err.sums);
  const double budget = 0.25 * s.tolerance * Store::kStoredAbove;  // per unit min(A_i, A_j)
  std::set<std::pair<int, int>> hard_pairs;
  double max_error = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    max_error = std::max(max_error, err.worst[size_t(i)]);
    if (s.order == 0 && err.worst[size_t(i)] > budget)
      store.for_each_upper_error_in_row(i, [&](int64_t, int64_t j, double e) {
        if (e > budget * std::min(area[i], area[j]))
          hard_pairs.insert({layout.patches[i].surface, layout.patches[j].surface});
      });
  }
  int worst_raw = -1;
  double raw_max = 0.0;
  for (int i = 0; i < n; ++i) {
    row[i] /= area[i], err_row[i] /= area[i];
    if (worst_raw < 0 || std::abs(1.0 - row[i]) > raw_max) raw_max = std::abs(1.0 - row[i]), worst_raw = i;
  }
  const bool raw_closed = looks_closed(row, err_row, s.tolerance);
  const bool enclosure =
      s.enclosure == Enclosure::yes || (s.enclosure == Enclosure::automatic && raw_closed);
  diagnose_surfaces(scene, layout, row, err_row, area, worst_raw, s, raw_closed, rep);
  rep.raw_max_closure = raw_max;
  rep.enclosure = enclosure;
  rep.pairs_culled = counts.pairs_culled;

  for (auto [x, y] : hard_pairs)
    rep.hard_surface_pairs.push_back(scene.surfaces[x].name + " — " + scene.surfaces[y].name);

  if (s.drop > 0) {
    drop_small(store, area, s.drop, r);
    s_sums = row_sums(S);
  }
  // S → F, row sums of F in the same pass (with closure scaling: fused).
  // Dense: S stays packed and F is S with the scaling d (all 1 without
  // closure), formed where it is read.
  std::vector<double> f_sums;
  const bool scale = s.enforce == Enforce::closure && enclosure;
  ClosureScaling c;
  auto view_factors = [&]() {
    if constexpr (is_packed_symmetric_v<typename Store::Matrix>) {
      std::vector<double> d(size_t(n), 1.0);
      if (scale) c = closure_scaling(S, area, s_sums, f_sums, d);
      PackedViewFactors packed(n, S.upper, std::move(d), area);
      if (!scale) {  // d = 1: Σ_j F_ij = Σ_j S_ij / A_i, known
        f_sums.resize(size_t(n));
        for (int i = 0; i < n; ++i) f_sums[size_t(i)] = s_sums[size_t(i)] / area[size_t(i)];
      }
      return packed;
    } else {
      if (scale) c = closure_view_factors(S, area, s_sums, f_sums);
      else f_sums = exchange_to_view_factors_summed(S, area);
      return std::ref(S);
    }
  };
  const auto F_held = view_factors();
  const auto& F = unwrap(F_held);
  if (scale) {
    // Scaling that cannot close (it diverges, or leaves rows far from 1) is
    // refused rather than written; rows that see nothing stay 0 (a flipped
    // surface, reported on its own).
    double worst = 0.0;
    int64_t at = 0;
    for (int64_t i = 0; i < n; ++i)
      if (f_sums[size_t(i)] != 0 && !(std::abs(1.0 - f_sums[size_t(i)]) <= worst))
        worst = std::abs(1.0 - f_sums[size_t(i)]), at = i;
    if (!(worst <= s.tolerance))
      throw ClosureImpossible(fmt::format(
          "closure cannot be enforced: after symmetric scaling the rows still miss 1 by {:.3g} "
          "(at {}); no scaling closes rows whose surfaces see only each other but differ in area",
          worst, patch_label(scene, layout, at)));
    rep.scaled = true;
    rep.scaling_iterations = c.iterations;
    rep.scaling_max_relative_change = c.max_relative_change;
  }
  const std::vector<double> ambient = ambient_factors(f_sums);
  const Residuals fin = residuals(F, area, f_sums);
  if (fin.worst_closure_row >= 0) rep.worst_closure_patch = patch_label(scene, layout, fin.worst_closure_row);
  if (fin.worst_reciprocity_row >= 0)
    rep.worst_reciprocity_pair = patch_label(scene, layout, fin.worst_reciprocity_row) + " / " +
                                 patch_label(scene, layout, fin.worst_reciprocity_col);

  r.scene_text = scene.text;
  const int Ns = int(scene.surfaces.size());
  for (int k = 0; k < Ns; ++k) {
    r.surface_names.push_back(scene.surfaces[k].name);
    r.surface_area.push_back(scene.surfaces[k].area());
    r.first_patch.push_back(layout.first_patch[k]);
    r.patch_count.push_back(layout.patch_count[k]);
  }
  r.patch_centroid.resize(n, 3);
  r.patch_normal.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const Patch& p = layout.patches[i];
    r.patch_surface.push_back(p.surface);
    r.patch_area.push_back(p.area);
    r.patch_centroid.row(i) = p.centroid.transpose();
    r.patch_normal.row(i) = p.normal.transpose();
  }
  r.surface_view_factors = surface_factors(F, layout, area, Ns);
  r.ambient_view_factors = ambient;
  r.surface_ambient_view_factors =
      surface_ambient_factors(ambient, area, r.first_patch, r.patch_count);
  r.raw_max_closure_error = raw_max;
  r.closure_iterations = rep.scaling_iterations;
  r.closure_max_relative_change = rep.scaling_max_relative_change;
  r.exchange_precision_bits = Store::kStoredRounding == 0.0 ? 64 : 32;
  r.tolerance = s.tolerance;
  r.order = s.order;
  r.enforce = to_string(s.enforce);
  r.enclosure = enclosure ? 1 : 0;
  r.max_reciprocity_error = fin.max_reciprocity;
  r.max_closure_error = fin.max_closure;
  r.pairs = counts.pairs;
  r.pairs_hard = counts.pairs_hard;
  r.kernel_evaluations = counts.evaluations;
  r.obstruction = to_string(s.obstruction);
  r.obstruction_computed = rep.obstruction_computed ? 1 : 0;
  r.pairs_unobstructed = counts.pairs_unobstructed;
  r.pairs_hidden = counts.pairs_hidden;
  r.pairs_partly_obstructed = counts.pairs_partly_obstructed;
  r.shadow_rays = counts.rays;
  // Closure moved each F_ij by at most rel / (1 − rel) of its final value
  // (rel = max |t_i t_j − 1|, t the total scaling): the estimates of F after
  // enforcement include that, as does their maximum (F_ij <= 1).
  const double rel = scale ? c.max_relative_change : 0.0;
  const double closure_widen = rel > 0 ? (rel < 1 ? rel / (1 - rel) : 1.0) : 0.0;
  // A float store (solver/packed_symmetric.h) rounded each S_ij once, when
  // it was stored (closure never scales it in place): F_ij, formed from the
  // stored value, is off the F of the assembled one by at most u' F_ij
  // (u' = kStoredRounding = u / (1 − u)), and that F is off the raw value
  // by at most closure_widen times itself ≤ (1 + u') F_ij: in all
  // (closure_widen + u' (1 + closure_widen)) F_ij. Double stores add
  // exactly 0: widen is closure's alone, as before.
  const double storage = Store::kStoredRounding * (1 + closure_widen);
  const double widen = closure_widen + storage;
  // −1: not estimated (the fixed-order seed method has no estimate).
  // (A float store's underflow, 2^-150 in S, is at most 2^-90 in F: its areas are ≥ 2^-60.)
  r.max_error_estimate = s.order != 0 ? -1.0 : max_error + widen + Store::kStoredUnderflow / kSingleAreaMin;
  if constexpr (std::is_same_v<typename Store::Matrix, SparseRowMatrix>) {
    r.sparse = true;
    if (s.order == 0) r.error_estimates_sparse = store.error_view_factors(area, widen);
    r.view_factors_sparse = store.take_view_factors();
  } else {
    if (s.order == 0) r.error_rows = store.error_view_factors(F, widen);
    // Small results carry F and the estimates as matrices too (callers index
    // them); large ones only packed and row by row: no N × N matrix.
    const int64_t bytes = int64_t(n) * n * 8;
    if (r.error_rows && double(bytes) <= kEstimateMatrixBytes) {
      r.error_estimates.resize(n, n);
      if (n > 0) r.error_rows.fill(0, n, r.error_estimates.data());
      r.error_rows = {};
    }
    if (bytes <= options.matrix_up_to_bytes) r.view_factors = F.dense();
    else r.view_factors_packed = F;
  }
  return r;
}

}  // namespace

bool single_precision_allowed(const SolverSettings& s) {
  return s.storage == Storage::dense && s.order == 0 && s.tolerance >= kSingleToleranceFloor;
}

bool dense_single_precision(const SolverSettings& s, const std::vector<double>& area) {
  if (!single_precision_allowed(s)) return false;
  for (double a : area)
    if (!(a >= kSingleAreaMin && a <= kSingleAreaMax)) return false;
  return true;
}

ViewFactorResult compute_view_factors(const Scene& scene, const ComputeOptions& options,
                                      ComputeReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const SolverSettings& s = options.solver;

  const PatchLayout layout = make_patches(scene);
  const int n = int(layout.patches.size());
  std::vector<double> area(n);
  for (int i = 0; i < n; ++i) area[i] = layout.patches[i].area;
  // Obstruction: `auto` casts no ray where nothing can stand between two
  // surfaces (and the shaft test would find every pair unobstructed anyway).
  // nothing_can_block walks a box tree over every piece: asked once per run.
  ComputeReport rep;
  rep.obstruction_possible = !nothing_can_block(scene);
  const bool shadowing = s.obstruction == Obstruction::on ||
                         (s.obstruction == Obstruction::automatic && rep.obstruction_possible);
  rep.obstruction_computed = shadowing;
  std::optional<Occluders> occluders;
  if (shadowing) occluders.emplace(scene);
  const AssemblyOptions assembly{s.tolerance, s.order, options.progress, options.cancel,
                                 occluders ? &*occluders : nullptr};

  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  auto run = [&](auto& store) {
    const auto a0 = std::chrono::steady_clock::now();
    const AssemblyCounts counts = assemble(scene, layout, assembly, store.sink());
    store.finish_assembly();
    rep.assembly_seconds = since(a0);
    const auto f0 = std::chrono::steady_clock::now();
    ViewFactorResult out = finish(scene, layout, area, counts, store, options, rep);
    rep.finish_seconds = since(f0);
    return out;
  };
  ViewFactorResult r;
  if (s.storage == Storage::sparse) {
    SparseExchange store(n);
    r = run(store);
  } else if (dense_single_precision(s, area)) {
    DenseExchangeSingle store(n);
    r = run(store);
  } else {
    DenseExchange store(n);
    r = run(store);
  }
  r.seconds = since(t0);
  if (report) *report = rep;
  return r;
}

}  // namespace vfs
