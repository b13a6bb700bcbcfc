// Obstruction by third surfaces: the shapes' shadow-ray tests, the pair
// classes, and obstructed view factors against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <tuple>
#include <utility>

#include "bench/closed_forms.h"
#include "geometry/cone.h"
#include "geometry/disk.h"
#include "geometry/frame.h"
#include "geometry/quad.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle.h"
#include "io/scene.h"
#include "solver/blocked_cylinder_view.h"
#include "solver/blocked_polygon_view.h"
#include "solver/blocked_region_view.h"
#include "solver/contour_view.h"
#include "solver/compute.h"
#include "solver/obstructed_pair.h"
#include "solver/patches.h"
#include "solver/visibility.h"
#include "tests/inward_cube.h"
#include "validation/suite.h"

namespace vfs {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------ shadow rays

TEST(ShadowRay, PlanarShapesBlockOnlyInside) {
  const Rectangle r(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  EXPECT_TRUE(r.blocks_segment(Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1)));
  EXPECT_FALSE(r.blocks_segment(Vec3(1.5, 0.5, -1), Vec3(1.5, 0.5, 1)));
  EXPECT_FALSE(r.blocks_segment(Vec3(0.5, 0.5, 0), Vec3(0.5, 0.5, 1)));  // starts on it
  EXPECT_FALSE(r.blocks_segment(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 1)));
  const Triangle t(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  EXPECT_TRUE(t.blocks_segment(Vec3(0.2, 0.2, 1), Vec3(0.2, 0.2, -1)));
  EXPECT_FALSE(t.blocks_segment(Vec3(0.6, 0.6, 1), Vec3(0.6, 0.6, -1)));
  const Frame f = make_frame(Vec3(0, 0, 1), std::nullopt);
  const Disk annulus(Vec3(0, 0, 0), f, 1.0, 0.5, 0.0, 2 * kPi);
  EXPECT_TRUE(annulus.blocks_segment(Vec3(0.7, 0, 1), Vec3(0.7, 0, -1)));
  EXPECT_FALSE(annulus.blocks_segment(Vec3(0.2, 0, 1), Vec3(0.2, 0, -1)));  // the hole
  const Quad twisted({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 1), Vec3(0, 1, 0)});
  // Its centre x(1/2, 1/2) = (0.5, 0.5, 0.25).
  EXPECT_TRUE(twisted.blocks_segment(Vec3(0.5, 0.5, 0.2), Vec3(0.5, 0.5, 0.3)));
  EXPECT_FALSE(twisted.blocks_segment(Vec3(0.5, 0.5, 0.3), Vec3(0.5, 0.5, 1)));
}

TEST(ShadowRay, CurvedShapesAreExactNotFaceted) {
  const Frame f = make_frame(Vec3(0, 0, 1), std::nullopt);
  const Sphere ball(Vec3(0, 0, 0), f, 1.0, 0.0, kPi, 0.0, 2 * kPi);
  // A ray grazing at 1 − 1e-9 from the centre hits; at 1 + 1e-9 it misses.
  EXPECT_TRUE(ball.blocks_segment(Vec3(-2, 1 - 1e-9, 0), Vec3(2, 1 - 1e-9, 0)));
  EXPECT_FALSE(ball.blocks_segment(Vec3(-2, 1 + 1e-9, 0), Vec3(2, 1 + 1e-9, 0)));
  const Sphere upper(Vec3(0, 0, 0), f, 1.0, 0.0, 0.5 * kPi, 0.0, 2 * kPi);  // a dome
  EXPECT_TRUE(upper.blocks_segment(Vec3(0, 0, 0), Vec3(0, 0, 2)));
  EXPECT_FALSE(upper.blocks_segment(Vec3(0, 0, 0), Vec3(0, 0, -2)));
  const Cone cyl(Vec3(0, 0, 0), f, 2.0, 1.0, 1.0, 0.0, 2 * kPi);
  EXPECT_TRUE(cyl.blocks_segment(Vec3(0, 0, 1), Vec3(3, 0, 1)));
  EXPECT_FALSE(cyl.blocks_segment(Vec3(0, 0, 3), Vec3(3, 0, 3)));  // above its top
  const Cone cone(Vec3(0, 0, 0), f, 1.0, 1.0, 0.0, 0.0, kPi);      // half a cone, y ≥ 0
  EXPECT_TRUE(cone.blocks_segment(Vec3(0, 0, 0.5), Vec3(0, 2, 0.5)));
  EXPECT_FALSE(cone.blocks_segment(Vec3(0, 0, 0.5), Vec3(0, -2, 0.5)));
}

