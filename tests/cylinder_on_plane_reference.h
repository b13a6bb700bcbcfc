#pragma once
// An independent reference for a cylinder lying on (or just above) a plane,
// in long double, for tests/test_hard_pairs.cpp. The cylinder's axis is the
// x axis lifted to height zc ≥ R; the plane is z = 0 with its front up. A
// cylinder point p (angle φ from +y towards +z, outward normal n) sees the
// part of a floor rectangle in front of its tangent plane, which is the
// rectangle clipped by a line y = const (the tangent plane runs along the
// axis): a rectangle again, whose point-to-polygon view factor is the
// exact edge sum (1/2π) Σ θ_k n·(R_k × R_{k+1})/|R_k × R_{k+1}|. That is
// integrated over the cylinder patch (x along the axis inner, φ outer) by
// tanh-sinh, split where the integrand changes form — at the contact angle,
// where the clip line crosses the rectangle's y edges, where it leaves for
// infinity (cos φ = 0), and at the rectangle's x edges — so that every
// near-singularity sits at an interval end. Floor → cylinder by reciprocity.
// Not the solver's path: it integrates the cylinder side, with the floor's
// polygon formula inside; the solver takes floor points outside and the
// cylinder's contour inside. Accuracy ~1e-10 when touching: within ~5e-10
// rad of the contact the point's height 1 + sin φ rounds to 0 in long double
// (the cylinder and cone forms below differ by 1.3e-10 on a quarter patch
// whose edge is the contact, by 4e-11 on the whole cylinder; each is stable
// to 1e-18 under subdivision away from the contact).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/sphere_pair_reference.h"

