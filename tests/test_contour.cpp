// The contour (Stokes) form of the point-to-region view factor against
// closed forms: a rectangle seen from above, patches inside a sphere (where
// the kernel is constant), a cylinder's wall seen from a point of its base
// next to the rim, and a disk and an annulus from a parallel element.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/cone.h"
#include "geometry/disk.h"
#include "geometry/frame.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/contour_view.h"
#include "solver/gauss_legendre.h"

namespace vfs {
namespace {

constexpr double kPi = std::numbers::pi;

// Element parallel to a rectangle a × b, above one of its corners at height h.
double corner_rectangle(double a, double b, double h) {
  const double A = a / h, B = b / h;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * kPi);
}

TEST(ContourView, RectangleSeenFromAbove) {
  const Rectangle sq({-1, -0.5, 0}, {3, 0, 0}, {0, 2, 0});
  const Region q = make_region(sq, 1.0, sq.domain());
  int64_t evals = 0;
  for (double h : {0.7, 1e-3}) {
    const double exact = corner_rectangle(1, 0.5, h) + corner_rectangle(2, 0.5, h) +
                         corner_rectangle(2, 1.5, h) + corner_rectangle(1, 1.5, h);
    const double w = 0.3;
    EXPECT_NEAR(point_to_region_contour({0, 0, h}, {0, 0, -w}, q, false, 1e-14, evals), w * exact,
                1e-13);
  }
  // Next to an edge (1e-6 away, 1e-6 above): the peak must be found.
  const double h = 1e-6;
  const double exact = corner_rectangle(1e-6, 0.5, h) + corner_rectangle(3 - 1e-6, 0.5, h) +
                       corner_rectangle(3 - 1e-6, 1.5, h) + corner_rectangle(1e-6, 1.5, h);
  EXPECT_NEAR(point_to_region_contour({-1 + 1e-6, 0, h}, {0, 0, -1}, q, false, 1e-13, evals),
              exact, 1e-11);
}

TEST(ContourView, InsideASphereEveryPatchGetsItsAreaShare) {
  // Inside a sphere the kernel is 1/(4πR²) everywhere: F(p → Q) = A_Q / (4πR²),
  // for p off the patch, next to it, and on it (the self-view).
  const double R = 1.7;
  const Sphere s({0.1, -0.2, 0.3}, make_frame({0, 0, 1}, std::nullopt), R, 0, kPi, 0, 2 * kPi);
  const double sign = -1;  // flipped: the inside radiates
  const ParamBox box{0.6, 1.1, 0.5, 1.9};
  const Region q = make_region(s, sign, box);
  // Exact patch area: R² (cos θ0 − cos θ1) Δφ.
  const double share = R * R * (std::cos(box.u0) - std::cos(box.u1)) * box.dv() / (4 * kPi * R * R);
  int64_t evals = 0;
  const struct { double th, ph; bool on; } points[] = {
      {2.5, 4.0, false}, {1.1 + 1e-5, 1.0, false}, {0.6 - 1e-5, 0.5 - 1e-5, false},
      {0.8, 1.2, true},  {0.6 + 1e-5, 1.0, true},  {0.05, 3.0, false}};
  for (const auto& pt : points) {
    const Vec3 p = s.eval(pt.th, pt.ph).x;
    const Vec3 inward = -(p - Vec3(0.1, -0.2, 0.3)).normalized();
    EXPECT_NEAR(point_to_region_contour(p, inward, q, pt.on, 1e-13, evals), share, 1e-12)
        << "theta " << pt.th << " phi " << pt.ph;
  }
  // A cap through the pole (a collapsed edge) seen from its own point.
  const Region cap = make_region(s, sign, {0, 0.9, 0, 2 * kPi});
  const double cap_share = (1 - std::cos(0.9)) / 2;
  const Vec3 p = s.eval(0.4, 2.0).x;
  EXPECT_NEAR(point_to_region_contour(p, -(p - Vec3(0.1, -0.2, 0.3)).normalized(), cap, true, 1e-13,
                                      evals),
              cap_share, 1e-12);
}

TEST(ContourView, CylinderWallFromItsBaseNextToTheRim) {
  // A point of the base disk sees the wall and the top disk only: the wall's
  // share is 1 − F(p → top), the latter by plain polar quadrature (smooth).
  const double R = 1, H = 2;
  const Frame f = make_frame({0, 0, 1}, std::nullopt);
  const Cone wall({0, 0, 0}, f, H, R, R, 0, 2 * kPi);
  const Region q = make_region(wall, wall.orientation() * -1.0, wall.domain());  // inside
  const auto to_top = [&](const Vec3& p) {
    const GaussRule& g = gauss_legendre(64);
    double s = 0;
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) {
        const double rho = R * g.x[i], phi = 2 * kPi * g.x[j];
        const Vec3 r = Vec3(rho * std::cos(phi), rho * std::sin(phi), H) - p;
        s += g.w[i] * g.w[j] * rho * r.z() * r.z() / (kPi * r.squaredNorm() * r.squaredNorm());
      }
    return s * R * 2 * kPi;
  };
  int64_t evals = 0;
  for (double x : {0.0, 0.5, 1 - 1e-4, 1 - 1e-6}) {
    const Vec3 p(x * std::cos(0.3), x * std::sin(0.3), 0);
    // Round-off grows like ε R / (distance to the rim).
    const double allowed = x > 1 - 1e-5 ? 1e-10 : 1e-12;
    EXPECT_NEAR(point_to_region_contour(p, {0, 0, 1}, q, false, 1e-13, evals), 1 - to_top(p), allowed)
        << "x " << x;
  }
}