// ------------------------------------------------------- facing squares

std::string squares_with_plate(const std::string& plate_origin, const std::string& extent) {
  return R"(
surfaces:
  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: upper, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]}
  - {name: plate, type: rectangle, origin: )" +
         plate_origin + ", u: [" + extent + ", 0, 0], v: [0, " + extent + ", 0], role: blocker}\n";
}

ViewFactorResult run(const std::string& text, Obstruction o = Obstruction::automatic, int threads = 0,
                     double tolerance = 1e-6) {
  ComputeOptions opt;
  opt.solver.tolerance = tolerance;
  opt.solver.enforce = Enforce::none;
  opt.solver.obstruction = o;
  opt.threads = threads;
  return compute_view_factors(parse_scene(text, "test.yaml"), opt);
}

TEST(Obstruction, FacingSquaresWithACentredPlate) {
  const ViewFactorResult r = run(squares_with_plate("[0.25, 0.25, 0.5]", "0.5"));
  EXPECT_NEAR(r.surface_view_factors(0, 1), 0.0995062945989848, 1e-6);
  EXPECT_EQ(r.pairs_partly_obstructed, 1);
  const ViewFactorResult off = run(squares_with_plate("[0.25, 0.25, 0.5]", "0.5"), Obstruction::off);
  EXPECT_NEAR(off.surface_view_factors(0, 1), 0.19982489569838738, 1e-6);  // no plate
  EXPECT_EQ(off.shadow_rays, 0);
}

TEST(Obstruction, FacingSquaresWithACornerPlate) {
  const ViewFactorResult r = run(squares_with_plate("[0, 0, 0.5]", "0.5"));
  EXPECT_NEAR(r.surface_view_factors(0, 1), 0.149868671773791, 1e-6);
  EXPECT_NEAR(r.surface_view_factors(1, 0), 0.149868671773791, 1e-6);
}

TEST(Obstruction, APlateCoveringTheShaftHidesThePairWithoutRays) {
  const ViewFactorResult r = run(squares_with_plate("[-1, -1, 0.5]", "3"));
  EXPECT_EQ(r.pairs_hidden, 1);
  EXPECT_EQ(r.shadow_rays, 0);
  EXPECT_EQ(r.view_factors(0, 1), 0.0);
}

TEST(Obstruction, ConvexEnclosureCastsNoRayInAuto) {
  const ViewFactorResult r = run("\nsurfaces:" + testing::inward_cube_faces(", patches: [2, 2]"));
  EXPECT_EQ(r.obstruction_computed, 0);
  EXPECT_EQ(r.shadow_rays, 0);
}

// A closed unit cube, one patch a face, a horizontal plate at its
// centre radiating from both sides: rows still sum to 1, obstructed factors
// never exceed unobstructed ones, and any thread count gives the same bits.
std::string cube_with_plate() {
  return "\nsurfaces:" + testing::inward_cube_faces() + R"(  - {name: plate_up, type: rectangle, origin: [0.25, 0.25, 0.5], u: [0.5, 0, 0], v: [0, 0.5, 0]}
  - {name: plate_down, type: rectangle, origin: [0.25, 0.25, 0.5], u: [0, 0.5, 0], v: [0.5, 0, 0]}
)";
}

