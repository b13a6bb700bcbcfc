// The analytic validation cases (validation/, copied from ../shared/validation):
// every check — hard and obstructed ones included — within the tolerance, and
// the solver's own estimate never below the actual error. At 1e-6 for every
// case (what `vfsolve validate --quick` runs), at 1e-4, 1e-8 and 1e-10;
// every case on grids × 2 at 1e-6 and 1e-8, some on × 3 as listed below
// (× 2 at 1e-10: `vfsolve validate`, docs/accuracy.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/hard_pair_references.h"
#include "tests/result_checks.h"
#include "validation/suite.h"

namespace vfs {
namespace {

using testing::expect_surface;

std::vector<std::string> scenes() {
  std::vector<std::string> out;
  for (const auto& c : load_checks(default_validation_dir()))
    if (std::find(out.begin(), out.end(), c.scene) == out.end())
      out.push_back(c.scene);
  return out;
}


void expect_within(const std::string& scene, double tol, int refine = 1) {
  const auto checks = load_checks(default_validation_dir());
  SolverSettings s;
  s.tolerance = tol;
  s.enforce = Enforce::none;  // the raw integration is what the tolerance promises
  int checked = 0;
  for (const ValidationOutcome& o : run_case(default_validation_dir(), scene, checks, s, 0, refine)) {
    ++checked;
    ASSERT_TRUE(std::isfinite(o.computed)) << o.check.case_name;
    EXPECT_LE(o.error, tol) << o.check.case_name << " " << o.check.kind << " " << o.check.from
                            << " -> " << o.check.to << ": computed " << o.computed << ", exact "
                            << o.check.value;
    EXPECT_GE(o.estimate, o.error) << o.check.case_name << " " << o.check.kind << " "
                                   << o.check.from << " -> " << o.check.to
                                   << ": estimate below actual error";
  }
  EXPECT_GT(checked, 0);
}

std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param.substr(info.param.rfind('/') + 1);
  s = s.substr(0, s.find(".yaml"));
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

class ValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(ValidationCase, WithinToleranceAt1e6) { expect_within(GetParam(), 1e-6); }
INSTANTIATE_TEST_SUITE_P(Shared, ValidationCase, ::testing::ValuesIn(scenes()), case_name);

class LooseValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(LooseValidationCase, WithinToleranceAt1e4) { expect_within(GetParam(), 1e-4); }
INSTANTIATE_TEST_SUITE_P(Shared, LooseValidationCase, ::testing::ValuesIn(scenes()), case_name);

class TightValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(TightValidationCase, WithinToleranceAt1e8) { expect_within(GetParam(), 1e-8); }
// Every case, the obstructed ones included (sphere_to_cube_face, a ball
// shadowing the cube's face pairs, 2 s on one core since its exact φ-pieces).
INSTANTIATE_TEST_SUITE_P(Shared, TightValidationCase, ::testing::ValuesIn(scenes()), case_name);

// 1e-10, where double precision still allows it on every case (the worst
// estimates are 1e-12–2e-11, the errors 1e-16–1e-11: docs/accuracy.md),
// patches as given: 11 s for all 30, 9 of them sphere_to_cube_face.
class TightestValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(TightestValidationCase, WithinToleranceAt1e10) { expect_within(GetParam(), 1e-10); }
INSTANTIATE_TEST_SUITE_P(Shared, TightestValidationCase, ::testing::ValuesIn(scenes()), case_name);

// Finer patch grids (every surface's grid × 2): surface-level checks, with
// every patch pair — rim-sharing wall/disk pairs, neighbouring wall
// patches, each patch's self-view, a refined sphere shadowing refined
// plates, patches of concentric spheres and cylinders — inside the budget.
// Every case at × 2, at 1e-6 and at 1e-8: the concentric cylinders take
// about 6 s each on one core at 1e-8 since their disk and cylinder edges
// are in closed form (solver/line_arc_edges.h; 60–75 s before), the four
// closed-cylinder cases (one scene, different checks) under 1 s each.
class RefinedValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(RefinedValidationCase, GridTimes2At1e6) { expect_within(GetParam(), 1e-6, 2); }
INSTANTIATE_TEST_SUITE_P(Shared, RefinedValidationCase, ::testing::ValuesIn(scenes()), case_name);

class RefinedTightValidationCase : public ::testing::TestWithParam<std::string> {};
TEST_P(RefinedTightValidationCase, GridTimes2At1e8) { expect_within(GetParam(), 1e-8, 2); }
INSTANTIATE_TEST_SUITE_P(Shared, RefinedTightValidationCase, ::testing::ValuesIn(scenes()), case_name);

// Concentric spheres split into 3 × 3 patches each: every pair off the
// whole-surface paths (1–2 s each).
const std::vector<std::string> kConcentricSpheres = {"cases/conc_spheres_inner_to_outer.yaml",
                                                     "cases/conc_spheres_outer_to_inner.yaml",
                                                     "cases/conc_spheres_outer_to_outer.yaml"};
class RefinedSpheresCase : public ::testing::TestWithParam<std::string> {};
TEST_P(RefinedSpheresCase, GridTimes3At1e6) { expect_within(GetParam(), 1e-6, 3); }
INSTANTIATE_TEST_SUITE_P(Shared, RefinedSpheresCase, ::testing::ValuesIn(kConcentricSpheres), case_name);

// The closed cylinder (touching rims, concave neighbours) also at × 3.
const std::vector<std::string> kClosedCylinder = {"cases/cyl_base_to_lateral.yaml",
                                                  "cases/cyl_lateral_to_lateral.yaml"};
class RefinedCylinderCase : public ::testing::TestWithParam<std::string> {};
TEST_P(RefinedCylinderCase, GridTimes3At1e6) { expect_within(GetParam(), 1e-6, 3); }
INSTANTIATE_TEST_SUITE_P(Shared, RefinedCylinderCase, ::testing::ValuesIn(kClosedCylinder), case_name);

ViewFactorResult solve(const std::string& yaml, double tol) {
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;
  return compute_view_factors(parse_scene(yaml, "inline.yaml"), opt);
}

// Every entry finite, in [0, 1], and its estimate finite and non-negative.
void expect_sane(const ViewFactorResult& r) {
  for (int64_t i = 0; i < r.view_factors.rows(); ++i)
    for (int64_t j = 0; j < r.view_factors.cols(); ++j) {
      const double f = r.view_factors(i, j);
      ASSERT_TRUE(std::isfinite(f)) << i << "," << j;
      EXPECT_GE(f, 0.0) << i << "," << j;
      EXPECT_LE(f, 1.0) << i << "," << j;
      if (r.error_estimates.size()) {
        ASSERT_TRUE(std::isfinite(r.error_estimates(i, j)));
        EXPECT_GE(r.error_estimates(i, j), 0.0);
      }
    }
}

TEST(ThinGaps, ParallelSquaresAtGap1e3WithFinePatchGrids) {
  // gap/size 1e-3 (the issue's thin gap), 6 × 6 patches each (rotated
  // against each other): each near patch pair within its budget.
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], patches: [6, 6]}
  - {name: upper, type: rectangle, origin: [0, 0, 0.001], u: [0, 1, 0], v: [1, 0, 0], patches: [6, 6]}
)",
                                   1e-6);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::aligned_parallel(1, 1, 1e-3L), 1e-6);
  // A patch pair: the lower corner patch (1/6 × 1/6) to the upper patch
  // right above it (the upper grid's patch 0 is the same corner).
  const long double a = 1.0L / 6;
  EXPECT_NEAR(r.view_factors(0, 36), double(reference::aligned_parallel(a, a, 1e-3L)), 1e-6);
}

