// The far-field fast path and the culling tables against independent
// references: every patch-to-patch factor of a closed cube against the
// rectangle closed forms (bench/closed_forms.h, view-factor algebra), and a
// box seen from outside, whose patch pairs all face away from each other.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "bench/closed_forms.h"
#include "tests/quad_pair_reference.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/far_kernel.h"
#include "solver/kernel.h"

namespace vfs {
namespace {

std::string box(int n, bool outward, const char* tolerance = "1.0e-6", const char* enforce = "none") {
  struct Face { const char *name, *origin, *u, *v; };
  // u × v into the unit cube; swapped for outward.
  const Face faces[] = {{"floor", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"ceiling", "[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"wall_x0", "[0, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"wall_x1", "[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"wall_y0", "[0, 0, 0]", "[0, 0, 1]", "[1, 0, 0]"},
                        {"wall_y1", "[0, 1, 0]", "[1, 0, 0]", "[0, 0, 1]"}};
  std::string s = fmt::format("solver:\n  tolerance: {}\n  enforce: {}\nsurfaces:\n", tolerance, enforce);
  for (const Face& f : faces)
    s += fmt::format("  - name: {}\n    type: rectangle\n    origin: {}\n    u: {}\n    v: {}\n"
                     "    patches: [{}, {}]\n", f.name, f.origin, outward ? f.v : f.u, outward ? f.u : f.v, n, n);
  return s;
}

// Exact F_ij between square patches (side h) of the unit cube's faces.
double exact(const ViewFactorResult& r, int i, int j, double h) {
  return bench::cube_patch_factor(&r.patch_centroid(i, 0), &r.patch_normal(i, 0), &r.patch_centroid(j, 0),
                                  &r.patch_normal(j, 0), h);
}

TEST(FarField, EveryCubePatchFactorWithinTolerance) {
  const int n = 8;
  const Scene scene = parse_scene(box(n, false), "cube.yaml");
  ComputeOptions opt;
  opt.solver = scene.solver;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  const int N = int(r.patch_area.size());
  ASSERT_EQ(N, 6 * n * n);
  double worst = 0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      if (r.patch_surface[i] == r.patch_surface[j]) {
        EXPECT_EQ(r.view_factors(i, j), 0.0);
        continue;
      }
      worst = std::max(worst, std::abs(r.view_factors(i, j) - exact(r, i, j, 1.0 / n)));
    }
  EXPECT_LE(worst, 1e-6);
  // Far pairs must not spoil the rows either (closure would spread it).
  EXPECT_LE(r.raw_max_closure_error, 1e-6);
}

// Every entry's estimate covers its error, far pairs included: towards
// grazing (patches near a shared cube edge, far apart along it) the
// one-point value understates a pair by its small cosines, and a rule
// scaled by it alone left 240 entries of the 12 × 12 cube at 1e-6 (576 of
// the 8 × 8 at 1e-4, 624 at 1e-8) above their estimates, by up to 2.5 ×.
// With closure enforced too (far rows may add up to ½ tol, and each
// estimate carries the change closure made): still every entry, and the
// largest estimate within the tolerance.
TEST(FarField, EveryCubePatchEstimateCoversItsError) {
  struct Run { int n; const char *tolerance, *enforce; };
  for (const Run& run : {Run{8, "1.0e-4", "none"}, Run{12, "1.0e-6", "none"}, Run{8, "1.0e-8", "none"},
                         Run{12, "1.0e-4", "closure"}, Run{12, "1.0e-6", "closure"}}) {
    const auto [n, tolerance, enforce] = run;
    const Scene scene = parse_scene(box(n, false, tolerance, enforce), "cube.yaml");
    ComputeOptions opt;
    opt.solver = scene.solver;
    const ViewFactorResult r = compute_view_factors(scene, opt);
    const int N = int(r.patch_area.size());
    ASSERT_EQ(r.error_estimates.rows(), N);
    int over = 0;
    double worst_ratio = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        if (r.patch_surface[i] == r.patch_surface[j]) continue;
        const double err = std::abs(r.view_factors(i, j) - exact(r, i, j, 1.0 / n));
        over += err > r.error_estimates(i, j);
        worst_ratio = std::max(worst_ratio, err / r.error_estimates(i, j));
      }
    EXPECT_EQ(over, 0) << n << " x " << n << " at " << tolerance << ", enforce " << enforce
                       << ": worst error / estimate " << worst_ratio;
    EXPECT_LE(r.max_error_estimate, std::stod(tolerance)) << n << " x " << n << ", enforce " << enforce;
  }
}

// A pair of quads as corners (P3: one corner).
struct RandomPair {
  reference::QuadCorners a, b;
};
using P3 = std::array<double, 3>;

// Random wholly facing pairs far apart (centres 6 to 60 sides apart, any
// orientation down to cosines of 0.05, skewed and unequal parallelograms,
// some twisted quads): each entry's estimate covers its error at every
// tolerance, however the rule picked its order. (On the rule scaled by
// the one-point value alone: 8 of the 198 entries checked above their
// estimates, by up to 2.4 ×; now the worst is 0.53 of its estimate.) No
// obstruction: a lone twisted quad's self-view would cast rays (not what
// is tested here).
TEST(FarField, RandomFacingPairsAreWithinTheirEstimates) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto unit = [&] {
    for (;;) {
      const Vec3 v(U(rng), U(rng), U(rng));
      if (v.norm() > 0.1 && v.norm() < 1) return Vec3(v.normalized());
    }
  };
  int checked = 0, over = 0;
  double worst = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Vec3 dir = unit();
    const double D = 6.0 * std::pow(10.0, 0.5 + 0.5 * U(rng));
    // Normals: facing along the line of centres, cosines from 0.05 to 1.
    auto tilt = [&](const Vec3& axis) {
      const double c = 0.05 + 0.95 * (0.5 + 0.5 * U(rng));
      const Vec3 side = (unit().cross(axis)).normalized();
      return Vec3(c * axis + std::sqrt(1 - c * c) * side);
    };
    const Vec3 na = tilt(dir), nb = tilt(-dir);
    const bool twisted = trial % 4 == 3;
    auto quad = [&](const Vec3& c, const Vec3& n, double size) {
      const Vec3 e1 = n.cross(unit()).normalized(), e2 = n.cross(e1);
      const Vec3 u = size * e1, v = size * (1 + 0.5 * U(rng)) * (e2 + 0.4 * U(rng) * e1);
      // u × v = size² … (e1 × e2) = n: front along n
      const Vec3 lift = twisted ? Vec3(0.15 * size * n) : Vec3::Zero();
      const Vec3 c0 = c - 0.5 * u - 0.5 * v;
      std::array<P3, 4> q;
      const Vec3 corners[4] = {c0 - lift, c0 + u + lift, c0 + u + v - lift, c0 + v + lift};
      for (int k = 0; k < 4; ++k) q[k] = {corners[k].x(), corners[k].y(), corners[k].z()};
      return q;
    };
    RandomPair p{quad(Vec3::Zero(), na, 1.0), quad(D * dir, nb, trial % 3 == 0 ? 0.3 + 2 * (0.5 + 0.5 * U(rng)) : 1.0)};
    const reference::LD ref = reference::quad_pair_exchange(p.a, p.b, 16);
    if (!(ref > 0)) continue;  // partly back-facing: not what this test is about
    auto yaml = [](const char* name, const std::array<P3, 4>& q) {
      return fmt::format("  - {{name: {}, type: quad, vertices: [[{:.17g}, {:.17g}, {:.17g}], [{:.17g}, {:.17g}, {:.17g}], "
                         "[{:.17g}, {:.17g}, {:.17g}], [{:.17g}, {:.17g}, {:.17g}]]}}\n",
                         name, q[0][0], q[0][1], q[0][2], q[1][0], q[1][1], q[1][2], q[2][0], q[2][1], q[2][2],
                         q[3][0], q[3][1], q[3][2]);
    };
    for (const char* tolerance : {"1.0e-6", "1.0e-10"}) {
      const std::string text = fmt::format("solver: {{tolerance: {}, enforce: none, obstruction: off}}\nsurfaces:\n", tolerance) +
                               yaml("a", p.a) + yaml("b", p.b);
      const Scene scene = parse_scene(text, "pair.yaml");
      ComputeOptions opt;
      opt.solver = scene.solver;
      const ViewFactorResult r = compute_view_factors(scene, opt);
      ASSERT_EQ(r.view_factors.rows(), 2);
      const double err = std::abs(r.view_factors(0, 1) - double(ref / reference::LD(r.patch_area[0])));
      const double est = r.error_estimates(0, 1);
      ++checked;
      over += err > est;
      worst = std::max(worst, err / est);
    }
  }
  EXPECT_GT(checked, 150);
  EXPECT_EQ(over, 0) << "worst error / estimate " << worst;
}