TEST(Obstruction, CubeWithPlateClosesAndNeverExceedsUnobstructed) {
  // The walls' patches straddle the plate's plane: the outer side is cut
  // along the kink lines (obstructed_pair.cpp), so 1e-6 is cheap.
  const ViewFactorResult on = run(cube_with_plate(), Obstruction::automatic, 1, 1e-6);
  const ViewFactorResult off = run(cube_with_plate(), Obstruction::off, 1, 1e-6);
  ASSERT_EQ(on.obstruction_computed, 1);
  EXPECT_GT(on.pairs_partly_obstructed, 0);
  const int n = int(on.view_factors.rows());
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(on.view_factors.row(i).sum(), 1.0, 1e-6) << "row " << i;
    for (int j = 0; j < n; ++j) EXPECT_LE(on.view_factors(i, j), off.view_factors(i, j) + 1e-12);
  }
  const ViewFactorResult two = run(cube_with_plate(), Obstruction::automatic, 2, 1e-6);
  EXPECT_EQ(0, std::memcmp(on.view_factors.data(), two.view_factors.data(), sizeof(double) * n * n));
  EXPECT_EQ(on.shadow_rays, two.shadow_rays);
}

// The benchmark's scene (bench/obstruction_bench.cpp) at 4 × 4 patches a
// face, 2 × 2 on each side of the plate, at 1e-6: raw rows sum to 1, and
// the patch pairs nothing can obstruct match the rectangle closed forms
// (bench/closed_forms.h, view-factor algebra): plate_up → ceiling and
// plate_down → floor (parallel, gap 0.5), plate_up → upper half of the wall
// x = 1 (perpendicular, apart). Every patch is a square: extents from
// centroid and area.
TEST(Obstruction, PlateBenchmarkSceneMatchesRectangleClosedForms) {
  std::string text = cube_with_plate();
  for (const char* face : {"z0", "z1", "x0", "x1", "y0", "y1"}) {
    const std::string key = std::string("name: ") + face + ",";
    const size_t at = text.find(key), end = text.find('}', at);
    text.insert(end, ", patches: [4, 4]");
  }
  for (const char* side : {"plate_up", "plate_down"}) {
    const size_t at = text.find(side), end = text.find('}', at);
    text.insert(end, ", patches: [2, 2]");
  }
  const ViewFactorResult r = run(text, Obstruction::automatic, 2, 1e-6);
  ASSERT_EQ(r.view_factors.rows(), 6 * 16 + 2 * 4);
  EXPECT_GT(r.pairs_partly_obstructed, 0);
  EXPECT_GT(r.pairs_hidden, 0);
  for (int i = 0; i < r.view_factors.rows(); ++i) EXPECT_NEAR(r.view_factors.row(i).sum(), 1.0, 1e-6) << i;
  auto c = [&](int i, int axis) { return (long double)r.patch_centroid(i, axis); };
  auto h = [&](int i) { return 0.5L * std::sqrt((long double)r.patch_area[i]); };
  const int z0 = 0, z1 = 16, x1 = 48, up = 96, down = 100;
  int checked = 0;
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 16; ++l) {
      for (auto [i, j] : {std::pair{up + k, z1 + l}, std::pair{down + k, z0 + l}}) {
        const long double s = bench::parallel_exchange(c(i, 0) - h(i), c(i, 0) + h(i), c(i, 1) - h(i),
                                                       c(i, 1) + h(i), c(j, 0) - h(j), c(j, 0) + h(j),
                                                       c(j, 1) - h(j), c(j, 1) + h(j), 0.5L);
        EXPECT_NEAR(r.view_factors(i, j), double(s / (long double)r.patch_area[i]), 1e-6) << i << " " << j;
        ++checked;
      }
      const int i = up + k, j = x1 + l;
      if (c(j, 2) < 0.5L) continue;
      // Wall x = 1 as the plane X = 1 − x = 0, height Z = z − 0.5 over the plate.
      const long double s = bench::perpendicular_exchange(1 - c(i, 0) - h(i), 1 - c(i, 0) + h(i), c(i, 1) - h(i),
                                                          c(i, 1) + h(i), c(j, 1) - h(j), c(j, 1) + h(j),
                                                          c(j, 2) - h(j) - 0.5L, c(j, 2) + h(j) - 0.5L);
      EXPECT_NEAR(r.view_factors(i, j), double(s / (long double)r.patch_area[i]), 1e-6) << i << " " << j;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * 16 * 2 + 4 * 8);
}

