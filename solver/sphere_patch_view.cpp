#include "solver/sphere_patch_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/sphere.h"
#include "solver/contour_view.h"

namespace vfs {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Roots in [0, 2π) of A cos w + B sin w = C.
void trig_roots(double A, double B, double C, std::vector<double>& out) {
  const double r = std::hypot(A, B);
  if (!(r > 0) || std::abs(C) > r) return;
  const double psi = std::atan2(B, A), alpha = std::acos(std::clamp(C / r, -1.0, 1.0));
  for (double w : {psi - alpha, psi + alpha}) {
    w = std::fmod(w, kTwoPi);
    if (w < 0) w += kTwoPi;
    out.push_back(w);
  }
}

// A cos w + B sin w + C, from three values (the form of any affine function
// of the point along a latitude or a meridian).
struct Trig {
  double A, B, C;
  double operator()(double w) const { return A * std::cos(w) + B * std::sin(w) + C; }
};
template <class G>
Trig fit_trig(G g) {
  const double g0 = g(0.0), g1 = g(0.5 * std::numbers::pi), g2 = g(std::numbers::pi);
  const double C = 0.5 * (g0 + g2);
  return {0.5 * (g0 - g2), g1 - C, C};
}

// Sub-intervals of [w0, w1] where every one of `fs` is positive.
std::vector<std::pair<double, double>> positive_parts(const std::vector<Trig>& fs, double w0, double w1) {
  std::vector<double> cuts{w0, w1};
  for (const Trig& f : fs) {
    std::vector<double> roots;
    trig_roots(f.A, f.B, -f.C, roots);
    for (double w : roots)
      for (double k = std::floor((w0 - w) / kTwoPi); w + k * kTwoPi < w1; ++k)
        if (w + k * kTwoPi > w0) cuts.push_back(w + k * kTwoPi);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> out;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    bool in = cuts[k + 1] > cuts[k];
    for (const Trig& f : fs) in = in && f(mid) > 0;
    if (in) out.push_back({cuts[k], cuts[k + 1]});
  }
  return out;
}

}  // namespace

bool is_sphere_piece_outside(const Region& q) {
  if (!dynamic_cast<const Sphere*>(q.shape)) return false;
  const ConvexBody body = q.shape->enclosing_body();
  return q.sign * body.outward_sign > 0;
}

