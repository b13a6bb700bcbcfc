// The exact view of a whole sphere partly behind a point's tangent plane
// (solver/sphere_view.h), against an independent direction-space
// quadrature: ∫ over the sphere's cone of directions of max(0, m̂·ω)/π, the
// azimuthal integral in closed form per ring, the polar one adaptive in
// long double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "geometry/frame.h"
#include "geometry/sphere.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/region.h"
#include "solver/gauss_legendre.h"
#include "solver/sphere_patch_view.h"
#include "solver/sphere_view.h"

namespace vfs {
namespace {

using LD = long double;
constexpr LD kPi = std::numbers::pi_v<LD>;

LD adaptive_simpson(const std::function<LD(LD)>& f, LD a, LD b, LD fa, LD fm, LD fb, LD whole, LD eps,
                    int depth) {
  const LD m = 0.5L * (a + b), lm = 0.5L * (a + m), rm = 0.5L * (m + b);
  const LD flm = f(lm), frm = f(rm);
  const LD left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth > 40 || std::abs(left + right - whole) <= 15 * eps) return left + right + (left + right - whole) / 15;
  return adaptive_simpson(f, a, m, fa, flm, fm, left, 0.5L * eps, depth + 1) +
         adaptive_simpson(f, m, b, fm, frm, fb, right, 0.5L * eps, depth + 1);
}

LD integrate(const std::function<LD(LD)>& f, LD a, LD b, LD eps) {
  const LD fa = f(a), fb = f(b), fm = f(0.5L * (a + b));
  return adaptive_simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), eps, 0);
}

// F from a point whose unit normal makes the angle phi with the direction to
// the centre of a sphere seen under the half-angle alpha.
LD direction_space_view(LD alpha, LD phi, LD eps) {
  const auto ring = [&](LD th) {
    // ∫_0^{2π} max(0, A + B cos ψ) dψ, A = cos φ cos θ, B = sin φ sin θ ≥ 0.
    const LD A = std::cos(phi) * std::cos(th), B = std::abs(std::sin(phi)) * std::sin(th);
    LD v;
    if (A >= B) v = 2 * kPi * A;
    else if (A <= -B) v = 0;
    else {
      const LD p0 = std::acos(-A / B);
      v = 2 * (A * p0 + B * std::sin(p0));
    }
    return v * std::sin(th) / kPi;
  };
  return integrate(ring, 0, alpha, eps);
}

Sphere unit_sphere_at(const Vec3& c, double radius) {
  return Sphere(c, make_frame(Vec3(0, 0, 1), Vec3(1, 0, 0)), radius, 0, std::numbers::pi, 0,
                2 * std::numbers::pi);
}

TEST(ClippedSphere, PointViewMatchesDirectionSpaceQuadrature) {
  const Sphere s = unit_sphere_at(Vec3(0, 0, 0), 1.0);
  const Region q = make_region(s, 1.0, s.domain());
  ASSERT_TRUE(is_whole_sphere_outside(q));
  double worst = 0;
  for (double d : {1.05, 1.5, 3.0, 20.0})
    for (double phi = 0; phi <= 3.1416; phi += 0.05) {
      // p on the −z side of the sphere, its normal tilted by phi from +z
      // (towards the centre) about the y axis; |m| = 2 checks the weight.
      const Vec3 p(0, 0, -d);
      const Vec3 m = 2.0 * Vec3(std::sin(phi), 0, std::cos(phi));
      SphereInView in_view;
      const double f = point_to_clipped_sphere(p, m, q, &in_view) / 2.0;
      const LD ref = direction_space_view(std::asin(1.0L / d), phi, 1e-17L);
      ASSERT_TRUE(std::isfinite(f));
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, 1.0);
      EXPECT_NEAR(f, double(ref), 1e-14) << "d " << d << " phi " << phi;
      worst = std::max(worst, std::abs(f - double(ref)));
    }
  RecordProperty("worst", std::to_string(worst));
}