// The exact hidden view behind a ball (blocked_polygon_view.h), where the
// ball's cone crosses the pyramid walls: over targets that tile a square
// whose pyramid holds the whole cone, the hidden parts add up to the whole
// sphere's closed form F(p → sphere) = R² m̂·(c − p)/|c − p|³.
TEST(BlockedView, BallHiddenPartsOfATilingAddUpToTheWholeSphere) {
  const Vec3 p(0, 0, 0), m = Vec3(0.1, 0.2, 1.0).normalized() * 2.0;
  for (const auto& [c, R, sx, sy] : {std::tuple{Vec3(0.2, -0.1, 1.0), 0.4, 0.0, 0.0},
                                     std::tuple{Vec3(0.2, -0.1, 1.0), 0.4, 0.15, -0.05},
                                     std::tuple{Vec3(-0.5, 0.7, 1.4), 0.3, -0.5, 0.9}}) {
    const double exact = R * R * m.dot(c - p) / std::pow((c - p).norm(), 3);
    double sum = 0;
    // The square [−3, 3]² at z = 2, facing down, cut at x = sx and y = sy.
    for (auto [x0, x1] : {std::pair{-3.0, sx}, std::pair{sx, 3.0}})
      for (auto [y0, y1] : {std::pair{-3.0, sy}, std::pair{sy, 3.0}}) {
        ConvexOutline t;
        t.v = {Vec3(x0, y0, 2), Vec3(x0, y1, 2), Vec3(x1, y1, 2), Vec3(x1, y0, 2)};
        t.normal = Vec3(0, 0, -1);
        double v = -1;
        ASSERT_TRUE(ball_hidden_view_of_polygon(p, m, t, c, R, v));
        EXPECT_GE(v, 0.0);
        sum += v;
      }
    EXPECT_NEAR(sum, exact, 1e-13 * exact) << c.transpose();
  }
  // The ball beyond the target's plane: not for this formula.
  ConvexOutline t;
  t.v = {Vec3(-1, -1, 2), Vec3(-1, 1, 2), Vec3(1, 1, 2), Vec3(1, -1, 2)};
  t.normal = Vec3(0, 0, -1);
  double v = -1;
  EXPECT_FALSE(ball_hidden_view_of_polygon(p, m, t, Vec3(0, 0, 2.5), 0.4, v));
}