namespace vfs::reference {

// F from the point (px, py, pz) with unit normal (0, ny, nz) to the
// rectangle [xa, xb] × [ya, yb] of z = 0, all of which lies in front of it.
inline LD point_to_floor_rectangle(LD px, LD py, LD pz, LD ny, LD nz, LD xa, LD xb, LD ya, LD yb) {
  if (!(xb > xa && yb > ya)) return 0;
  const LD vx[4] = {xa, xb, xb, xa}, vy[4] = {ya, ya, yb, yb};
  LD sum = 0;
  for (int k = 0; k < 4; ++k) {
    const int l = (k + 1) % 4;
    const LD ax = vx[k] - px, ay = vy[k] - py, az = -pz;
    const LD bx = vx[l] - px, by = vy[l] - py, bz = -pz;
    const LD cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const LD c = std::sqrt(cx * cx + cy * cy + cz * cz);
    if (!(c > 0)) continue;  // p on the edge's line: no angle
    const LD theta = std::atan2(c, ax * bx + ay * by + az * bz);
    sum += theta * (ny * cy + nz * cz) / c;
  }
  return std::abs(sum) / (2 * std::numbers::pi_v<LD>);
}

// Cylinder of radius R, axis along x at height zc, over axial x ∈ [x0, x1]
// and φ ∈ [f0, f1] (point (x, R cos φ, zc + R sin φ)) → the rectangle
// [xa, xb] × [ya, yb] of z = 0: F (cylinder patch → rectangle).
inline LD cylinder_patch_to_floor(LD R, LD zc, LD x0, LD x1, LD f0, LD f1, LD xa, LD xb, LD ya, LD yb) {
  const LD pi = std::numbers::pi_v<LD>;
  const auto over_x = [&](LD f) {
    const LD c = std::cos(f), s = std::sin(f);
    const LD py = R * c, pz = zc + R * s;
    // In front of the tangent plane: y cos φ > R + zc sin φ.
    const LD rhs = R + zc * s;
    LD lo = ya, hi = yb;
    if (c > 0) lo = std::max(lo, rhs / c);
    else if (c < 0) hi = std::min(hi, rhs / c);
    else if (!(rhs < 0)) return LD(0);
    if (!(hi > lo)) return LD(0);
    const auto g = [&](LD x) { return point_to_floor_rectangle(x, py, pz, c, s, xa, xb, lo, hi); };
    std::vector<LD> cuts{x0, x1};
    for (LD e : {xa, xb})
      if (e > x0 && e < x1) cuts.push_back(e);
    return tanh_sinh_over_cuts(g, cuts);
  };
  std::vector<LD> cuts{f0, f1};
  std::vector<LD> at{-pi / 2, pi / 2};  // the contact (for zc = R) and the top
  // Where the clip line y cos φ − zc sin φ = R passes y = ya or yb.
  for (LD y : {ya, yb}) {
    const LD rho = std::hypot(y, zc), psi = std::atan2(zc, y);
    if (rho >= R) {
      const LD a = std::acos(R / rho);
      at.push_back(-psi + a), at.push_back(-psi - a);
    }
  }
  for (LD a : at)
    for (LD k = -2; k <= 2; ++k) {
      const LD v = a + 2 * pi * k;
      if (v > f0 && v < f1) cuts.push_back(v);
    }
  return tanh_sinh_over_cuts(over_x, cuts) * R / (R * (f1 - f0) * (x1 - x0));
}

// F from the point p with unit normal n to the convex polygon (vx, vy) of
// z = 0 (counted vertices), all of which lies in front of it.
inline LD point_to_floor_polygon(const LD p[3], const LD n[3], const LD* vx, const LD* vy, int count) {
  LD sum = 0;
  for (int k = 0; k < count; ++k) {
    const int l = (k + 1) % count;
    const LD a[3] = {vx[k] - p[0], vy[k] - p[1], -p[2]}, b[3] = {vx[l] - p[0], vy[l] - p[1], -p[2]};
    const LD c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const LD cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (!(cn > 0)) continue;
    const LD theta = std::atan2(cn, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    sum += theta * (n[0] * c[0] + n[1] * c[1] + n[2] * c[2]) / cn;
  }
  return std::abs(sum) / (2 * std::numbers::pi_v<LD>);
}

// A cone frustum x(h, φ) = c + h A + ρ(h) (cos φ e1 + sin φ e2), ρ = r0 + k h,
// over h ∈ [h0, h1], φ ∈ [f0, f1] (outward normal (r̂ − k A)/√(1 + k²)), whose
// front lies above z = 0 → the rectangle [xa, xb] × [ya, yb] of z = 0: F.
// Its tangent plane is the same along a generator, so the rectangle clipped
// by it (Sutherland–Hodgman) depends on φ alone; φ is split at the contact
// (the normal straight down) and where the clip line passes a corner, h where
// the point's x passes the rectangle's x edges.
struct ConeFrame {
  LD c[3], A[3], e1[3], e2[3];
  LD r0, k;
};
inline LD cone_patch_to_floor(const ConeFrame& g, LD h0, LD h1, LD f0, LD f1, LD xa, LD xb, LD ya, LD yb) {
  const LD pi = std::numbers::pi_v<LD>, w = std::sqrt(1 + g.k * g.k);
  const auto point = [&](LD h, LD f, LD x[3], LD n[3]) {
    const LD rho = g.r0 + g.k * h;
    for (int i = 0; i < 3; ++i) {
      const LD r = std::cos(f) * g.e1[i] + std::sin(f) * g.e2[i];
      x[i] = g.c[i] + h * g.A[i] + rho * r;
      n[i] = (r - g.k * g.A[i]) / w;
    }
  };
  const LD cx[4] = {xa, xb, xb, xa}, cy[4] = {ya, ya, yb, yb};
  const auto clip_at = [&](LD f, LD h, const LD corner[2]) {
    LD x[3], n[3];
    point(h, f, x, n);
    return n[0] * (corner[0] - x[0]) + n[1] * (corner[1] - x[1]) + n[2] * (0 - x[2]);
  };
  const auto over_h = [&](LD f) {
    const auto g_h = [&](LD h) {
      LD x[3], n[3];
      point(h, f, x, n);
      LD px[8], py[8];
      int m = 0;
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        const LD sk = n[0] * (cx[k] - x[0]) + n[1] * (cy[k] - x[1]) - n[2] * x[2];
        const LD sl = n[0] * (cx[l] - x[0]) + n[1] * (cy[l] - x[1]) - n[2] * x[2];
        if (sk > 0) px[m] = cx[k], py[m] = cy[k], ++m;
        if ((sk > 0) != (sl > 0)) {
          const LD t = sk / (sk - sl);
          px[m] = cx[k] + t * (cx[l] - cx[k]), py[m] = cy[k] + t * (cy[l] - cy[k]), ++m;
        }
      }
      if (m < 3) return LD(0);
      return point_to_floor_polygon(x, n, px, py, m) * (g.r0 + g.k * h) * w;
    };
    std::vector<LD> cuts{h0, h1};
    LD xa0[3], xb0[3], nn[3];
    point(h0, f, xa0, nn), point(h1, f, xb0, nn);
    for (LD e : {xa, xb}) {
      const LD d = xb0[0] - xa0[0];
      if (d == 0) continue;
      const LD h = h0 + (h1 - h0) * (e - xa0[0]) / d;  // x is linear in h
      if (h > h0 && h < h1) cuts.push_back(h);
    }
    return tanh_sinh_over_cuts(g_h, cuts);
  };
  // Cuts in φ: the contact (the lowest normal) and the corner roots, by a
  // scan and bisection.
  std::vector<LD> cuts{f0, f1};
  constexpr int kScan = 720;
  for (int which = 0; which < 5; ++which) {
    const auto fn = [&](LD f) {
      // dn_z/dφ: zero where the normal is lowest (the contact) or highest.
      if (which == 4) return -std::sin(f) * g.e1[2] + std::cos(f) * g.e2[2];
      const LD corner[2] = {cx[which], cy[which]};
      return clip_at(f, h0, corner);
    };
    for (int s = 0; s < kScan; ++s) {
      LD lo = f0 + (f1 - f0) * s / kScan, hi = f0 + (f1 - f0) * (s + 1) / kScan;
      if ((fn(lo) < 0) == (fn(hi) < 0)) continue;
      for (int it = 0; it < 100; ++it) {
        const LD mid = (lo + hi) / 2;
        ((fn(mid) < 0) == (fn(lo) < 0) ? lo : hi) = mid;
      }
      cuts.push_back((lo + hi) / 2);
    }
  }
  const LD sum = tanh_sinh_over_cuts(over_h, cuts);
  const LD area = (f1 - f0) * w * ((g.r0 * (h1 - h0)) + g.k * (h1 * h1 - h0 * h0) / 2);
  return sum / area;
}

}  // namespace vfs::reference
