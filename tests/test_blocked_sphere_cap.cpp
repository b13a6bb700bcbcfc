// The hidden view of a target on the inside of a sphere behind a concentric
// ball (solver/blocked_sphere_cap_view.h), against closed forms and an
// independent brute-force integral: the whole sphere hides (r/R)² of a
// point's view, patches tiling it add up to that, and one patch agrees
// with a sum over θ-lines whose hidden φ-interval is bisected on the
// segment–ball test, with the kernel itself (not the constant it reduces to).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/frame.h"
#include "geometry/sphere.h"
#include "solver/blocked_sphere_cap_view.h"

namespace vfs {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kC(0.3, -0.7, 1.1);
constexpr double kR = 1.0, kr = 0.5;

const Sphere& outer() {
  static const Sphere s(kC, make_frame(Vec3(0.48, -0.096, 0.872), Vec3(0.36, 0.928, -0.096)), kR, 0, kPi, 0, 2 * kPi);
  return s;
}

// A point on the sphere at (θ, φ) with its inward unit normal.
void point(double th, double ph, Vec3& p, Vec3& m) {
  p = outer().eval(th, ph).x;
  m = (kC - p) / kR;
}

double hidden(const ParamBox& box, const Vec3& p, const Vec3& m, bool* ok) {
  const Region q = make_region(outer(), -1.0, box);  // the inside is the front
  SphereTarget t;
  EXPECT_TRUE(concentric_sphere_target(q, kC, kr, t));
  int64_t evals = 0;
  double v = -1;
  *ok = ball_hidden_view_on_sphere(p, m, q, t, kr, 1e-15, evals, v);
  return v;
}

const double kPoints[][2] = {{0.3, 0.2}, {1.2, 4.0}, {2.9, 1.0}, {kPi / 2, kPi}, {1e-3, 0.5}};

TEST(BlockedSphereCap, WholeSphereHidesRatioSquared) {
  for (const auto& tp : kPoints) {
    Vec3 p, m;
    point(tp[0], tp[1], p, m);
    bool ok = false;
    const double v = hidden({0, kPi, 0, 2 * kPi}, p, m, &ok);
    ASSERT_TRUE(ok);
    EXPECT_NEAR(v, (kr / kR) * (kr / kR), 1e-13);
  }
}

TEST(BlockedSphereCap, PatchesTileTheWhole) {
  for (const auto& tp : kPoints) {
    Vec3 p, m;
    point(tp[0], tp[1], p, m);
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        bool ok = false;
        sum += hidden({i * kPi / 3, (i + 1) * kPi / 3, j * kPi / 2, (j + 1) * kPi / 2}, p, m, &ok);
        ASSERT_TRUE(ok);
      }
    EXPECT_NEAR(sum, 0.25, 1e-13);
  }
}

// Uneven tilings (latitude and meridian cuts at odd angles, so the cap's
// circle crosses tiles' edges and corners in every way) from points all
// over the sphere: each tile's closed-form pieces add up to (r/R)².
TEST(BlockedSphereCap, UnevenTilesAddUpFromManyPoints) {
  const double th_cuts[] = {0, 0.37, 0.9, 1.6, 2.05, 2.71, kPi};
  const double ph_cuts[] = {0, 0.5, 1.9, 2.2, 3.6, 5.1, 2 * kPi};
  for (int i = 0; i < 40; ++i) {
    Vec3 p, m;
    point(0.02 + 3.1 * ((i * 7) % 40) / 40.0, 0.3 + 6.2 * ((i * 13) % 40) / 40.0, p, m);
    double sum = 0;
    for (int a = 0; a + 1 < 7; ++a)
      for (int b = 0; b + 1 < 7; ++b) {
        bool ok = false;
        sum += hidden({th_cuts[a], th_cuts[a + 1], ph_cuts[b], ph_cuts[b + 1]}, p, m, &ok);
        ASSERT_TRUE(ok);
      }
    EXPECT_NEAR(sum, (kr / kR) * (kr / kR), 1e-13) << i;
  }
}

// Brute force over one patch: θ-lines (midpoint rule, many), the hidden φ-run
// of each line found by sampling and bisecting the segment–ball test.
double brute(const ParamBox& box, const Vec3& p, const Vec3& m) {
  auto blocked = [&](const Vec3& x) {
    const Vec3 d = x - p;
    const double t = std::clamp((kC - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p + t * d - kC).norm() < kr;
  };
  const int nt = 1500, nf = 200;
  long double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double th = box.u0 + (i + 0.5) / nt * box.du();
    // Integrate the kernel over φ with the indicator resolved by bisection
    // at every change between samples.
    double prev = box.v0;
    bool state = blocked(outer().eval(th, prev).x);
    long double line = 0;
    auto add = [&](double a, double b) {  // ∫_a^b kernel dφ, 8-point Gauss-free Simpson
      const int n = 16;
      for (int k = 0; k <= n; ++k) {
        const double ph = a + (b - a) * k / n;
        const SurfacePoint s = outer().eval(th, ph);
        const Vec3 R = s.x - p;
        const Vec3 nx = (kC - s.x) / kR;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        line += w * (b - a) / (3 * n) * m.dot(R) * (-nx.dot(R)) / (kPi * R.squaredNorm() * R.squaredNorm()) *
                s.xu.cross(s.xv).norm();
      }
    };
    for (int k = 1; k <= nf; ++k) {
      const double ph = box.v0 + k * box.dv() / nf;
      const bool st = blocked(outer().eval(th, ph).x);
      double a = prev, b = ph;
      if (st != state) {
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (a + b);
          (blocked(outer().eval(th, mid).x) == state ? a : b) = mid;
        }
        if (state) add(prev, a);
        if (st) add(a, ph);
      } else if (state) {
        add(prev, ph);
      }
      prev = ph, state = st;
    }
    sum += line * box.du() / nt;
  }
  return double(sum);
}

TEST(BlockedSphereCap, OnePatchAgainstBruteForce) {
  const ParamBox box{0.4, 1.9, 1.0, 3.5};
  Vec3 p, m;
  point(2.2, 5.5, p, m);
  bool ok = false;
  const double v = hidden(box, p, m, &ok);
  ASSERT_TRUE(ok);
  EXPECT_GT(v, 1e-3);  // the cap does cross the patch
  EXPECT_NEAR(v, brute(box, p, m), 1e-6);
}

TEST(BlockedSphereCap, RefusesPointsOffTheSphere) {
  Vec3 p, m;
  point(1.0, 1.0, p, m);
  bool ok = true;
  hidden({0, kPi, 0, 2 * kPi}, kC + 0.9 * (p - kC), m, &ok);
  EXPECT_FALSE(ok);
  hidden({0, kPi, 0, 2 * kPi}, p, Vec3(m + Vec3(0.1, 0, 0)).normalized(), &ok);
  EXPECT_FALSE(ok);
}

}  // namespace
}  // namespace vfs