TEST(FarField, BoxSeenFromOutsideIsCulledEntirely) {
  const Scene scene = parse_scene(box(4, true), "box.yaml");
  ComputeOptions opt;
  opt.solver = scene.solver;
  ComputeReport rep;
  const ViewFactorResult r = compute_view_factors(scene, opt, &rep);
  EXPECT_EQ(rep.pairs_culled, r.pairs);
  EXPECT_EQ(r.kernel_evaluations, 0);
  EXPECT_EQ(r.view_factors.cwiseAbs().maxCoeff(), 0.0);
}

// Every unordered pair i <= j is counted once; inside a closed cube the
// culled ones are exactly the pairs within one face (a patch with itself
// included): every pair of patches on different faces faces the other.
TEST(FarField, CountsEveryPairAndCullsExactlyTheSameFacePairs) {
  const int n = 3, per_face = n * n, N = 6 * per_face;
  const Scene scene = parse_scene(box(n, false), "box.yaml");
  ComputeOptions opt;
  opt.solver = scene.solver;
  ComputeReport rep;
  const ViewFactorResult r = compute_view_factors(scene, opt, &rep);
  EXPECT_EQ(r.pairs, int64_t(N) * (N + 1) / 2);
  EXPECT_EQ(rep.pairs_culled, 6 * int64_t(per_face) * (per_face + 1) / 2);
}

