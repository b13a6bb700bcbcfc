// Hard unobstructed pairs beyond the shared validation suite, with patch
// grids: each value against an independent reference
// (tests/hard_pair_references.h: catalogue closed forms in long double,
// view-factor algebra, or a 1-D reduction integrated in long double), at
// tolerances 1e-6 and 1e-8 on the raw integration (no enforcement). Every
// entry finite and in [0, 1]; every checked estimate at least the error.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/cylinder_on_plane_reference.h"
#include "tests/hard_pair_references.h"
#include "tests/parallel_cylinder_reference.h"
#include "tests/pipe_on_disk_reference.h"
#include "tests/result_checks.h"
#include "tests/sphere_patch_polygon_reference.h"
#include "tests/sphere_cylinder_reference.h"
#include "tests/sphere_pair_reference.h"

namespace vfs {
namespace {

using reference::LD;
using reference::kPi;
using testing::expect_surface;

// Every scene here is unobstructed (convex enclosures, pairs of convex or
// planar surfaces): the solver must see that and integrate without rays.
ViewFactorResult solve(const std::string& yaml, double tol) {
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;  // the raw integration is what the tolerance promises
  ComputeReport report;
  ViewFactorResult r = compute_view_factors(parse_scene(yaml, "inline.yaml"), opt, &report);
  EXPECT_FALSE(report.obstruction_computed);
  return r;
}

void expect_sane(const ViewFactorResult& r) {
  for (int64_t i = 0; i < r.view_factors.rows(); ++i)
    for (int64_t j = 0; j < r.view_factors.cols(); ++j) {
      const double f = r.view_factors(i, j), e = r.error_estimates(i, j);
      ASSERT_TRUE(std::isfinite(f) && std::isfinite(e)) << i << "," << j;
      ASSERT_GE(f, 0.0) << i << "," << j;
      ASSERT_LE(f, 1.0) << i << "," << j;
      ASSERT_GE(e, 0.0) << i << "," << j;
    }
}

// Patch entry i → j.
void expect_entry(const ViewFactorResult& r, int64_t i, int64_t j, LD exact, double tol) {
  const double err = std::abs(r.view_factors(i, j) - double(exact));
  EXPECT_LE(err, tol) << i << " -> " << j << ": " << r.view_factors(i, j) << " exact " << double(exact);
  EXPECT_GE(r.error_estimates(i, j), err) << i << " -> " << j << ": estimate below the error";
}

// Patch i → every patch of surface t (a row's share), its estimate the
// sum of the entries' estimates.
void expect_patch_to_surface(const ViewFactorResult& r, int64_t i, int t, LD exact, double tol) {
  double f = 0, est = 0;
  for (int64_t j = r.first_patch[t]; j < r.first_patch[t] + r.patch_count[t]; ++j)
    f += r.view_factors(i, j), est += r.error_estimates(i, j);
  const double err = std::abs(f - double(exact));
  EXPECT_LE(err, tol) << i << " -> surface " << t << ": " << f << " exact " << double(exact);
  EXPECT_GE(est, err) << i << " -> surface " << t << ": estimate below the error";
}

std::string num(LD x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", double(x));
  return buf;
}

class HardPairs : public ::testing::TestWithParam<double> {};

// The references themselves against catalogue values (Howell C-11, C-14 and
// the shared suite's stored digits), so that a wrong sign or factor in a
// general formula cannot pass as a solver error.
TEST(HardPairReferences, MatchCatalogueValues) {
  using namespace reference;
  EXPECT_NEAR(double(parallel_exchange(0, 1, 0, 1, 0, 1, 0, 1, 1)), 0.19982489569838738, 1e-16);
  EXPECT_NEAR(double(parallel_exchange(0, 1, 0, 1, 1, 2, 0, 1, 1)), 0.086050489152327335, 1e-16);
  EXPECT_NEAR(double(parallel_exchange(0, 1, 0, 1, -0.5L, 1.5L, -0.5L, 1.5L, 1)), 0.51765307951553390,
              1e-16);
  EXPECT_NEAR(double(perpendicular_exchange(0, 1, 0, 1, 0, 1, 0, 1)), 0.20004377607540315, 1e-16);
  EXPECT_NEAR(double(perpendicular_exchange(0, 2, 0, 1, 0, 1, 0, 1) / 2), 0.11642630139768094, 1e-16);
  EXPECT_NEAR(double(perpendicular_exchange(0, 1, 0, 1, 0, 1, 0.5L, 1.5L)), 0.076136640422677841, 1e-16);
  // The shared-edge reduction at 90° is the perpendicular closed form.
  EXPECT_NEAR(double(shared_edge_plates(1, 1, 1, kPi / 2)), 0.20004377607540315, 1e-16);
  EXPECT_NEAR(double(shared_edge_plates(1, 2, 1, kPi / 2)), 0.11642630139768094, 1e-16);
  EXPECT_NEAR(double(shared_edge_plates(1, 1, 0.5L, kPi / 6)), double(shared_edge_plates(1, 1, 0.5L, kPi / 6, 32, 30)),
              1e-17);
}

// The cylinder-on-a-plane reference against the 2-D limit: a cylinder
// (any length) on a strip 0 ≤ y ≤ b that is endless along the axis sees it
// as in 2-D, F = atan(b/R)/(2π) (a strip element sees the cylinder at
// R²/(R² + y²); reciprocity per unit length).
TEST(HardPairReferences, CylinderOnAPlaneMatchesThe2DLimit) {
  using namespace reference;
  const LD far = 1e7L;
  EXPECT_NEAR(double(cylinder_patch_to_floor(1, 1, 0, 2, 0, 2 * kPi, -far, far, 0, 1)), 0.125, 1e-14);
  EXPECT_NEAR(double(cylinder_patch_to_floor(1, 1, 0, 2, 0, 2 * kPi, -far, far, -3, 3)),
              double(std::atan(3.0L) / kPi), 1e-14);
  EXPECT_NEAR(double(cylinder_patch_to_floor(2, 2, 0, 1, 0, 2 * kPi, -far, far, 0, 5)),
              double(std::atan(2.5L) / (2 * kPi)), 1e-14);
}

// The sphere-beside-a-cylinder reference: its element formula (closed form)
// against the direction-space integral of sphere_pair_reference.h (a
// numeric integral of the same view: whole ball, partly and not at all in
// front of the element, touching included), and the whole cylinder far
// from the ball against the far-field limit: a ball radiates like a point
// source, so A_cyl F = 4πR² · (2 R_c h)/(4π D²) · (1 + π/(4D) + O(D⁻²)),
// the second term from the distance to the near side varying as cos ψ.
TEST(HardPairReferences, SphereBesideACylinder) {
  using namespace reference;
  for (LD H : {1.0L, 1.000001L, 1.01L, 1.5L, 3.0L, 20.0L})
    for (int k = 0; k <= 24; ++k) {
      const LD phi = kPi * k / 24, d = H, h = d * std::cos(phi);
      const LD closed = point_to_ball_closed_form(1, d * d - 1, h, d * d - h * h, 1 - h);
      EXPECT_NEAR(double(closed), double(point_to_ball(std::asin(1 / d), phi)), 1e-16) << H << " " << phi;
    }
  for (LD D : {1e3L, 1e4L}) {
    const LD exchange = cylinder_patch_to_ball(1, 1, D, 0, -2, 2, 0, 2 * kPi) * 8 * kPi;
    EXPECT_NEAR(double(exchange / (8 / (D * D)) - 1), double(kPi / (4 * D)), double(3 / (D * D))) << D;
  }
  // Cut differently (the patch in 2 × 3 pieces), the same sum.
  LD pieces = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 3; ++b)
      pieces += cylinder_patch_to_ball(1, 1, 2, 0, a, a + 1, kPi / 6 * b, kPi / 6 * (b + 1)) / 6;
  EXPECT_NEAR(double(pieces), double(cylinder_patch_to_ball(1, 1, 2, 0, 0, 2, 0, kPi / 2)), 1e-16);
}

// Inside a sphere every kernel value is 1/(4πR²): F_ij = A_j/(4πR²) for
// every i and j, i = j included, whatever the grid. Odd grids put patch
// edges off the axis's symmetry planes; the axis is tilted.
TEST_P(HardPairs, InsideASphereOddGrid) {
  const double tol = GetParam();
  const int nu = 3, nv = 7;
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: s, type: sphere, center: [0.3, -0.2, 0.1], radius: 2, axis: [0, 0.6, 0.8], flip: true, patches: [3, 7]}
)",
                                   tol);
  expect_sane(r);
  for (int64_t i = 0; i < nu * nv; ++i)
    for (int64_t j = 0; j < nu * nv; ++j) {
      const int band = int(j % nu);
      // A_j / (4πR²) = (cos θa − cos θb) Δφ / (4π), Δφ = 2π/nv.
      const LD exact = (std::cos(kPi * band / nu) - std::cos(kPi * (band + 1) / nu)) / (2 * nv);
      expect_entry(r, i, j, exact, tol);
    }
}