// Few patches at gap/size 1e-3: patches of a plate sit edge to edge, so an
// outer point over one patch is 1e-3 from the edges of the patch above it
// and of its neighbours. (The order rule once took the gap for the distance
// to the integrand's singularity everywhere and hit the work cap: 2.4e-4 off.)
void expect_thin_plates(int patches) {
  const std::string grid = std::to_string(patches);
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], patches: [)" +
                                       grid + ", " + grid + R"(]}
  - {name: upper, type: rectangle, origin: [0, 0, 0.001], u: [0, 1, 0], v: [1, 0, 0], patches: [)" +
                                       grid + ", " + grid + R"(]}
)",
                                   1e-6);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::aligned_parallel(1, 1, 1e-3L), 1e-6);
  // The corner patches, one right above the other.
  const long double a = 1.0L / patches;
  const int64_t corner = int64_t(patches) * patches;
  const double exact = double(reference::aligned_parallel(a, a, 1e-3L));
  EXPECT_NEAR(r.view_factors(0, corner), exact, 1e-6);
  EXPECT_GE(r.error_estimates(0, corner), std::abs(r.view_factors(0, corner) - exact));
}

TEST(ThinGaps, ParallelSquaresAtGap1e3With2x2Patches) { expect_thin_plates(2); }
TEST(ThinGaps, ParallelSquaresAtGap1e3With4x4Patches) { expect_thin_plates(4); }

