// A non-planar bilinear quad seeing itself and its own neighbouring
// patches (issue 3), against the long-double reference of
// tests/bilinear_quad_reference.h (Lambert's formula over the straight
// parameter lines bounding what each point sees; none of the solver's
// integrators): every entry within the tolerance and within its estimate,
// finite and in [0, 1], on the raw integration (no enforcement).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/bilinear_quad_reference.h"

namespace vfs {
namespace {

using reference::Box;
using reference::LD;
using reference::LVec;

struct QuadCase {
  std::array<std::array<double, 3>, 4> corners;
};

std::string scene_of(const QuadCase& c, int n) {
  std::string v;
  for (int k = 0; k < 4; ++k) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g, %.17g]", k ? ", " : "", c.corners[k][0], c.corners[k][1],
                  c.corners[k][2]);
    v += buf;
  }
  return "surfaces:\n  - {name: q, type: quad, vertices: [" + v + "], patches: [" + std::to_string(n) + ", " +
         std::to_string(n) + "]}\n";
}

reference::BilinearQuad reference_of(const QuadCase& c) {
  reference::BilinearQuad q;
  for (int k = 0; k < 4; ++k) q.p[k] = LVec{c.corners[k][0], c.corners[k][1], c.corners[k][2]};
  return q;
}

// The n × n grid's boxes in the solver's patch order (u fastest).
std::vector<Box> grid(int n) {
  std::vector<Box> boxes;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) boxes.push_back({LD(i) / n, LD(i + 1) / n, LD(j) / n, LD(j + 1) / n});
  return boxes;
}

// Reference exchange areas S[i][j] of the grid (symmetric) and areas.
struct GridReference {
  std::vector<std::vector<LD>> S;
  std::vector<LD> area;
};

GridReference grid_reference(const QuadCase& c, int n) {
  const reference::BilinearQuad q = reference_of(c);
  const std::vector<Box> boxes = grid(n);
  const size_t m = boxes.size();
  GridReference g{std::vector<std::vector<LD>>(m, std::vector<LD>(m)), std::vector<LD>(m)};
  for (size_t i = 0; i < m; ++i) {
    g.area[i] = reference::quad_area(q, boxes[i]);
    for (size_t j = i; j < m; ++j) g.S[i][j] = g.S[j][i] = reference::quad_exchange(q, boxes[i], boxes[j]);
  }
  return g;
}

ViewFactorResult solve(const std::string& yaml, double tol) {
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;  // the raw integration is what the tolerance promises
  return compute_view_factors(parse_scene(yaml, "inline.yaml"), opt);
}

void expect_grid(const QuadCase& c, int n, const GridReference& ref, double tol) {
  const ViewFactorResult r = solve(scene_of(c, n), tol);
  const int64_t m = int64_t(ref.area.size());
  ASSERT_EQ(r.view_factors.rows(), m);
  double worst_error = 0, worst_estimate = 0, least_ratio = INFINITY;
  for (int64_t i = 0; i < m; ++i)
    for (int64_t j = 0; j < m; ++j) {
      const double f = r.view_factors(i, j), e = r.error_estimates(i, j);
      ASSERT_TRUE(std::isfinite(f) && std::isfinite(e)) << i << "," << j;
      EXPECT_GE(f, 0.0) << i << "," << j;
      EXPECT_LE(f, 1.0) << i << "," << j;
      const double exact = double(ref.S[i][j] / ref.area[i]);
      const double err = std::abs(f - exact);
      EXPECT_LE(err, tol) << i << " -> " << j << ": " << f << " exact " << exact;
      EXPECT_GE(e, err) << i << " -> " << j << ": estimate below the error (" << e << ")";
      worst_error = std::max(worst_error, err), worst_estimate = std::max(worst_estimate, e);
      if (err > 0) least_ratio = std::min(least_ratio, e / err);
    }
  std::printf("[%d, %d] at %g: worst error %.3g, worst estimate %.3g, least estimate/error %.3g\n", n, n, tol,
              worst_error, worst_estimate, least_ratio);
}

// A saddle z = h s t (front +z: it sees itself along Δu Δv > 0), and a
// tilted, more strongly twisted quad with its vertices in the other order
// (front −z: the other two quadrants).
const QuadCase kSaddle{{{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}}}};
const QuadCase kTwisted{{{{0, 0, 0}, {0, 1.2, 0.4}, {1, 1, 0.8}, {0.9, -0.1, -0.7}}}};

// The reference itself: a flat quad sees nothing of itself (F ~ h² as
// h → 0).
TEST(BilinearQuadReference, PlanarLimit) {
  QuadCase flat = kSaddle;
  const Box whole{0, 1, 0, 1};
  flat.corners[2][2] = 1e-4;
  const LD s1 = reference::quad_exchange(reference_of(flat), whole, whole);
  flat.corners[2][2] = 2e-4;
  const LD s2 = reference::quad_exchange(reference_of(flat), whole, whole);
  EXPECT_GT(s1, 0);
  EXPECT_LT(s1, 1e-9L);
  EXPECT_NEAR(double(s2 / s1), 4.0, 1e-3);
}