// The inside of a spherical cap closed by its lid (a convex enclosure):
// cap patch → cap patch = A_j/(4πR²) as inside the whole sphere; each cap
// patch's row is then 1 with the lid taking (1 + cos θ0)/2; each lid patch
// sees only the cap. A cap above and one below a hemisphere.
void expect_cap_and_lid(double theta0_deg, double tol) {
  const LD t0 = theta0_deg * kPi / 180, R = 1.5L;
  const std::string yaml = R"(
surfaces:
  - {name: cap, type: sphere, center: [0, 0, 0], radius: 1.5, theta: [0, )" +
                           num(theta0_deg) + R"(], flip: true, patches: [3, 5]}
  - {name: lid, type: disk, center: [0, 0, )" + num(R * std::cos(t0)) +
                           R"(], normal: [0, 0, 1], radius: )" + num(R * std::sin(t0)) +
                           R"(, patches: [2, 3]}
)";
  const ViewFactorResult r = solve(yaml, tol);
  expect_sane(r);
  for (int64_t i = 0; i < 15; ++i) {
    for (int64_t j = 0; j < 15; ++j) {
      const int band = int(j % 3);
      const LD exact = (std::cos(t0 * band / 3) - std::cos(t0 * (band + 1) / 3)) / 10;
      expect_entry(r, i, j, exact, tol);
    }
    expect_patch_to_surface(r, i, 1, 0.5L * (1 + std::cos(t0)), tol);
  }
  for (int64_t i = 15; i < 21; ++i) expect_patch_to_surface(r, i, 0, 1, tol);
}
TEST_P(HardPairs, SphericalCapOf60DegreesAndItsLid) { expect_cap_and_lid(60, GetParam()); }
TEST_P(HardPairs, SphericalCapOf120DegreesAndItsLid) { expect_cap_and_lid(120, GetParam()); }

// The inside of a unit-radius cone of the given height on [2, 3] patches,
// closed by its base disk in `base_sectors` sectors: the base sees only the
// cone (F = 1, each base patch), so F(cone → base) = A_base/A_cone = R/ℓ
// (ℓ = √(1 + height²) the slant height). Returns the result and R/ℓ.
std::pair<ViewFactorResult, LD> expect_cone_over_its_base(const std::string& height, int base_sectors,
                                                          LD slant, double tol) {
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: cone, type: cone, center: [0, 0, 0], axis: [0, 0, 1], height: )" + height +
                                       R"(, base_radius: 1, top_radius: 0, flip: true, patches: [2, 3]}
  - {name: base, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [1, )" +
                                       std::to_string(base_sectors) + "]}\n",
                                   tol);
  expect_sane(r);
  const LD ratio = 1 / slant;
  expect_surface(r, 0, 1, ratio, tol);
  for (int64_t i = 6; i < 6 + base_sectors; ++i) expect_patch_to_surface(r, i, 0, 1, tol);
  return {r, ratio};
}

// The cone of height 2, which also sees itself with the rest, 1 − R/ℓ.
TEST_P(HardPairs, InsideAConeWithItsBase) {
  const double tol = GetParam();
  const auto [r, ratio] = expect_cone_over_its_base("2", 2, std::sqrt(5.0L), tol);  // ℓ = √(1 + 2²)
  expect_surface(r, 0, 0, 1 - ratio, tol);
}

// Coaxial cylinders (radii 0.5 and 1, height 2) on [2, 2] grids: the inner
// one's outside against the outer one's inside, half-turn patches partly
// behind each other's tangent planes. Every outer point sees a φ-interval of
// each inner patch, which ends at a silhouette generator or a box edge;
// where the silhouette crosses the edge inside an outer cell, the outer
// integrand has a kink (F ~ x₊²), and orders 5 and 7 once agreed to 1e-9 on
// a cell 7e-7 off (docs/accuracy.md). By symmetry every inner patch sees
// the same share of the outer cylinder as the whole inner one (Modest
// App. D, configuration 45; the shared case conc_cyl_inner_to_outer).
// Only inner → outer entries are checked, and those no third surface can
// block: obstruction is off (the outer cylinder's view of itself would
// need it).
TEST_P(HardPairs, CoaxialCylindersOn2x2Grids) {
  const double tol = GetParam();
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;
  opt.solver.obstruction = Obstruction::off;
  const ViewFactorResult r = compute_view_factors(parse_scene(R"(
surfaces:
  - {name: inner, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 0.5, height: 2, patches: [2, 2]}
  - {name: outer, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 1, height: 2, flip: true, patches: [2, 2]}
)", "inline.yaml"), opt);
  expect_sane(r);
  const LD exact = 0.8252558204276483537452304L;
  expect_surface(r, 0, 1, exact, tol);
  for (int64_t i = 0; i < 4; ++i) expect_patch_to_surface(r, i, 1, exact, tol);
}

// The inside of a nearly flat cone (height 1e-3) over its base, sectors
// lined up: the base sees only the cone, so each base patch → cone = 1 and
// F(cone → base) = A_base/A_cone = R/ℓ. The inner-ring cone patches see
// the neighbouring base sectors through a gap of 5e-4 to 1e-3; orders 16
// and 18 agreed there while the rows were 1.3e-7 off at tol 1e-7 (estimate
// 2.9e-8). At 1e-7 only: 18 s (1e-8: 23 s; docs/accuracy.md).
TEST(HardPairsFlat, InsideANearlyFlatConeWithItsBase) {
  expect_cone_over_its_base("0.001", 3, std::sqrt(1 + 1e-6L), 1e-7);  // ℓ = √(1 + 0.001²)
}

// A frustum closed by both end disks: bottom → top is the coaxial-disk
// closed form; the rest follows by closure and reciprocity. The lids'
// sectors (3 and 2) do not line up: such disk pairs once split to the
// work cap (docs/accuracy.md).
TEST_P(HardPairs, InsideAFrustumWithBothLids) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: wall, type: cone, center: [0, 0, 0], axis: [0, 0, 1], height: 1, base_radius: 1, top_radius: 0.5, flip: true, patches: [2, 2]}
  - {name: bottom, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [1, 3]}
  - {name: top, type: disk, center: [0, 0, 1], normal: [0, 0, -1], radius: 0.5, patches: [1, 2]}
)",
                                   tol);
  expect_sane(r);
  const LD a_b = kPi, a_t = kPi / 4, a_w = kPi * 1.5L * std::sqrt(1.25L);
  const LD bt = reference::coaxial_disks(1, 0.5L, 1), tb = a_b * bt / a_t;
  const LD wb = a_b * (1 - bt) / a_w, wt = a_t * (1 - tb) / a_w;
  expect_surface(r, 1, 2, bt, tol);
  expect_surface(r, 1, 0, 1 - bt, tol);
  expect_surface(r, 2, 1, tb, tol);
  expect_surface(r, 2, 0, 1 - tb, tol);
  expect_surface(r, 0, 1, wb, tol);
  expect_surface(r, 0, 2, wt, tol);
  expect_surface(r, 0, 0, 1 - wb - wt, tol);
}

