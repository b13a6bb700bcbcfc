#include "solver/point_to_region.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver/gauss_legendre.h"
#include "solver/illinois_root.h"
#include "solver/point_set.h"

namespace vfs {
namespace {

constexpr int kSamples = 16;  // sign-change search: intervals per line
constexpr int kMaxExtra = 16;  // extra samples per line (turning points)

struct Integrand {
  const Vec3& p;
  const Vec3& m;
  const Region& q;
  int64_t& evals;

  // The two cosines' numerators (emitter side, receiver side) and the kernel.
  void at(double u, double v, double& c1, double& c2, double& f) const {
    ++evals;
    const SurfacePoint s = q.shape->eval(u, v);
    const Vec3 r = s.x - p;
    const Vec3 n = q.sign * s.xu.cross(s.xv);
    c1 = m.dot(r);
    c2 = -n.dot(r);
    const double r2 = r.squaredNorm();
    f = (c1 > 0 && c2 > 0 && r2 > 0) ? c1 * c2 / (std::numbers::pi * r2 * r2) : 0.0;
  }
};

// Roots of both cosines along a line on [a, b], where sampling shows a sign
// change, refined by the Illinois variant of regula falsi. `g(t, c1, c2)`
// fills both cosines. Besides uniform samples, `extra` points inside (a, b)
// are sampled: near a turning point of the cut, its two roots on a line are
// closer than the uniform spacing but straddle the turning point's position.
template <class G>
void roots_on_line(const G& g, double a, double b, std::vector<double>& out,
                   const std::vector<double>& extra = {}) {
  double ts[kSamples + 1 + kMaxExtra], c1[kSamples + 1 + kMaxExtra], c2[kSamples + 1 + kMaxExtra];
  int n = 0;
  for (int k = 0; k <= kSamples; ++k) ts[n++] = a + (b - a) * k / kSamples;
  for (double t : extra)
    if (t > a && t < b && n < kSamples + 1 + kMaxExtra) ts[n++] = t;
  std::sort(ts, ts + n);
  for (int k = 0; k < n; ++k) g(ts[k], c1[k], c2[k]);
  for (int which = 0; which < 2; ++which) {
    const double* c = which == 0 ? c1 : c2;
    for (int k = 0; k + 1 < n; ++k) {
      if ((c[k] > 0) == (c[k + 1] > 0)) continue;
      out.push_back(illinois_root(
          [&](double t) {
            double v1, v2;
            g(t, v1, v2);
            return which == 0 ? v1 : v2;
          },
          ts[k], ts[k + 1], c[k], c[k + 1]));
    }
  }
}

// Sorted breakpoints: the ends plus the roots found inside.
std::vector<double> breakpoints(double a, double b, std::vector<double> roots) {
  roots.push_back(a);
  roots.push_back(b);
  std::sort(roots.begin(), roots.end());
  std::vector<double> out;
  for (double t : roots)
    if (out.empty() || t - out.back() > 1e-14 * (b - a)) out.push_back(std::clamp(t, a, b));
  if (out.back() != b) out.back() = b;
  return out;
}

}  // namespace

namespace {

// Turning points of the cut curves {c = 0} with respect to u (where the
// curve is tangent to a u = const line): solutions of c = 0, ∂c/∂v = 0,
// found by Newton's method (finite-difference derivatives) from the cells of
// a sample grid where both c and ∂c/∂v change sign. Appends their u.
void turning_points(const Integrand& I, const ParamBox& box, std::vector<double>& out_u,
                    std::vector<double>& out_v) {
  constexpr int G = 16;
  const double hv = 1e-5 * box.dv(), hu = 1e-5 * box.du();
  // Both cosines and their v-derivatives (central differences) on the grid.
  double c[2][G + 1][G + 1], d[2][G + 1][G + 1];
  for (int i = 0; i <= G; ++i)
    for (int k = 0; k <= G; ++k) {
      const double u = box.u0 + box.du() * i / G, v = box.v0 + box.dv() * k / G;
      double f, a1, a2, b1, b2;
      I.at(u, v, c[0][i][k], c[1][i][k], f);
      I.at(u, v + hv, a1, a2, f);
      I.at(u, v - hv, b1, b2, f);
      d[0][i][k] = a1 - b1;
      d[1][i][k] = a2 - b2;
    }
  auto at = [&](double u, double v, int which) {
    double c1, c2, f;
    I.at(u, v, c1, c2, f);
    return which == 0 ? c1 : c2;
  };
  for (int which = 0; which < 2; ++which) {
    auto F = [&](double u, double v, double& f1, double& f2) {
      f1 = at(u, v, which);
      f2 = (at(u, v + hv, which) - at(u, v - hv, which)) / (2 * hv);
    };
    // Does c change sign over the corners of cell (i, k)? Of ∂c/∂v?
    auto changes = [&](const double (&g)[G + 1][G + 1], int i, int k) {
      bool pos = false, neg = false;
      for (int di = 0; di < 2; ++di)
        for (int dk = 0; dk < 2; ++dk) (g[i + di][k + dk] > 0 ? pos : neg) = true;
      return pos && neg;
    };
    for (int i = 0; i < G; ++i)
      for (int k = 0; k < G; ++k) {
        // Candidates: ∂c/∂v changes sign here and c here or in a u-neighbour
        // (a shallow turn may stay inside one row of cells).
        if (!changes(d[which], i, k)) continue;
        if (!(changes(c[which], i, k) || (i > 0 && changes(c[which], i - 1, k)) ||
              (i + 1 < G && changes(c[which], i + 1, k))))
          continue;
        double u = box.u0 + box.du() * (i + 0.5) / G, v = box.v0 + box.dv() * (k + 0.5) / G;
        bool converged = false;
        for (int it = 0; it < 30; ++it) {
          double f1, f2, a1, a2, b1, b2;
          F(u, v, f1, f2);
          F(u + hu, v, a1, a2);
          F(u, v + hv, b1, b2);
          const double j11 = (a1 - f1) / hu, j12 = (b1 - f1) / hv;
          const double j21 = (a2 - f2) / hu, j22 = (b2 - f2) / hv;
          const double det = j11 * j22 - j12 * j21;
          if (det == 0 || !std::isfinite(det)) break;
          const double du = (f1 * j22 - f2 * j12) / det, dv = (j11 * f2 - j21 * f1) / det;
          u -= du, v -= dv;
          if (!(u > box.u0 && u < box.u1 && v > box.v0 && v < box.v1)) break;
          // Finite differences leave ~1e-11 of noise in the steps.
          if (std::abs(du) < 1e-10 * box.du() && std::abs(dv) < 1e-10 * box.dv()) {
            converged = true;
            break;
          }
        }
        if (converged) out_u.push_back(u), out_v.push_back(v);
      }
  }
}

// s(t) = 3t² − 2t³ maps [0, 1] onto itself with s' = 0 at both ends: the
// (u − u*)^(k/2) behaviour of the line integral where the cut curve turns
// (or meets the box edge) becomes smooth in t, so Gauss converges again.
inline double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }
inline double smoothstep_slope(double t) { return 6.0 * t * (1.0 - t); }

}  // namespace

