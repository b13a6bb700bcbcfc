#pragma once
// The far-field fast path of assembly: pairs of patches that face each
// other wholly and are far apart against their size, integrated at the
// lowest Gauss order the distance/size rule (DESIGN.md §1) certifies —
// often one point per patch — from point arrays sampled once per patch.
// Everything else (near, partly back-facing, curved-and-close, self pairs)
// goes to the adaptive pair integrator. Per pair: a sphere distance, a few
// multiplications for the rule (no logarithms), n⁴ kernel evaluations, no
// allocation.
//
// Far pairs are many, and the error of a low-order rule has one sign along
// a row, so their budgets must also bound the row sums (closure scaling
// would otherwise spread a row's error onto its large entries): pair (i, j)
// gets at most row_tolerance · A_i A_j / A_total, which sums to
// row_tolerance · A_i over any row.
#include <array>
#include <cstdint>
#include <vector>

#include "io/scene.h"
#include "solver/far_kernel.h"
#include "solver/pair_integrator.h"
#include "solver/patches.h"
#include "solver/point_set.h"

namespace vfs {

// How two surfaces face each other as wholes, when that decides every one
// of their patch pairs (planar surfaces: exact plane tests).
enum class SurfaceFacing { per_pair, all, none };

class FarField {
 public:
  static constexpr int kMaxOrder = 4;  // n⁴ = 256 evaluations at most
  // Curved maps: the rule's order n ≤ kMaxOrder is checked against n + 2.
  static constexpr int kMaxNestedOrder = kMaxOrder + 2;

  // The far pairs of one row against a run of patches, and per-thread
  // scratch (reused: no allocation per row once grown).
  struct Row {
    std::vector<int8_t> order;  // per j − j0: the Gauss order used, 0 = not a far pair
    std::vector<double> value, error;
    std::vector<double> one;
    std::vector<double> orders;  // the rule loop's orders, as doubles (vectorises)
    PointSet a;  // the row patch's points at the order being swept
  };

  // `row_tolerance`: what the far pairs of one row may add up to in Σ_j F_ij.
  FarField(const Scene& scene, const PatchLayout& layout, double row_tolerance);

  SurfaceFacing facing(int surface_a, int surface_b) const {
    return facing_[size_t(surface_a) * surfaces_ + surface_b];
  }

  // Integrates (i, j) if the rule certifies an order ≤ kMaxOrder for it with
  // the pair wholly facing (`known_all`: the surfaces say so; else it is
  // classified here). Returns false, leaving `out` alone, otherwise.
  // A pair with a curved map (disk, sphere, cylinder, cone patches: the
  // map's own variation enters the integrand, which the rule from d/h does
  // not bound) must also pass the nested check the adaptive integrator
  // uses: orders n and n + 2 within the budget of each other.
  bool try_pair(int i, int j, double budget, bool known_all, PairEstimate& out) const;

  // Every pair (i, j), j in [j0, j1), of patches on two surfaces that face
  // each other wholly (facing() == all), by the same rule as try_pair with
  // budget min(share · min(A_i, A_j), row cap), but batched: the one-point
  // values of the whole run in one vector sweep, then the pairs grouped by
  // order and each run of one order in one sweep (far_kernel.h). Fills `row` (order 0:
  // not far, integrate it otherwise); returns the kernel evaluations.
  int64_t sweep(int i, int j0, int j1, double share, Row& row) const;

 private:
  struct PatchData {
    // Polynomial (affine or bilinear) map: rectangles, triangles, quads. The
    // rule's ρ from d/h only bounds the Gauss error for these; a curved map
    // (polar angle over a disk, a sphere's θ, φ) puts its own trigonometric
    // variation into the integrand (measured: coaxial unit disks at 100,
    // one patch each: order 2 off by 1e-9 against a rule bound of 2e-11).
    bool polynomial_map = false;
    Vec3 center;         // of the bounding sphere
    double radius = 0;
    double h = 0;        // longest physical side
    double area = 0;     // estimate, as the integrator's magnitude uses
    Vec3 normal;         // unit, at the parameter centre
    // Index into curved_points_ (curved maps), −1 for a polynomial map,
    // whose points (orders 1..kMaxOrder) live in run_points_ alone: kept
    // per patch they cost ~3 KB of small vectors, 30 MB on the cube
    // 40 × 40, all resident while the dense matrix fills.
    int curved = -1;
  };
  // Patch p's order-`order` points: its own (curved) or gathered from
  // run_points_ into `scratch` (polynomial; empty above kMaxOrder).
  const PointSet& points(int p, int order, PointSet& scratch) const;
  // What the batched rule reads of every patch, as arrays (the sweep's rule
  // loop vectorises across the run).
  struct RuleArrays {
    std::vector<double> cx, cy, cz, radius, h, area, patch_area;
    std::vector<double> nx, ny, nz;  // unit normals
    std::vector<double> polynomial_map;  // 1 or 0 (a double: the loop stays one width)
  };
  const PatchLayout& layout_;
  std::vector<PatchData> patch_;
  RuleArrays rule_;
  // Gauss orders 1..kMaxNestedOrder of each curved patch.
  std::vector<std::array<PointSet, kMaxNestedOrder>> curved_points_;
  std::array<PatchPoints, kMaxOrder> run_points_;  // every patch, orders 1..kMaxOrder
  std::vector<SurfaceFacing> facing_;
  double row_budget_scale_ = 0;  // row_tolerance / total area
  size_t surfaces_ = 0;
};

}  // namespace vfs