// F(sphere 1 → sphere 2), radii r1, r2, centre distance D: by symmetry a
// 1-D integral over the polar angle θ of sphere 1 (measured from the line of
// centres) of the point view, itself by direction-space quadrature.
LD sphere_to_sphere(LD r1, LD r2, LD D) {
  const auto element = [&](LD th) {
    const LD px = r1 * std::sin(th), pz = r1 * std::cos(th);
    const LD rx = -px, rz = D - pz, d = std::sqrt(rx * rx + rz * rz);
    const LD cosphi = (std::sin(th) * rx + std::cos(th) * rz) / d;
    const LD phi = std::acos(std::clamp(cosphi, LD(-1), LD(1)));
    return direction_space_view(std::asin(r2 / d), phi, 1e-15L) * 0.5L * std::sin(th);
  };
  return integrate(element, 0, kPi, 1e-13L);
}

TEST(ClippedSphere, UnequalSpheresSideBySideWithinTolerance) {
  // Radii 1 and 0.5 at centre distance 2.2, axes tilted against the line of
  // centres (so the kinks of the outer integrand cross the parameter grid).
  const double tol = 1e-9;
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;
  const ViewFactorResult r = compute_view_factors(parse_scene(R"(
surfaces:
  - {name: big, type: sphere, center: [0, 0, 0], axis: [0.6, 0, 0.8], radius: 1, ref: [0.8, 0, -0.6], patches: [1, 1]}
  - {name: small, type: sphere, center: [0, 0, 2.2], axis: [0, 0.6, 0.8], radius: 0.5, ref: [1, 0, 0], patches: [1, 1]}
)",
                                                              "inline.yaml"),
                                                  opt);
  const LD f12 = sphere_to_sphere(1, 0.5L, 2.2L), f21 = f12 * 4;  // A1/A2 = 4
  const double fs[2] = {double(f12), double(f21)};
  for (int k = 0; k < 2; ++k) {
    const int i = k, j = 1 - k;
    const double f = r.view_factors(i, j), est = r.error_estimates(i, j);
    ASSERT_TRUE(std::isfinite(f) && std::isfinite(est));
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    EXPECT_NEAR(f, fs[k], tol) << i << " -> " << j;
    EXPECT_GE(est, std::abs(f - fs[k])) << i << " -> " << j << ": estimate below the actual error";
    EXPECT_LE(est, tol) << i << " -> " << j << ": not certified";
  }
}

// A sphere's pieces seen from a point whose tangent plane has the whole
// sphere in front but which faces only part of each piece: the pieces sum to
// the whole sphere's closed form, and one piece matches brute-force
// quadrature of the kernel over it.
// A plate whose plane cuts a sphere it sees (outside the ball): F(plate →
// sphere) for the whole sphere and for 2 × 2 sphere patches, against a
// composite Gauss over the plate of the direction-space quadrature.
TEST(ClippedSphere, PlateBesideASphereSeesItClipped) {
  // Reference: plate z = 0, x ∈ [1.2, 3], y ∈ [−1, 1]; sphere c = (0, 0, 0.5), R = 1.
  const GaussRule& g = gauss_legendre(4);
  const int nx = 16, ny = 8;  // y ∈ [0, 1] by symmetry
  LD ref = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) {
          const LD x = 1.2L + (i + LD(g.x[k])) * 1.8L / nx, y = (j + LD(g.x[l])) / ny;
          const LD rx = -x, ry = -y, rz = 0.5L, d = std::sqrt(rx * rx + ry * ry + rz * rz);
          ref += LD(g.w[k]) * g.w[l] * direction_space_view(std::asin(1 / d), std::acos(rz / d), 1e-13L);
        }
  ref /= nx * ny;  // mean over the half plate = mean over the plate
  for (const char* grid : {"[1, 1]", "[2, 2]"}) {
    ComputeOptions opt;
    opt.solver.tolerance = 1e-8;
    opt.solver.enforce = Enforce::none;
    const ViewFactorResult r = compute_view_factors(
        parse_scene(std::string(R"(
surfaces:
  - {name: ball, type: sphere, center: [0, 0, 0.5], axis: [0.3, 0.4, 0.866], radius: 1, ref: [1, 0, 0], patches: )") +
                        grid + R"(}
  - {name: plate, type: rectangle, origin: [1.2, -1, 0], u: [1.8, 0, 0], v: [0, 2, 0], patches: [1, 1]}
)",
                    "inline.yaml"),
        opt);
    const int64_t plate = r.view_factors.rows() - 1;
    double f = 0, est = 0;
    for (int64_t j = 0; j < plate; ++j) {
      ASSERT_TRUE(std::isfinite(r.view_factors(plate, j)));
      EXPECT_GE(r.view_factors(plate, j), 0.0);
      EXPECT_LE(r.view_factors(plate, j), 1.0);
      f += r.view_factors(plate, j), est += r.error_estimates(plate, j);
    }
    EXPECT_NEAR(f, double(ref), 1e-8) << grid;
    EXPECT_GE(est, std::abs(f - double(ref))) << grid << ": estimate below the actual error";
  }
}

