#include "solver/contour_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "solver/gauss_legendre.h"
#include "solver/line_arc_edges.h"

namespace vfs {
namespace {

constexpr int kLowOrder = 8, kHighOrder = 12;  // nested pair per interval
constexpr int kMaxDepth = 30;                  // bisections of one interval
constexpr int kSamples = 16;                   // to find the nearest point
constexpr double kGrading = 4.0;               // interval growth away from it

// One edge of the parameter box: a straight line from (u0, v0) to (u1, v1).
struct Edge {
  const Shape* shape;
  double u0, v0, du, dv;
  const Vec3* p;
  const Vec3* m;
  bool line_arc;  // a segment or a circle arc: closed form (line_arc_edges.h)

  Vec3 at(double t) const { return shape->eval(u0 + t * du, v0 + t * dv).x; }
  // m·(R × dR/dt)/|R|², and in `noise` a bound of its round-off: R = x − p
  // carries an absolute error of a few ulps of |x| + |p|, which the cross
  // product passes on undiminished (R and dR are nearly parallel away from
  // the nearest point).
  double integrand(double t, double& noise) const {
    const SurfacePoint s = shape->eval(u0 + t * du, v0 + t * dv);
    const Vec3 r = s.x - *p;
    const Vec3 dr = du * s.xu + dv * s.xv;
    const double r2 = r.squaredNorm();
    if (!(r2 > 0)) return noise = 0, 0.0;
    const double f = m->dot(r.cross(dr)) / r2;
    noise = 8 * std::numeric_limits<double>::epsilon() * (s.x.norm() + p->norm()) *
            m->norm() * dr.norm() / r2;
    return f;
  }
};

// Gauss with n points on [a, b]; `noise` gets the round-off bound of the sum.
double gauss(const Edge& e, double a, double b, int n, double& noise, int64_t& evals) {
  const GaussRule& g = gauss_legendre(n);
  double s = 0, bound = 0;
  for (int k = 0; k < n; ++k) {
    double nk;
    s += g.w[k] * e.integrand(a + g.x[k] * (b - a), nk);
    bound += g.w[k] * nk;
  }
  evals += n;
  noise = bound * (b - a);
  return s * (b - a);
}

double adaptive(const Edge& e, double a, double b, double tol, int depth, int64_t& evals) {
  double noise_lo, noise_hi;
  const double lo = gauss(e, a, b, kLowOrder, noise_lo, evals);
  const double hi = gauss(e, a, b, kHighOrder, noise_hi, evals);
  // The round-off floor: the tolerance halves at every level, the floor
  // does not, so the recursion ends where the digits do.
  const double floor = 2 * (noise_lo + noise_hi);
  if (std::abs(hi - lo) <= std::max(tol, floor) || depth >= kMaxDepth) return hi;
  const double c = 0.5 * (a + b);
  return adaptive(e, a, c, 0.5 * tol, depth + 1, evals) +
         adaptive(e, c, b, 0.5 * tol, depth + 1, evals);
}

// ∫_0^1 of the edge's integrand. Where p comes close to the edge the
// integrand peaks like δ/(δ² + s²): both nested rules could step over the
// peak, so the interval is first cut at the nearest point and graded
// geometrically away from it.
double edge_integral(const Edge& e, double tol, int64_t& evals) {
  // Segments and circle arcs (disks, cylinders, cones): in closed form.
  if (double exact; e.line_arc &&
                    line_arc_edge(*e.shape, e.u0, e.v0, e.du, e.dv, *e.p, *e.m, exact, evals))
    return exact;
  Vec3 x[kSamples + 1];
  double best = 1e300, length = 0;
  int kbest = 0;
  for (int k = 0; k <= kSamples; ++k) {
    x[k] = e.at(double(k) / kSamples);
    if (k > 0) length += (x[k] - x[k - 1]).norm();
    const double d = (x[k] - *e.p).squaredNorm();
    if (d < best) best = d, kbest = k;
  }
  evals += kSamples + 1;
  if (!(length > 0)) return 0.0;  // a pole or an apex: no length, no contribution
  if (std::sqrt(best) > 0.25 * length) return adaptive(e, 0, 1, tol, 0, evals);
  // Golden-section search for the nearest point around the best sample.
  double a = std::max(0.0, double(kbest - 1) / kSamples), b = std::min(1.0, double(kbest + 1) / kSamples);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = (e.at(c) - *e.p).squaredNorm(), fd = (e.at(d) - *e.p).squaredNorm();
  for (int it = 0; it < 60 && b - a > 1e-15; ++it) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = (e.at(c) - *e.p).squaredNorm();
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = (e.at(d) - *e.p).squaredNorm();
  }
  evals += 62;
  const double ts = 0.5 * (a + b);
  const double delta = (e.at(ts) - *e.p).norm();
  // Parameter step that moves about δ/2 along the edge near ts.
  const double step = std::max(0.5 * delta / length, 1e-18);
  std::vector<double> cuts{ts};
  for (double s = step; ts + s < 1; s *= kGrading) cuts.push_back(ts + s);
  for (double s = step; ts - s > 0; s *= kGrading) cuts.push_back(ts - s);
  cuts.push_back(0), cuts.push_back(1);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const double part = tol / double(cuts.size() - 1);
  double sum = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k)
    if (cuts[k + 1] > cuts[k]) sum += adaptive(e, cuts[k], cuts[k + 1], part, 0, evals);
  return sum;
}

}  // namespace

