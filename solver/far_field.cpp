#include "solver/far_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/kernel.h"

namespace vfs {
namespace {

// The pair integrator's rule, error ≈ C S̃ ρ^(−2n), but with 4 × its C: here
// the rule's bound is the error estimate itself (no nested estimate), and
// C = 10 falls just short at one point per patch (aligned unit squares at
// gap 100: rule 2.05e-9, actual 2.12e-9 — the validation suite's check).
constexpr double kRuleConstant = 40.0;
// The rule alone is trusted (no nested estimate) only this far out: δ = 2d/h
// at least this, where the integrand is analytic well beyond the patches.
constexpr double kCertainDelta = 6.0;
// Towards grazing the one-point value understates the pair: each cosine
// varies across the other patch by ~ its sine times h/d, which the rule's
// ρ^(−2n) covers only relative to a cosine of that order. So each cosine c
// (at the centres) counts as at least c + kGrazing √(1 − c²). Measured by
// `build/far_rule_ratios` (order-12 Gauss references; docs/accuracy.md,
// "Far-field rule"): with the one-point value alone the error reached 166
// M ρ^(−2n) on 12 373 random facing planar pairs and 156 on cube-like
// pairs, over the rule's 40; with this floor 16.7 and 17.5 at most.
constexpr double kGrazing = 0.3;

// The magnitude the rule multiplies: the one-point value, or the cosine-free
// bound A_a A_b / (π d²) times each cosine's floor, whichever is larger.
// `ca`, `cb`: |cos| of the line of centres against each unit normal.
inline double rule_magnitude(double one_point, double bound, double ca, double cb) {
  const double fa = ca + kGrazing * std::sqrt(std::max(0.0, 1.0 - ca * ca));
  const double fb = cb + kGrazing * std::sqrt(std::max(0.0, 1.0 - cb * cb));
  return std::max(one_point, bound * std::min(1.0, fa) * std::min(1.0, fb));
}

// A whole planar surface seen from another: every patch of `a` faces all of
// `b` when b's patch hulls all lie in front of a's plane (and conversely).
Facing planar_surface_facing(const Surface& a, const Surface& b, const PatchLayout& layout, int ia,
                             int ib) {
  bool all = true, none = false;
  const int a0 = layout.first_patch[ia], b0 = layout.first_patch[ib];
  // One patch of `a` carries the plane of all of them (planar surface, one piece).
  const Region& ra = layout.patches[a0].region;
  const Vec3 n = ra.cone.axis.normalized();
  double lo = 1e300, hi = -1e300, scale = ra.radius;
  for (int k = b0; k < b0 + layout.patch_count[ib]; ++k) {
    const Region& rb = layout.patches[k].region;
    scale = std::max(scale, rb.radius + (rb.center - ra.center).norm());
    for (int c = 0; c < rb.hull_size; ++c) {
      const double s = n.dot(rb.hull[c] - ra.anchor);
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
  }
  const double eps = 1e-12 * scale;
  none = hi <= eps;
  all = lo >= -eps;  // on the plane counts: the cosine is 0 there, not negative
  (void)a, (void)b;
  return none ? Facing::none : all ? Facing::all : Facing::partial;
}

bool single_planar_piece(const Surface& s) {
  return !s.blocker && s.pieces.size() == 1 && s.pieces[0]->planar() && s.patch_count() > 0;
}

// Σ over all point pairs of the two small sets (n² × n², n ≤ kMaxOrder) in one
// function: no call or reduction set-up per outer point. Built for AVX-512,
// AVX2 and baseline x86-64, chosen at load time; the same machine always runs
// the same clone, so results stay bit-identical for any thread count.
[[gnu::target_clones("avx512f", "avx2", "default")]]
double small_kernel_sum(const PointSet& a, const PointSet& b) {
  constexpr int kMaxPoints = FarField::kMaxNestedOrder * FarField::kMaxNestedOrder;
  const int na = a.size(), nb = b.size();
  const double* __restrict bx = b.x.data();
  const double* __restrict by = b.y.data();
  const double* __restrict bz = b.z.data();
  const double* __restrict bnx = b.nx.data();
  const double* __restrict bny = b.ny.data();
  const double* __restrict bnz = b.nz.data();
  // One partial sum per b point, reduced once at the end: the vector loop
  // runs across b with no horizontal sum per a point.
  alignas(64) double acc[kMaxPoints] = {};
  for (int i = 0; i < na; ++i) {
    const double px = a.x[i], py = a.y[i], pz = a.z[i];
    const double mx = a.nx[i], my = a.ny[i], mz = a.nz[i];
    // Far pairs face each other wholly: both cosines are ≥ 0, no clipping.
#pragma omp simd aligned(acc : 64)
    for (int k = 0; k < nb; ++k) {
      const double rx = bx[k] - px, ry = by[k] - py, rz = bz[k] - pz;
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double ci = mx * rx + my * ry + mz * rz;
      const double cj = -(bnx[k] * rx + bny[k] * ry + bnz[k] * rz);
      acc[k] += ci * cj / (r2 * r2);
    }
  }
  double total = 0.0;
  for (int k = 0; k < nb; ++k) total += acc[k];
  return total * std::numbers::inv_pi;
}

}  // namespace

FarField::FarField(const Scene& scene, const PatchLayout& layout, double row_tolerance)
    : layout_(layout) {
  const size_t n = layout.patches.size();
  patch_.resize(n);
  double total = 0;
  for (const Patch& p : layout.patches) total += p.area;
  row_budget_scale_ = total > 0 ? row_tolerance / total : 0;
  for (int o = 1; o <= kMaxOrder; ++o) run_points_[o - 1] = PatchPoints(o * o, int(n));
  for (size_t i = 0; i < n; ++i) {
    const Region& r = layout.patches[i].region;
    PatchData& p = patch_[i];
    // The shapes whose hull is their corners, and flat: a twisted bilinear
    // quad's normal turns across it, which ρ from d/h does not bound
    // (measured: up to 416 M ρ^(−2n) with the grazing floor, far_rule_ratios),
    // so it takes the nested check like a curved map.
    p.polynomial_map = r.hull_size == 4 && r.planar;
    p.center = r.center, p.radius = r.radius, p.area = r.area;
    p.normal = layout.patches[i].normal;
    p.h = std::max(r.len_u, r.len_v);
    if (!p.polynomial_map) p.curved = int(curved_points_.size()), curved_points_.emplace_back();
  }
  // Sampling, patch by patch in parallel (each writes its own points only).
#pragma omp parallel
  {
    PointSet sampled;
#pragma omp for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      const Region& r = layout.patches[i].region;
      const PatchData& p = patch_[i];
      const int top = p.polynomial_map ? kMaxOrder : kMaxNestedOrder;
      for (int o = 1; o <= top; ++o) {
        PointSet& out = p.polynomial_map ? sampled : curved_points_[p.curved][o - 1];
        out.clear();
        sample_box(*r.shape, r.sign, r.box, o, o, out);
        if (o <= kMaxOrder) run_points_[o - 1].set(int(i), out);
      }
    }
  }
  for (RuleArrays& r = rule_; const PatchData& p : patch_) {
    r.cx.push_back(p.center.x()), r.cy.push_back(p.center.y()), r.cz.push_back(p.center.z());
    r.radius.push_back(p.radius), r.h.push_back(p.h), r.area.push_back(p.area);
    r.nx.push_back(p.normal.x()), r.ny.push_back(p.normal.y()), r.nz.push_back(p.normal.z());
    r.polynomial_map.push_back(p.polynomial_map ? 1.0 : 0.0);
  }
  for (const Patch& p : layout.patches) rule_.patch_area.push_back(p.area);
  surfaces_ = scene.surfaces.size();
  facing_.assign(surfaces_ * surfaces_, SurfaceFacing::per_pair);
  for (size_t a = 0; a < surfaces_; ++a)
    for (size_t b = 0; b < surfaces_; ++b) {
      const Surface &sa = scene.surfaces[a], &sb = scene.surfaces[b];
      if (a == b || !single_planar_piece(sa) || !single_planar_piece(sb)) continue;
      const Facing ab = planar_surface_facing(sa, sb, layout, int(a), int(b));
      const Facing ba = planar_surface_facing(sb, sa, layout, int(b), int(a));
      if (ab == Facing::none || ba == Facing::none) facing_[a * surfaces_ + b] = SurfaceFacing::none;
      else if (ab == Facing::all && ba == Facing::all) facing_[a * surfaces_ + b] = SurfaceFacing::all;
    }
}

const PointSet& FarField::points(int p, int order, PointSet& scratch) const {
  if (patch_[p].curved >= 0) return curved_points_[patch_[p].curved][order - 1];
  if (order > kMaxOrder) {
    scratch.clear();
    return scratch;
  }
  run_points_[order - 1].get(p, scratch);
  return scratch;
}

bool FarField::try_pair(int i, int j, double budget, bool known_all, PairEstimate& out) const {
  const PatchData &a = patch_[i], &b = patch_[j];
  const bool curved = !a.polynomial_map || !b.polynomial_map;
  budget = std::min(budget, row_budget_scale_ * layout_.patches[i].area * layout_.patches[j].area);
  const double dc = (a.center - b.center).norm();
  const double gap = dc - a.radius - b.radius;
  const double h = std::max(a.h, b.h);
  const double delta = 2.0 * gap / h;
  if (!(delta >= kCertainDelta)) return false;
  if (!known_all) {
    const Region &ra = layout_.patches[i].region, &rb = layout_.patches[j].region;
    const Facing f = classify_facing(ra, rb);
    // Cones and spheres are loose for curved patches: the certain whole-body
    // test decides the rest (the inside of a cylinder faces all of itself).
    if (f == Facing::none || (f == Facing::partial && !(curved && front_sees_whole(ra, rb) &&
                                                        front_sees_whole(rb, ra))))
      return false;
  }
  // The smallest n with C S̃ ρ^(−2n) ≤ budget, by repeated multiplication.
  const double rho = delta + std::sqrt(1.0 + delta * delta);
  const double rho2 = rho * rho;
  // The pair's size: its one-point value, floored towards grazing
  // (rule_magnitude). Scratch for the points of polynomial patches
  // (gathered, not stored per patch).
  thread_local PointSet sa, sb;
  const double one_point = small_kernel_sum(points(i, 1, sa), points(j, 1, sb));
  const double bound = a.area * b.area / (std::numbers::pi * dc * dc);
  const Vec3 line = (b.center - a.center) / dc;
  const double magnitude =
      rule_magnitude(one_point, bound, std::abs(a.normal.dot(line)), std::abs(b.normal.dot(line)));
  double predicted = kRuleConstant * magnitude / rho2;
  int order = 1;
  while (predicted > budget && order < kMaxOrder) predicted /= rho2, ++order;
  if (predicted > budget) return false;
  if (curved) {
    const double lo =
        order == 1 ? one_point : small_kernel_sum(points(i, order, sa), points(j, order, sb));
    const PointSet &pa = points(i, order + 2, sa), &pb = points(j, order + 2, sb);
    const double hi = small_kernel_sum(pa, pb);
    if (!(std::abs(hi - lo) + predicted <= budget)) return false;
    out.value = hi;
    out.error = std::abs(hi - lo) + predicted;
    out.evaluations = 1 + (order == 1 ? 0 : int64_t(order) * order * order * order) +
                      int64_t(pa.size()) * pb.size();
    out.hard = false;
    return true;
  }
  const PointSet &pa = points(i, order, sa), &pb = points(j, order, sb);
  out.value = order == 1 ? one_point : small_kernel_sum(pa, pb);
  out.error = predicted;
  out.evaluations = int64_t(pa.size()) * pb.size() + (order == 1 ? 0 : 1);
  out.hard = false;
  return true;
}

// Built for AVX-512, AVX2 and baseline x86-64 like the kernels (the rule
// loop below vectorises across the run); the same machine always runs the
// same clone.
[[gnu::target_clones("avx512f", "avx2", "default")]]
int64_t FarField::sweep(int i, int j0, int j1, double share, Row& row) const {
  const int n = j1 - j0;
  row.order.assign(n, 0);
  row.value.resize(n), row.error.resize(n), row.one.resize(n), row.orders.resize(n);
  if (n <= 0 || !patch_[i].polynomial_map) return 0;
  int64_t evals = 0;
  // One-point values of the whole run (needed for the rule's magnitude).
  run_points_[0].get(i, row.a);
  far_run_sum(row.a, run_points_[0], j0, j1, row.one.data());
  // The rule for every pair of the run in one vector loop: no branch, the
  // order found by three conditional divisions (the bound only falls, so
  // this is the smallest n with C S̃ ρ^(−2n) ≤ budget), order 0 where the pair
  // is not far, not certified at kMaxOrder, or has a curved map.
  const RuleArrays& r = rule_;
  const double area_i = r.patch_area[i], ax = r.cx[i], ay = r.cy[i], az = r.cz[i];
  const double ra = r.radius[i], ha = r.h[i], sa = r.area[i];
  const double nxa = r.nx[i], nya = r.ny[i], nza = r.nz[i];
  const double* __restrict nx = r.nx.data();
  const double* __restrict ny = r.ny.data();
  const double* __restrict nz = r.nz.data();
  const double* __restrict cx = r.cx.data();
  const double* __restrict cy = r.cy.data();
  const double* __restrict cz = r.cz.data();
  const double* __restrict radius = r.radius.data();
  const double* __restrict h = r.h.data();
  const double* __restrict area = r.area.data();
  const double* __restrict patch_area = r.patch_area.data();
  const double* __restrict polynomial_map = r.polynomial_map.data();
  const double row_scale = row_budget_scale_;
  const double* __restrict one = row.one.data();
  double* __restrict error = row.error.data();
  double* __restrict value = row.value.data();
  double* __restrict orders = row.orders.data();
#pragma omp simd
  for (int j = j0; j < j1; ++j) {
    const double area_j = patch_area[j];
    const double budget =
        std::min(share * std::min(area_i, area_j), row_scale * area_i * area_j);
    const double dx = ax - cx[j], dy = ay - cy[j], dz = az - cz[j];
    const double d2 = dx * dx + dy * dy + dz * dz, dc = std::sqrt(d2);
    const double gap = dc - ra - radius[j];
    const double delta = 2.0 * gap / std::max(ha, h[j]);
    const double rho = delta + std::sqrt(1.0 + delta * delta);
    const double inv_rho2 = 1.0 / (rho * rho);
    const double one_point = one[j - j0];
    const double bound = sa * area[j] / (std::numbers::pi * d2);
    const double ca = std::abs(nxa * dx + nya * dy + nza * dz) / dc;
    const double cb = std::abs(nx[j] * dx + ny[j] * dy + nz[j] * dz) / dc;
    double predicted = kRuleConstant * rule_magnitude(one_point, bound, ca, cb) * inv_rho2;
    static_assert(kMaxOrder == 4, "three steps below: orders 1 to 4");
    double order = 1;
    const auto step = [&] {
      const bool more = predicted > budget;
      predicted = more ? predicted * inv_rho2 : predicted;
      order += more ? 1.0 : 0.0;
    };
    step(), step(), step();
    const bool far = (delta >= kCertainDelta) & (predicted <= budget) & (polynomial_map[j] > 0);
    orders[j - j0] = far ? order : 0.0;
    error[j - j0] = predicted;
    value[j - j0] = one_point;
  }
  for (int k = 0; k < n; ++k) {
    const int order = int(orders[k]);
    row.order[k] = int8_t(order);
    evals += order == 0 ? 0 : order == 1 ? 1 : 1 + order * order * order * order;
  }
  // Each run of consecutive pairs of one order above 1 in one sweep.
  for (int s = 0; s < n;) {
    const int order = row.order[s];
    int e = s + 1;
    while (e < n && row.order[e] == order) ++e;
    if (order > 1) {
      if (row.a.size() != order * order) run_points_[order - 1].get(i, row.a);
      far_run_sum(row.a, run_points_[order - 1], j0 + s, j0 + e, row.value.data() + s);
    }
    s = e;
  }
  return evals;
}

}  // namespace vfs