// A sphere resting on a disk (touching at the disk's centre): sphere →
// coaxial disk in closed form with h = R, the disk's factor by reciprocity.
// One patch each (the whole sphere's exact view from the disk); patch grids
// below.
void expect_tangent_sphere(const std::string& ball_grid, const std::string& disk_grid, double a,
                           double tol) {
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: ball, type: sphere, center: [0, 0, 1], radius: 1, patches: )" + ball_grid + R"(}
  - {name: floor, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: )" + num(a) +
                                       ", patches: " + disk_grid + R"(}
)",
                                   tol);
  expect_sane(r);
  const LD f = reference::sphere_to_disk(a, 1);
  expect_surface(r, 0, 1, f, tol);
  expect_surface(r, 1, 0, 4 * f / (LD(a) * a), tol);  // A_ball/A_disk = 4/a²
}
TEST_P(HardPairs, SphereTouchingADisk) { expect_tangent_sphere("[1, 1]", "[1, 1]", 3, GetParam()); }
TEST_P(HardPairs, SphereTouchingALargeDisk) { expect_tangent_sphere("[1, 1]", "[1, 1]", 1e3, GetParam()); }

// A unit sphere with patch grids over a disk of radius 3 at `gap` below it
// (0: resting on it, touching at the disk's centre). References: sphere →
// coaxial disk at h = 1 + gap in closed form (both ways by reciprocity);
// each disk patch (annular sector r0..r1) → the whole sphere, integrating
// the whole sphere's closed form R² h/(ρ² + h²)^(3/2) over the sector:
// 2 h (1/√(r0² + h²) − 1/√(r1² + h²)) / (r1² − r0²); and by the scene's
// symmetry the sphere patches of one θ band (the sphere's axis is the
// disk's) send the same share to the disk, within the tolerance.
ViewFactorResult expect_sphere_over_disk_grids(int ball_nu, int ball_nv, int disk_nu, int disk_nv, double gap,
                                               double tol) {
  const LD a = 3, h = 1 + LD(gap);
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: ball, type: sphere, center: [0, 0, )" + num(h) + R"(], radius: 1, patches: [)" +
                                       std::to_string(ball_nu) + ", " + std::to_string(ball_nv) + R"(]}
  - {name: floor, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 3, patches: [)" +
                                       std::to_string(disk_nu) + ", " + std::to_string(disk_nv) + R"(]}
)",
                                   tol);
  expect_sane(r);
  const LD f = reference::sphere_to_disk(a, h);
  expect_surface(r, 0, 1, f, tol);
  expect_surface(r, 1, 0, 4 * f / (a * a), tol);  // A_ball/A_disk = 4/a²
  for (int64_t k = 0; k < r.patch_count[1]; ++k) {
    const LD r0 = a * (k % disk_nu) / disk_nu, r1 = a * (k % disk_nu + 1) / disk_nu;
    const LD exact = 2 * h * (1 / std::sqrt(r0 * r0 + h * h) - 1 / std::sqrt(r1 * r1 + h * h)) /
                     ((r1 - r0) * (r1 + r0));
    expect_patch_to_surface(r, r.first_patch[1] + k, 0, exact, tol);
  }
  // Ball patch → floor and its estimate (the entries' estimates summed).
  const auto share = [&](int64_t i, double& est) {
    double s = 0;
    est = 0;
    for (int64_t j = r.first_patch[1]; j < r.first_patch[1] + r.patch_count[1]; ++j)
      s += r.view_factors(i, j), est += r.error_estimates(i, j);
    return s;
  };
  for (int64_t k = ball_nu; k < r.patch_count[0]; ++k) {
    double ek, e0;
    const double sk = share(k, ek), s0 = share(k % ball_nu, e0);
    EXPECT_LE(std::abs(sk - s0), ek + e0 + 1e-15) << "ball patch " << k;
  }
  return r;
}

// Certified: no pair over its share of the tolerance, every entry's
// estimate within the tolerance (the checks above: and at least its error).
void expect_certified(const ViewFactorResult& r, double tol) {
  EXPECT_EQ(r.pairs_hard, 0);
  EXPECT_LE(r.max_error_estimate, tol);
}
TEST_P(HardPairs, SphereTouchingADiskWithPatchGrids) { expect_sphere_over_disk_grids(3, 5, 2, 3, 0, GetParam()); }
// Every disk point's tangent plane touches the sphere at the bottom pole,
// a corner of the polar patches (acc-9c: 11 pairs uncertified at 1e-8
// before; 8 s on one core at 1e-8 now).
TEST_P(HardPairs, SphereTouchingADiskWithFinerGrids) {
  expect_certified(expect_sphere_over_disk_grids(4, 8, 3, 4, 0, GetParam()), GetParam());
}
// At 1e-6 only: at 1e-8 this takes 10 s (docs/accuracy.md).
TEST(HardPairsAt1e6, SphereAtGap1e3OverADiskWithPatchGrids) {
  expect_sphere_over_disk_grids(3, 5, 2, 3, 1e-3, 1e-6);
}

// "[a, b]", a scene's patch grid.
std::string grid(int a, int b) { return "[" + std::to_string(a) + ", " + std::to_string(b) + "]"; }

// Two spheres touching or nearly touching (radii 1 and r2, centres D apart
// along x), each with a [nu, nv] grid. `pole`: both axes along x, so the
// contact is at a pole and each θ band of one sphere sends the same share
// to the other; else axes along z, the contact on the equator at φ = 0
// (ref x), a corner of four patches of a [2, 4] grid, whose union is the
// hemisphere facing the other sphere. References: the band → sphere
// integral in direction space (tests/sphere_pair_reference.h).
ViewFactorResult expect_two_spheres(LD r2, LD D, bool pole, int nu, int nv, double tol) {
  const std::string axes = pole ? "axis: [1, 0, 0], ref: [0, 1, 0]" : "axis: [0, 0, 1], ref: [1, 0, 0]";
  const std::string patches = grid(nu, nv);
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: a, type: sphere, center: [0, 0, 0], radius: 1, )" + axes + ", patches: " + patches + R"(}
  - {name: b, type: sphere, center: [)" + num(D) + ", 0, 0], radius: " + num(r2) + ", " + axes +
                                       ", patches: " + patches + R"(}
)",
                                   tol);
  expect_sane(r);
  const LD f = reference::sphere_to_sphere(1, r2, D);
  expect_surface(r, 0, 1, f, tol);
  expect_surface(r, 1, 0, f / (r2 * r2), tol);  // reciprocity: A_a/A_b = 1/r2²
  EXPECT_TRUE(pole || (nu == 2 && nv == 4));
  if (!pole && !(nu == 2 && nv == 4)) return r;
  for (int s = 0; s < 2; ++s) {
    const LD ra = s ? r2 : 1, rb = s ? 1 : r2;
    std::map<std::pair<LD, LD>, LD> bands;  // each band's reference once
    for (int64_t k = 0; k < r.patch_count[s]; ++k) {
      const int i = int(k % nu), j = int(k / nu);
      LD t0 = kPi * i / nu, t1 = kPi * (i + 1) / nu;  // from the direction to the other centre
      if (pole && s == 1) std::swap(t0, t1), t0 = kPi - t0, t1 = kPi - t1;
      if (!pole) {
        const bool towards = std::cos(2 * kPi * (j + 0.5L) / nv) > 0;
        t0 = towards == (s == 0) ? 0 : kPi / 2, t1 = t0 + kPi / 2;
      }
      if (!bands.count({t0, t1})) bands[{t0, t1}] = reference::band_to_sphere(ra, rb, D, t0, t1);
      expect_patch_to_surface(r, r.first_patch[s] + k, 1 - s, bands[{t0, t1}], tol);
    }
  }
  return r;
}
TEST_P(HardPairs, TwoTouchingSpheres) { expect_two_spheres(1, 2, true, 1, 1, GetParam()); }
TEST_P(HardPairs, TouchingSpheresOneTenTheOther) { expect_two_spheres(10, 11, true, 1, 1, GetParam()); }
TEST_P(HardPairs, TouchingSpheresContactAtPoles) { expect_two_spheres(1, 2, true, 2, 4, GetParam()); }
TEST_P(HardPairs, SpheresAtGap1e3ContactAtPoles) { expect_two_spheres(1, 2.001L, true, 2, 4, GetParam()); }
// The contact at a corner of four patches of each, radii 1 and 1 or 1 and
// 10: certified since acc-9s (the Duffy rule about the contact) and acc-9c
// (halves ordered by their distance to the contact); the 1 : 10 pair had
// 8.7e-6 estimates and a row 1.1e-6 off at 1e-6 before (docs/accuracy.md).
TEST_P(HardPairs, TouchingSpheresContactAtAPatchCorner) {
  expect_certified(expect_two_spheres(1, 2, false, 2, 4, GetParam()), GetParam());
}
TEST_P(HardPairs, TouchingSpheresOneTenTheOtherContactAtAPatchCorner) {
  expect_certified(expect_two_spheres(10, 11, false, 2, 4, GetParam()), GetParam());
}

