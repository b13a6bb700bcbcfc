#pragma once
// An independent reference for a ball beside a cylinder's lateral surface
// (touching or apart), in long double, for tests/test_hard_pairs.cpp. A
// cylinder point sees the whole ball through the closed form for a tilted
// element and a sphere (Howell's catalogue, "differential element to a
// sphere", fully or partly above the element's plane), written without
// cancellation near the contact; that is integrated over the cylinder patch
// (z inner, the angle outer) by tanh-sinh, with cuts at the contact
// generator and height (where the integrand's limit depends on the
// direction) and where the case changes. The case depends on the angle
// alone (a cylinder's tangent plane is the same along a generator), so the
// z integrand is analytic between its cuts. Not the solver's path: the
// solver integrates over the sphere patches (contours, sphere pieces).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/sphere_pair_reference.h"

namespace vfs::reference {

// F from a point to a ball of radius R: d² − R² (`out2`, ≥ 0), the centre's
// height above the point's tangent plane `h` (n·(c − p)), and d² − h²
// (`side2`, the squared distance of the centre from the normal's line),
// each passed in so that callers can form them without cancellation; also
// R − h (`below`). Whole ball in front (h ≥ R): F = h R²/d³. Partly
// (|h| < R), with H = d/R, cos φ = h/d:
//   F = 1/2 − asin(√(H²−1)/(H sin φ))/π
//       + (cos φ acos(−√(H²−1) cot φ) − √(H²−1) √(1 − H² cos² φ))/(π H²).
inline LD point_to_ball_closed_form(LD R, LD out2, LD h, LD side2, LD below) {
  const LD pi = std::numbers::pi_v<LD>;
  const LD d2 = out2 + R * R, d = std::sqrt(d2);
  if (below <= 0) return h * R * R / (d2 * d);
  if (h <= -R) return 0;
  const LD s = std::sqrt(out2) / R;                // √(H² − 1)
  const LD hs = std::sqrt(side2) / R;              // H sin φ
  const LD hc = h / R;                             // H cos φ
  const LD inside = std::sqrt(below * (R + h)) / R;  // √(1 − H² cos² φ)
  const LD x = std::min<LD>(1, s / hs), y = std::clamp<LD>(-s * hc / hs, -1, 1);
  const LD f = LD(0.5) - std::asin(x) / pi + (h / d * std::acos(y) - s * inside) * R * R / (pi * d2);
  return std::max<LD>(f, 0);  // rounding where the ball sinks below the plane
}

// A cylinder of radius Rc about the z axis, the patch z ∈ [z0, z1], angle
// ψ ∈ [f0, f1] from the x axis (point (Rc cos ψ, Rc sin ψ, z), outward
// normal (cos ψ, sin ψ, 0)), and a ball of radius Rs centred at (ρ, 0, zc)
// with ρ ≥ Rc + Rs: F (cylinder patch → ball).
inline LD cylinder_patch_to_ball(LD Rc, LD Rs, LD rho, LD zc, LD z0, LD z1, LD f0, LD f1) {
  const LD pi = std::numbers::pi_v<LD>, gap = rho - Rc - Rs;
  const auto over_z = [&](LD f) {
    const LD c = std::cos(f), s = std::sin(f), half = std::sin(f / 2);
    const LD h = rho * c - Rc;                          // n·(centre − p)
    const LD below = -gap + 2 * rho * half * half;      // Rs − h
    const LD flat = gap * (gap + 2 * Rs) + 4 * Rc * rho * half * half;  // d² − Rs² at z = zc
    const auto g = [&](LD z) {
      const LD dz = z - zc;
      return point_to_ball_closed_form(Rs, flat + dz * dz, h, rho * rho * s * s + dz * dz, below);
    };
    std::vector<LD> cuts{z0, z1};
    if (zc > z0 && zc < z1) cuts.push_back(zc);
    return tanh_sinh_over_cuts(g, cuts);
  };
  // The contact generator ψ = 0 and where the case changes: ρ cos ψ − Rc = ±Rs.
  std::vector<LD> cuts{f0, f1};
  std::vector<LD> at{0};
  for (LD edge : {Rc + Rs, Rc - Rs})
    if (std::abs(edge) < rho) at.push_back(std::acos(edge / rho)), at.push_back(-std::acos(edge / rho));
  for (LD a : at)
    for (LD k = -2; k <= 2; ++k) {
      const LD v = a + 2 * pi * k;
      if (v > f0 && v < f1) cuts.push_back(v);
    }
  return tanh_sinh_over_cuts(over_z, cuts) / ((f1 - f0) * (z1 - z0));
}

}  // namespace vfs::reference