// Brute force in direction space, written apart from the formula: polar
// coordinates (β, φ) about the ball's cone axis, on each radial line the
// directions that reach the target (ray–plane hit inside the polygon, in
// front of p's tangent plane) found by sampling and bisection, ∫ (m·d) sin β
// dβ over them in closed form, and φ by adaptive Gauss.
long double ball_view_brute(const Vec3& p, const Vec3& m, const ConvexOutline& t, const Vec3& c, double R) {
  const Vec3 a = (c - p).normalized(), f1 = a.unitOrthogonal(), f2 = a.cross(f1);
  const double alpha = std::asin(R / (c - p).norm());
  auto reaches = [&](const Vec3& d) {
    if (m.dot(d) <= 0) return false;
    const double den = t.normal.dot(d);
    if (!(den < 0)) return false;  // the front faces −d
    const Vec3 x = p + d * (t.normal.dot(t.v[0] - p) / den);
    for (size_t k = 0; k < t.v.size(); ++k) {
      const Vec3& u = t.v[k];
      const Vec3& w = t.v[(k + 1) % t.v.size()];
      if ((w - u).cross(x - u).dot(t.normal) < 0) return false;  // counter-clockwise about the normal
    }
    return true;
  };
  const int ns = 128;
  auto radial = [&](double phi) {
    const Vec3 e = std::cos(phi) * f1 + std::sin(phi) * f2;
    auto d_at = [&](double b) { return Vec3(std::cos(b) * a + std::sin(b) * e); };
    const long double ma = m.dot(a), me = m.dot(e);
    auto prim = [&](long double b) {  // ∫_0^b (ma cos β + me sin β) sin β dβ
      return ma * std::sin(b) * std::sin(b) / 2 + me * (b / 2 - std::sin(2 * b) / 4);
    };
    long double line = 0;
    double prev = 0, start = 0;
    bool in = reaches(d_at(0));
    for (int k = 1; k <= ns; ++k) {
      const double b = alpha * k / ns;
      const bool now = reaches(d_at(b));
      if (now != in) {
        double lo = prev, hi = b;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (reaches(d_at(mid)) == in ? lo : hi) = mid;
        }
        if (in) line += prim(lo) - prim(start);
        else start = lo;
        in = now;
      }
      prev = b;
    }
    if (in) line += prim(alpha) - prim(start);
    return line;
  };
  // φ adaptively: 3- against 5-point Gauss, halved until they agree (the
  // radial integral has kinks where a wall meets the rim or at corners).
  auto gauss = [&](double lo, double hi, int n) {
    static const double x3[3] = {-0.774596669241483, 0, 0.774596669241483}, w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    static const double x5[5] = {-0.906179845938664, -0.538469310105683, 0, 0.538469310105683, 0.906179845938664};
    static const double w5[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889, 0.478628670499366,
                                 0.236926885056189};
    long double sum = 0;
    for (int i = 0; i < n; ++i)
      sum += (n == 3 ? w3[i] : w5[i]) * radial(0.5 * (lo + hi) + 0.5 * (hi - lo) * (n == 3 ? x3[i] : x5[i]));
    return sum * 0.5L * (hi - lo);
  };
  auto adapt = [&](auto&& self, double lo, double hi, int depth) -> long double {
    const long double c = gauss(lo, hi, 3), f = gauss(lo, hi, 5);
    if (std::abs(double(f - c)) < 1e-14 || depth > 40) return f;
    const double mid = 0.5 * (lo + hi);
    return self(self, lo, mid, depth + 1) + self(self, mid, hi, depth + 1);
  };
  long double total = 0;
  for (int k = 0; k < 256; ++k) total += adapt(adapt, 2 * std::numbers::pi * k / 256, 2 * std::numbers::pi * (k + 1) / 256, 0);
  return total / std::numbers::pi;
}

TEST(BlockedView, BallHiddenViewMatchesDirectionSpaceBruteForce) {
  // The cone crossing one or two walls, a corner inside it, the tangent
  // plane cutting it, a target wholly inside the cone; the axis always
  // meets the target (else a radial line may cross P in a chord too short
  // for the sampling: the tiling test above covers that).
  const Vec3 p(0, 0, 0);
  struct Case {
    Vec3 m, c;
    double R, x0, x1, y0, y1;
  };
  for (const Case& k : {Case{Vec3(0.1, 0.2, 1.0), Vec3(0.2, -0.1, 1.0), 0.4, -3, 0.5, -3, -0.1},
                        Case{Vec3(0.1, 0.2, 1.0), Vec3(0.2, -0.1, 1.0), 0.4, 0.1, 3, -0.25, 3},
                        Case{Vec3(0.9, 0.0, 0.3), Vec3(0.6, 0.1, 0.9), 0.5, -1, 2, -1, 1},
                        Case{Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.0, 1.2), 0.6, -0.2, 0.3, -0.1, 0.25},
                        Case{Vec3(-0.3, 0.5, 0.2), Vec3(-0.5, 0.7, 1.4), 0.3, -1.2, -0.4, 0.2, 3}}) {
    ConvexOutline t;
    t.v = {Vec3(k.x0, k.y0, 2), Vec3(k.x0, k.y1, 2), Vec3(k.x1, k.y1, 2), Vec3(k.x1, k.y0, 2)};
    t.normal = Vec3(0, 0, -1);
    const Vec3 m = k.m.normalized();
    double v = -1;
    ASSERT_TRUE(ball_hidden_view_of_polygon(p, m, t, k.c, k.R, v));
    const double ref = double(ball_view_brute(p, m, t, k.c, k.R));
    EXPECT_GT(ref, 1e-3);
    EXPECT_NEAR(v, ref, 5e-9) << k.c.transpose();  // the brute force's own accuracy (≈ 2e-9)
  }
  // A target wholly inside the cone is hidden whole: the point-to-polygon
  // formula (DESIGN.md §1), written out here.
  ConvexOutline t;
  t.v = {Vec3(-0.2, -0.1, 2), Vec3(-0.2, 0.25, 2), Vec3(0.3, 0.25, 2), Vec3(0.3, -0.1, 2)};
  t.normal = Vec3(0, 0, -1);
  long double whole = 0;
  for (size_t k = 0; k < 4; ++k) {
    const Vec3 x = t.v[k] - p, y = t.v[(k + 1) % 4] - p, c = x.cross(y);
    whole += std::atan2(c.norm(), x.dot(y)) * c.z() / c.norm();
  }
  double v = -1;
  ASSERT_TRUE(ball_hidden_view_of_polygon(p, Vec3(0, 0, 1), t, Vec3(0, 0, 1.2), 0.6, v));
  EXPECT_NEAR(v, double(std::abs(whole) / (2 * std::numbers::pi)), 1e-15);
}

