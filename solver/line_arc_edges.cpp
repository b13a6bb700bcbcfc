#include "solver/line_arc_edges.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/cone.h"
#include "geometry/disk.h"
#include "solver/gauss_legendre.h"

namespace vfs {

// m·(Ra × Rb)/|Ra × Rb| times the angle the segment subtends at p (R × dR is
// constant along it: DESIGN.md §1's polygon term).
bool segment_term(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& m, double& out) {
  const Vec3 ra = a - p, rb = b - p;
  const Vec3 c = ra.cross(rb);
  const double cn = c.norm(), dot = ra.dot(rb);
  if (!(cn > 1e-14 * ra.norm() * rb.norm())) {
    if (dot < 0) return false;  // p on the segment
    out = 0.0;  // p on the segment's line outside it: R ∥ dR
    return true;
  }
  out = m.dot(c) / cn * std::atan2(cn, dot);
  return true;
}

namespace {

// The arc x(φ) = C + ρ (cos φ e1 + sin φ e2), φ from f1 to f2 > f1, in the
// frame's coordinates (p and m given there). With R = x − p,
//   m·(R × x_φ) = N0 + P cos t + Q sin t,  |R|² = C0 − K cos t,  t = φ − ψ,
// ψ the direction of p's projection (distance σ from the axis, height z):
// K = 2ρσ, C0 − K = (ρ − σ)² + z² (the squared distance to the circle's
// nearest point, computed without cancellation), and
//   ∫ = −(P/K) L + (N0 + P C0/K) ∫dt/(C0 − K cos t) + (Q/K) ln(D(t2)/D(t1)).
// N0 + P C0/K = N(0) + (P/K)(C0 − K), with N(0) = m·(R × x_φ) at the nearest
// point formed from ρ − σ and z: both terms vanish as p nears the circle,
// where the integral's other factor grows like 1/distance.
struct Arc {
  double rho, px, py, pz, mx, my, mz;
};

// Near the circle's axis (K ≤ C0/1000), where the closed form would cancel
// terms ~1/σ: |R|² ≈ C0 along the arc and the integrand is analytic in a
// strip |Im φ| < acosh(1000), so 8-point Gauss on pieces ≤ π/2 is exact to
// round-off.
double arc_by_gauss(const Arc& a, double f1, double f2, int64_t& evaluations) {
  const double alpha = a.pz * a.mx - a.mz * a.px, beta = a.pz * a.my - a.mz * a.py;
  const double c0 = a.rho * a.rho + a.px * a.px + a.py * a.py + a.pz * a.pz;
  const int pieces = std::max(1, int(std::ceil((f2 - f1) / (0.5 * std::numbers::pi))));
  const GaussRule& g = gauss_legendre(8);
  const double h = (f2 - f1) / pieces;
  double sum = 0;
  for (int k = 0; k < pieces; ++k)
    for (int q = 0; q < 8; ++q) {
      const double phi = f1 + (k + g.x[q]) * h;
      const double c = std::cos(phi), s = std::sin(phi);
      const double num = a.mz * a.rho * a.rho + a.rho * (alpha * c + beta * s);
      const double den = c0 - 2 * a.rho * (a.px * c + a.py * s);
      sum += g.w[q] * h * num / den;
    }
  evaluations += pieces * 8;
  return sum;
}

// (cos, sin) of half an angle.
struct Half {
  double c, s;
};
Half half_of(double angle) { return {std::cos(0.5 * angle), std::sin(0.5 * angle)}; }
// cos and sin of (x − y)/2 from those of x/2 and y/2.
Half half_difference(const Half& x, const Half& y) { return {x.c * y.c + x.s * y.s, x.s * y.c - x.c * y.s}; }

double arc_closed(const Arc& a, double f1, double f2) {
  const double sigma = std::hypot(a.px, a.py);
  const double cp = a.px / sigma, sp = a.py / sigma;  // ψ, the direction of p's projection
  // ψ/2 (in (−π/2, π/2]) by the half-angle formulas, from the larger one.
  Half hpsi;
  if (cp >= 0) {
    hpsi.c = std::sqrt(0.5 * (1 + cp)), hpsi.s = sp / (2 * hpsi.c);
  } else {
    hpsi.s = std::copysign(std::sqrt(0.5 * (1 - cp)), sp), hpsi.c = sp / (2 * hpsi.s);
  }
  const double mr = a.mx * cp + a.my * sp, mt = a.my * cp - a.mx * sp;
  const double gap = a.rho - sigma;
  const double dm = gap * gap + a.pz * a.pz;
  const double sum_r = a.rho + sigma;
  const double dp = sum_r * sum_r + a.pz * a.pz;
  const double k = 2 * a.rho * sigma;
  const double s = std::sqrt(dm * dp);
  const double p_over_k = (a.pz * mr - a.mz * sigma) / (2 * sigma);
  const double q_over_k = a.pz * mt / (2 * sigma);
  const double e = a.rho * (a.mz * gap + a.pz * mr) + p_over_k * dm;
  // Pieces of at most π keep the angle of the atan2 form below in (0, π).
  const bool two = f2 - f1 > std::numbers::pi;
  const double ends[3] = {f1, two ? 0.5 * (f1 + f2) : f2, f2};
  Half at_end[3];
  for (int j = 0; j <= (two ? 2 : 1); ++j) at_end[j] = half_of(ends[j]);
  double sum = 0;
  for (int j = 0; j < (two ? 2 : 1); ++j) {
    const double h = ends[j + 1] - ends[j];
    const Half t1 = half_difference(at_end[j], hpsi), t2 = half_difference(at_end[j + 1], hpsi);
    const double sin_half_h = half_difference(at_end[j + 1], at_end[j]).s;
    // ∫ dt/(C0 − K cos t) = (2/S) [atan(√(Dp/Dm) tan(t/2))], S = √(Dm Dp),
    // the difference of the two atans as one atan2 (no branch at t = ±π).
    const double integral = 2 / s * std::atan2(s * sin_half_h, dm * t1.c * t2.c + dp * t1.s * t2.s);
    const double d1 = dm + 2 * k * t1.s * t1.s, d2 = dm + 2 * k * t2.s * t2.s;
    sum += -p_over_k * h + e * integral + q_over_k * std::log(d2 / d1);
  }
  return sum;
}

}  // namespace

bool has_line_arc_edges(const Shape& shape) {
  return dynamic_cast<const Disk*>(&shape) != nullptr || dynamic_cast<const Cone*>(&shape) != nullptr;
}

bool arc_term(const Vec3& c, const Vec3& e1, const Vec3& e2, double rho, double f_from, double f_to,
              const Vec3& p, const Vec3& m, double& out, int64_t& evaluations) {
  if (!(rho > 0) || f_from == f_to) return out = 0.0, true;  // the centre of a disk, an apex
  const Vec3 axis = e1.cross(e2), d = p - c;
  const Arc a{rho, d.dot(e1), d.dot(e2), d.dot(axis), m.dot(e1), m.dot(e2), m.dot(axis)};
  const double f1 = std::min(f_from, f_to), f2 = std::max(f_from, f_to);
  const double sigma = std::hypot(a.px, a.py);
  const double c0 = rho * rho + sigma * sigma + a.pz * a.pz;
  double value;
  if (2 * rho * sigma <= 1e-3 * c0) {
    value = arc_by_gauss(a, f1, f2, evaluations);
  } else {
    const double gap = rho - sigma;
    if (!(gap * gap + a.pz * a.pz > 1e-24 * rho * rho)) return false;  // p on the circle
    value = arc_closed(a, f1, f2);
    ++evaluations;
  }
  out = f_to > f_from ? value : -value;
  return true;
}

bool line_arc_edge(const Shape& shape, double u0, double v0, double du, double dv, const Vec3& p,
                   const Vec3& m, double& out, int64_t& evaluations) {
  evaluations += 2;
  if (dv == 0)  // along u at constant φ: a radial segment or a generator
    return segment_term(shape.eval(u0, v0).x, shape.eval(u0 + du, v0).x, p, m, out);
  // Along φ at constant u: for both shapes x_φ = ρ (−sin φ e1 + cos φ e2),
  // so two evaluations give the circle.
  const SurfacePoint s0 = shape.eval(u0, 0), s1 = shape.eval(u0, 0.5 * std::numbers::pi);
  const double rho = s0.xv.norm();
  if (!(rho > 0)) return out = 0.0, true;
  const Vec3 e1 = -s1.xv / rho, e2 = s0.xv / rho;
  return arc_term(s0.x - rho * e1, e1, e2, rho, v0, v0 + dv, p, m, out, evaluations);
}

}  // namespace vfs