double point_to_sphere_piece(const Vec3& p, const Vec3& m, const Region& q, double tol,
                             int64_t& evaluations, int* layout) {
  const ConvexBody body = q.shape->enclosing_body();
  const Vec3& c = body.center;
  const double R = body.radius;
  const ParamBox& b = q.box;
  if ((p - c).norm() <= R) return 0.0;
  // The sphere's frame, from its own map.
  const Vec3 ax = (q.shape->eval(0, 0).x - c) / R;
  const Vec3 e1 = (q.shape->eval(0.5 * std::numbers::pi, 0).x - c) / R;
  const Vec3 e2 = (q.shape->eval(0.5 * std::numbers::pi, 0.5 * std::numbers::pi).x - c) / R;
  evaluations += 3;
  const Vec3 pc = p - c;
  const double d2 = pc.squaredNorm(), d = std::sqrt(d2);
  // Facing p: (x − c)·(p − c) > R²; in front of p's tangent plane: m·(x − p) > 0.
  const auto facing = [&](const Vec3& x) { return (x - c).dot(pc) - R * R; };
  const auto front = [&](const Vec3& x) { return m.dot(x - p); };
  // p's tangent plane at the signed distance sd from c. Touching the ball (a
  // plate under a sphere resting on it) it cuts nothing, but to round-off
  // it is a double root on the edges through the contact and a circle of
  // radius ~1e-8 there, and the edge sliver between the split roots counted
  // or not at random (relative noise 2e-5 in F on a polar cap piece): no cut
  // then. The cap it could leave is ~1e-12 R high and seen edge-on.
  const double mn = m.norm();
  const Vec3 mh = mn > 0 ? Vec3(m / mn) : Vec3::Zero();
  const double sd = mh.dot(c - p);
  if (mn > 0 && sd <= -R * (1 - 1e-12)) return 0.0;  // the ball behind the plane
  const bool plane_cuts = mn > 0 && sd < R * (1 - 1e-12);
  const auto inside_box_at = [&](const Vec3& y) {  // y = x − c
    const double th = std::acos(std::clamp(ax.dot(y) / R, -1.0, 1.0));
    double ph = std::atan2(e2.dot(y), e1.dot(y));
    ph = b.v0 + std::fmod(std::fmod(ph - b.v0, kTwoPi) + kTwoPi, kTwoPi);
    return th >= b.u0 && th <= b.u1 && ph <= b.v1;
  };
  // Where a circle z + r (cos w g1 + sin w g2) on the sphere crosses the
  // box's latitudes and meridian planes. A pole is a point, not an edge: a
  // circle through it only touches its "latitude", a double root that
  // round-off splits into two ~1e-8 apart, and the sliver of arc between
  // them fell inside or outside the box at random (a plate's points, whose
  // tangent plane touches the sphere at the pole, saw a polar cap piece
  // with 2e-5 relative noise).
  const auto box_crossings = [&](const Vec3& zc, double r, const Vec3& g1, const Vec3& g2,
                                 std::vector<double>& cuts) {
    for (double th : {b.u0, b.u1})
      if (th > 0 && th < std::numbers::pi)
        trig_roots(r * ax.dot(g1), r * ax.dot(g2), R * std::cos(th) - ax.dot(zc), cuts);
    for (double ph : {b.v0, b.v1}) {
      const Vec3 w = -std::sin(ph) * e1 + std::cos(ph) * e2;
      trig_roots(r * w.dot(g1), r * w.dot(g2), -w.dot(zc), cuts);
    }
  };
  // Box edges, counter-clockwise in (θ, φ), each over its facing intervals.
  struct Side { double u0, v0, du, dv; bool along_phi; };
  const Side sides[4] = {{b.u0, b.v0, b.du(), 0, false},
                         {b.u1, b.v0, 0, b.dv(), true},
                         {b.u1, b.v1, -b.du(), 0, false},
                         {b.u0, b.v1, 0, -b.dv(), true}};
  const double edge_tol = 0.125 * kTwoPi * tol;
  double sum = 0;
  int pieces = 0;
  for (const Side& s : sides) {
    const double w0 = s.along_phi ? std::min(s.v0, s.v0 + s.dv) : std::min(s.u0, s.u0 + s.du);
    const double w1 = s.along_phi ? std::max(s.v0, s.v0 + s.dv) : std::max(s.u0, s.u0 + s.du);
    const auto at = [&](double w) { return s.along_phi ? q.shape->eval(s.u0, w).x : q.shape->eval(w, s.v0).x; };
    std::vector<Trig> conditions{fit_trig([&](double w) { return facing(at(w)); })};
    if (plane_cuts) conditions.push_back(fit_trig([&](double w) { return front(at(w)); }));
    evaluations += 6;
    for (const auto& [lo, hi] : positive_parts(conditions, w0, w1)) {
      ++pieces;
      // Same direction as the whole side.
      if (s.along_phi) {
        const double a = s.dv > 0 ? lo : hi;
        sum += contour_segment(*q.shape, s.u0, a, 0, s.dv > 0 ? hi - lo : lo - hi, p, m, edge_tol, evaluations);
      } else {
        const double a = s.du > 0 ? lo : hi;
        sum += contour_segment(*q.shape, a, s.v0, s.du > 0 ? hi - lo : lo - hi, 0, p, m, edge_tol, evaluations);
      }
    }
  }
  // The silhouette circle y(t) = c + (R²/d²) (p − c) + ρ (cos t f1 + sin t f2),
  // ρ = R √(d² − R²)/d, (f1, f2, a) right-handed with a = (c − p)/d.
  const Vec3 a = -pc / d;
  const Vec3 f1 = (std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(a).normalized();
  const Vec3 f2 = a.cross(f1);
  const double L2 = d2 - R * R, rho = R * std::sqrt(L2) / d, h = L2 / d;
  const Vec3 q0 = c + (R * R / d2) * pc;  // the circle's centre
  std::vector<double> cuts{0.0, kTwoPi};
  const Vec3 q0c = q0 - c;
  box_crossings(q0c, rho, f1, f2, cuts);
  // ... and p's tangent plane.
  if (plane_cuts) trig_roots(rho * m.dot(f1), rho * m.dot(f2), -m.dot(q0 - p), cuts);
  std::sort(cuts.begin(), cuts.end());
  const auto inside_box = [&](double t) {
    const Vec3 y = q0c + rho * (std::cos(t) * f1 + std::sin(t) * f2);
    return inside_box_at(y) && (!plane_cuts || front(c + y) > 0);
  };
  // ∫ m·(R × dR)/|R|² over t ∈ [t1, t2], increasing t:
  // (ρ/L²)[ρ (m·a)(t2 − t1) − h (m·f1 (sin t2 − sin t1) − m·f2 (cos t2 − cos t1))].
  const double ma = m.dot(a), m1 = m.dot(f1), m2 = m.dot(f2);
  double arc = 0;
  int arcs = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double t1 = cuts[k], t2 = cuts[k + 1];
    if (!(t2 > t1) || !inside_box(0.5 * (t1 + t2))) continue;
    ++arcs;
    arc += (rho / L2) *
           (rho * ma * (t2 - t1) - h * (m1 * (std::sin(t2) - std::sin(t1)) - m2 * (std::cos(t2) - std::cos(t1))));
  }
  evaluations += int64_t(cuts.size());
  // Counter-clockwise in (θ, φ) is counter-clockwise about x_θ × x_φ =
  // outward_sign · outward, and outward on the cap facing p is −a: the arc
  // runs towards decreasing t when outward_sign = +1.
  sum += -body.outward_sign * arc;
  // Where p's tangent plane cuts the sphere: the circle z + r (cos w g1 +
  // sin w g2), (g1, g2, m̂) right-handed, bounds the part in front. Along it
  // R and dR lie in the plane, m·(R × dR)/|R|² = |m| dψ (ψ the angle of R
  // about m̂), so each piece adds |m| times the angle it subtends at p
  // (below π: p is outside the ball). With the front side on its left about
  // the outward normal it runs towards increasing w.
  int chords = 0;
  if (plane_cuts) {
    const Vec3 z = c - sd * mh;
    const double r = std::sqrt((R - sd) * (R + sd));
    const Vec3 g1 = (std::abs(mh.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(mh).normalized();
    const Vec3 g2 = mh.cross(g1);
    std::vector<double> ws{0.0, kTwoPi};
    box_crossings(z - c, r, g1, g2, ws);
    trig_roots(r * g1.dot(pc), r * g2.dot(pc), R * R - (z - c).dot(pc), ws);  // the silhouette
    std::sort(ws.begin(), ws.end());
    const auto point = [&](double w) { return Vec3(z + r * (std::cos(w) * g1 + std::sin(w) * g2)); };
    double swept = 0;
    for (size_t k = 0; k + 1 < ws.size(); ++k) {
      const double w1 = ws[k], w2 = ws[k + 1];
      const Vec3 mid = point(0.5 * (w1 + w2));
      if (!(w2 > w1) || !inside_box_at(mid - c) || !(facing(mid) > 0)) continue;
      ++chords;
      const Vec3 r1 = point(w1) - p, r2 = point(w2) - p;
      swept += std::atan2(mh.dot(r1.cross(r2)), r1.dot(r2));
    }
    sum += body.outward_sign * mn * swept;
    evaluations += int64_t(ws.size());
  }
  if (layout) *layout = (chords * 16 + arcs) * 16 + pieces;
  return std::max(0.0, -q.sign * sum / kTwoPi);
}

}  // namespace vfs
