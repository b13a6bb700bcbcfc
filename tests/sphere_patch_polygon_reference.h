#pragma once
// Independent reference for a sphere patch → a planar polygon (a ball inside
// a cube, say), in long double: over the patch, in (θ, φ), nested adaptive
// Gauss–Kronrod (7, 15) of the exact point-to-polygon view factor of each
// sphere point, the polygon first clipped by that point's tangent plane.
// Nothing else can block such a pair when the polygon is outside the ball
// and no third surface is in between (a point of a ball sees only its
// tangent half-space, which the ball does not enter). None of the solver's
// code: not its contour integrals, not its point-to-polygon formula.
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace vfs::reference {

using LDv = std::array<long double, 3>;

inline LDv sub(const LDv& a, const LDv& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline long double dot(const LDv& a, const LDv& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline LDv cross(const LDv& a, const LDv& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline long double norm(const LDv& a) { return std::sqrt(dot(a, a)); }

// F(dA at x, unit normal n → convex polygon P) with P clipped to the
// half-space n·(y − x) ≥ 0 (what x can see): the edge sum
// |Σ n·(a × b)/|a × b| · ∠(a, b)| / 2π, a and b an edge's ends from x.
inline long double point_to_clipped_polygon(const LDv& x, const LDv& n, const std::vector<LDv>& poly) {
  std::vector<LDv> q;
  const size_t N = poly.size();
  for (size_t i = 0; i < N; ++i) {  // Sutherland–Hodgman against one plane
    const LDv &a = poly[i], &b = poly[(i + 1) % N];
    const long double da = dot(n, sub(a, x)), db = dot(n, sub(b, x));
    if (da >= 0) q.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const long double t = da / (da - db);
      q.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
  }
  if (q.size() < 3) return 0;
  long double s = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    const LDv a = sub(q[i], x), b = sub(q[(i + 1) % q.size()], x), c = cross(a, b);
    const long double cn = norm(c);
    if (cn > 0) s += dot(n, c) / cn * std::atan2(cn, dot(a, b));
  }
  return std::abs(s) / (2 * std::numbers::pi_v<long double>);
}

// ∫ f over [a, b] to absolute tolerance tol: Gauss–Kronrod (7, 15), halved
// where the two differ by more than the interval's share of tol.
template <class F>
long double adaptive_gk15(const F& f, long double a, long double b, long double tol, int depth = 0) {
  static const long double xk[8] = {0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
                                    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
                                    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
                                    0.207784955007898467600689403773245L, 0.0L};
  static const long double wk[8] = {0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
                                    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
                                    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
                                    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  static const long double wg[4] = {0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
                                    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
  const long double c = (a + b) / 2, h = (b - a) / 2;
  long double k = wk[7] * f(c), g = wg[3] * f(c);
  for (int i = 0; i < 7; ++i) {
    const long double fl = f(c - h * xk[i]), fr = f(c + h * xk[i]);
    k += wk[i] * (fl + fr);
    if (i % 2 == 1) g += wg[i / 2] * (fl + fr);
  }
  k *= h, g *= h;
  if (std::abs(k - g) <= tol || depth >= 40) return k;
  return adaptive_gk15(f, a, c, tol / 2, depth + 1) + adaptive_gk15(f, c, b, tol / 2, depth + 1);
}

// F(patch θ ∈ [t0, t1], φ ∈ [p0, p1] of the sphere c + R(sin θ cos φ e1 +
// sin θ sin φ e2 + cos θ e3) → polygon), each integral to absolute
// tolerance tol (relative to the patch area).
inline long double sphere_patch_to_polygon(const LDv& c, long double R, const LDv& e1, const LDv& e2, const LDv& e3,
                                           long double t0, long double t1, long double p0, long double p1,
                                           const std::vector<LDv>& poly, long double tol) {
  const long double area = R * R * (p1 - p0) * (std::cos(t0) - std::cos(t1));
  const auto over_phi = [&](long double t) {
    const long double st = std::sin(t), ct = std::cos(t);
    const auto f = [&](long double p) {
      const long double sp = std::sin(p), cp = std::cos(p);
      LDv n;
      for (int k = 0; k < 3; ++k) n[k] = st * cp * e1[k] + st * sp * e2[k] + ct * e3[k];
      const LDv x = {c[0] + R * n[0], c[1] + R * n[1], c[2] + R * n[2]};
      return point_to_clipped_polygon(x, n, poly);
    };
    return R * R * st * adaptive_gk15(f, p0, p1, tol * area / ((t1 - t0) * R * R));
  };
  return adaptive_gk15(over_phi, t0, t1, tol * area) / area;
}

// The same for a patch h ∈ [h0, h1], φ ∈ [p0, p1] of the outside of the
// cone c + h e3 + ρ(h) (cos φ e1 + sin φ e2), ρ = r0 + k h (k = 0: a
// cylinder): a tube or a frustum standing on a plate, each point seeing the
// plate clipped by its tangent plane; unit normal (r̂ − k e3) / √(1 + k²),
// area element ρ √(1 + k²).
inline long double cone_patch_to_polygon(const LDv& c, long double r0, long double k, const LDv& e1, const LDv& e2,
                                         const LDv& e3, long double h0, long double h1, long double p0,
                                         long double p1, const std::vector<LDv>& poly, long double tol) {
  const long double w = std::sqrt(1 + k * k);
  const long double area = (p1 - p0) * w * (r0 * (h1 - h0) + k * (h1 * h1 - h0 * h0) / 2);
  const auto over_phi = [&](long double h) {
    const long double rho = r0 + k * h;
    const auto f = [&](long double p) {
      LDv n, x;
      for (int j = 0; j < 3; ++j) {
        const long double radial = std::cos(p) * e1[j] + std::sin(p) * e2[j];
        x[j] = c[j] + h * e3[j] + rho * radial;
        n[j] = (radial - k * e3[j]) / w;
      }
      return point_to_clipped_polygon(x, n, poly);
    };
    return rho * w * adaptive_gk15(f, p0, p1, tol * area / ((h1 - h0) * rho * w));
  };
  return adaptive_gk15(over_phi, h0, h1, tol * area) / area;
}

}  // namespace vfs::reference