double point_to_region_contour(const Vec3& p, const Vec3& m, const Region& q, bool p_on_q,
                               double tol, int64_t& evaluations) {
  const ParamBox& b = q.box;
  // Counter-clockwise in (u, v): along u at v0, along v at u1, back along u
  // at v1, back along v at u0.
  const bool la = has_line_arc_edges(*q.shape);
  const Edge edges[4] = {{q.shape, b.u0, b.v0, b.du(), 0, &p, &m, la},
                         {q.shape, b.u1, b.v0, 0, b.dv(), &p, &m, la},
                         {q.shape, b.u1, b.v1, -b.du(), 0, &p, &m, la},
                         {q.shape, b.u0, b.v1, 0, -b.dv(), &p, &m, la}};
  const double edge_tol = 0.25 * 2 * std::numbers::pi * tol;
  double sum = 0;
  for (const Edge& e : edges) sum += edge_integral(e, edge_tol, evaluations);
  double value = -q.sign * sum / (2 * std::numbers::pi);
  if (p_on_q) value += m.norm();
  return value;
}

double contour_segment(const Shape& shape, double u0, double v0, double du, double dv, const Vec3& p,
                       const Vec3& m, double tol, int64_t& evaluations) {
  // Adaptive, not the closed form: its callers are sphere pieces, whose
  // edges are neither segments nor circle arcs (and the per-call type test
  // would cost what 2f5f9a1 took out of point_to_region_contour).
  return edge_integral(Edge{&shape, u0, v0, du, dv, &p, &m, false}, tol, evaluations);
}

bool facing_part_is_phi_interval(const Region& q) {
  const ConvexBody body = q.shape->enclosing_body();
  return body.kind == ConvexBody::Kind::cone && q.sign * body.outward_sign > 0;
}

FacingSinusoid facing_sinusoid(const Vec3& p, const Region& q, int64_t& evaluations) {
  const ParamBox& b = q.box;
  const double h = std::abs(q.shape->eval(b.u0, b.v0).xv.norm()) >= std::abs(q.shape->eval(b.u1, b.v0).xv.norm())
                       ? b.u0 : b.u1;
  const auto g = [&](double phi) {
    const SurfacePoint s = q.shape->eval(h, phi);
    return q.sign * s.xu.cross(s.xv).dot(p - s.x);
  };
  const double g0 = g(0), g1 = g(0.5 * std::numbers::pi), g2 = g(std::numbers::pi);
  evaluations += 3;
  const double C = 0.5 * (g0 + g2);
  return {0.5 * (g0 - g2), g1 - C, C};
}

std::vector<std::pair<double, double>> positive_phi_intervals(const FacingSinusoid& g, double v0, double v1) {
  const auto [A, B, C] = g;
  const double rho = std::hypot(A, B);
  std::vector<std::pair<double, double>> parts;
  if (rho <= 1e-15 * std::abs(C)) {
    if (C > 0) parts.push_back({v0, v1});
  } else if (C >= rho) {
    parts.push_back({v0, v1});
  } else if (-C < rho) {
    // Positive where cos(φ − ψ) > −C/ρ: ψ ± α, intersected with [v0, v1]
    // (over every period that meets it).
    const double psi = std::atan2(B, A), alpha = std::acos(std::clamp(-C / rho, -1.0, 1.0));
    const double period = 2 * std::numbers::pi;
    const double k0 = std::floor((v0 - (psi + alpha)) / period);
    for (double k = k0; psi - alpha + k * period < v1; ++k) {
      const double lo = std::max(v0, psi - alpha + k * period);
      const double hi = std::min(v1, psi + alpha + k * period);
      if (hi > lo) parts.push_back({lo, hi});
    }
  }
  return parts;
}

FacingSinusoid front_sinusoid(const Vec3& p, const Vec3& m, const Region& q, int64_t& evaluations) {
  const double h = 0.5 * (q.box.u0 + q.box.u1);
  const auto f = [&](double phi) { return m.dot(q.shape->eval(h, phi).x - p); };
  const double f0 = f(0), f1 = f(0.5 * std::numbers::pi), f2 = f(std::numbers::pi);
  evaluations += 3;
  const double C = 0.5 * (f0 + f2);
  return {0.5 * (f0 - f2), f1 - C, C};
}

double point_to_facing_part_contour(const Vec3& p, const Vec3& m, const Region& q, double tol,
                                    int64_t& evaluations, bool cut_by_tangent_plane) {
  const ParamBox& b = q.box;
  std::vector<std::pair<double, double>> parts =
      positive_phi_intervals(facing_sinusoid(p, q, evaluations), b.v0, b.v1);
  // p's tangent plane along q's generators (parallel cylinders): keep the
  // parts in front of it too; the contour then runs along the cut
  // generators, in the plane, as along any other edge.
  if (cut_by_tangent_plane) {
    const FacingSinusoid front = front_sinusoid(p, m, q, evaluations);
    std::vector<std::pair<double, double>> cut;
    for (const auto& [lo, hi] : parts)
      for (const auto& piece : positive_phi_intervals(front, lo, hi)) cut.push_back(piece);
    parts.swap(cut);
  }
  double sum = 0;
  for (const auto& [lo, hi] : parts) {
    Region part = q;
    part.box.v0 = lo, part.box.v1 = hi;
    sum += point_to_region_contour(p, m, part, false, tol / double(parts.size()), evaluations);
  }
  return sum;
}

}  // namespace vfs
