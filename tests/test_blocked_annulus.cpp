// The hidden view of a disk/annulus target across the axis of a whole
// cylinder blocker (solver/blocked_annulus_view.h), against an independent
// reference: per ring ρ, the hidden φ-interval found by bisection of the 2-D
// segment–disk test (not the closed form), and Gauss in long double over it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <numbers>

#include "geometry/disk.h"
#include "geometry/frame.h"
#include "solver/blocked_annulus_view.h"
#include "solver/gauss_legendre.h"

namespace vfs {
namespace {

using LD = long double;
constexpr LD kPi = std::numbers::pi_v<LD>;

// Blocker: radius r, axis z, over z ∈ [0, H]. Target in the plane z = zt,
// facing −z, centred on the axis.
struct Scene2 {
  double r = 0.5, H = 2, zt = 2;
  double rho0 = 0.5, rho1 = 1, phi0 = 0, phi1 = 2 * std::numbers::pi;
};

// Whether the 2-D segment (px, 0) → (x, y) meets the disk of radius r.
bool meets_disk(LD px, LD x, LD y, LD r) {
  const LD dx = x - px, dy = y;
  LD t = -(px * dx) / (dx * dx + dy * dy);
  t = std::clamp(t, LD(0), LD(1));
  return std::hypot(px + t * dx, t * dy) < r;
}

// Half-width (from φ = π) of the hidden arc on the ring ρ, by bisection.
LD half_width(LD px, LD rho, LD r) {
  if (!meets_disk(px, -rho, 0, r)) return -1;
  LD lo = 0, hi = kPi;  // hidden at lo, not at hi
  for (int it = 0; it < 200; ++it) {
    const LD mid = 0.5L * (lo + hi);
    (meets_disk(px, rho * std::cos(kPi - mid), rho * std::sin(kPi - mid), r) ? lo : hi) = mid;
  }
  return lo;
}

// |m| F(p → hidden part), p = (px, 0, pz), m = unit normal `mn`.
LD reference(const Scene2& s, LD px, LD pz, const Vec3& mn) {
  // The ρ where an arc end crosses φ0 or φ1 (a kink in ρ): by bisection.
  std::vector<LD> cuts{s.rho0, s.rho1};
  for (LD w : {kPi - s.phi0, s.phi1 - kPi}) {
    LD a = s.rho0, b = s.rho1;
    const LD fa = half_width(px, a, s.r) - w, fb = half_width(px, b, s.r) - w;
    if ((fa > 0) == (fb > 0)) continue;
    for (int it = 0; it < 200; ++it) {
      const LD mid = 0.5L * (a + b);
      ((half_width(px, mid, s.r) - w > 0) == (fa > 0) ? a : b) = mid;
    }
    cuts.push_back(a);
  }
  std::sort(cuts.begin(), cuts.end());
  const GaussRule& g = gauss_legendre(48);
  LD total = 0;
  for (size_t c = 0; c + 1 < cuts.size(); ++c)
    for (size_t a = 0; a < g.x.size(); ++a) {
      // Graded in ρ: the ends move like √(ρ − r) at ρ = r, and kink at the cuts.
      const LD t = g.x[a], rho = cuts[c] + (cuts[c + 1] - cuts[c]) * t * t * (3 - 2 * t);
      const LD wr = g.w[a] * 6 * t * (1 - t) * (cuts[c + 1] - cuts[c]);
      const LD hw = half_width(px, rho, s.r);
      if (hw < 0) continue;
      // Arc [π − hw, π + hw] intersected with [φ0, φ1] (φ0 ≥ 0, φ1 ≤ 2π here).
      const LD a0 = std::max<LD>(kPi - hw, s.phi0), a1 = std::min<LD>(kPi + hw, s.phi1);
      if (a1 <= a0) continue;
      LD ring = 0;
      for (int piece = 0; piece < 8; ++piece) {
        const LD b0 = a0 + (a1 - a0) * piece / 8, b1 = a0 + (a1 - a0) * (piece + 1) / 8;
        for (size_t k = 0; k < g.x.size(); ++k) {
          const LD phi = b0 + (b1 - b0) * g.x[k];
          const LD Rx = rho * std::cos(phi) - px, Ry = rho * std::sin(phi), Rz = s.zt - pz;
          const LD r2 = Rx * Rx + Ry * Ry + Rz * Rz;
          const LD cp = mn.x() * Rx + mn.y() * Ry + mn.z() * Rz;  // m·R
          ring += g.w[k] * (b1 - b0) * std::max<LD>(0, cp) * Rz / (kPi * r2 * r2);
        }
      }
      total += wr * rho * ring;
    }
  return total;
}

double computed(const Scene2& s, double px, double pz, const Vec3& m, bool* ok) {
  const Disk disk(Vec3(0, 0, s.zt), make_frame(Vec3(0, 0, -1), Vec3(1, 0, 0)), s.rho1, s.rho0, s.phi0, s.phi1);
  // make_frame(−z, x): e1 = x, e2 = axis × e1 = −y, so φ runs clockwise
  // seen from above; the reference's φ runs the other way: mirror p's y
  // (zero here) and the normal's y.
  const Region q = make_region(disk, 1.0, {s.rho0, s.rho1, s.phi0, s.phi1});
  const CylinderBlocker b{Vec3(0, 0, 0), Vec3(0, 0, 1), s.r, s.H};
  AnnulusTarget t;
  EXPECT_TRUE(coaxial_annulus_target(q, b, t));
  int64_t evals = 0;
  double out = -1;
  *ok = cylinder_hidden_view_of_annulus(Vec3(px, 0, pz), Vec3(m.x(), -m.y(), m.z()), q, t, b, 1e-14, evals, out);
  return out;
}

TEST(BlockedAnnulusView, FullAnnulusFromTheOtherEnd) {
  const Scene2 s;
  for (double px : {0.5000001, 0.51, 0.6, 0.8, 0.99})
    for (const Vec3& m : {Vec3(0, 0, 1), Vec3(0.3, 0.2, 0.9).normalized()}) {
      bool ok = false;
      const double v = computed(s, px, 0.0, m, &ok);
      ASSERT_TRUE(ok) << px;
      EXPECT_NEAR(v, double(reference(s, px, 0.0, m)), 1e-12) << px;
    }
}

TEST(BlockedAnnulusView, SectorsAndPointsInsideTheSlab) {
  Scene2 s;
  s.rho0 = 0.6, s.rho1 = 1.3, s.phi0 = 2.0, s.phi1 = 4.0, s.zt = 1.5;
  for (double px : {0.55, 0.9, 1.7})
    for (double pz : {0.0, 0.4, 1.2}) {
      bool ok = false;
      const double v = computed(s, px, pz, Vec3(0, 0, 1), &ok);
      ASSERT_TRUE(ok) << px << " " << pz;
      EXPECT_NEAR(v, double(reference(s, px, pz, Vec3(0, 0, 1))), 1e-12) << px << " " << pz;
    }
}

TEST(BlockedAnnulusView, RefusesWhatItCannotCertify) {
  Scene2 s;
  bool ok = true;
  computed(s, 0.4, 0.0, Vec3(0, 0, 1), &ok);  // p inside the blocker's disk
  EXPECT_FALSE(ok);
  computed(s, 0.8, -0.1, Vec3(0, 0, 1), &ok);  // p below the slab
  EXPECT_FALSE(ok);
  computed(s, 0.8, 0.0, Vec3(0.9, 0, 0.1).normalized(), &ok);  // target partly behind p's tangent plane
  EXPECT_FALSE(ok);
  // A target reaching inside the blocker's radius is not such a target.
  const Disk disk(Vec3(0, 0, 2), make_frame(Vec3(0, 0, -1), Vec3(1, 0, 0)), 1.0, 0.3, 0, 2 * std::numbers::pi);
  const Region q = make_region(disk, 1.0, disk.domain());
  AnnulusTarget t;
  EXPECT_FALSE(coaxial_annulus_target(q, {Vec3(0, 0, 0), Vec3(0, 0, 1), 0.5, 2.0}, t));
}

}  // namespace
}  // namespace vfs
