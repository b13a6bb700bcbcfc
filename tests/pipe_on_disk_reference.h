#pragma once
// An independent reference for a pipe (cylinder) lying on a disk, its contact
// line a chord, in long double, for tests/test_hard_pairs.cpp. Local frame:
// the disk is z = 0 around the origin (front up), the pipe's axis runs along
// x at height R over the line y = y0. A pipe point at angle ψ from the
// contact (p = (x, y0 + R sin ψ, R (1 − cos ψ)), outward normal
// m = (0, sin ψ, −cos ψ)) sees the part of the plane in front of its tangent
// plane, the half-plane sin ψ · y > R (1 − cos ψ) + y0 sin ψ: its edge is the
// line y = y0 + R tan(ψ/2). So it sees a disk patch (an annular sector)
// clipped by a line, and F(p → that) is the contour sum (1/2π) ∮ m·(R × dR)/|R|²
// around it: straight pieces (the clip line, radial edges) exactly as the
// subtended angle times m·n̂, circle arcs by Gauss–Legendre on pieces no
// longer than the point's distance to the circle. That is integrated over the
// pipe's patch (ψ outer, x inner) by adaptive Gauss–Kronrod, split where the clip line
// passes a corner of the patch or is tangent to one of its circles (ψ), and
// where the contact line crosses the patch's edges (x), so that every
// near-singularity sits at an interval end. Not the solver's path (the solver
// takes disk points outside and the pipe's facing part inside, the other way
// round, with its own arc formula).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/hard_pair_references.h"
#include "tests/sphere_patch_polygon_reference.h"

namespace vfs::reference {

// A patch of the disk in the local frame: r ∈ [r0, r1], angle ∈ [t0, t1]
// (from +x towards +y; t1 − t0 ≤ 2π).
struct DiskPatch {
  LD r0, r1, t0, t1;
  bool full() const { return t1 - t0 >= 2 * kPi - 1e-15L; }
  bool holds(LD x, LD y) const {
    const LD r = std::hypot(x, y);
    if (r < r0 || r > r1) return false;
    if (full()) return true;
    LD t = std::atan2(y, x);
    t -= 2 * kPi * std::floor((t - t0) / (2 * kPi));
    return t <= t1;
  }
};

// (1/2π)-less contour terms from the point p with normal m.
struct ContourFromPoint {
  LD p[3], m[3];

