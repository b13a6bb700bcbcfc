// Solver pieces against independent references: quadrature exactness,
// closed-form far-field limits, reciprocity by construction, thread-count
// independence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/rectangle.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/estimate_code.h"
#include "solver/gauss_legendre.h"
#include "solver/pair_integrator.h"
#include "solver/point_to_region.h"
#include "solver/polygon_view.h"

namespace vfs {
namespace {

TEST(GaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  for (int n = 1; n <= 40; ++n) {
    const GaussRule& r = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += r.w[i] * std::pow(r.x[i], k);
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-14) << "n=" << n << " k=" << k;
    }
  }
}

TEST(GaussLegendre, RejectsBadOrders) {
  EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre(kMaxGaussOrder + 1), std::invalid_argument);
}

// Two small parallel facing squares far apart: with one Gauss point each the
// seed method gives exactly A1 A2 / (π d²) (both cosines are 1).
TEST(FixedOrder, OnePointIsTheFarFieldFormula) {
  const Rectangle lower({0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0});
  const Rectangle upper({0, 0, 10}, {0, 0.1, 0}, {0.1, 0, 0});  // faces down
  const Region a = make_region(lower, 1.0, lower.domain());
  const Region b = make_region(upper, 1.0, upper.domain());
  const PairEstimate e = fixed_order_pair(a, b, 1);
  EXPECT_NEAR(e.value, 0.01 * 0.01 / (std::numbers::pi * 100.0), 1e-18);
}

// Point above the centre of a square, partly back-facing: a point at height h
// on the axis of a square of side 2a with its normal tilted 90° (pointing
// along +x) sees exactly the half x > 0 with the cosine weighting; by
// symmetry that is half the view factor from a point whose normal is along x
// to the full square... instead compare with the exact point-to-polygon
// formula evaluated independently for the clipped half-square.
double point_to_polygon(const Vec3& p, const Vec3& m, const std::vector<Vec3>& v) {
  double f = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const Vec3 a = v[k] - p, b = v[(k + 1) % v.size()] - p;
    const Vec3 c = a.cross(b);
    const double g = std::atan2(c.norm(), a.dot(b));
    f += g * m.dot(c) / c.norm();
  }
  return std::abs(f) / (2 * std::numbers::pi);
}

TEST(PointToRegion, ResolvesTheBackFaceCut) {
  const Rectangle sq({-1, -1, 0}, {2, 0, 0}, {0, 2, 0});  // faces +z
  const Region q = make_region(sq, 1.0, sq.domain());
  const Vec3 p(0.3, -0.2, 0.5);
  const Vec3 m = Vec3(1, 0.5, -1).normalized();  // tilted: its tangent plane cuts the square
  int64_t evals = 0;
  const double got = point_to_region(p, m, q, 48, evals);
  // The visible part: the square clipped by the half-space m·(x − p) > 0.
  std::vector<Vec3> poly = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, clipped;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec3 a = poly[k], b = poly[(k + 1) % poly.size()];
    const double da = m.dot(a - p), db = m.dot(b - p);
    if (da > 0) clipped.push_back(a);
    if ((da > 0) != (db > 0)) clipped.push_back(a + (b - a) * (da / (da - db)));
  }
  const double exact = point_to_polygon(p, m, clipped);
  EXPECT_NEAR(got, exact, 1e-12);
  EXPECT_GT(exact, 0.05);
}

Scene two_plates_and_a_cylinder() {
  return parse_scene(R"(
surfaces:
  - name: floor
    type: rectangle
    origin: [0, 0, 0]
    u: [1, 0, 0]
    v: [0, 1, 0]
    patches: [3, 2]
  - name: lid
    type: rectangle
    origin: [0, 0, 0.8]
    u: [0, 1, 0]
    v: [1, 0, 0]
    patches: [2, 2]
  - name: post
    type: cylinder
    center: [2, 0.5, 0]
    axis: [0, 0, 1]
    radius: 0.2
    height: 0.8
    patches: [2, 4]
)",
                     "test.yaml");
}