// ------------------------------------------- curved: concentric surfaces

// What the inner surface hides from the outer one's self-view, against
// closed forms: concentric spheres r/R = 1/2, F_oo = 1 − (r/R)² of an
// unobstructed 1, so (r/R)² = 1/4 is hidden; concentric cylinders (r = 1/2,
// R = 1, length 2): the unobstructed self-view of the outer is 2 − √2 (one
// minus both ends by the coaxial-disk formula), obstructed
// 0.328598251206169049 (validation/expected.json).
double hidden_self_factor(const std::string& scene_file) {
  const Scene scene = load_scene(default_validation_dir() + scene_file);
  const PatchLayout layout = make_patches(scene);
  const Occluders occ(scene);
  const Patch& outer = layout.patches[1];
  const ShaftResult shaft = occ.classify(outer.region, outer.surface, outer.region, outer.surface);
  EXPECT_EQ(shaft.kind, Shadowing::partial);
  RayCount count;
  const PairEstimate e =
      hidden_exchange(outer.region, outer.region, occ, shaft.candidates, 1e-7 * outer.area, count);
  EXPECT_FALSE(e.hard);
  return e.value / outer.area;
}

TEST(Obstruction, ConcentricSpheresHideAQuarter) {
  EXPECT_NEAR(hidden_self_factor("/cases/conc_spheres_outer_to_outer.yaml"), 0.25, 1e-6);
}

TEST(Obstruction, ConcentricCylindersHideTheirShare) {
  EXPECT_NEAR(hidden_self_factor("/cases/conc_cyl_outer_to_outer.yaml"),
              2.0 - std::sqrt(2.0) - 0.328598251206169049, 1e-6);
}

// The exact hidden view behind a coaxial cylinder (blocked_cylinder_view.h).
// conc_cyl_outer_to_outer: blocker r = 1/2 over z ∈ [0, 2], target the inside
// of R = 1 over the same range. From p = (1, 0, z) on the target the tangents
// to the blocker's circle meet at 2γ = 60° (sin γ = r/d), so the hidden arc
// subtends 120° and is centred opposite p: φ ∈ [120°, 240°] (frame e1 = x).
struct CoaxScene {
  Scene scene = load_scene(default_validation_dir() + "/cases/conc_cyl_outer_to_outer.yaml");
  PatchLayout layout = make_patches(scene);
  Occluders occ{scene};
  const Region& target = layout.patches[1].region;
  const Occluder& blocker = occ.items()[0];
  Region sub(double v0, double v1) const {
    ParamBox box = target.box;
    box.v0 = v0, box.v1 = v1;
    return make_region(*target.shape, target.sign, box);
  }
};