TEST(ThinGaps, CoaxialDisksAtGap1e3WithFinePatchGrids) {
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: a, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [1, 2]}
  - {name: b, type: disk, center: [0, 0, 0.001], normal: [0, 0, -1], radius: 1, patches: [1, 2]}
)",
                                   1e-6);
  expect_sane(r);
  expect_surface(r, 0, 1, reference::coaxial_disks(1, 1, 1e-3L), 1e-6);
}

// The same disks tilted: their bounding boxes overlap, and the pair had
// been taken for touching (distance bound 0), its estimates below the
// error (1e-4 on [3, 4]: 1.4e-4 off, estimated 7e-5; 1e-6: 1.0e-6 off,
// estimated 7.4e-7). The off-plane bound gives them their gap back.
TEST(ThinGaps, TiltedCoaxialDisksAtGap1e3) {
  const long double n[3] = {0, 0.6L, 0.8L}, h = 1e-3L;
  for (const char* grid : {"[1, 1]", "[3, 4]"})
    for (const double ratio : {1.0, 0.99})
      for (const double tol : {1e-4, 1e-6}) {
        const std::string yaml = std::string("surfaces:\n") +
            "  - {name: a, type: disk, center: [0.1, 0.2, 0.3], normal: [0, 0.6, 0.8], radius: 1, patches: " +
            grid + "}\n  - {name: b, type: disk, center: [0.1, " +
            std::to_string(double(0.2L + h * n[1])) + ", " + std::to_string(double(0.3L + h * n[2])) +
            "], normal: [0, -0.6, -0.8], radius: " + std::to_string(ratio) + ", patches: " + grid + "}\n";
        SCOPED_TRACE(yaml + " tol " + std::to_string(tol));
        const ViewFactorResult r = solve(yaml, tol);
        expect_sane(r);
        expect_surface(r, 0, 1, reference::coaxial_disks(1, (long double)ratio, h), tol);
      }
}

TEST(Degenerate, DiskOfRadius1e6Beside1e3) {
  // A disk of radius 1e-6 facing one of radius 1e3 at distance 1: area
  // ratio 1e18; F small → large = closed form, large → small by reciprocity.
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: small, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1.0e-6}
  - {name: large, type: disk, center: [0, 0, 1], normal: [0, 0, -1], radius: 1.0e3, patches: [2, 2]}
)",
                                   1e-6);
  expect_sane(r);
  const long double f = reference::coaxial_disks(1e-6L, 1e3L, 1);
  expect_surface(r, 0, 1, f, 1e-6);
  EXPECT_NEAR(r.surface_view_factors(1, 0), double(f * 1e-18L), 1e-6);
}

TEST(Degenerate, SphereCapOf1e3DegreesWithItsLid) {
  // The inside of a cap of half-angle 1e-3° closed by its base disk: the
  // lid sees only the cap, so F(cap → lid) = A_lid / A_cap = (1 + cos θ)/2 and
  // the cap sees itself with the rest, (1 − cos θ)/2 ≈ 7.6e-11.
  const double theta = 1e-3 * std::numbers::pi / 180;
  const ViewFactorResult r = solve(R"(
surfaces:
  - {name: cap, type: sphere, center: [0, 0, 0], radius: 1, theta: [0, 0.001], flip: true, patches: [2, 2]}
  - {name: lid, type: disk, center: [0, 0, 0.99999999984769129], normal: [0, 0, 1], radius: 1.7453292519057202e-05}
)",
                                   1e-6);
  expect_sane(r);
  expect_surface(r, 0, 1, 0.5L * (1 + std::cos((long double)theta)), 1e-6);
  expect_surface(r, 1, 0, 1, 1e-6);
  EXPECT_NEAR(r.surface_view_factors(0, 0), 0.5 * (1 - std::cos(theta)), 1e-6);
}

}  // namespace
}  // namespace vfs