double point_to_region(const Vec3& p, const Vec3& m, const Region& q, int order,
                       int64_t& evaluations) {
  const Integrand I{p, m, q, evaluations};
  const ParamBox& box = q.box;
  const GaussRule& rule = gauss_legendre(order);
  auto along_v = [&](double u) {
    return [&, u](double v, double& c1, double& c2) { double f; I.at(u, v, c1, c2, f); };
  };

  // Where the visible set on a u = const line changes topology, the line
  // integral is not smooth in u: split there. Those places are where the
  // cut meets the v = v0, v1 edges (found as roots) and where it turns.
  std::vector<double> uroots;
  for (double v : {box.v0, box.v1})
    roots_on_line([&](double u, double& c1, double& c2) { double f; I.at(u, v, c1, c2, f); },
                  box.u0, box.u1, uroots);
  std::vector<double> turning_v;
  turning_points(I, box, uroots, turning_v);
  const std::vector<double> us = breakpoints(box.u0, box.u1, std::move(uroots));

  double total = 0.0;
  std::vector<double> vroots;
  for (size_t iu = 0; iu + 1 < us.size(); ++iu) {
    const double ua = us[iu], ub = us[iu + 1];
    for (int a = 0; a < order; ++a) {
      const double u = ua + smoothstep(rule.x[a]) * (ub - ua);
      const double wu = rule.w[a] * smoothstep_slope(rule.x[a]) * (ub - ua);
      vroots.clear();
      roots_on_line(along_v(u), box.v0, box.v1, vroots, turning_v);
      const std::vector<double> vs = breakpoints(box.v0, box.v1, vroots);
      double line = 0.0;
      for (size_t iv = 0; iv + 1 < vs.size(); ++iv) {
        const double va = vs[iv], vb = vs[iv + 1];
        double c1, c2, f;
        I.at(u, 0.5 * (va + vb), c1, c2, f);
        if (!(c1 > 0 && c2 > 0)) continue;  // this piece is not visible
        // The kernel vanishes linearly at the cut: smooth up to the ends.
        double piece = 0.0;
        for (int b = 0; b < order; ++b) {
          I.at(u, va + rule.x[b] * (vb - va), c1, c2, f);
          piece += rule.w[b] * f;
        }
        line += piece * (vb - va);
      }
      total += wu * line;
    }
  }
  return total;
}

double partial_pair(const Region& a, const Region& b, int order, int inner_order,
                    int64_t& evaluations) {
  PointSet outer;
  sample_box(*a.shape, a.sign, a.box, order, order, outer);
  evaluations += outer.size();
  double sum = 0.0;
  for (int k = 0; k < outer.size(); ++k)
    sum += point_to_region(Vec3(outer.x[k], outer.y[k], outer.z[k]),
                           Vec3(outer.nx[k], outer.ny[k], outer.nz[k]), b, inner_order, evaluations);
  return sum;
}

}  // namespace vfs