void expect_pieces_match(const Vec3& p, const Vec3& m) {
  const Sphere s(Vec3(0.2, -0.1, 0.3), make_frame(Vec3(0.3, 0.5, 0.8), Vec3(1, 0, 0)), 0.7, 0,
                 std::numbers::pi, 0, 2 * std::numbers::pi);
  const Region whole = make_region(s, 1.0, s.domain());
  // The whole sphere's clipped view (checked against direction-space
  // quadrature above).
  const double exact = point_to_clipped_sphere(p, m, whole);
  const int nt = 3, np = 4;
  double sum = 0;
  int64_t evals = 0;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const ParamBox box{i * std::numbers::pi / nt, (i + 1) * std::numbers::pi / nt,
                         j * 2 * std::numbers::pi / np, (j + 1) * 2 * std::numbers::pi / np};
      const Region piece = make_region(s, 1.0, box);
      ASSERT_TRUE(is_sphere_piece_outside(piece));
      const double f = point_to_sphere_piece(p, m, piece, 1e-15, evals);
      ASSERT_TRUE(std::isfinite(f));
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, m.norm());
      sum += f;
      // Brute force: 64 × 64 cells of 6 × 6 Gauss points (the kernel has a
      // kink along the silhouette: algebraic, ~1e-9 here).
      const GaussRule& g = gauss_legendre(6);
      const int cells = 64;
      double brute = 0;
      for (int a = 0; a < cells; ++a)
        for (int b = 0; b < cells; ++b)
          for (int k = 0; k < 6; ++k)
            for (int l = 0; l < 6; ++l) {
              const double u = box.u0 + (a + g.x[k]) * box.du() / cells;
              const double v = box.v0 + (b + g.x[l]) * box.dv() / cells;
              const SurfacePoint x = s.eval(u, v);
              const Vec3 n = x.xu.cross(x.xv), r = x.x - p;
              const double r2 = r.squaredNorm();
              brute += g.w[k] * g.w[l] * std::max(0.0, m.dot(r)) * std::max(0.0, -n.dot(r)) /
                       (std::numbers::pi * r2 * r2);
            }
      brute *= box.du() * box.dv() / (cells * cells);
      EXPECT_NEAR(f, brute, 1e-7) << "piece " << i << ", " << j;
    }
  EXPECT_NEAR(sum, exact, 1e-13);
}

TEST(SpherePiece, PiecesSumToTheWholeSphereAndMatchQuadrature) {
  // The whole sphere in front of p's tangent plane, partly facing each piece.
  expect_pieces_match(Vec3(0.9, 0.4, -1.6), 1.5 * Vec3(-0.3, 0.1, 1.0).normalized());
}

TEST(SpherePiece, PiecesCutByTheTangentPlaneSumAndMatchQuadrature) {
  // p's tangent plane through the sphere: pieces cut by it, by the
  // silhouette, or both.
  expect_pieces_match(Vec3(0.9, 0.4, -1.6), 1.5 * Vec3(1.0, 0.2, 0.3).normalized());
  expect_pieces_match(Vec3(-1.1, 0.3, 1.2), Vec3(0.1, -0.9, 0.4));
}

}  // namespace
}  // namespace vfs
