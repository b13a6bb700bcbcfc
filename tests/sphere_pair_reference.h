#pragma once
// An independent reference for two spheres (touching, apart, any radii), in
// long double, for tests/test_hard_pairs.cpp. The point → sphere view
// is integrated in direction space — the cone of directions into the other
// ball, polar angle β from its axis, the azimuth in closed form — not by
// the solver's rim contour; the outer integral runs over a band of the
// first sphere about the line of centres (the view depends only on the
// polar angle there). Both integrals by tanh-sinh, split where the
// integrand's case changes, so that their kinks sit at interval ends.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace vfs::reference {

using LD = long double;

// ∫ f over [a, b] by tanh-sinh (double-exponential) with step h = 1/steps
// over t ∈ [−4, 4]: endpoint singularities (square roots, the touching
// contact) cost nothing. 32 steps by default; 8 (65 points) already reach
// ~1e-15 on integrands analytic inside.
template <class F>
LD tanh_sinh(F f, LD a, LD b, int steps = 32) {
  if (!(b > a)) return 0;
  const LD h = 1.0L / steps, half_pi = std::numbers::pi_v<LD> / 2;
  const LD mid = (a + b) / 2, rad = (b - a) / 2;
  LD sum = 0;
  for (int k = -4 * steps; k <= 4 * steps; ++k) {
    const LD t = k * h, s = half_pi * std::sinh(t), ch = std::cosh(s);
    const LD x = std::tanh(s), w = half_pi * std::cosh(t) / (ch * ch);
    // Distance to the nearer end, without the cancellation of 1 − tanh.
    const LD gap = rad / (std::exp(2 * std::abs(s)) + 1) * 2;
    if (!(gap > 0)) continue;
    const LD at = x < 0 ? a + gap : b - gap;
    sum += w * f(at);
  }
  return sum * rad * h;
}

// ∫ f over [min cuts, max cuts], by tanh_sinh between neighbouring cuts
// (the integrand's kinks and singularities): sorts `cuts`.
template <class F>
LD tanh_sinh_over_cuts(F f, std::vector<LD>& cuts) {
  std::sort(cuts.begin(), cuts.end());
  LD sum = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) sum += tanh_sinh(f, cuts[k], cuts[k + 1]);
  return sum;
}

// ∫₀^{2π} max(0, A + B cos t) dt, B ≥ 0.
inline LD positive_cosine_integral(LD A, LD B) {
  const LD pi = std::numbers::pi_v<LD>;
  if (A >= B) return 2 * pi * A;
  if (A <= -B) return 0;
  const LD t0 = std::acos(-A / B);
  return 2 * (A * t0 + B * std::sin(t0));
}

// F from a point to a ball it is outside of (or on), seen at half-angle α
// (sin α = R/d), its unit normal at angle φ from the direction to the centre:
// (1/π) ∫₀^α sin β dβ ∫ max(0, cos β cos φ + sin β sin φ cos t) dt. The t
// integral changes form at β = |π/2 − φ|.
inline LD point_to_ball(LD alpha, LD phi) {
  const LD pi = std::numbers::pi_v<LD>;
  const auto f = [&](LD beta) {
    return std::sin(beta) * positive_cosine_integral(std::cos(beta) * std::cos(phi), std::sin(beta) * std::sin(phi));
  };
  const LD kink = std::abs(pi / 2 - phi);
  if (kink >= alpha) return tanh_sinh(f, 0, alpha) / pi;
  return (tanh_sinh(f, 0, kink) + tanh_sinh(f, kink, alpha)) / pi;
}

// Sphere 1 (radius r1) and sphere 2 (radius r2), centres D ≥ r1 + r2 apart.
// A point of sphere 1 at polar angle θ from the direction to centre 2 sees
// sphere 2 with F(θ); this is the band θ ∈ [t0, t1] → sphere 2:
// ∫ F sin θ dθ / (cos t0 − cos t1).
inline LD band_to_sphere(LD r1, LD r2, LD D, LD t0, LD t1) {
  const auto geometry = [&](LD th, LD& alpha, LD& phi) {
    // p = r1 (cos θ, sin θ), normal (cos θ, sin θ); centre 2 at (D, 0).
    const LD px = r1 * std::cos(th), py = r1 * std::sin(th);
    const LD dx = D - px, dy = -py, d = std::hypot(dx, dy);
    alpha = std::asin(std::min<LD>(1, r2 / d));
    phi = std::acos(std::clamp<LD>((std::cos(th) * dx + std::sin(th) * dy) / d, -1, 1));
  };
  const auto F = [&](LD th) {
    LD alpha, phi;
    geometry(th, alpha, phi);
    return point_to_ball(alpha, phi) * std::sin(th);
  };
  // Where the case changes (whole ball in front: φ + α = π/2; none: φ − α =
  // π/2), by sign changes on a fine scan, then bisection.
  const LD pi = std::numbers::pi_v<LD>;
  const auto g = [&](LD th, int which) {
    LD alpha, phi;
    geometry(th, alpha, phi);
    return which == 0 ? phi + alpha - pi / 2 : phi - alpha - pi / 2;
  };
  std::vector<LD> cuts{t0};
  constexpr int kScan = 2000;
  for (int which = 0; which < 2; ++which)
    for (int k = 0; k < kScan; ++k) {
      LD lo = t0 + (t1 - t0) * k / kScan, hi = t0 + (t1 - t0) * (k + 1) / kScan;
      if ((g(lo, which) < 0) == (g(hi, which) < 0)) continue;
      for (int it = 0; it < 200; ++it) {
        const LD m = (lo + hi) / 2;
        ((g(m, which) < 0) == (g(lo, which) < 0) ? lo : hi) = m;
      }
      cuts.push_back((lo + hi) / 2);
    }
  cuts.push_back(t1);
  return tanh_sinh_over_cuts(F, cuts) / (std::cos(t0) - std::cos(t1));
}

// Whole sphere 1 → sphere 2.
inline LD sphere_to_sphere(LD r1, LD r2, LD D) {
  return band_to_sphere(r1, r2, D, 0, std::numbers::pi_v<LD>);
}

}  // namespace vfs::reference