// Each quad: the [2, 2] grid's references sum to the whole quad's
// self-view (a patch with itself, neighbours along an edge and at a
// corner: each a different layout of the quadrants), then the solver on
// one patch and on the grid at 1e-6 and 1e-8, every entry.
class BilinearSelfView : public ::testing::TestWithParam<const QuadCase*> {};

TEST_P(BilinearSelfView, OnePatchAndTwoByTwoGrid) {
  const QuadCase& c = *GetParam();
  const GridReference whole = grid_reference(c, 1), two = grid_reference(c, 2);
  LD sum = 0;
  for (const auto& row : two.S)
    for (LD s : row) sum += s;
  EXPECT_GT(whole.S[0][0], 1e-3L);
  EXPECT_NEAR(double(sum / whole.S[0][0]), 1.0, 1e-15);
  for (double tol : {1e-6, 1e-8}) {
    expect_grid(c, 1, whole, tol);
    expect_grid(c, 2, two, tol);
  }
}

// Patches apart on a [3, 3] grid (the reference for all 45 pairs would take
// most of the suite's budget): across a corner (every point pair faces),
// along a row and a column (the quadrants cut them), a knight's move;
// every zero entry exactly zero.
TEST_P(BilinearSelfView, PatchesApartOnAThreeByThreeGrid) {
  const QuadCase& c = *GetParam();
  const reference::BilinearQuad q = reference_of(c);
  const std::vector<Box> boxes = grid(3);
  struct Entry {
    int i, j;
    LD exact;
  };
  std::vector<Entry> entries;
  for (const auto [i, j] : {std::pair{0, 8}, {2, 6}, {0, 2}, {0, 6}, {0, 5}, {3, 8}}) {
    const LD s = reference::quad_exchange(q, boxes[i], boxes[j]);
    entries.push_back({i, j, s / reference::quad_area(q, boxes[i])});
    entries.push_back({j, i, s / reference::quad_area(q, boxes[j])});
  }
  for (double tol : {1e-6, 1e-8}) {
    const ViewFactorResult r = solve(scene_of(c, 3), tol);
    for (const Entry& e : entries) {
      const double f = r.view_factors(e.i, e.j), err = std::abs(f - double(e.exact));
      EXPECT_LE(err, tol) << e.i << " -> " << e.j << ": " << f << " exact " << double(e.exact);
      EXPECT_GE(r.error_estimates(e.i, e.j), err) << e.i << " -> " << e.j;
      if (e.exact == 0) EXPECT_EQ(f, 0.0) << e.i << " -> " << e.j;
    }
  }
}

// With another surface in the scene obstruction is on (`auto`), but a
// bilinear quad never blocks its own chords (an affine image of w = s t: a
// chord is off it by λ (1 − λ) Δs Δt): its self-view casts no ray at
// itself and stays certified. Before, this scene took 26 s, one self-view
// pair flagged hard (two twisted quads 57 apart: 3.7e8 shadow rays).
TEST(BilinearSelfView, NoRayAtItselfBesideAnotherSurface) {
  QuadCase moved = kSaddle;
  for (auto& corner : moved.corners) corner[2] -= 20.0;  // below, facing up at the twisted one
  std::string second = scene_of(moved, 1).substr(std::string("surfaces:\n").size());
  second.replace(second.find("name: q"), 7, "name: far");
  const double tol = 1e-6;
  const ViewFactorResult r = solve(scene_of(kTwisted, 1) + second, tol);
  ASSERT_EQ(r.view_factors.rows(), 2);
  EXPECT_EQ(r.pairs_hard, 0);
  const GridReference twisted = grid_reference(kTwisted, 1), saddle = grid_reference(kSaddle, 1);
  EXPECT_NEAR(r.view_factors(0, 0), double(twisted.S[0][0] / twisted.area[0]), tol);
  EXPECT_NEAR(r.view_factors(1, 1), double(saddle.S[0][0] / saddle.area[0]), tol);
  EXPECT_GE(r.error_estimates(0, 0), std::abs(r.view_factors(0, 0) - double(twisted.S[0][0] / twisted.area[0])));
  EXPECT_GE(r.error_estimates(1, 1), std::abs(r.view_factors(1, 1) - double(saddle.S[0][0] / saddle.area[0])));
}

INSTANTIATE_TEST_SUITE_P(Quads, BilinearSelfView, ::testing::Values(&kSaddle, &kTwisted),
                         [](const auto& info) { return info.param == &kSaddle ? "saddle" : "twisted"; });

}  // namespace
}  // namespace vfs