// The dense store keeps estimates in 16 bits: never below the computed
// estimate, at most 2⁻⁷ above it, order kept, zero exact.
TEST(EstimateCode, RoundsUpByLessThanOnePartIn128) {
  EXPECT_EQ(vfs::decode_estimate(vfs::encode_estimate(0.0)), 0.0);
  double previous = 0.0;
  for (double e = 1e-300; e < 1e40; e *= 1.0 + std::numbers::pi / 97) {
    const double back = vfs::decode_estimate(vfs::encode_estimate(e));
    ASSERT_GE(back, e) << e;
    if (e >= 1e-38 && e <= 3e38) ASSERT_LE(back, e * (1.0 + 1.0 / 128)) << e;
    ASSERT_GE(back, previous) << e;
    previous = back;
  }
  EXPECT_TRUE(std::isinf(vfs::decode_estimate(vfs::encode_estimate(1e300))));
  const float f = 3.0e-7f;  // a code's value is its own code
  const double c = vfs::decode_estimate(vfs::encode_estimate(f));
  EXPECT_EQ(vfs::decode_estimate(vfs::encode_estimate(c)), c);
}

TEST(Assembly, ReciprocityHoldsByConstruction) {
  const Scene scene = two_plates_and_a_cylinder();
  ComputeOptions opt;
  opt.solver.enforce = Enforce::none;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  const int n = int(r.view_factors.rows());
  ASSERT_EQ(n, 6 + 4 + 8);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double sij = r.patch_area[i] * r.view_factors(i, j);
      const double sji = r.patch_area[j] * r.view_factors(j, i);
      EXPECT_NEAR(sij, sji, 1e-15 * std::max(1.0, std::abs(sij)));
      EXPECT_GE(r.view_factors(i, j), 0.0);
    }
  EXPECT_LE(r.max_reciprocity_error, 1e-15);
}

// Perpendicular rectangles sharing an edge: the edge's last slivers go
// through a best-effort leaf whose part is far inside the budget, so the
// pair is certified and not counted hard (it was, with an estimate of 3e-13).
TEST(Assembly, PairsHardCountsOnlyPairsOverTheirBudget) {
  const Scene scene = parse_scene(R"(
surfaces:
  - {name: a, type: rectangle, origin: [0, 0, 0], u: [2, 0, 0], v: [0, 3, 0]}
  - {name: b, type: rectangle, origin: [0, 0, 0], u: [0, 0, 1.5], v: [2, 0, 0]}
)", "perpendicular.yaml");
  const ViewFactorResult r = compute_view_factors(scene, ComputeOptions{});
  EXPECT_EQ(r.pairs_hard, 0);
  EXPECT_LE(r.max_error_estimate, 0.25 * 1e-6);
}

// Closure moves entries; the estimates written after it must cover that
// move on top of the raw error (a flagged pair's error spread by the scaling
// onto entries whose estimates still said 1e-6 was the failure). Checked
// against the same run without enforcement, dense and sparse.
TEST(Assembly, EstimatesAfterClosureCoverWhatItMoved) {
  const Scene scene = parse_scene(R"(
solver: {tolerance: 1.0e-3}
surfaces:
  - {name: in, type: sphere, center: [0, 0, 0], radius: 1, patches: [2, 4]}
  - {name: out, type: sphere, center: [0, 0, 0], radius: 1.1, patches: [2, 4], flip: true}
)", "spheres.yaml");
  for (const Storage storage : {Storage::dense, Storage::sparse}) {
    ComputeOptions raw, closed;
    raw.solver = closed.solver = scene.solver;
    raw.solver.storage = closed.solver.storage = storage;
    raw.solver.enforce = Enforce::none;
    const ViewFactorResult a = compute_view_factors(scene, raw), b = compute_view_factors(scene, closed);
    ASSERT_GT(b.closure_max_relative_change, 0.0);
    const RowMatrix Fa = storage == Storage::sparse ? RowMatrix(a.view_factors_sparse) : a.view_factors;
    const RowMatrix Fb = storage == Storage::sparse ? RowMatrix(b.view_factors_sparse) : b.view_factors;
    const RowMatrix Ea = storage == Storage::sparse ? RowMatrix(a.error_estimates_sparse) : a.error_estimates;
    const RowMatrix Eb = storage == Storage::sparse ? RowMatrix(b.error_estimates_sparse) : b.error_estimates;
    ASSERT_EQ(Fb.rows(), 16);
    double moved = 0.0;
    for (int i = 0; i < 16; ++i)
      for (int j = 0; j < 16; ++j) {
        moved = std::max(moved, std::abs(Fb(i, j) - Fa(i, j)));
        EXPECT_GE(Eb(i, j), Ea(i, j) + std::abs(Fb(i, j) - Fa(i, j)) * (1 - 1e-9)) << i << " " << j;
      }
    EXPECT_GT(moved, 0.0);
    EXPECT_GE(b.max_error_estimate, a.max_error_estimate + moved * (1 - 1e-9));
  }
}