// The batched far kernel against the pairwise one, on point sets of facing
// patches (all cosines positive), for runs cut at every offset: each pair's
// value must not depend on where its run starts or ends (bit for bit), so
// results stay independent of how rows and runs fall.
TEST(FarKernel, RunSumMatchesPairKernelWhateverTheCut) {
  const int q = 9, count = 21;
  auto patch = [](int p, int k) {  // a point of patch p on z = 1, facing down
    PointSet s;
    for (int a = 0; a < k; ++a)
      s.push(Vec3(0.1 * p + 0.013 * a, 0.05 * (p % 3) + 0.007 * a * a, 1.0 + 0.001 * a),
             Vec3(2e-5 * a, -1e-5 * p, -1e-3 * (1 + 0.1 * a)));
    return s;
  };
  PointSet row;
  for (int a = 0; a < 4; ++a) row.push(Vec3(0.3 + 0.02 * a, 0.1 - 0.01 * a, 0.0), Vec3(0, 0, 1e-3 * (1 + a)));
  PatchPoints pts(q, count);
  std::vector<PointSet> sets;
  for (int p = 0; p < count; ++p) sets.push_back(patch(p, q)), pts.set(p, sets.back());
  std::vector<double> whole(count);
  far_run_sum(row, pts, 0, count, whole.data());
  for (int p = 0; p < count; ++p)
    EXPECT_NEAR(whole[p], kernel_sum(row, sets[p]), 1e-14 * std::abs(whole[p])) << p;
  for (int p0 = 0; p0 < count; ++p0)
    for (int p1 = p0 + 1; p1 <= count; p1 += 3) {
      std::vector<double> part(p1 - p0);
      far_run_sum(row, pts, p0, p1, part.data());
      for (int p = p0; p < p1; ++p) EXPECT_EQ(part[p - p0], whole[p]) << p0 << ".." << p1 << ": " << p;
    }
}

// Curved maps in the far field (polar disk patches: orders n and n + 2
// checked against each other): coaxial disks far apart against the
// closed form (Howell C-41), as wholes and through every patch pair.
TEST(FarField, CoaxialDisksFarApartAgainstClosedForm) {
  for (const double h : {3.0, 10.0})
    for (const double tol : {1e-6, 1e-9}) {
      const std::string text = fmt::format(R"(solver:
  tolerance: {}
  enforce: none
surfaces:
  - {{name: a, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [2, 8]}}
  - {{name: b, type: disk, center: [0, 0, {}], normal: [0, 0, -1], radius: 1, patches: [2, 8]}}
)", tol, h);
      const Scene scene = parse_scene(text, "disks.yaml");
      ComputeOptions opt;
      opt.solver = scene.solver;
      const ViewFactorResult r = compute_view_factors(scene, opt);
      const double R = 1.0 / h, X = 1.0 + (1.0 + R * R) / (R * R);
      const double exact = 0.5 * (X - std::sqrt(X * X - 4.0));
      EXPECT_NEAR(r.surface_view_factors(0, 1), exact, tol) << "gap " << h << ", tol " << tol;
      // Patches on one ring (same radial index, u fastest) see b alike.
      auto to_b = [&](int i) {
        double row = 0;
        for (int j = 16; j < int(r.patch_area.size()); ++j) row += r.view_factors(i, j);
        return row;
      };
      for (int i = 2; i < 16; ++i) EXPECT_NEAR(to_b(i), to_b(i % 2), 2 * tol) << i;
    }
}

}  // namespace
}  // namespace vfs