TEST(BlockedView, CoaxialCylinderHidesTheArcOfTheTangentWedge) {
  const CoaxScene s;
  ASSERT_TRUE(s.blocker.cylinder);
  CoaxialTarget t;
  ASSERT_TRUE(coaxial_cylinder_target(s.target, s.blocker.cyl, t));
  ASSERT_NEAR(t.e1.x(), 1.0, 1e-15);  // the arc below is in this frame
  const Vec3 p(1, 0, 0.7), m(-0.3, 0, 0);  // on the target, its inward normal
  const double third = 2 * kPi / 3;
  int64_t evals = 0;
  double v;
  // Wholly outside the hidden arc: nothing hidden.
  for (auto [v0, v1] : {std::pair{0.0, third - 1e-9}, std::pair{4 * kPi / 3 + 1e-9, 2 * kPi}}) {
    v = -1;
    ASSERT_TRUE(cylinder_hidden_view_of_coaxial(p, m, s.sub(v0, v1), t, s.blocker.cyl, 1e-15, evals, v));
    EXPECT_EQ(v, 0.0);
  }
  // Wholly inside it: all of the patch hidden, its unobstructed view.
  for (auto [v0, v1] : {std::pair{third, 4 * kPi / 3}, std::pair{2.5, 3.5}}) {
    const Region q = s.sub(v0, v1);
    ASSERT_TRUE(cylinder_hidden_view_of_coaxial(p, m, q, t, s.blocker.cyl, 1e-15, evals, v));
    EXPECT_NEAR(v, point_to_region_contour(p, m, q, false, 1e-15, evals), 1e-14);
  }
  // The arc's ends are where the shadow ray starts or stops hitting.
  for (double phi : {third, 4 * kPi / 3})
    for (double eps : {-1e-7, 1e-7}) {
      const Vec3 x(std::cos(phi + eps), std::sin(phi + eps), 1.3);
      const bool inside = phi == third ? eps > 0 : eps < 0;
      EXPECT_EQ(s.blocker.shape->blocks_segment(p, x), inside) << phi << " " << eps;
    }
  // p inside the blocker's circle or outside the slab: not for this formula.
  EXPECT_FALSE(cylinder_hidden_view_of_coaxial(Vec3(0.4, 0, 1), m, s.target, t, s.blocker.cyl, 1e-15, evals, v));
  EXPECT_FALSE(cylinder_hidden_view_of_coaxial(Vec3(0.9, 0, 2.1), m, s.target, t, s.blocker.cyl, 1e-15, evals, v));
}

// Against the transition-resolved integral (shadow rays, bisection): points
// on the target (self-view) and inside it with tilted normals, over the
// whole target and over a patch the arc's end crosses.
TEST(BlockedView, CoaxialCylinderAgreesWithTheSampledHiddenView) {
  const CoaxScene s;
  CoaxialTarget t;
  ASSERT_TRUE(coaxial_cylinder_target(s.target, s.blocker.cyl, t));
  int checked = 0;
  for (const Region& q : {s.target, s.sub(0.3, 2.4)})
    for (const auto& [p, m] : {std::pair{Vec3(std::cos(0.4), std::sin(0.4), 0.3), Vec3(-std::cos(0.4), -std::sin(0.4), 0)},
                               std::pair{Vec3(0.75, 0, 1.0), Vec3(-1, 0, 0)},
                               std::pair{Vec3(-0.2, 0.6, 0.0), Vec3(0, 0, 0.5)},
                               std::pair{Vec3(0.55, -0.4, 2.0), Vec3(0.1, 0.1, -1)}}) {
      int64_t evals = 0;
      double exact = -1;
      if (!cylinder_hidden_view_of_coaxial(p, m, q, t, s.blocker.cyl, 1e-14, evals, exact)) continue;
      RayCount count;
      const double sampled = blocked_view_of_region(p, m, q, s.occ, {0}, 24, count);
      EXPECT_NEAR(exact, sampled, 1e-9) << p.transpose();
      checked += exact > 1e-3;
    }
  EXPECT_GE(checked, 4);
}

TEST(Obstruction, SelfViewsAroundAnotherSurfaceCanBeBlocked) {
  EXPECT_FALSE(nothing_can_block(load_scene(default_validation_dir() +
                                            "/cases/conc_spheres_outer_to_outer.yaml")));
}

}  // namespace
}  // namespace vfs