TEST(Assembly, IdenticalForAnyThreadCount) {
  const Scene scene = two_plates_and_a_cylinder();
  ComputeOptions one, two, three;
  one.threads = 1, two.threads = 2, three.threads = 3;
  const ViewFactorResult a = compute_view_factors(scene, one);
  const ViewFactorResult b = compute_view_factors(scene, two);
  const ViewFactorResult c = compute_view_factors(scene, three);
  EXPECT_TRUE(a.view_factors == b.view_factors);
  EXPECT_TRUE(a.view_factors == c.view_factors);
  EXPECT_TRUE(a.error_estimates == b.error_estimates);
  EXPECT_TRUE(a.surface_view_factors == c.surface_view_factors);
}

// The floor's patch areas add up to the exact area, and surface factors are
// the area-weighted sums of patch factors.
TEST(Assembly, SurfaceFactorsAggregatePatches) {
  const Scene scene = two_plates_and_a_cylinder();
  ComputeOptions opt;
  opt.solver.enforce = Enforce::none;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  double floor_area = 0, s = 0;
  for (int i = 0; i < 6; ++i) {
    floor_area += r.patch_area[i];
    for (int j = 6; j < 10; ++j) s += r.patch_area[i] * r.view_factors(i, j);
  }
  EXPECT_NEAR(floor_area, 1.0, 1e-14);
  EXPECT_NEAR(r.surface_view_factors(0, 1), s / floor_area, 1e-15);
}

}  // namespace
}  // namespace vfs

namespace vfs {
namespace {

// Element to a parallel rectangle with one corner above it (Howell B-3):
// F = (1/2π)[A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))], A = a/h, B = b/h.
double corner_rectangle(double a, double b, double h) {
  const double A = a / h, B = b / h;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * std::numbers::pi);
}

TEST(PointToPolygon, MatchesTheElementToRectangleFormula) {
  // A square [-1, 2] × [-0.5, 1.5] facing +z, seen from (0, 0, 0.7) facing down:
  // the sum of four corner rectangles meeting below the point.
  const Polygon4 sq{{Vec3(-1, -0.5, 0), Vec3(2, -0.5, 0), Vec3(2, 1.5, 0), Vec3(-1, 1.5, 0)}, Vec3(0, 0, 1)};
  const double h = 0.7;
  const double exact = corner_rectangle(1, 0.5, h) + corner_rectangle(2, 0.5, h) +
                       corner_rectangle(2, 1.5, h) + corner_rectangle(1, 1.5, h);
  const double weight = 0.3;  // the formula is linear in |m|
  EXPECT_NEAR(point_to_polygon(Vec3(0, 0, h), Vec3(0, 0, -weight), sq), weight * exact, 1e-15);
  // Behind the polygon, or on its plane: nothing.
  EXPECT_EQ(point_to_polygon(Vec3(0, 0, -h), Vec3(0, 0, 1), sq), 0.0);
  EXPECT_EQ(point_to_polygon(Vec3(5, 0, 0), Vec3(-1, 0, 0), sq), 0.0);
}

TEST(PointToPolygon, ClipsAtTheTangentPlane) {
  // A point above the line x = 0 with its normal along +x sees, of the
  // rectangle [−1, 1] × [0, 1], exactly the half x > 0: the square [0, 1]².
  const Polygon4 wide{{Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)}, Vec3(0, 0, 1)};
  const Polygon4 half{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, Vec3(0, 0, 1)};
  const Vec3 p(0, 0.3, 0.5), m(1, 0, 0);
  EXPECT_NEAR(point_to_polygon(p, m, wide), point_to_polygon(p, m, half), 1e-15);
  EXPECT_GT(point_to_polygon(p, m, half), 0.01);
}

}  // namespace
}  // namespace vfs