// Two parallel unit cylinders of height 2, centres D apart along x
// (touching along a line at D = 2), ref x, each with a [2, 4] grid (or one
// patch): each patch → the other cylinder against the reference with the
// z integrals in closed form (tests/parallel_cylinder_reference.h). By the
// scene's symmetry the quarters facing the other cylinder (φ from −90° to
// 90° about the other's centre) send the same share V, the others nothing
// (their tangent planes have the other cylinder behind them), and the
// surface factor is V / 2.
void expect_parallel_cylinders(LD D, bool grid, double tol) {
  const std::string patches = grid ? "[2, 4]" : "[1, 1]";
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: c1, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], ref: [1, 0, 0], radius: 1, height: 2, patches: )" +
                                       patches + R"(}
  - {name: c2, type: cylinder, center: [)" + num(D) +
                                       R"(, 0, 0], axis: [0, 0, 1], ref: [1, 0, 0], radius: 1, height: 2, patches: )" +
                                       patches + R"(}
)",
                                   tol);
  expect_sane(r);
  const LD V = reference::parallel_cylinder_patch(1, 1, D, 2, 0, 1, 0, kPi / 2);
  expect_surface(r, 0, 1, V / 2, tol);
  expect_surface(r, 1, 0, V / 2, tol);
  if (!grid) return;
  for (int s = 0; s < 2; ++s)
    for (int64_t k = 0; k < r.patch_count[s]; ++k) {
      const LD mid = 2 * kPi * (k / 2 + 0.5L) / 4;  // the quarter's middle angle
      const bool facing = s == 0 ? std::cos(mid) > 0 : std::cos(mid) < 0;
      expect_patch_to_surface(r, r.first_patch[s] + k, 1 - s, facing ? V : 0, tol);
    }
}

// A unit ball beside the side of a unit cylinder (axis z, z ∈ [−2, 2]),
// touching it (gap 0) or `gap` away, its centre at angle `beta` from the
// x axis (the cylinder's φ = 0), height 0; grids [nh, nf] on the cylinder,
// [2, 4] on the ball. Each cylinder patch → the ball against the
// long-double reference (tests/sphere_cylinder_reference.h), and both
// surface factors (reciprocity: A_ball = 4π, A_cyl = 8π).
void expect_sphere_beside_cylinder(LD gap, LD beta_deg, int nh, int nf, double tol) {
  const LD beta = beta_deg * kPi / 180, rho = 2 + gap;
  const ViewFactorResult r = solve("surfaces:\n  - {name: ball, type: sphere, center: [" + num(rho * std::cos(beta)) +
                                       ", " + num(rho * std::sin(beta)) +
                                       ", 0], radius: 1, patches: [2, 4]}\n"
                                       "  - {name: cyl, type: cylinder, center: [0, 0, -2], axis: [0, 0, 1], "
                                       "radius: 1, height: 4, patches: " + grid(nh, nf) + "}\n",
                                   tol);
  expect_sane(r);
  LD total = 0;
  for (int64_t k = 0; k < r.patch_count[1]; ++k) {
    const int i = int(k % nh), j = int(k / nh);
    const LD z0 = -2 + 4 * LD(i) / nh, z1 = -2 + 4 * LD(i + 1) / nh;
    const LD f0 = 2 * kPi * j / nf - beta, f1 = 2 * kPi * (j + 1) / nf - beta;  // from the ball's direction
    const LD f = reference::cylinder_patch_to_ball(1, 1, rho, 0, z0, z1, f0, f1);
    expect_patch_to_surface(r, r.first_patch[1] + k, 0, f, tol);
    total += f / (nh * nf);
  }
  expect_surface(r, 1, 0, total, tol);
  expect_surface(r, 0, 1, 2 * total, tol);
}
// The contact at a corner of four patches of each surface, and inside a
// cylinder patch (0.4-0.7 s at 1e-6, 2.3 s at 1e-8 on one core); at gap
// 1e-3 at 1e-6 only (3.1 s; docs/accuracy.md, "acc-9s").
TEST_P(HardPairs, SphereTouchingACylindersSide) { expect_sphere_beside_cylinder(0, 0, 2, 4, GetParam()); }
TEST_P(HardPairs, SphereTouchingACylindersSideInsideAPatch) {
  expect_sphere_beside_cylinder(0, 60, 3, 3, GetParam());
}
TEST(HardPairsAt1e6, SphereAtGap1e3BesideACylindersSide) { expect_sphere_beside_cylinder(1e-3L, 0, 2, 4, 1e-6); }

