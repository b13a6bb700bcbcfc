#pragma once
// Independent references for tests/test_hard_pairs.cpp, in long double:
// Howell's catalogue closed forms for axis-aligned rectangles (parallel and
// perpendicular, any placement), coaxial disks, a sphere over a coaxial disk,
// and two rectangles sharing an edge at any dihedral angle (reduced
// analytically to one smooth integral, then composite Gauss–Legendre — no
// 2AI, no point-to-polygon formula, none of the solver's code).
#include <cmath>
#include <numbers>
#include <vector>

#include "bench/closed_forms.h"

namespace vfs::reference {

using LD = long double;
constexpr LD kPi = std::numbers::pi_v<LD>;

// Parallel rectangles [x1, x2] × [y1, y2] at z = 0 and [ξ1, ξ2] × [η1, η2] at
// z = c, facing each other: A1 F12 (the general parallel corner sum, in
// long double, shared with the benchmarks' error columns).
using bench::parallel_exchange;

// Perpendicular rectangles sharing the y axis direction: rectangle 1 at
// distances [p1, p2] from the planes' common line and y ∈ [y1, y2];
// rectangle 2 at distances [q1, q2] and y ∈ [η1, η2], facing each other:
// A1 F12 (Howell C-17, the general perpendicular sum, shared with the
// benchmarks like the parallel one).
using bench::perpendicular_exchange;

// Aligned parallel rectangles a × b at gap c (Howell C-11).
inline LD aligned_parallel(LD a, LD b, LD c) {
  const LD X = a / c, Y = b / c, x = 1 + X * X, y = 1 + Y * Y;
  return 2 / (kPi * X * Y) *
         (0.5L * std::log(x * y / (x + Y * Y)) + X * std::sqrt(y) * std::atan(X / std::sqrt(y)) +
          Y * std::sqrt(x) * std::atan(Y / std::sqrt(x)) - X * std::atan(X) - Y * std::atan(Y));
}

// Coaxial parallel disks r1 → r2 at distance h (Howell C-41), the
// cancellation-free form.
inline LD coaxial_disks(LD r1, LD r2, LD h) {
  const LD R1 = r1 / h, R2 = r2 / h, X = 1 + (1 + R2 * R2) / (R1 * R1), c = (R2 / R1) * (R2 / R1);
  return 2 * c / (X + std::sqrt(X * X - 4 * c));
}

// A sphere → a coaxial disk of radius a whose plane is h ≥ R from the
// centre (Howell C-? "sphere to disk"): (1 − 1/√(1 + (a/h)²)) / 2, written
// without cancellation.
inline LD sphere_to_disk(LD a, LD h) {
  const LD x = (a / h) * (a / h), s = std::sqrt(1 + x);
  return 0.5L * x / (s * (s + 1));
}

// Gauss–Legendre nodes and weights on [0, 1] (Newton on the recurrence).
inline void gauss_legendre(int n, std::vector<LD>& x, std::vector<LD>& w) {
  x.assign(n, 0), w.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    LD t = std::cos(kPi * (k + 0.75L) / (n + 0.5L)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      LD p0 = 1, p1 = t;
      for (int m = 2; m <= n; ++m) {
        const LD p2 = ((2 * m - 1) * t * p1 - (m - 1) * p0) / m;
        p0 = p1, p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const LD step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-19L) break;
    }
    x[k] = 0.5L * (1 - t);
    w[k] = 1 / ((1 - t * t) * dp * dp);  // 2/((1−t²)P'²) on [−1, 1], halved
  }
}

// ∫ f over [lo, hi], `cells` equal cells of n-point Gauss–Legendre.
template <class F>
LD composite_gauss(F f, LD lo, LD hi, int cells, int n) {
  std::vector<LD> x, w;
  gauss_legendre(n, x, w);
  LD sum = 0;
  const LD h = (hi - lo) / cells;
  for (int c = 0; c < cells; ++c)
    for (int k = 0; k < n; ++k) sum += w[k] * f(lo + (c + x[k]) * h);
  return sum * h;
}

// Two rectangles sharing an edge of length L, widths a (plate 1) and b
// (plate 2), at dihedral angle phi (radians, 0 < phi < π): F12.
// Plate 1 is (x, s, 0), plate 2 (ξ, t cos φ, t sin φ); the kernel is
// s t sin²φ / (π (w² + D²)²), w = x − ξ, D² = s² + t² − 2 s t cos φ. The
// double integral over x, ξ ∈ [0, L] is L atan(L/D)/D³; in polar (s, t) =
// ρ (cos α, sin α), D = ρ g(α), the ρ integral is closed too:
// ∫₀^ρ atan(c/r) dr = ρ atan(c/ρ) + (c/2) ln(1 + ρ²/c²), c = L/g. What is left
// is smooth in α on each side of the corner direction atan(b/a).
inline LD shared_edge_plates(LD L, LD a, LD b, LD phi, int cells = 16, int n = 20) {
  const LD cphi = std::cos(phi), s2 = std::sin(phi) * std::sin(phi);
  const auto f = [&](LD alpha) {
    const LD ca = std::cos(alpha), sa = std::sin(alpha);
    const LD g = std::sqrt(1 - 2 * sa * ca * cphi), c = L / g;
    const LD rho = std::min(a / ca, b / sa);
    const LD h = rho * std::atan(c / rho) + 0.5L * c * std::log1p((rho / c) * (rho / c));
    return ca * sa * h / (g * g * g);
  };
  const LD corner = std::atan2(b, a);
  const LD S = s2 * L / kPi *
               (composite_gauss(f, 0, corner, cells, n) + composite_gauss(f, corner, kPi / 2, cells, n));
  return S / (a * L);
}

}  // namespace vfs::reference
