// Per-entry certification (issue 3): every entry's /error_estimates value at
// least its actual error, checked entry by entry against an independent
// reference (tests/sphere_patch_polygon_reference.h), where the validation
// suite checks only surface sums.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/sphere_in_cube_case.h"
#include "tests/sphere_patch_polygon_reference.h"

namespace vfs {
namespace {

using reference::LDv;
using LD = long double;

// validation/cases/sphere_to_cube_face.yaml with every grid × 2 (what
// `vfsolve validate --refine 2` runs): a ball of radius 0.5 at the centre of
// a cube of side 2, both rotated. The sphere's 2 × 2 patches see the six
// faces' 2 × 2 patches unobstructed (a ball point sees only its tangent
// half-space, the cube is convex); the faces see each other past the ball.
// At 1e-6 eight of these entries had errors of 2.8–6.0e-8 over estimates
// of 2.6–3.3e-8 (kinked outer cells whose two Gauss orders agreed falsely,
// solver/pair_integrator.cpp).
TEST(HardPairEntries, SphereInACubeTimesTwoEveryEntryWithinItsEstimate) {
  constexpr double kTol = 1e-6;
  constexpr int kGrid = 2;
  Scene scene = load_scene(std::string(VFSOLVE_SOURCE_DIR) + "/validation/cases/sphere_to_cube_face.yaml");
  for (Surface& s : scene.surfaces) s.nu *= kGrid, s.nv *= kGrid;
  ComputeOptions opt;
  opt.solver.tolerance = kTol;
  opt.solver.enforce = Enforce::none;  // the raw integration is what the estimate is for
  opt.threads = 1;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  ASSERT_EQ(r.patch_count.size(), 7u);

  // The case file's numbers (sphere first, then the faces in file order).
  namespace cube = reference::sphere_in_cube;
  const LD pi = std::numbers::pi_v<LD>, R = cube::kRadius;
  const LDv c = cube::kCenter, axis = cube::kAxis, ref = cube::kRef;
  ASSERT_LT(std::abs(reference::dot(ref, axis)), 1e-15L);
  const LDv e1 = ref, e2 = reference::cross(axis, e1);
  const auto& faces = cube::kFaces;
  const LD face_patch_area = 4.0L / (kGrid * kGrid);

  LD to_z0 = 0;  // F(sphere → z0), exactly 1/6: a check of the reference
  for (int64_t sp = 0; sp < r.patch_count[0]; ++sp) {
    // Patches u (θ) fastest: θ ∈ [0, π] and φ ∈ [0, 2π] on the grid.
    const int i = int(sp % kGrid), j = int(sp / kGrid);
    const LD t0 = pi * i / kGrid, t1 = pi * (i + 1) / kGrid, p0 = 2 * pi * j / kGrid, p1 = 2 * pi * (j + 1) / kGrid;
    const LD sphere_patch_area = R * R * (p1 - p0) * (std::cos(t0) - std::cos(t1));
    LD row = 0;  // the patch → the whole cube, exactly 1
    for (int f = 0; f < 6; ++f)
      for (int64_t k = 0; k < r.patch_count[f + 1]; ++k) {
        const LD s0 = LD(k % kGrid) / kGrid, s1 = LD(k % kGrid + 1) / kGrid;
        const LD q0 = LD(k / kGrid) / kGrid, q1 = LD(k / kGrid + 1) / kGrid;
        const auto at = [&](LD s, LD q) {
          LDv x;
          for (int d = 0; d < 3; ++d) x[d] = faces[f].o[d] + s * faces[f].u[d] + q * faces[f].v[d];
          return x;
        };
        const LD F = reference::sphere_patch_to_polygon(c, R, e1, e2, axis, t0, t1, p0, p1,
                                                        {at(s0, q0), at(s1, q0), at(s1, q1), at(s0, q1)}, 1e-10L);
        row += F;
        if (f == 0) to_z0 += F * sphere_patch_area / (pi * R * R * 4);
        const int64_t fp = r.first_patch[f + 1] + k;
        // Both directions, the reverse by reciprocity with the exact areas.
        for (const auto& [a, b, exact] : {std::tuple{sp, fp, F}, std::tuple{fp, sp, F * sphere_patch_area / face_patch_area}}) {
          const double err = std::abs(r.view_factors(a, b) - double(exact));
          EXPECT_LE(err, kTol) << a << " -> " << b;
          EXPECT_GE(r.error_estimates(a, b), err)
              << a << " -> " << b << ": " << r.view_factors(a, b) << ", reference " << double(exact);
        }
      }
    EXPECT_NEAR(double(row), 1.0, 1e-9) << "reference row of sphere patch " << sp;
  }
  EXPECT_NEAR(double(to_z0), 1.0 / 6, 1e-10) << "reference F(sphere -> z0)";
}

// A ball of radius 0.5 1e-3 above the plate [−2, 2]² (its centre over
// (0.2, 0.1)), grids [2, 3] on the plate and [3, 4] on the sphere, 1e-8:
// plate cells far from the ball's foot had counted as near the ball (their
// plane is 1e-3 from it), so their kinked cells went without the third
// order: these entries were 1.2–3 × their estimates, and sphere patch 6
// (θ ∈ [0, π/3], φ ∈ [π, 3π/2]) → plate patch 2 1.5e-8 off with an
// estimate of 1.4e-9. Now a kinked cell that does not hold the foot takes
// the third order (docs/accuracy.md, "A ball over a plate on grids").
TEST(HardPairEntries, BallOverAPlateFarCellsTakeTheThirdOrder) {
  constexpr double kTol = 1e-8;
  const Scene scene = parse_scene(R"(
surfaces:
  - {name: plate, type: rectangle, origin: [-2, -2, 0], u: [4, 0, 0], v: [0, 4, 0], patches: [2, 3]}
  - {name: ball, type: sphere, center: [0.2, 0.1, 0.501], radius: 0.5, axis: [0, 0, 1], ref: [1, 0, 0], patches: [3, 4]}
)",
                                  "ball_over_plate.yaml");
  ComputeOptions opt;
  opt.solver.tolerance = kTol;
  opt.solver.enforce = Enforce::none;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  const LD pi = std::numbers::pi_v<LD>, R = 0.5L;
  for (const auto& [sp, pp] : {std::pair{0, 1}, std::pair{1, 5}, std::pair{4, 5}, std::pair{6, 2}, std::pair{7, 3}, std::pair{8, 3}}) {
    // Sphere patches θ (3 cells) fastest, plate patches x (2 cells) fastest.
    const LD t0 = pi * (sp % 3) / 3, t1 = pi * (sp % 3 + 1) / 3, p0 = pi / 2 * (sp / 3), p1 = pi / 2 * (sp / 3 + 1);
    const LD x0 = -2 + 2 * LD(pp % 2), x1 = x0 + 2, y0 = -2 + 4 * LD(pp / 2) / 3, y1 = y0 + 4.0L / 3;
    const LD F = reference::sphere_patch_to_polygon({0.2L, 0.1L, 0.501L}, R, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, t0, t1, p0,
                                                    p1, {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}, 1e-14L);
    const LD back = F * R * R * (p1 - p0) * (std::cos(t0) - std::cos(t1)) / ((x1 - x0) * (y1 - y0));
    const int64_t i = r.first_patch[1] + sp, j = r.first_patch[0] + pp;
    for (const auto& [a, b, exact] : {std::tuple{i, j, F}, std::tuple{j, i, back}}) {
      const double err = std::abs(r.view_factors(a, b) - double(exact));
      EXPECT_LE(err, kTol) << a << " -> " << b;
      EXPECT_GE(r.error_estimates(a, b), err) << a << " -> " << b << ": " << r.view_factors(a, b) << ", reference "
                                              << double(exact);
    }
  }
}

}  // namespace
}  // namespace vfs
