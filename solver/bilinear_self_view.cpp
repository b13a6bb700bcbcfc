#include "solver/bilinear_self_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/gauss_legendre.h"

namespace vfs {

namespace {

// Nested Gauss orders of a wedge, its widest angle before it is cut (the
// kernel's complex poles in the angle come within about the wedge's own
// width of it), and how often it may be bisected.
constexpr int kLowOrder = 6;
constexpr int kHighOrder = 10;
constexpr double kMaxSpan = std::numbers::pi / 6;
constexpr int kMaxDepth = 30;

struct Offset {
  double u, v;  // Δu, Δv
};

// The surface at p: the kernel K² Δu² Δv² / (π |r|⁴) with
// r = x_u Δu + x_v Δv + d Δu Δv.
struct AtPoint {
  Vec3 xu, xv, d;
  double k2_over_pi;
  Vec3 linear(const Offset& e) const { return e.u * xu + e.v * xv; }
};

double triple(const BilinearMap& m) { return m.b.dot(m.c.cross(m.d)); }

// The triangle p, p + P1, p + P2 in Duffy coordinates: Δ = ξ (P1 + η (P2 −
// P1)), dΔ = ξ |P1 × P2| dξ dη, and with e = P1 + η (P2 − P1) the kernel
// times the Jacobian is K² e_u² e_v² |P1 × P2| ξ / (π |x_u e_u + x_v e_v +
// ξ d e_u e_v|⁴): analytic, nothing singular left at p.
class Triangle {
 public:
  Triangle(const AtPoint& at, Offset p1, Offset p2)
      : at_(at), p1_(p1), p2_(p2), jacobian_(std::abs(p1.u * p2.v - p1.v * p2.u)) {}

  double integrate(double tol, int64_t& evals) const { return cell(0, 1, 0, 1, tol, 0, evals); }

 private:
  Offset along(double eta) const { return {p1_.u + eta * (p2_.u - p1_.u), p1_.v + eta * (p2_.v - p1_.v)}; }

  double span(double e0, double e1) const {
    const Vec3 a = at_.linear(along(e0)), b = at_.linear(along(e1));
    return std::atan2(a.cross(b).norm(), a.dot(b));
  }

  double rule(double x0, double x1, double e0, double e1, int n, int64_t& evals) const {
    const GaussRule& g = gauss_legendre(n);
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      const Offset e = along(e0 + g.x[j] * (e1 - e0));
      const Vec3 lin = at_.linear(e);
      const double uv = e.u * e.v, top = uv * uv;
      double inner = 0;
      for (int i = 0; i < n; ++i) {
        const double xi = x0 + g.x[i] * (x1 - x0);
        const double w2 = (lin + (xi * uv) * at_.d).squaredNorm();
        inner += g.w[i] * xi / (w2 * w2);
      }
      sum += g.w[j] * top * inner;
    }
    evals += n * n;
    return sum * at_.k2_over_pi * jacobian_ * (x1 - x0) * (e1 - e0);
  }

  // Wider than kMaxSpan: cut in the angle. Else two orders, and where they
  // differ by more than the share, the direction least resolved (ξ's
  // length against the angle's share of kMaxSpan) is halved.
  double cell(double x0, double x1, double e0, double e1, double tol, int depth, int64_t& evals) const {
    const double angle = span(e0, e1);
    const bool cut_angle = angle > kMaxSpan;
    if (!cut_angle || depth >= kMaxDepth) {
      const double lo = rule(x0, x1, e0, e1, kLowOrder, evals);
      const double hi = rule(x0, x1, e0, e1, kHighOrder, evals);
      const double diff = std::abs(hi - lo);
      // Below the digits of the sum itself there is nothing to gain.
      if (diff <= tol || diff <= 1e-13 * std::abs(hi) || depth >= kMaxDepth) return hi;
    }
    if (cut_angle || angle / kMaxSpan >= x1 - x0) {
      const double m = 0.5 * (e0 + e1);
      return cell(x0, x1, e0, m, 0.5 * tol, depth + 1, evals) + cell(x0, x1, m, e1, 0.5 * tol, depth + 1, evals);
    }
    const double m = 0.5 * (x0 + x1);
    return cell(x0, m, e0, e1, 0.5 * tol, depth + 1, evals) + cell(m, x1, e0, e1, 0.5 * tol, depth + 1, evals);
  }

  const AtPoint& at_;
  Offset p1_, p2_;
  double jacobian_;
};

// The rectangle between p and p + (su a, sv b), a, b ≥ 0: its two
// triangles from p.
double corner_rectangle(const AtPoint& at, double su, double sv, double a, double b, double tol,
                        int64_t& evals) {
  if (!(a > 0 && b > 0)) return 0;
  const Offset pa{su * a, 0}, pab{su * a, sv * b}, pb{0, sv * b};
  return Triangle(at, pa, pab).integrate(0.5 * tol, evals) + Triangle(at, pab, pb).integrate(0.5 * tol, evals);
}

}  // namespace

bool same_bilinear_surface(const Region& a, const Region& b) {
  return a.shape == b.shape && a.sign == b.sign && !a.shape->planar() && a.shape->bilinear_map() != nullptr;
}

Facing bilinear_facing(const Region& a, const Region& b) {
  // The sign of Δ over the two ranges: +1 or −1 when they are apart or
  // touch, 0 when they overlap.
  const auto side = [](double a0, double a1, double b0, double b1) { return b0 >= a1 ? 1 : b1 <= a0 ? -1 : 0; };
  const int su = side(a.box.u0, a.box.u1, b.box.u0, b.box.u1);
  const int sv = side(a.box.v0, a.box.v1, b.box.v0, b.box.v1);
  if (su == 0 || sv == 0) return Facing::partial;
  const double sigma = a.sign * triple(*a.shape->bilinear_map());
  return sigma * su * sv > 0 ? Facing::all : Facing::none;
}

double point_to_bilinear_part(const Region& q, double u, double v, double tol, int64_t& evaluations) {
  const BilinearMap& m = *q.shape->bilinear_map();
  const double k = triple(m);
  const AtPoint at{m.b + v * m.d, m.c + u * m.d, m.d, k * k / std::numbers::pi};
  // The quadrants p faces: sign · K Δu Δv > 0.
  const double sigma = q.sign * k > 0 ? 1 : -1;
  const ParamBox& box = q.box;
  double sum = 0;
  for (double su : {1.0, -1.0}) {
    const double sv = sigma * su;
    // The quadrant's part of the box, in offsets from p: [a0, a1] × [b0, b1].
    const double a0 = std::max(0.0, su > 0 ? box.u0 - u : u - box.u1), a1 = su > 0 ? box.u1 - u : u - box.u0;
    const double b0 = std::max(0.0, sv > 0 ? box.v0 - v : v - box.v1), b1 = sv > 0 ? box.v1 - v : v - box.v0;
    if (!(a1 > a0 && b1 > b0)) continue;
    const double share = 0.125 * tol;
    sum += corner_rectangle(at, su, sv, a1, b1, share, evaluations) -
           corner_rectangle(at, su, sv, a0, b1, share, evaluations) -
           corner_rectangle(at, su, sv, a1, b0, share, evaluations) +
           corner_rectangle(at, su, sv, a0, b0, share, evaluations);
  }
  return std::max(sum, 0.0);
}

}  // namespace vfs