// Element parallel to a coaxial disk of radius R, at distance r from its
// axis and height z (Howell's catalogue), written with the distances to the
// rim so that it keeps its digits next to it.
double element_to_parallel_disk(double R, double r, double z) {
  const double near = (r - R) * (r - R) + z * z, far = (r + R) * (r + R) + z * z;
  return 0.5 * (1 - (z * z + (r - R) * (r + R)) / std::sqrt(near * far));
}

TEST(ContourView, DiskAndAnnulusFromAParallelElement) {
  // Every edge an arc (the seams cancel): the closed-form arcs, on the axis,
  // off it, and 1e-6 from the rim inside and outside.
  const Frame f = make_frame({0.48, -0.096, 0.872}, Vec3(0.36, 0.928, -0.096));
  const Vec3 c(0.3, -0.7, 1.1);
  const Disk disk(c, f, 1, 0, 0, 2 * kPi), annulus(c, f, 1, 0.5, 0, 2 * kPi);
  int64_t evals = 0;
  for (double r : {0.0, 0.3, 1 - 1e-6, 1 + 1e-6, 2.0})
    for (double z : {1e-6, 0.5, 2.0}) {
      const Vec3 p = c + r * (std::cos(0.7) * f.e1 + std::sin(0.7) * f.e2) + z * f.axis;
      const Vec3 m = -f.axis;
      const double full = element_to_parallel_disk(1, r, z);
      // Round-off grows like ε R / (distance to the rim).
      const double allowed = std::abs(r - 1) < 1e-5 && z < 1e-5 ? 1e-9 : 1e-13;
      EXPECT_NEAR(point_to_region_contour(p, m, make_region(disk, 1.0, disk.domain()), false, 1e-14, evals),
                  full, allowed) << "r " << r << " z " << z;
      EXPECT_NEAR(point_to_region_contour(p, m, make_region(annulus, 1.0, annulus.domain()), false, 1e-14, evals),
                  full - element_to_parallel_disk(0.5, r, z), allowed) << "r " << r << " z " << z;
    }
}

}  // namespace
}  // namespace vfs

namespace vfs {
namespace {

// Patch-level exactness inside a sphere: on any grid every F_ij, the
// self-views F_ii and the pole patches included, is A_j / (4πR²).
TEST(SphereInterior, EveryPatchPairGetsTheAreaShare) {
  const Scene scene = parse_scene(R"(
surfaces:
  - name: inside
    type: sphere
    center: [0.3, -1, 2]
    radius: 1.5
    flip: true
    patches: [3, 5]
)",
                                  "sphere.yaml");
  for (double tol : {1e-6, 1e-9}) {
    ComputeOptions opt;
    opt.solver = scene.solver;
    opt.solver.tolerance = tol;
    opt.solver.enforce = Enforce::none;
    const ViewFactorResult r = compute_view_factors(scene, opt);
    const double R = 1.5;
    const int n = int(r.patch_area.size());
    ASSERT_EQ(n, 15);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double exact = r.patch_area[j] / (4 * kPi * R * R);
        EXPECT_NEAR(r.view_factors(i, j), exact, tol) << i << " -> " << j << " at " << tol;
        EXPECT_GE(r.error_estimates(i, j), std::abs(r.view_factors(i, j) - exact)) << i << " -> " << j;
      }
  }
}

// A closed cube of n × n patches per face: raw rows (no enforcement) sum to
// 1 within n² · tol.
TEST(CubeInterior, RawRowsSumToOne) {
  // The validated cube of the shared cases, its grids raised to 4 × 4.
  Scene scene = load_scene(std::string(VFSOLVE_VALIDATION_DIR) + "/cases/derived_cube_3x3.yaml");
  for (Surface& f : scene.surfaces) f.nu = f.nv = 4;
  ComputeOptions opt;
  opt.solver = scene.solver;
  opt.solver.tolerance = 1e-8;
  opt.solver.enforce = Enforce::none;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  ASSERT_EQ(r.patch_area.size(), 96u);
  for (int i = 0; i < 96; ++i) EXPECT_NEAR(r.view_factors.row(i).sum(), 1.0, 16 * 1e-8) << i;
}

}  // namespace
}  // namespace vfs