// A point (x → R x + t) or a vector (x → R x) of a floor scene turned by
// the shared suite's rational rotation and moved: every F is unchanged, so
// the floor frame's references hold, while the boxes of the tilted patches
// overlap where the upright ones do not.
std::string tilted(LD x, LD y, LD z, bool point) {
  const LD R[3][3] = {{0.36L, -0.8L, 0.48L}, {0.928L, 0.36L, -0.096L}, {-0.096L, 0.48L, 0.872L}};
  const LD t[3] = {0.3L, -0.7L, 1.1L};
  LD v[3];
  for (int i = 0; i < 3; ++i) v[i] = R[i][0] * x + R[i][1] * y + R[i][2] * z + (point ? t[i] : 0);
  return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

// A body (one scene line, `patches` patches) lying on the 4 × 6 floor of
// [nx, ny] patches: every entry both ways and both surface factors against
// ref(a, xa, xb, ya, yb), body patch a → floor cell [xa, xb] × [ya, yb];
// area(a) is patch a's area, `body_area` the whole body's.
template <class Ref, class Area>
void expect_body_on_floor(const std::string& body, int patches, LD body_area, int nx, int ny, double tol,
                          Ref&& ref, Area&& area) {
  const ViewFactorResult r = solve("surfaces:\n  - " + body +
                                       "\n  - {name: floor, type: rectangle, origin: [-1, -3, 0], u: [4, 0, 0], "
                                       "v: [0, 6, 0], patches: " + grid(nx, ny) + "}\n",
                                   tol);
  expect_sane(r);
  LD total = 0;
  for (int a = 0; a < patches; ++a) {
    const LD area_a = area(a);
    for (int b = 0; b < nx * ny; ++b) {
      const LD xa = -1 + 4 * LD(b % nx) / nx, xb = -1 + 4 * LD(b % nx + 1) / nx;
      const LD ya = -3 + 6 * LD(b / nx) / ny, yb = -3 + 6 * LD(b / nx + 1) / ny;
      const LD f = ref(a, xa, xb, ya, yb);
      const int64_t i = r.first_patch[0] + a, j = r.first_patch[1] + b;
      expect_entry(r, i, j, f, tol);
      expect_entry(r, j, i, f * area_a / ((xb - xa) * (yb - ya)), tol);
      total += f * area_a / body_area;
    }
  }
  expect_surface(r, 0, 1, total, tol);
  expect_surface(r, 1, 0, total * body_area / 24, tol);  // the floor's area is 24
}

// A unit cylinder along x (x from 0 to 2, default frame: φ from +y towards
// +z, so the contact generator is φ = 270°) lying on the rectangle
// [-1, 3] × [-3, 3] of z = 0, or lifted by `gap`; grids nh × nφ on the
// cylinder, nx × ny on the floor. Every entry both ways against the
// long-double reference (tests/cylinder_on_plane_reference.h; floor →
// cylinder by reciprocity), and both surface factors. nφ = 4 puts the
// contact on a patch edge, nφ = 2 or 3 inside a patch; ny = 2 puts it on the
// floor's patch edge, ny = 1 or 3 inside one; nx = 2 crosses it with a
// floor edge at x = 1. `shift` moves the cylinder along x (its ends off the
// floor cells' dyadic points).
void expect_cylinder_on_floor(LD gap, int nh, int nf, int nx, int ny, double tol, LD shift = 0) {
  const LD zc = 1 + gap;
  // Patch a: x in [x0, x1] (a % nh), φ in [f0, f1] (a / nh); area (x1 − x0)(f1 − f0).
  const auto x_of = [&](int k) { return shift + 2 * LD(k) / nh; };
  const auto f_of = [&](int k) { return 2 * kPi * k / nf; };
  expect_body_on_floor(
      "{name: pipe, type: cylinder, center: [" + num(shift) + ", 0, " + num(zc) +
          "], axis: [1, 0, 0], radius: 1, height: 2, patches: " + grid(nh, nf) + "}",
      nh * nf, 4 * kPi, nx, ny, tol,
      [&](int a, LD xa, LD xb, LD ya, LD yb) {
        return reference::cylinder_patch_to_floor(1, zc, x_of(a % nh), x_of(a % nh + 1), f_of(a / nh),
                                                  f_of(a / nh + 1), xa, xb, ya, yb);
      },
      [&](int a) { return (x_of(a % nh + 1) - x_of(a % nh)) * (f_of(a / nh + 1) - f_of(a / nh)); });
}
TEST_P(HardPairs, CylinderAtGap1e3OverAPlate) { expect_cylinder_on_floor(1e-3L, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, CylinderLyingOnAPlate) { expect_cylinder_on_floor(0, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, CylinderLyingOnAPlateContactOnPatchEdges) { expect_cylinder_on_floor(0, 2, 4, 2, 2, GetParam()); }
TEST_P(HardPairs, CylinderLyingOnAPlateContactInsidePatches) { expect_cylinder_on_floor(0, 2, 3, 2, 3, GetParam()); }
TEST_P(HardPairs, CylinderLyingOnAPlateEndsOffTheGrid) { expect_cylinder_on_floor(0, 1, 1, 1, 1, GetParam(), 0.1L); }
// The scene where tilting went wrong (docs/accuracy.md, "Tilted thin
// gaps"): a pipe of radius 0.5, x ∈ [−1, 1], its axis at y = 0.3 and height
// 0.5 + gap over the plate [−2, 2]², grids [2, 3] on both, the pipe's φ from
// +z, the whole turned and moved. Entries had been 1.6e-6 off with
// estimates of 5e-10 at 1e-8; every one, both ways, and both surface
// factors against the long-double reference now.
void expect_pipe_over_tilted_plate(LD gap, double tol) {
  const LD R = 0.5L, zc = R + gap, yc = 0.3L;
  const ViewFactorResult r = solve(
      "surfaces:\n  - {name: plate, type: rectangle, origin: " + tilted(-2, -2, 0, true) + ", u: " +
          tilted(4, 0, 0, false) + ", v: " + tilted(0, 4, 0, false) + ", patches: [2, 3]}\n"
          "  - {name: pipe, type: cylinder, center: " + tilted(-1, yc, zc, true) + ", axis: " + tilted(1, 0, 0, false) +
          ", ref: " + tilted(0, 0, 1, false) + ", radius: 0.5, height: 2, patches: [2, 3]}\n",
      tol);
  expect_sane(r);
  LD total = 0;
  const LD pipe_area = 2 * kPi * R * 2;
  for (int a = 0; a < 6; ++a) {  // pipe patch a: x cell a % 2, φ cell a / 2 (from +z: φ_ref = 90° + φ)
    const LD x0 = -1 + LD(a % 2), x1 = x0 + 1;
    const LD f0 = kPi / 2 + 2 * kPi * (a / 2) / 3, f1 = f0 + 2 * kPi / 3;
    const LD area_a = (x1 - x0) * R * (f1 - f0);
    for (int b = 0; b < 6; ++b) {  // plate cell b: x cell b % 2, y cell b / 2 (y from the pipe's axis)
      const LD xa = -2 + 2 * LD(b % 2), xb = xa + 2;
      const LD ya = -2 + 4 * LD(b / 2) / 3 - yc, yb = ya + LD(4) / 3;
      const LD f = reference::cylinder_patch_to_floor(R, zc, x0, x1, f0, f1, xa, xb, ya, yb);
      const int64_t i = r.first_patch[1] + a, j = r.first_patch[0] + b;
      expect_entry(r, i, j, f, tol);
      expect_entry(r, j, i, f * area_a / ((xb - xa) * (yb - ya)), tol);
      total += f * area_a / pipe_area;
    }
  }
  expect_surface(r, 1, 0, total, tol);
  expect_surface(r, 0, 1, total * pipe_area / 16, tol);
}
TEST_P(HardPairs, PipeAtGap1e3OverATiltedPlate) { expect_pipe_over_tilted_plate(1e-3L, GetParam()); }
TEST_P(HardPairs, PipeLyingOnATiltedPlate) { expect_pipe_over_tilted_plate(0, GetParam()); }

// One patch of a cylinder or cone `body` (base centre c, unit axis, base
// radius r0, slope k, height h; e1 ⊥ axis) over one patch of the plate
// [−2, 2]²: both entries against the long-double reference of the body
// (each point seeing the plate clipped by its tangent plane), and the
// entry certified.
void expect_one_patch_over_plate(const std::string& body, const reference::LDv& c, const reference::LDv& axis,
                                 const reference::LDv& e1, LD r0, LD k, LD h, double tol) {
  const ViewFactorResult r = solve(
      "surfaces:\n  - {name: plate, type: rectangle, origin: [-2, -2, 0], u: [4, 0, 0], v: [0, 4, 0]}\n  - " + body +
          "\n",
      tol);
  expect_sane(r);
  const std::vector<reference::LDv> plate = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  const LD f = reference::cone_patch_to_polygon(c, r0, k, e1, reference::cross(axis, e1), axis, 0, h, 0, 2 * kPi,
                                                plate, 1e-13L);
  const LD area = 2 * kPi * std::sqrt(1 + k * k) * (r0 * h + k * h * h / 2);  // 2π √(1+k²) ∫ρ dh
  expect_entry(r, 1, 0, f, tol);
  expect_entry(r, 0, 1, f * area / 16, tol);
  EXPECT_LE(r.error_estimates(1, 0), tol) << "not certified";
}
// A pipe (radius 0.5, x ∈ [−1, 1], axis at y = 0.3) over the plate [−2, 2]²,
// its axis rising by `tilt` from the height zc at x = −1. One patch each,
// both entries against the long-double reference of the tilted pipe (its
// points see the plate clipped by their tangent planes), φ from the lowest
// generator. At zc = 0.5 and tilt 9e-13 the contact had been decided cell
// by cell (touching near one end, not near the other): 1.05e-8 off with an
// estimate of 1.8e-9 at 1e-8. At tilt 1e-3, the rim 2.5e-7 above the
// plate or resting on it: uncertified (estimates 0.35 and 0.24 at 1e-8,
// the curved side outer), and on the plate's path 4.8e-6 off with an
// estimate of 2.1e-7 at 1e-6 before the rim's foot was split towards.
// Resting on the rim at tilt 2e-2 (certified before, the curved side
// outer) guards the plate's path at the threshold: 2.6e-6 off, estimate
// 2.9e-7 there before the touching foot was made a corner.
void expect_pipe_almost_on_plate(LD tilt, LD zc, double tol) {
  const LD m = std::sqrt(1 + tilt * tilt);
  const reference::LDv axis = {1 / m, 0, tilt / m}, down = {tilt / m, 0, -1 / m};  // to the lowest generator
  expect_one_patch_over_plate("{name: pipe, type: cylinder, center: [-1, 0.3, " + num(zc) + "], axis: [1, 0, " +
                                  num(tilt) + "], radius: 0.5, height: 2}",
                              {-1, 0.3L, zc}, axis, down, 0.5L, 0, 2, tol);
}
TEST_P(HardPairs, PipeTiltedBy9e13OnAPlate) { expect_pipe_almost_on_plate(9e-13L, 0.5L, GetParam()); }
TEST_P(HardPairs, PipeTiltedBy1e3OverAPlate) { expect_pipe_almost_on_plate(1e-3L, 0.5L, GetParam()); }
TEST_P(HardPairs, PipeTiltedBy1e3RestingOnItsRim) {
  expect_pipe_almost_on_plate(1e-3L, 0.5L / std::sqrt(1 + 1e-6L), GetParam());
}
TEST_P(HardPairs, PipeTiltedBy2e2RestingOnItsRim) {
  // The rim's lowest point on the plate: zc = R cos(atan t).
  expect_pipe_almost_on_plate(2e-2L, 0.5L / std::sqrt(1 + 4e-4L), GetParam());
}
// A frustum (radii 0.5 → 0.3, height 1, axis (sin θ, 0, cos θ)) resting on
// its base rim on the plate, one patch each: at θ = 0.3 it had been 6.7e-6
// off with an estimate of 2.4e-9 at 1e-8 (the plate's path, which misses
// the tilted cone's trace; now the cone outer).
void expect_frustum_resting_on_rim(LD theta, double tol) {
  const reference::LDv axis = {std::sin(theta), 0, std::cos(theta)}, e1 = {std::cos(theta), 0, -std::sin(theta)};
  const LD zc = 0.5L * std::sin(theta);  // the base rim's lowest point on the plate
  expect_one_patch_over_plate("{name: f, type: cone, center: [0.1, 0.2, " + num(zc) + "], axis: [" + num(axis[0]) +
                                  ", 0, " + num(axis[2]) + "], base_radius: 0.5, top_radius: 0.3, height: 1}",
                              {0.1L, 0.2L, zc}, axis, e1, 0.5L, -0.2L, 1, tol);
}
TEST_P(HardPairs, FrustumTiltedBy03RestingOnItsRim) { expect_frustum_resting_on_rim(0.3L, GetParam()); }
TEST_P(HardPairs, FrustumTiltedBy1RestingOnItsRim) { expect_frustum_resting_on_rim(1.0L, GetParam()); }

// An open tube (radius 0.6, height 1) or a frustum (radii 0.8 → 0.4)
// standing on the plate [−2, 2]², its axis at (0.1, 0.2), at height 1.1 or
// turned: the plate's points inside the rim see the body's back, so over
// the plate the view jumps across the rim circle; the body is integrated
// outer instead (docs/accuracy.md, "A tube standing on a plate"). Before:
// uncertified, estimates 0.12–0.14, 5–70 s. Every entry both ways and both
// surface factors against the long-double reference
// (tests/sphere_patch_polygon_reference.h).
void expect_body_standing_on_plate(bool turned, LD r0, LD r1, int nh, int nf, double tol) {
  const auto place = [&](LD x, LD y, LD z, bool point) {
    return turned ? tilted(x, y, z, point)
                  : "[" + num(x) + ", " + num(y) + ", " + num(z + (point ? 1.1L : 0)) + "]";
  };
  const LD H = 1, k = (r1 - r0) / H, cx = 0.1L, cy = 0.2L;
  const std::string body = r0 == r1 ? "type: cylinder, radius: " + num(r0)
                                    : "type: cone, base_radius: " + num(r0) + ", top_radius: " + num(r1);
  const ViewFactorResult r = solve(
      "surfaces:\n  - {name: plate, type: rectangle, origin: " + place(-2, -2, 0, true) + ", u: " +
          place(4, 0, 0, false) + ", v: " + place(0, 4, 0, false) + ", patches: [2, 2]}\n"
          "  - {name: body, " + body + ", center: " + place(cx, cy, 0, true) + ", axis: " + place(0, 0, 1, false) +
          ", ref: " + place(1, 0, 0, false) + ", height: 1, patches: " + grid(nh, nf) + "}\n",
      tol);
  expect_sane(r);
  const LD w = std::sqrt(1 + k * k), body_area = 2 * kPi * w * (r0 + r1) / 2 * H;
  LD total = 0;
  for (int a = 0; a < nh * nf; ++a) {  // body patch a: height cell a % nh, φ cell a / nh (φ from +x)
    const LD h0 = H * (a % nh) / nh, h1 = H * (a % nh + 1) / nh;
    const LD p0 = 2 * kPi * (a / nh) / nf, p1 = 2 * kPi * (a / nh + 1) / nf;
    const LD area_a = (p1 - p0) * w * (r0 * (h1 - h0) + k * (h1 * h1 - h0 * h0) / 2);
    for (int b = 0; b < 4; ++b) {  // plate cell b: x cell b % 2, y cell b / 2
      const LD x0 = -2 + 2 * LD(b % 2), y0 = -2 + 2 * LD(b / 2);
      const std::vector<reference::LDv> cell{{x0, y0, 0}, {x0 + 2, y0, 0}, {x0 + 2, y0 + 2, 0}, {x0, y0 + 2, 0}};
      const LD f = reference::cone_patch_to_polygon({cx, cy, 0}, r0, k, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, h0, h1,
                                                    p0, p1, cell, 1e-10L);
      const int64_t i = r.first_patch[1] + a, j = r.first_patch[0] + b;
      expect_entry(r, i, j, f, tol);
      expect_entry(r, j, i, f * area_a / 4, tol);
      total += f * area_a / body_area;
    }
  }
  expect_surface(r, 1, 0, total, tol);
  expect_surface(r, 0, 1, total * body_area / 16, tol);
}
TEST_P(HardPairs, TubeStandingOnAPlate) { expect_body_standing_on_plate(false, 0.6L, 0.6L, 1, 1, GetParam()); }
TEST_P(HardPairs, TubeStandingOnATiltedPlate) { expect_body_standing_on_plate(true, 0.6L, 0.6L, 2, 3, GetParam()); }
TEST_P(HardPairs, FrustumStandingOnATiltedPlate) { expect_body_standing_on_plate(true, 0.8L, 0.4L, 2, 3, GetParam()); }

// A cone frustum (radii 1 and 0.5, height 2) lying on the same plate along
// a generator: axis (cos β, 0, sin β) with sin β = k/√(1 + k²), k = −1/4, so
// that the generator at φ = 270° (default frame: e1 = y, e2 = axis × y) lies
// in z = 0, the base centre at height cos β. Every entry both ways and both
// surface factors against the cone form of the reference.
void expect_cone_on_floor(int nh, int nf, int nx, int ny, double tol) {
  const LD k = -0.25L, s = k / std::sqrt(1 + k * k), c = std::sqrt(1 - s * s);
  const reference::ConeFrame g{{0, 0, c}, {c, 0, s}, {0, 1, 0}, {-s, 0, c}, 1, k};
  const LD w = std::sqrt(1 + k * k);
  const LD cone_area = 2 * kPi * w * (2 + k * 2);  // 2π √(1+k²) ∫ρ dh
  const auto h_of = [&](int m) { return 2 * LD(m) / nh; };
  const auto f_of = [&](int m) { return 2 * kPi * m / nf; };
  expect_body_on_floor(
      "{name: cone, type: cone, center: [0, 0, " + num(c) + "], axis: [" + num(c) + ", 0, " + num(s) +
          "], base_radius: 1, top_radius: 0.5, height: 2, patches: " + grid(nh, nf) + "}",
      nh * nf, cone_area, nx, ny, tol,
      [&](int a, LD xa, LD xb, LD ya, LD yb) {
        return reference::cone_patch_to_floor(g, h_of(a % nh), h_of(a % nh + 1), f_of(a / nh),
                                              f_of(a / nh + 1), xa, xb, ya, yb);
      },
      [&](int a) {
        const LD h0 = h_of(a % nh), h1 = h_of(a % nh + 1);
        return (f_of(a / nh + 1) - f_of(a / nh)) * w * (h1 - h0 + k * (h1 * h1 - h0 * h0) / 2);
      });
}
TEST_P(HardPairs, ConeLyingOnAPlate) { expect_cone_on_floor(1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, ConeLyingOnAPlateWithPatchGrids) { expect_cone_on_floor(2, 4, 2, 3, GetParam()); }

// A pipe (radius 0.5, length 2) lying on a disk of radius 3, its contact line
// the chord 0.7 from the centre, turned by `deg` about the disk's axis: F is
// the same at every turn, but the chord moves against the disk's (r, θ)
// grid, along none of its parameter lines (nor are the end planes' traces).
// Grids nh × nf on the pipe (φ from the top, the contact at φ = 180°), nr × nt
// on the disk. Every pipe patch's share of the disk and both surface factors
// against the long-double reference (tests/pipe_on_disk_reference.h: from the
// pipe's side, the disk clipped by each point's tangent plane); with one disk
// patch those shares are the entries, checked both ways.
void expect_pipe_on_disk(double deg, int nh, int nf, int nr, int nt, double tol) {
  const double a = deg * std::numbers::pi / 180, ca = std::cos(a), sa = std::sin(a);
  const ViewFactorResult r = solve(
      "surfaces:\n  - {name: plate, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 3, ref: [1, 0, 0], "
      "patches: " + grid(nr, nt) + "}\n  - {name: pipe, type: cylinder, center: [" + num(-0.7 * sa - ca) + ", " +
          num(0.7 * ca - sa) + ", 0.5], axis: [" + num(ca) + ", " + num(sa) +
          ", 0], radius: 0.5, height: 2, ref: [0, 0, 1], patches: " + grid(nh, nf) + "}\n",
      tol);
  expect_sane(r);
  const LD disk_area = 9 * kPi, patch_area = 2 * kPi / (nh * nf);
  LD total = 0;
  for (int k = 0; k < nh * nf; ++k) {
    const LD x0 = -1 + 2 * LD(k % nh) / nh, x1 = -1 + 2 * LD(k % nh + 1) / nh;
    const LD f0 = 2 * kPi * (k / nh) / nf - kPi, f1 = 2 * kPi * (k / nh + 1) / nf - kPi;  // from the contact
    const LD f = reference::pipe_patch_to_disk_patch(0.5L, 0.7L, x0, x1, f0, f1, {0, 3, 0, 2 * kPi});
    const int64_t i = r.first_patch[1] + k;
    expect_patch_to_surface(r, i, 0, f, tol);
    if (nr * nt == 1) expect_entry(r, r.first_patch[0], i, f * patch_area / disk_area, tol);
    total += f / (nh * nf);
  }
  expect_surface(r, 1, 0, total, tol);
  expect_surface(r, 0, 1, total * 2 * kPi / disk_area, tol);
  if (nh * nf * nr * nt == 1) expect_certified(r, tol);
}
// One patch each at five turns (0° and 73° were hard at 1e-8 before acc-10p:
// the chord's ends inside cells, and the layer along the end planes' traces;
// 120° was hard on the branch until an end's parameters snapped to the edges),
// and patch grids at 0° (the contact on the pipe's patch edge, the chord
// across disk cells): docs/accuracy.md, "acc-10p".
TEST_P(HardPairs, PipeLyingOnADiskAlongAChord) { expect_pipe_on_disk(0, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, PipeLyingOnADiskAlongAChordTurned17) { expect_pipe_on_disk(17, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, PipeLyingOnADiskAlongAChordTurned73) { expect_pipe_on_disk(73, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, PipeLyingOnADiskAlongAChordTurned120) { expect_pipe_on_disk(120, 1, 1, 1, 1, GetParam()); }
TEST_P(HardPairs, PipeLyingOnADiskAlongAChordTurned150) { expect_pipe_on_disk(150, 1, 1, 1, 1, GetParam()); }
TEST(HardPairsAt1e6, PipeLyingOnADiskAlongAChordWithPatchGrids) { expect_pipe_on_disk(0, 4, 2, 3, 4, 1e-6); }
// Pipe patches ending inside the disk, at 73° (2 hard, 0.44 estimated before
// the contact line alone was cut in the cells at an end).
TEST(HardPairsAt1e6, PipeLyingOnADiskAlongAChordWithPipeGridTurned73) { expect_pipe_on_disk(73, 4, 2, 1, 1, 1e-6); }
// The contact inside pipe patches that end where the chord is tangent to a
// circle of the disk's cuts, at 1e-8 (2 hard, 1.6e-3 estimated while the
// contact line was cut there too; certified on main in 6.8 s).
TEST(HardPairsAt1e8, PipeLyingOnADiskAlongAChordWithPatchGridsTurned45) { expect_pipe_on_disk(45, 2, 3, 2, 4, 1e-8); }

// At 1e-6 only: 1-4 s on one core, 4.5 s for one patch each at 1e-8; the
// [2, 4] grids at gap 1e-3 take 10 s at 1e-6 (docs/accuracy.md).
TEST(HardPairsAt1e6, ParallelCylindersTouching) { expect_parallel_cylinders(2, false, 1e-6); }
TEST(HardPairsAt1e6, ParallelCylindersTouchingWithPatchGrids) { expect_parallel_cylinders(2, true, 1e-6); }

// Coaxial unit disks at gap 1e-3, one patch each.
TEST_P(HardPairs, CoaxialDisksAtGap1e3) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: a, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1}
  - {name: b, type: disk, center: [0, 0, 0.001], normal: [0, 0, -1], radius: 1}
)",
                                   tol);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::coaxial_disks(1, 1, 1e-3L), tol);
}

// An axis-aligned patch of the unit cube: the axis it is normal to, that
// coordinate, and its intervals along the two other axes (in axis order).
struct CubePatch {
  int axis;
  LD c;
  LD lo[3], hi[3];
};

// F between two inward-facing patches of the unit cube, by the general
// parallel or perpendicular closed form.
LD cube_patch_factor(const CubePatch& p, const CubePatch& q) {
  const LD area = [&] {
    LD a = 1;
    for (int k = 0; k < 3; ++k)
      if (k != p.axis) a *= p.hi[k] - p.lo[k];
    return a;
  }();
  if (p.axis == q.axis) {
    if (p.c == q.c) return 0;  // same face
    const int k1 = (p.axis + 1) % 3, k2 = (p.axis + 2) % 3;
    return reference::parallel_exchange(p.lo[k1], p.hi[k1], p.lo[k2], p.hi[k2], q.lo[k1], q.hi[k1],
                                        q.lo[k2], q.hi[k2], std::abs(p.c - q.c)) /
           area;
  }
  const int m = 3 - p.axis - q.axis;  // the common direction
  // Distances from the planes' common line: p along q's normal axis, q along p's.
  const auto dist = [](LD lo, LD hi, LD c) {
    const LD d0 = std::abs(lo - c), d1 = std::abs(hi - c);
    return std::pair{std::min(d0, d1), std::max(d0, d1)};
  };
  const auto [p1, p2] = dist(p.lo[q.axis], p.hi[q.axis], q.c);
  const auto [q1, q2] = dist(q.lo[p.axis], q.hi[p.axis], p.c);
  return reference::perpendicular_exchange(p1, p2, p.lo[m], p.hi[m], q.lo[m], q.hi[m], q1, q2) / area;
}

// The closed unit cube, n × n patches per face (inward): every raw row sums
// to 1 within n² tol before any enforcement, and every entry is the
// rectangle closed form.
void expect_cube(int n, double tol) {
  struct Face { const char* name; int axis; int c; int u_axis, v_axis; const char* yaml; };
  const Face faces[6] = {
      {"floor", 2, 0, 0, 1, "origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]"},
      {"ceiling", 2, 1, 1, 0, "origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]"},
      {"west", 0, 0, 1, 2, "origin: [0, 0, 0], u: [0, 1, 0], v: [0, 0, 1]"},
      {"east", 0, 1, 2, 1, "origin: [1, 0, 0], u: [0, 0, 1], v: [0, 1, 0]"},
      {"south", 1, 0, 2, 0, "origin: [0, 0, 0], u: [0, 0, 1], v: [1, 0, 0]"},
      {"north", 1, 1, 0, 2, "origin: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1]"}};
  std::string yaml = "surfaces:\n";
  std::vector<CubePatch> patches;
  for (const Face& f : faces) {
    yaml += std::string("  - {name: ") + f.name + ", type: rectangle, " + f.yaml + ", patches: [" +
            std::to_string(n) + ", " + std::to_string(n) + "]}\n";
    for (int iv = 0; iv < n; ++iv)  // u fastest
      for (int iu = 0; iu < n; ++iu) {
        CubePatch p{f.axis, LD(f.c), {0, 0, 0}, {0, 0, 0}};
        p.lo[f.axis] = p.hi[f.axis] = f.c;
        p.lo[f.u_axis] = LD(iu) / n, p.hi[f.u_axis] = LD(iu + 1) / n;
        p.lo[f.v_axis] = LD(iv) / n, p.hi[f.v_axis] = LD(iv + 1) / n;
        patches.push_back(p);
      }
  }
  const ViewFactorResult r = solve(yaml, tol);
  expect_sane(r);
  const int64_t N = int64_t(patches.size());
  ASSERT_EQ(r.view_factors.rows(), N);
  for (int64_t i = 0; i < N; ++i) {
    double row = 0;
    for (int64_t j = 0; j < N; ++j) {
      row += r.view_factors(i, j);
      expect_entry(r, i, j, cube_patch_factor(patches[i], patches[j]), tol);
    }
    EXPECT_NEAR(row, 1.0, n * n * tol) << "raw row " << i;
  }
}
TEST_P(HardPairs, Cube3x3PerFace) { expect_cube(3, GetParam()); }
TEST_P(HardPairs, Cube5x5PerFace) { expect_cube(5, GetParam()); }

// Two rectangles sharing an edge (length 1; widths 1 and 0.5) at dihedral
// angle phi: F against the 1-D reduction, one patch each and with grids
// whose patches meet the shared edge and each other.
void expect_shared_edge(double phi_deg, const std::string& grid1, const std::string& grid2,
                        double tol) {
  const LD phi = phi_deg * kPi / 180, c = std::cos(phi), s = std::sin(phi);
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: one, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], patches: )" + grid1 +
                                       R"(}
  - {name: two, type: rectangle, origin: [0, 0, 0], u: [0, )" + num(0.5L * c) + ", " + num(0.5L * s) +
                                       R"(], v: [1, 0, 0], patches: )" + grid2 + R"(}
)",
                                   tol);
  expect_sane(r);
  // The scene's edge vectors are rounded to double: the reference takes the
  // angle the solver actually sees (atan2 of the rounded components).
  const LD seen = std::atan2(LD(std::stod(num(0.5L * s))), LD(std::stod(num(0.5L * c))));
  const LD f12 = reference::shared_edge_plates(1, 1, 0.5L, seen);
  expect_surface(r, 0, 1, f12, tol);
  expect_surface(r, 1, 0, 2 * f12, tol);  // A1/A2 = 2
}
TEST_P(HardPairs, SharedEdgeAt30Degrees) { expect_shared_edge(30, "[1, 1]", "[1, 1]", GetParam()); }
TEST_P(HardPairs, SharedEdgeAt120Degrees) { expect_shared_edge(120, "[1, 1]", "[1, 1]", GetParam()); }
TEST_P(HardPairs, SharedEdgeAt170Degrees) { expect_shared_edge(170, "[1, 1]", "[1, 1]", GetParam()); }
TEST_P(HardPairs, SharedEdgeAt30DegreesWithPatchGrids) {
  expect_shared_edge(30, "[3, 2]", "[2, 3]", GetParam());
}
TEST_P(HardPairs, SharedEdgeAt120DegreesWithPatchGrids) {
  expect_shared_edge(120, "[3, 2]", "[2, 3]", GetParam());
}
TEST_P(HardPairs, SharedEdgeAt170DegreesWithPatchGrids) {
  expect_shared_edge(170, "[3, 2]", "[2, 3]", GetParam());
}