  // The straight piece a → b of z = 0: the angle it subtends times m·n̂.
  LD segment(LD ax, LD ay, LD bx, LD by) const {
    const LD a[3] = {ax - p[0], ay - p[1], -p[2]}, b[3] = {bx - p[0], by - p[1], -p[2]};
    const LD c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const LD cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (!(cn > 0)) return 0;
    const LD theta = std::atan2(cn, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    return theta * (m[0] * c[0] + m[1] * c[1] + m[2] * c[2]) / cn;
  }

  // The arc of radius rho about the origin from angle ta to tb (either way).
  LD arc(LD rho, LD ta, LD tb, const std::vector<LD>& gx, const std::vector<LD>& gw) const {
    const LD dist = std::hypot(std::hypot(p[0], p[1]) - rho, p[2]);
    const LD step = std::min<LD>(kPi / 4, std::max<LD>(dist / rho, 1e-6L));
    const int cells = std::max(1, static_cast<int>(std::ceil(std::abs(tb - ta) / step)));
    const LD h = (tb - ta) / cells;
    LD sum = 0;
    for (int c = 0; c < cells; ++c)
      for (size_t k = 0; k < gx.size(); ++k) {
        const LD t = ta + (c + gx[k]) * h, ct = std::cos(t), st = std::sin(t);
        const LD r[3] = {rho * ct - p[0], rho * st - p[1], -p[2]}, d[2] = {-rho * st, rho * ct};
        // m·(r × d), d = (d0, d1, 0).
        const LD cross = m[0] * (-r[2] * d[1]) + m[1] * (r[2] * d[0]) + m[2] * (r[0] * d[1] - r[1] * d[0]);
        sum += gw[k] * cross / (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      }
    return sum * h;
  }
};

// The sub-intervals of [lo, hi] where g > 0, given every root of g in it.
template <class G>
std::vector<std::pair<LD, LD>> positive_parts(G g, LD lo, LD hi, std::vector<LD> roots) {
  roots.push_back(lo), roots.push_back(hi);
  std::sort(roots.begin(), roots.end());
  std::vector<std::pair<LD, LD>> out;
  for (size_t k = 0; k + 1 < roots.size(); ++k) {
    const LD a = std::max(lo, roots[k]), b = std::min(hi, roots[k + 1]);
    if (b > a && g((a + b) / 2) > 0) out.emplace_back(a, b);
  }
  return out;
}

// F from p (normal m) to the part of `q` where alpha · y > beta.
inline LD point_to_clipped_disk_patch(const ContourFromPoint& from, const DiskPatch& q, LD alpha, LD beta,
                                      const std::vector<LD>& gx, const std::vector<LD>& gw) {
  LD sum = 0;
  // Arcs: the outer one counterclockwise, the inner one back.
  const auto arc_roots = [&](LD rho) {
    std::vector<LD> roots;
    if (alpha != 0 && std::abs(beta / (alpha * rho)) <= 1) {
      const LD s = std::asin(beta / (alpha * rho));
      for (LD base : {s, kPi - s})
        for (int k = -2; k <= 2; ++k) roots.push_back(base + 2 * kPi * k);
    }
    return roots;
  };
  for (const LD rho : {q.r1, q.r0}) {
    if (!(rho > 0)) continue;
    const LD sign = rho == q.r1 ? 1 : -1;
    const auto g = [&](LD t) { return alpha * rho * std::sin(t) - beta; };
    for (const auto& [a, b] : positive_parts(g, q.t0, q.t1, arc_roots(rho)))
      sum += sign * from.arc(rho, a, b, gx, gw);
  }
  // Radial edges: outwards along t0, inwards along t1.
  if (!q.full()) {
    for (const LD t : {q.t0, q.t1}) {
      const LD c = std::cos(t), s = std::sin(t);
      const auto g = [&](LD r) { return alpha * r * s - beta; };
      std::vector<LD> roots;
      if (alpha * s != 0) roots.push_back(beta / (alpha * s));
      for (const auto& [a, b] : positive_parts(g, q.r0, q.r1, roots))
        sum += t == q.t0 ? from.segment(a * c, a * s, b * c, b * s) : from.segment(b * c, b * s, a * c, a * s);
    }
  }
  // The clip line y = yc inside the patch, with the half-plane on its left.
  if (alpha != 0) {
    const LD yc = beta / alpha;
    std::vector<LD> xs;
    for (const LD rho : {q.r0, q.r1})
      if (rho > std::abs(yc)) xs.push_back(std::sqrt(rho * rho - yc * yc)), xs.push_back(-xs.back());
    for (const LD t : {q.t0, q.t1})
      if (std::sin(t) * yc > 0) xs.push_back(yc * std::cos(t) / std::sin(t));
    const auto inside = [&](LD x) { return q.holds(x, yc) ? LD(1) : LD(-1); };
    for (const auto& [a, b] : positive_parts(inside, -q.r1, q.r1, xs))
      sum += alpha > 0 ? from.segment(a, yc, b, yc) : from.segment(b, yc, a, yc);
  }
  return std::abs(sum) / (2 * kPi);
}

// ∫ f over [min cuts, max cuts] to absolute tolerance tol, adaptively between
// neighbouring cuts (sorts `cuts`).
template <class F>
LD adaptive_over_cuts(const F& f, std::vector<LD>& cuts, LD tol) {
  std::sort(cuts.begin(), cuts.end());
  const LD span = cuts.back() - cuts.front();
  LD sum = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) sum += adaptive_gk15(f, cuts[k], cuts[k + 1], tol * (cuts[k + 1] - cuts[k]) / span);
  return sum;
}

// F(pipe patch → disk patch): the pipe of radius R over the contact line
// y = y0, its patch x ∈ [x0, x1] along the axis, ψ ∈ [f0, f1] from the
// contact (within [−π, π]).
inline LD pipe_patch_to_disk_patch(LD R, LD y0, LD x0, LD x1, LD f0, LD f1, const DiskPatch& q, LD tol = 1e-14L) {
  std::vector<LD> gx, gw;
  gauss_legendre(16, gx, gw);
  const auto over_x = [&](LD f) {
    const LD s = std::sin(f), c = std::cos(f);
    ContourFromPoint from{{0, y0 + R * s, R * (1 - c)}, {0, s, -c}};
    const LD alpha = s, beta = R * (1 - c) + y0 * s;
    const auto g = [&](LD x) {
      from.p[0] = x;
      return point_to_clipped_disk_patch(from, q, alpha, beta, gx, gw);
    };
    // Where the clip line, and the line under p, meet the patch's circles
    // and radial edges (near the contact p is near those points).
    std::vector<LD> cuts{x0, x1};
    const auto add = [&](LD x) {
      if (x > x0 && x < x1) cuts.push_back(x);
    };
    for (const LD y : {beta / alpha, from.p[1]}) {
      if (!std::isfinite(y)) continue;
      for (const LD rho : {q.r0, q.r1})
        if (rho > std::abs(y)) add(std::sqrt(rho * rho - y * y)), add(-std::sqrt(rho * rho - y * y));
      if (!q.full())
        for (const LD t : {q.t0, q.t1})
          if (std::sin(t) * y > 0) add(y * std::cos(t) / std::sin(t));
    }
    return adaptive_over_cuts(g, cuts, tol / 8);
  };
  // ψ where the clip line passes a corner of the patch or the centre, or is
  // tangent to one of its circles.
  std::vector<LD> cuts{f0, f1};
  const auto add = [&](LD f) {
    if (f > f0 && f < f1) cuts.push_back(f);
  };
  // Graded towards the contact, where the x integral varies on the scale ψ.
  for (LD f = 0.5L; f > 1e-4L; f /= 4) add(f), add(-f);
  add(0);
  std::vector<LD> ys{0, q.r0, -q.r0, q.r1, -q.r1};
  if (!q.full())
    for (const LD t : {q.t0, q.t1})
      for (const LD rho : {q.r0, q.r1}) ys.push_back(rho * std::sin(t));
  for (const LD y : ys) add(2 * std::atan((y - y0) / R));
  return adaptive_over_cuts(over_x, cuts, tol * (x1 - x0)) / ((f1 - f0) * (x1 - x0));
}

}  // namespace vfs::reference
