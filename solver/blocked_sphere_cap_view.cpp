#include "solver/blocked_sphere_cap_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "solver/gauss_legendre.h"

namespace vfs {
namespace {

constexpr double kPi = std::numbers::pi, kTwoPi = 2 * kPi;
constexpr int kLow = 12, kHigh = 20, kMaxDepth = 20;

// The φ-measure of latitude θ inside the cap x̂·ĉ ≥ κ, within [φ0, φ1].
struct Latitude {
  double cz, rc, psi, kappa, phi0, phi1;
  bool full;  // the box spans 360°
  double operator()(double theta) const {
    const double S = std::sin(theta) * rc, Cq = kappa - std::cos(theta) * cz;
    const double span = phi1 - phi0;
    if (!(S > 0)) return Cq <= 0 ? span : 0.0;
    const double q = Cq / S;
    if (q <= -1) return span;
    if (q >= 1) return 0.0;
    const double w = std::acos(q);
    if (full) return 2 * w;
    double L = 0;
    for (double k = std::floor((phi0 - psi - w) / kTwoPi); psi - w + k * kTwoPi < phi1; ++k)
      L += std::max(0.0, std::min(phi1, psi + w + k * kTwoPi) - std::max(phi0, psi - w + k * kTwoPi));
    return L;
  }
  // L(θ) = α + β w(θ) on a piece where no bound changes branch (w clamped
  // to [0, π]); the branch each bound takes at θ.
  void branches(double theta, double& alpha, double& beta) const {
    alpha = beta = 0;
    const double S = std::sin(theta) * rc, Cq = kappa - std::cos(theta) * cz;
    const double w = !(S > 0) ? (Cq <= 0 ? kPi : 0.0) : std::acos(std::clamp(Cq / S, -1.0, 1.0));
    if (full) return void(beta = 2);
    for (double k = std::floor((phi0 - psi - w) / kTwoPi); psi - w + k * kTwoPi < phi1; ++k) {
      const double hi = psi + w + k * kTwoPi, lo = psi - w + k * kTwoPi;
      if (std::min(phi1, hi) <= std::max(phi0, lo)) continue;
      if (phi1 < hi) alpha += phi1;
      else alpha += psi + k * kTwoPi, beta += 1;
      if (phi0 > lo) alpha -= phi0;
      else alpha -= psi + k * kTwoPi, beta += 1;
    }
  }
};

// Half the area of the cap θ' ≤ θ about the pole intersected with the cap
// of angular radius g about a point at angle d from the pole: the integral
// of sin θ' w(θ') over [0, θ]. Gauss–Bonnet on the lens: 2(π − γ) −
// 2 φ1 cos θ − 2 φ2 cos g, φ1, φ2 the half-arcs seen from the two centres
// and γ the circles' angle at a crossing, all three from one √Δ (Δ the
// Gram determinant of the centres and a crossing): near tangency √Δ is
// ill-conditioned, but the area depends on it only at third order.
double half_lens(double theta, double cg, double cd) {
  if (!(theta > 0)) return 0.0;
  const double ct = std::cos(theta);
  // Where the circles do not cross, s = 0 and each angle is 0 or π by the
  // sign of its cosine: one cap inside the other, apart, or together
  // covering the sphere all come out of the same formula.
  const double s = std::sqrt(std::max(0.0, 1 - ct * ct - cg * cg - cd * cd + 2 * ct * cg * cd));
  const double p1 = std::atan2(s, cg - ct * cd), p2 = std::atan2(s, ct - cg * cd), ga = std::atan2(s, cd - ct * cg);
  return (kPi - ga) - p1 * ct - p2 * cg;
}

double gauss(const Latitude& f, double a, double b, const GaussRule& g) {
  double s = 0;
  for (size_t i = 0; i < g.x.size(); ++i) {
    const double t = g.x[i], th = a + (b - a) * t * t * (3 - 2 * t);
    s += g.w[i] * 6 * t * (1 - t) * std::sin(th) * f(th);
  }
  return s * (b - a);
}

double piece(const Latitude& f, double a, double b, double tol, int depth, int64_t& evaluations) {
  const double lo = gauss(f, a, b, gauss_legendre(kLow)), hi = gauss(f, a, b, gauss_legendre(kHigh));
  evaluations += kLow + kHigh;
  if (std::abs(hi - lo) <= tol || depth >= kMaxDepth) return hi;
  const double mid = 0.5 * (a + b);
  return piece(f, a, mid, 0.5 * tol, depth + 1, evaluations) + piece(f, mid, b, 0.5 * tol, depth + 1, evaluations);
}

}  // namespace

bool concentric_sphere_target(const Region& q, const Vec3& bc, double br, SphereTarget& t) {
  const ConvexBody body = q.shape->enclosing_body();
  if (body.kind != ConvexBody::Kind::ball || !(q.sign * body.outward_sign < 0)) return false;
  const double R = body.radius, scale = R + br + body.center.norm();
  if (!(R > br * (1 + 1e-9)) || (body.center - bc).norm() > 1e-12 * scale) return false;
  const Vec3 c = body.center;
  t.c = c, t.R = R;
  t.a = (q.shape->eval(0, 0).x - c) / R;
  t.e1 = (q.shape->eval(0.5 * kPi, 0).x - c) / R;
  t.e2 = (q.shape->eval(0.5 * kPi, 0.5 * kPi).x - c) / R;
  for (const auto& [th, ph] : {std::pair{1.0, 2.0}, std::pair{2.5, 4.0}}) {
    const Vec3 model = c + R * (std::sin(th) * (std::cos(ph) * t.e1 + std::sin(ph) * t.e2) + std::cos(th) * t.a);
    if ((q.shape->eval(th, ph).x - model).norm() > 1e-12 * scale) return false;
  }
  return true;
}

bool ball_hidden_view_on_sphere(const Vec3& p, const Vec3& m, const Region& q, const SphereTarget& t, double br,
                                double tol, int64_t& evaluations, double& out) {
  const Vec3 rel = p - t.c;
  const double R = t.R, mn = m.norm();
  if (std::abs(rel.norm() - R) > 1e-9 * R || !(mn > 0) || (m / mn + rel / R).norm() > 1e-9) return false;
  // The cap's centre −p̂ in the target's frame, and its bound κ.
  const Vec3 ch = -rel / R;
  const double cx = ch.dot(t.e1), cy = ch.dot(t.e2), cz = ch.dot(t.a);
  const double ratio = br / R, kappa = 1 - 2 * ratio * ratio;
  const ParamBox& box = q.box;
  const bool full = box.v1 - box.v0 >= kTwoPi * (1 - 1e-15);
  const Latitude f{cz, std::hypot(cx, cy), std::atan2(cy, cx), kappa, box.v0, box.v1, full};
  // Breakpoints: latitudes tangent to the cap's circle (|q| = 1: θ = ±θc ± g
  // mod 2π), and where the circle crosses a box meridian.
  std::array<double, 32> br_;
  int nb = 0;
  br_[nb++] = box.u0, br_[nb++] = box.u1;
  const double thc = std::atan2(f.rc, cz), g = std::acos(std::clamp(kappa, -1.0, 1.0));
  for (double base : {thc, -thc})
    for (double sgn : {-1.0, 1.0})
      for (double k : {-1.0, 0.0, 1.0}) br_[nb++] = base + sgn * g + k * kTwoPi;
  if (!full)
    for (double phk : {box.v0, box.v1}) {
      const double A = cz, B = f.rc * std::cos(phk - f.psi), h = std::hypot(A, B);
      if (h > 0 && std::abs(kappa) <= h) {
        const double at = std::atan2(B, A), dl = std::acos(kappa / h);
        for (double k : {-1.0, 0.0, 1.0}) br_[nb++] = at + dl + k * kTwoPi, br_[nb++] = at - dl + k * kTwoPi;
      }
    }
  std::sort(br_.begin(), br_.begin() + nb);
  const double tol_area = 4 * kPi * tol / mn;
  double area = 0;
  int pieces = 0;
  for (int k = 0; k + 1 < nb; ++k) pieces += br_[k] >= box.u0 && br_[k + 1] <= box.u1 && br_[k + 1] > br_[k];
  const double cd = std::cos(thc), cg = std::cos(g);
  for (int k = 0; k + 1 < nb; ++k) {
    const double a = std::max(br_[k], box.u0), b = std::min(br_[k + 1], box.u1);
    if (!(b > a)) continue;
    // Exact where the branches agree at two inner points (they always
    // should between breakpoints); else Gauss, adaptive.
    double al1, be1, al2, be2;
    f.branches(a + (b - a) / 3, al1, be1);
    f.branches(a + 2 * (b - a) / 3, al2, be2);
    ++evaluations;
    if (al1 == al2 && be1 == be2)
      area += al1 * (std::cos(a) - std::cos(b)) + be1 * (half_lens(b, cg, cd) - half_lens(a, cg, cd));
    else
      area += piece(f, a, b, tol_area / std::max(pieces, 1), 0, evaluations);
  }
  out = mn * area / (4 * kPi);
  return true;
}

}  // namespace vfs