// Area ratio 1e4: a 0.01 square off-centre over a unit square, a disk of
// radius 0.01 over a unit disk; both directions (the large side's factor
// is 1e-4 of the small one's).
TEST_P(HardPairs, VeryUnequalSquares) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: big, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], patches: [2, 2]}
  - {name: small, type: rectangle, origin: [0.3, 0.6, 0.5], u: [0, 0.01, 0], v: [0.01, 0, 0]}
)",
                                   tol);
  expect_sane(r);
  const LD f = reference::parallel_exchange(0.3L, 0.31L, 0.6L, 0.61L, 0, 1, 0, 1, 0.5L) / 1e-4L;
  expect_surface(r, 1, 0, f, tol);
  expect_surface(r, 0, 1, f * 1e-4L, tol);
}
TEST_P(HardPairs, VeryUnequalDisks) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: big, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [2, 3]}
  - {name: small, type: disk, center: [0, 0, 0.5], normal: [0, 0, -1], radius: 0.01}
)",
                                   tol);
  expect_sane(r);
  const LD f = reference::coaxial_disks(0.01L, 1, 0.5L);
  expect_surface(r, 1, 0, f, tol);
  expect_surface(r, 0, 1, f * 1e-4L, tol);
}

// Gap/size 1e3: unit squares (aligned, and shifted sideways by 300), unit
// disks, a sphere over a disk.
TEST_P(HardPairs, DistantSquares) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: upper, type: rectangle, origin: [0, 0, 1000], u: [0, 1, 0], v: [1, 0, 0]}
)",
                                   tol);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::parallel_exchange(0, 1, 0, 1, 0, 1, 0, 1, 1000), tol);
  const ViewFactorResult s = solve(R"(
surfaces:
  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: shifted, type: rectangle, origin: [300, 0, 1000], u: [0, 1, 0], v: [1, 0, 0]}
)",
                                   tol);
  expect_sane(s);
  expect_surface(s, 0, 1, reference::parallel_exchange(0, 1, 0, 1, 300, 301, 0, 1, 1000), tol);
}
TEST_P(HardPairs, DistantDisksAndSphere) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: disk1, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1}
  - {name: disk2, type: disk, center: [0, 0, 1000], normal: [0, 0, -1], radius: 1}
)",
                                   tol);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::coaxial_disks(1, 1, 1000), tol);
  const ViewFactorResult s = solve(R"(
surfaces:
  - {name: ball, type: sphere, center: [0, 0, 1000], radius: 1, patches: [2, 2]}
  - {name: floor, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1}
)",
                                   tol);
  expect_sane(s);
  expect_surface(s, 0, 1, reference::sphere_to_disk(1, 1000), tol);
}

