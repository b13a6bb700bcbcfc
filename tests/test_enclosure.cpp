// Enclosure rules against independent references: the ambient share of an
// open box (the missing lid's exact factors), the enclosure decision on a
// closed cube, a flipped face named, and the guarantees of closure scaling on
// a perturbed exact cube matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "io/scene.h"
#include "solver/compute.h"
#include "solver/enclosure.h"

namespace vfs {
namespace {

// Aligned parallel unit squares at gap 1 and perpendicular unit squares
// sharing an edge (Howell C-11, C-14; DESIGN.md §4).
constexpr double kOpposite = 0.19982489569838738;
constexpr double kAdjacent = 0.20004377607540315;

// The unit cube [0, 1]^3 with every face facing inwards; optionally without
// its lid (z = 1) and with wall_x1 flipped (facing outwards).
std::string cube(bool lid, bool flip_wall_x1, int patches, const char* enclosure = "auto") {
  struct Face {
    const char *name, *origin, *u, *v;
  };
  const Face faces[] = {{"floor", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"lid", "[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"wall_x0", "[0, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"wall_x1", "[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"wall_y0", "[0, 0, 0]", "[0, 0, 1]", "[1, 0, 0]"},
                        {"wall_y1", "[0, 1, 0]", "[1, 0, 0]", "[0, 0, 1]"}};
  std::string s = fmt::format("solver:\n  tolerance: 1.0e-6\n  enclosure: {}\nsurfaces:\n", enclosure);
  for (const Face& f : faces) {
    if (!lid && std::string(f.name) == "lid") continue;
    s += fmt::format(
        "  - name: {}\n    type: rectangle\n    origin: {}\n    u: {}\n    v: {}\n    patches: [{}, {}]\n",
        f.name, f.origin, f.u, f.v, patches, patches);
    if (flip_wall_x1 && std::string(f.name) == "wall_x1") s += "    flip: true\n";
  }
  return s;
}

ViewFactorResult run(const std::string& text, ComputeReport* rep) {
  const Scene scene = parse_scene(text, "cube.yaml");
  ComputeOptions opt;
  opt.solver = scene.solver;
  return compute_view_factors(scene, opt, rep);
}

int surface_index(const ViewFactorResult& r, const std::string& name) {
  for (size_t k = 0; k < r.surface_names.size(); ++k)
    if (r.surface_names[k] == name) return int(k);
  return -1;
}

TEST(Ambient, OpenBoxSendsTheLidsShareToTheSurroundings) {
  ComputeReport rep;
  const ViewFactorResult r = run(cube(false, false, 2), &rep);
  EXPECT_FALSE(rep.enclosure);
  ASSERT_EQ(r.ambient_view_factors.size(), r.patch_area.size());
  ASSERT_EQ(r.surface_ambient_view_factors.size(), r.surface_names.size());
  for (size_t k = 0; k < r.surface_names.size(); ++k) {
    // The floor sees the missing lid as the opposite square, each wall as an adjacent one.
    const double lid = r.surface_names[k] == "floor" ? kOpposite : kAdjacent;
    EXPECT_NEAR(r.surface_ambient_view_factors[k], lid, 1e-6) << r.surface_names[k];
    // Per patch: 1 − Σ_j F_ij, positive, and area-weighted to the surface value.
    double sa = 0, area = 0;
    for (int64_t i = r.first_patch[k]; i < r.first_patch[k] + r.patch_count[k]; ++i) {
      EXPECT_GT(r.ambient_view_factors[i], 0.05);
      EXPECT_NEAR(r.ambient_view_factors[i], 1.0 - r.view_factors.row(i).sum(), 1e-15);
      sa += r.patch_area[i] * r.ambient_view_factors[i], area += r.patch_area[i];
    }
    EXPECT_NEAR(sa / area, r.surface_ambient_view_factors[k], 1e-14);
  }
  // Open, and every surface sees the opening: all five are named, and no
  // orientation warning (nothing is flipped).
  EXPECT_EQ(rep.open_surfaces.size(), 5u);
  EXPECT_TRUE(rep.sees_nothing.empty());
  // Not scaled, so the raw residual is the final one; the worst patch misses
  // at least what its whole wall misses.
  EXPECT_EQ(r.raw_max_closure_error, r.max_closure_error);
  EXPECT_GT(r.raw_max_closure_error, kAdjacent - 1e-6);
  EXPECT_EQ(r.closure_iterations, 0);
}

TEST(Ambient, RoundOffOnlyIsClampedToZero) {
  RowMatrix F(3, 3);
  F << 0.5, 0.5 + 5e-13, 0,  // sums to 1 + 5e-13: round-off
      0.5, 0.5 + 1e-9, 0,    // sums above 1 by 1e-9: kept visible
      0.25, 0, 0;
  const std::vector<double> a = ambient_factors(F);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_NEAR(a[1], -1e-9, 1e-15);
  EXPECT_EQ(a[2], 0.75);
  const std::vector<double> s = surface_ambient_factors(a, {1.0, 1.0, 2.0}, {0, 2}, {2, 1});
  EXPECT_NEAR(s[0], -0.5e-9, 1e-15);
  EXPECT_EQ(s[1], 0.75);
}

TEST(EnclosureDecision, ClosedCubeIsClosed) {
  ComputeReport rep;
  const ViewFactorResult r = run(cube(true, false, 2), &rep);
  EXPECT_TRUE(rep.enclosure);
  EXPECT_EQ(r.enclosure, 1);
  EXPECT_TRUE(rep.open_surfaces.empty());
  EXPECT_TRUE(rep.far_from_closed.empty());
  EXPECT_TRUE(rep.sees_nothing.empty());
  EXPECT_LT(r.raw_max_closure_error, 1e-5);
  EXPECT_GT(r.closure_iterations, 0);
  for (double a : r.ambient_view_factors) EXPECT_LE(std::abs(a), 1e-12);
  // Surface factors against the exact ones.
  const int floor = surface_index(r, "floor");
  EXPECT_NEAR(r.surface_view_factors(floor, surface_index(r, "lid")), kOpposite, 1e-6);
  EXPECT_NEAR(r.surface_view_factors(floor, surface_index(r, "wall_x0")), kAdjacent, 1e-6);
}

TEST(EnclosureDecision, FlippedFaceIsNamed) {
  ComputeReport rep;
  const ViewFactorResult r = run(cube(true, true, 1), &rep);
  EXPECT_FALSE(rep.enclosure);
  ASSERT_EQ(rep.sees_nothing.size(), 1u);
  EXPECT_EQ(rep.sees_nothing[0], "wall_x1");
  ASSERT_FALSE(rep.far_from_closed.empty());
  EXPECT_EQ(rep.far_from_closed[0].first, "wall_x1");
  EXPECT_NEAR(rep.far_from_closed[0].second, 1.0, 1e-12);
  ASSERT_FALSE(rep.open_surfaces.empty());
  EXPECT_EQ(rep.open_surfaces[0], "wall_x1");
  EXPECT_NEAR(r.surface_ambient_view_factors[surface_index(r, "wall_x1")], 1.0, 1e-12);
}

// ---------------------------------------------------------------------------
// Closure scaling on a perturbed exact matrix: a closed cube, one patch per
// face (unit areas, so S = F), faces ordered floor, lid, x0, x1, y0, y1.

RowMatrix exact_cube() {
  RowMatrix S(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) S(i, j) = i == j ? 0.0 : (i / 2 == j / 2 ? kOpposite : kAdjacent);
  return S;
}

bool adjacent(int i, int j) { return i != j && i / 2 != j / 2; }

// S_ij (1 + noise_ij) with symmetric Gaussian relative noise, plus a planted
// relative bias on the edge-adjacent pairs.
RowMatrix perturbed(const RowMatrix& S, double sigma, double bias, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  RowMatrix P = S;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      const double f = 1.0 + sigma * g(rng) + (adjacent(i, j) ? bias : 0.0);
      P(i, j) = P(j, i) = S(i, j) * f;
    }
  return P;
}

void expect_guarantees(const RowMatrix& before, const RowMatrix& after, const ClosureScaling& c) {
  EXPECT_TRUE(c.converged);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(after.row(i).sum(), 1.0, 1e-12) << "row " << i;
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(after(i, j), after(j, i)) << i << ", " << j;
      EXPECT_GE(after(i, j), 0.0);
      if (before(i, j) == 0) EXPECT_EQ(after(i, j), 0.0) << "structural zero " << i << ", " << j;
      if (before(i, j) != 0) EXPECT_GT(after(i, j), 0.0);
    }
  }
  double change = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (before(i, j) != 0) change = std::max(change, std::abs(after(i, j) / before(i, j) - 1));
  EXPECT_NEAR(c.max_relative_change, change, 1e-12);
}

TEST(ClosureScaling, KeepsEveryGuaranteeAndReducesUnbiasedNoise) {
  const RowMatrix exact = exact_cube();
  const std::vector<double> area(6, 1.0);
  for (double sigma : {1e-3, 1e-2}) {
    double err_before = 0, err_after = 0;
    const int seeds = 20;
    for (int seed = 1; seed <= seeds; ++seed) {
      const RowMatrix before = perturbed(exact, sigma, 0.0, seed);
      RowMatrix after = before;
      const ClosureScaling c = scale_to_closure(after, area);
      expect_guarantees(before, after, c);
      err_before += (before - exact).norm();
      err_after += (after - exact).norm();
    }
    // Scaling projects onto the closed matrices: on average it must help.
    EXPECT_LT(err_after, 0.9 * err_before) << "sigma " << sigma;
  }
}

TEST(ClosureScaling, PlantedBiasKeepsTheGuarantees) {
  const RowMatrix exact = exact_cube();
  const std::vector<double> area(6, 1.0);
  for (double bias : {1e-3, 1e-2}) {
    const RowMatrix before = perturbed(exact, 1e-3, bias, 7);
    RowMatrix after = before;
    const ClosureScaling c = scale_to_closure(after, area);
    expect_guarantees(before, after, c);
    // A uniform bias on the adjacent pairs shows up as a change of that order.
    EXPECT_GT(c.max_relative_change, 0.3 * bias);
  }
}

TEST(ClosureScaling, StructuralZerosStayZero) {
  // The exact cube with the floor split into two coplanar halves (area 1/2
  // each), which do not see each other: a structural zero between them. Each
  // half gets half the floor's exchange areas (not the physical split, but a
  // symmetric matrix whose rows sum exactly to the areas), then noise.
  RowMatrix S = RowMatrix::Zero(7, 7);
  const RowMatrix c = exact_cube();
  for (int i = 1; i < 6; ++i)
    for (int j = 1; j < 6; ++j) S(i + 1, j + 1) = c(i, j);
  for (int j = 1; j < 6; ++j) S(0, j + 1) = S(1, j + 1) = S(j + 1, 0) = S(j + 1, 1) = c(0, j) / 2;
  const std::vector<double> area = {0.5, 0.5, 1, 1, 1, 1, 1};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e-2, 1e-2);
  for (int i = 0; i < 7; ++i)
    for (int j = i + 1; j < 7; ++j) S(i, j) = S(j, i) = S(i, j) * (1 + u(rng));
  const ClosureScaling res = scale_to_closure(S, area);
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(S(0, 1), 0.0);
  EXPECT_EQ(S(1, 0), 0.0);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(S(i, i), 0.0);
    EXPECT_NEAR(S.row(i).sum() / area[i], 1.0, 1e-12);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(S(i, j), S(j, i));
  }
}

}  // namespace
}  // namespace vfs
