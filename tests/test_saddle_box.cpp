// A saddle (a non-planar bilinear quad) closed by four walls on its
// straight edges (two of them trapezoids) and a lid (issue 3, acc-10w): the
// saddle's patches touch the walls along its edges, partly back-facing, and
// stand between wall pairs. Against tests/saddle_box_reference.h (long
// double, none of the solver's code), on the raw integration (no
// enforcement): every saddle patch's factor to each wall and to the lid, and
// every wall-to-wall factor, within the tolerance and within its estimate;
// every row sums to 1 within the sum of its estimates (a closed enclosure).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/saddle_box_reference.h"

namespace vfs {
namespace {

namespace ref = reference::saddle_box;
using reference::Box;
using reference::LD;

// The saddle z = c x y, the walls x1 and y1 rising with it.
std::string scene(double c) {
  char top[32];
  std::snprintf(top, sizeof top, "%.17g", c);
  const std::string t = top;
  return "surfaces:\n"
         "  - {name: saddle, type: quad, vertices: [[0,0,0],[1,0,0],[1,1," + t + "],[0,1,0]], patches: [2, 2]}\n"
         "  - {name: x0, type: rectangle, origin: [0,0,0], u: [0,1,0], v: [0,0,2]}\n"
         "  - {name: y0, type: rectangle, origin: [0,0,0], u: [0,0,2], v: [1,0,0]}\n"
         "  - {name: x1, type: polygon, vertices: [[1,0,0],[1,0,2],[1,1,2],[1,1," + t + "]]}\n"
         "  - {name: y1, type: polygon, vertices: [[0,1,0],[1,1," + t + "],[1,1,2],[0,1,2]]}\n"
         "  - {name: lid, type: rectangle, origin: [0,0,2], u: [0,1,0], v: [1,0,0]}\n";
}

struct Entry {
  int from_patch;  // a saddle patch, or −1: from the whole surface `from`
  int from, to;    // surfaces
  double exact;
};

// The references: saddle patch → wall or lid, wall → wall.
std::vector<Entry> reference_entries(double c) {
  const std::array<ref::Wall, 4> walls = ref::walls(c);
  const reference::BilinearQuad quad = ref::saddle(c);
  std::vector<Entry> out;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const Box P{LD(i) / 2, LD(i + 1) / 2, LD(j) / 2, LD(j + 1) / 2};
      const LD area = reference::quad_area(quad, P);
      for (int w = 0; w < 5; ++w) {
        const std::vector<reference::LDv> poly = w < 4 ? walls[w].polygon() : ref::kLid;
        out.push_back({i + 2 * j, 0, w + 1, double(ref::saddle_patch_to_polygon(quad, P, poly) / area)});
      }
    }
  const LD wall_area[4] = {2, 2, 2 - LD(c) / 2, 2 - LD(c) / 2};
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      const LD S = ref::walls_exchange(walls[a], walls[b]);  // symmetric
      out.push_back({-1, a + 1, b + 1, double(S / wall_area[a])});
      out.push_back({-1, b + 1, a + 1, double(S / wall_area[b])});
    }
  return out;
}

// F and its estimate from a patch (or a surface, area-weighted) to a surface.
void factor(const ViewFactorResult& r, const Entry& e, double& f, double& estimate) {
  f = estimate = 0;
  const int64_t i0 = e.from_patch >= 0 ? r.first_patch[e.from] + e.from_patch : r.first_patch[e.from];
  const int64_t i1 = e.from_patch >= 0 ? i0 + 1 : r.first_patch[e.from] + r.patch_count[e.from];
  double area = 0;
  for (int64_t i = i0; i < i1; ++i) {
    area += r.patch_area[i];
    for (int64_t j = r.first_patch[e.to]; j < r.first_patch[e.to] + r.patch_count[e.to]; ++j) {
      f += r.patch_area[i] * r.view_factors(i, j);
      estimate += r.patch_area[i] * r.error_estimates(i, j);
    }
  }
  f /= area, estimate /= area;
}

struct BoxCase {
  double c, tol;
};

void PrintTo(const BoxCase& b, std::ostream* os) { *os << "h = " << b.c << ", tol " << b.tol; }

class SaddleBox : public ::testing::TestWithParam<BoxCase> {};

TEST_P(SaddleBox, EntriesAndRowsAgainstTheReference) {
  const auto [c, tol] = GetParam();
  const std::vector<Entry> entries = reference_entries(c);
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;  // the raw integration is what the tolerance promises
  const ViewFactorResult r = compute_view_factors(parse_scene(scene(c), "saddle_box.yaml"), opt);
  const int64_t n = r.view_factors.rows();
  ASSERT_EQ(n, 11);
  EXPECT_EQ(r.pairs_hard, 0);
  EXPECT_LE(r.max_error_estimate, tol);
  double worst_error = 0, least_ratio = INFINITY, worst_row = 0;
  for (const Entry& e : entries) {
    double f, estimate;
    factor(r, e, f, estimate);
    const double err = std::abs(f - e.exact);
    const std::string what = r.surface_names[e.from] + (e.from_patch >= 0 ? "[" + std::to_string(e.from_patch) + "]" : "") +
                             " -> " + r.surface_names[e.to];
    EXPECT_LE(err, tol) << what << ": " << f << " exact " << e.exact;
    EXPECT_GE(estimate, err) << what << ": estimate below the error (" << estimate << ")";
    worst_error = std::max(worst_error, err);
    if (err > 0) least_ratio = std::min(least_ratio, estimate / err);
  }
  for (int64_t i = 0; i < n; ++i) {
    double sum = 0, estimate = 0;
    for (int64_t j = 0; j < n; ++j) {
      const double f = r.view_factors(i, j);
      ASSERT_TRUE(std::isfinite(f) && f >= 0 && f <= 1) << i << "," << j << ": " << f;
      sum += f, estimate += r.error_estimates(i, j);
    }
    EXPECT_LE(std::abs(1 - sum), estimate) << "row " << i;
    EXPECT_LE(std::abs(1 - sum), double(n) * tol) << "row " << i;
    worst_row = std::max(worst_row, std::abs(1 - sum));
  }
  std::printf("saddle box h = %g at %g: worst error %.3g, least estimate/error %.3g, worst raw row %.3g\n", c,
              tol, worst_error, least_ratio, worst_row);
}

// h = 1 at three tolerances; h = 0.5, where the hidden part of the walls
// x1 and y1 ends inside a triangle of each (two orders of the outer rule
// had agreed to 8e-10 there, 5.1e-7 off), at 1e-6.
INSTANTIATE_TEST_SUITE_P(Saddles, SaddleBox,
                         ::testing::Values(BoxCase{1, 1e-4}, BoxCase{1, 1e-6}, BoxCase{1, 1e-8}, BoxCase{0.5, 1e-6}),
                         [](const auto& info) {
                           const BoxCase& b = info.param;
                           return std::string(b.c == 1 ? "h1" : "h05") +
                                  (b.tol == 1e-4 ? "_tol1e4" : b.tol == 1e-6 ? "_tol1e6" : "_tol1e8");
                         });

}  // namespace
}  // namespace vfs