// Degenerate but valid: a 1 × 1e-6 sliver over a unit square, a 1e-3°
// sector of a disk facing a coaxial disk (it sees what the whole disk
// sees), an annulus of width 1e-6. (A refined sphere resting on a refined
// disk is not certified yet: docs/accuracy.md.)
TEST_P(HardPairs, SliverOverASquare) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: square, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: sliver, type: rectangle, origin: [0, 0.5, 1], u: [0, 1.0e-6, 0], v: [1, 0, 0]}
)",
                                   tol);
  expect_sane(r);
  expect_surface(r, 1, 0, reference::parallel_exchange(0, 1, 0.5L, 0.500001L, 0, 1, 0, 1, 1) / 1e-6L, tol);
}
TEST_P(HardPairs, ThinSectorAndThinAnnulus) {
  const double tol = GetParam();
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: sector, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, angles: [0, 0.001]}
  - {name: target, type: disk, center: [0, 0, 1], normal: [0, 0, -1], radius: 1}
)",
                                   tol);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::coaxial_disks(1, 1, 1), tol);
  const ViewFactorResult s = solve(R"(
surfaces:
  - {name: ring, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, inner_radius: 0.999999}
  - {name: facing, type: disk, center: [0, 0, 1], normal: [0, 0, -1], radius: 1}
)",
                                   tol);
  expect_sane(s);
  // facing → ring = F(facing → disk of 1) − F(facing → disk of 0.999999).
  expect_surface(s, 1, 0, reference::coaxial_disks(1, 1, 1) - reference::coaxial_disks(1, 0.999999L, 1), tol);
}
INSTANTIATE_TEST_SUITE_P(Tolerances, HardPairs, ::testing::Values(1e-6, 1e-8),
                         [](const auto& info) { return info.param == 1e-6 ? "tol1e6" : "tol1e8"; });

}  // namespace
}  // namespace vfs
