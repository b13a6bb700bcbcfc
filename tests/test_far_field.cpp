// The far-field fast path and the culling tables against independent
// references: every patch-to-patch factor of a closed cube against the
// rectangle closed forms (bench/closed_forms.h, view-factor algebra), and a
// box seen from outside, whose patch pairs all face away from each other.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "bench/closed_forms.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/far_kernel.h"
#include "solver/kernel.h"

namespace vfs {
namespace {

std::string box(int n, bool outward) {
  struct Face { const char *name, *origin, *u, *v; };
  // u × v into the unit cube; swapped for outward.
  const Face faces[] = {{"floor", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"ceiling", "[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"wall_x0", "[0, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"wall_x1", "[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"wall_y0", "[0, 0, 0]", "[0, 0, 1]", "[1, 0, 0]"},
                        {"wall_y1", "[0, 1, 0]", "[1, 0, 0]", "[0, 0, 1]"}};
  std::string s = "solver:\n  tolerance: 1.0e-6\n  enforce: none\nsurfaces:\n";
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
