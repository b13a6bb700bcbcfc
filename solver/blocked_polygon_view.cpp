#include "solver/blocked_polygon_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "solver/gauss_legendre.h"

namespace vfs {
namespace {

// Gauss points per φ-piece of the ball's hidden view (smooth pieces; checked
// against the whole-ball closed form in tests/test_obstruction.cpp).
constexpr int kBallOrder = 20;

struct P2 { double x, y; };

// A polygon with its vertices in place: this runs once per outer quadrature
// point, and heap vectors cost more than the clipping itself (measured: 30 %
// of the plate benchmark in malloc/free). Clipping a convex polygon adds at
// most one vertex per plane; targets and blockers have ≤ 8, clipped by ≤ 10
// planes.
template <class T>
struct Small {
  static constexpr int kCap = 32;
  std::array<T, kCap> v;
  int n = 0;
  void push_back(const T& x) {
    if (n < kCap) v[n++] = x;
  }
  size_t size() const { return size_t(n); }
  void clear() { n = 0; }
  T& operator[](size_t k) { return v[k]; }
  const T& operator[](size_t k) const { return v[k]; }
  T* begin() { return v.data(); }
  T* end() { return v.data() + n; }
  const T* begin() const { return v.data(); }
  const T* end() const { return v.data() + n; }
};
using Poly2 = Small<P2>;
using Poly3 = Small<Vec3>;

// Keeps the part of `in` where a x + b y + c ≥ 0 (Sutherland–Hodgman).
Poly2 clip(const Poly2& in, double a, double b, double c) {
  Poly2 out;
  const size_t n = in.size();
  for (size_t k = 0; k < n; ++k) {
    const P2& s = in[k];
    const P2& e = in[(k + 1) % n];
    const double ds = a * s.x + b * s.y + c, de = a * e.x + b * e.y + c;
    if (ds >= 0) out.push_back(s);
    if ((ds >= 0) != (de >= 0)) {
      const double t = ds / (ds - de);
      out.push_back({s.x + t * (e.x - s.x), s.y + t * (e.y - s.y)});
    }
  }
  return out;
}

double signed_area(const Poly2& p) {
  double a = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    const P2& s = p[k];
    const P2& e = p[(k + 1) % p.size()];
    a += s.x * e.y - e.x * s.y;
  }
  return 0.5 * a;
}

// The half-plane left of the directed edge s → e: a x + b y + c ≥ 0.
void left_of(const P2& s, const P2& e, double& a, double& b, double& c) {
  a = -(e.y - s.y), b = e.x - s.x, c = -(a * s.x + b * s.y);
}

// a \ b for convex a and counter-clockwise convex b, as disjoint convex pieces:
// the part of a outside each edge of b in turn.
void subtract(Poly2 a, const Poly2& b, std::vector<Poly2>& out, double tiny) {
  for (size_t k = 0; k < b.size() && a.size() >= 3; ++k) {
    double ea, eb, ec;
    left_of(b[k], b[(k + 1) % b.size()], ea, eb, ec);
    if (ea == 0 && eb == 0) continue;  // a repeated vertex: no edge (and no half-plane)
    Poly2 outside = clip(a, -ea, -eb, -ec);
    if (outside.size() >= 3 && std::abs(signed_area(outside)) > tiny) out.push_back(outside);
    a = clip(a, ea, eb, ec);
  }
}

// |m| F(p → convex polygon lying in front of p), vertices relative to p.
double view_of_convex(const Vec3& m, const Poly3& r) {
  double sum = 0.0;
  const size_t n = r.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec3& a = r[k];
    const Vec3& b = r[(k + 1) % n];
    const Vec3 c = a.cross(b);
    const double cn = c.norm();
    if (cn == 0.0) continue;
    sum += std::atan2(cn, a.dot(b)) * m.dot(c) / cn;
  }
  return std::abs(sum) * (0.5 * std::numbers::inv_pi);
}

}  // namespace

double blocked_view_of_polygon(const Vec3& p, const Vec3& m, const ConvexOutline& target,
                               const std::vector<const std::vector<Vec3>*>& blockers) {
  const Vec3& n = target.normal;
  const Vec3& t0 = target.v[0];
  const double sp = n.dot(p - t0);
  if (sp <= 0) return 0.0;
  // 2D frame of the target plane.
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  auto to2 = [&](const Vec3& x) { return P2{e1.dot(x - t0), e2.dot(x - t0)}; };
  auto to3 = [&](const P2& q) { return Vec3(t0 + q.x * e1 + q.y * e2); };
  Poly2 T;
  for (const Vec3& x : target.v) T.push_back(to2(x));
  if (signed_area(T) < 0) std::reverse(T.begin(), T.end());
  // p's tangent plane, m·(x − p) ≥ 0, restricted to the target plane.
  T = clip(T, m.dot(e1), m.dot(e2), m.dot(t0 - p));
  if (T.size() < 3) return 0.0;
  const double size = std::sqrt(std::abs(signed_area(T)));
  const double tiny = 1e-28 * size * size + 1e-300;
  // The pyramid from p over T: planes through p and each edge of T, their
  // normals pointing inwards (towards T's centroid).
  Poly3 Tv;
  for (const P2& q : T) Tv.push_back(to3(q));
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& x : Tv) centroid += x;
  centroid /= double(Tv.size());
  Poly3 walls;
  for (size_t k = 0; k < Tv.size(); ++k) {
    Vec3 w = (Tv[k] - p).cross(Tv[(k + 1) % Tv.size()] - p);
    if (w.norm() == 0) continue;
    if (w.dot(centroid - p) < 0) w = -w;
    walls.push_back(w);
  }
  // Each blocker: clip to the pyramid and to the target's front half-space,
  // project from p onto the target plane.
  thread_local std::vector<Poly2> shadows, frags, next;
  shadows.clear();
  for (const std::vector<Vec3>* b : blockers) {
    // p in the blocker's plane: the segments from p cross it nowhere.
    const Vec3 bn = ((*b)[1] - (*b)[0]).cross((*b)[2] - (*b)[0]);
    if (std::abs(bn.dot(p - (*b)[0])) <= 1e-12 * bn.norm() * (size + (p - (*b)[0]).norm())) continue;
    Poly3 poly;
    for (const Vec3& x : *b) poly.push_back(x);
    auto clip3 = [&](const Vec3& w, const Vec3& o) {
      Poly3 out;
      for (size_t k = 0; k < poly.size(); ++k) {
        const Vec3& s = poly[k];
        const Vec3& e = poly[(k + 1) % poly.size()];
        const double ds = w.dot(s - o), de = w.dot(e - o);
        if (ds >= 0) out.push_back(s);
        if ((ds >= 0) != (de >= 0)) out.push_back(s + (e - s) * (ds / (ds - de)));
      }
      poly = out;
    };
    clip3(n, t0);
    for (const Vec3& w : walls) {
      if (poly.size() < 3) break;
      clip3(w, p);
    }
    if (poly.size() < 3) continue;
    Poly2 s;
    for (const Vec3& x : poly) {
      const double d = sp - n.dot(x - t0);
      if (!(d > 1e-14 * sp)) { s.clear(); break; }  // at p itself: not a blocker of a gap
      s.push_back(to2(p + (x - p) * (sp / d)));
    }
    if (s.size() < 3) continue;
    const double a = signed_area(s);
    if (std::abs(a) <= tiny) continue;
    if (a < 0) std::reverse(s.begin(), s.end());
    // Rounding may leave it a hair outside T: clip to T.
    for (size_t k = 0; k < T.size() && s.size() >= 3; ++k) {
      double ea, eb, ec;
      left_of(T[k], T[(k + 1) % T.size()], ea, eb, ec);
      if (ea != 0 || eb != 0) s = clip(s, ea, eb, ec);
    }
    if (s.size() >= 3) shadows.push_back(s);
  }
  // Disjoint pieces of the union of the shadows.
  double total = 0.0;
  Poly3 rel;
  for (size_t k = 0; k < shadows.size(); ++k) {
    frags.assign(1, shadows[k]);
    for (size_t j = 0; j < k && !frags.empty(); ++j) {
      next.clear();
      for (const Poly2& f : frags) subtract(f, shadows[j], next, tiny);
      frags.swap(next);
    }
    for (const Poly2& f : frags) {
      rel.clear();
      for (const P2& q : f) rel.push_back(to3(q) - p);
      total += view_of_convex(m, rel);
    }
  }
  return total;
}

bool ball_hidden_view_of_polygon(const Vec3& p, const Vec3& m, const ConvexOutline& target, const Vec3& c,
                                 double R, double& out) {
  const Vec3& n = target.normal;
  const Vec3& t0 = target.v[0];
  const double sp = n.dot(p - t0);
  const Vec3 cp = c - p;
  const double d = cp.norm();
  // The ball between p and the plane, p outside it (with a margin for the
  // rounding of the tests below).
  if (!(sp > 0 && n.dot(c - t0) > R * (1 + 1e-12) && d > R * (1 + 1e-9))) return false;
  if (m.dot(cp) <= -R) {  // the ball wholly behind p's tangent plane
    out = 0.0;
    return true;
  }
  // Target clipped by p's tangent plane, as in blocked_view_of_polygon.
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  auto to2 = [&](const Vec3& x) { return P2{e1.dot(x - t0), e2.dot(x - t0)}; };
  Poly2 T;
  for (const Vec3& x : target.v) T.push_back(to2(x));
  if (signed_area(T) < 0) std::reverse(T.begin(), T.end());
  T = clip(T, m.dot(e1), m.dot(e2), m.dot(t0 - p));
  out = 0.0;
  if (T.size() < 3) return true;
  Poly3 Tv;  // relative to p
  for (const P2& q : T) Tv.push_back(Vec3(t0 + q.x * e1 + q.y * e2 - p));
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& x : Tv) centroid += x;
  double span = 0;
  for (const Vec3& x : Tv) span = std::max(span, (x - Tv[0]).norm());
  Poly3 walls;
  for (size_t k = 0; k < Tv.size(); ++k) {
    // An edge of round-off length (the tangent plane's clip through a
    // vertex, p on the plane of a target edge) has no direction: its wall
    // would be noise, and normalised it would cut the cone anywhere.
    const Vec3& x = Tv[k];
    const Vec3& y = Tv[(k + 1) % Tv.size()];
    if ((y - x).norm() <= 1e-9 * span) continue;
    Vec3 w = x.cross(y);
    const double wn = w.norm();
    if (wn == 0) continue;
    w /= wn;
    if (w.dot(centroid) < 0) w = -w;
    walls.push_back(w);
  }
  // Polar frame about the cone's axis a.
  const Vec3 a = cp / d, f1 = a.unitOrthogonal(), f2 = a.cross(f1);
  const double alpha = std::asin(R / d), ca = std::cos(alpha), sa = std::sin(alpha);
  // Certain shortcuts: the cone wholly outside one wall (nothing hidden), or
  // wholly inside every wall (the whole ball hides: its closed form, and
  // the tangent plane cuts nothing of the cone since m·a ≥ sin α then
  // follows from the walls containing the cone and T lying in front of p).
  // Only the walls that cut the cone bound the radial arcs: one whose plane
  // the axis clears by more than α (w·a ≥ sin α) holds the whole cone, so it
  // is left out of the φ integral below (typically 1–2 of 4 remain).
  struct Wall {
    double A, B1, B2;  // w·d(β, φ) = A cos β + (B1 cos φ + B2 sin φ) sin β
  };
  std::array<Wall, Poly3::kCap> cut;  // one per wall at most
  int nc = 0;
  for (const Vec3& w : walls) {
    const double s = w.dot(a);  // sine of the axis' elevation over the wall
    if (s <= -sa) return true;  // out = 0
    if (s < sa) cut[nc++] = {s, w.dot(f1), w.dot(f2)};
  }
  if (nc == 0) {
    out = R * R * m.dot(cp) / (d * d * d);
    return true;
  }
  // Breakpoints in φ: where a cutting wall crosses the rim (β = α), and the
  // corners of P inside the cone (both walls of a corner outside it meet
  // there beyond the rim, where the bound is α: no kink). Two per wall, one
  // per corner, and the closing one.
  std::array<double, 3 * Poly3::kCap + 1> br;
  int nb = 0;
  for (int k = 0; k < nc; ++k) {
    // w·d(α, φ) = ca A + sa (B1 cos φ + B2 sin φ) = 0.
    const double A = cut[k].A, rho = std::hypot(cut[k].B1, cut[k].B2);
    if (rho * sa <= std::abs(A) * ca) continue;
    const double psi = std::atan2(cut[k].B2, cut[k].B1), delta = std::acos(std::clamp(-A * ca / (rho * sa), -1.0, 1.0));
    br[nb++] = psi + delta, br[nb++] = psi - delta;
  }
  for (const Vec3& x : Tv)
    if (x.dot(a) >= x.norm() * (ca - 1e-9)) br[nb++] = std::atan2(f2.dot(x), f1.dot(x));
  if (nb == 0) br[nb++] = 0;
  for (int k = 0; k < nb; ++k) {  // into [0, 2π)
    br[k] = std::fmod(br[k], 2 * std::numbers::pi);
    if (br[k] < 0) br[k] += 2 * std::numbers::pi;
  }
  std::sort(br.begin(), br.begin() + nb);
  br[nb++] = br[0] + 2 * std::numbers::pi;
  const double ma = m.dot(a), m1 = m.dot(f1), m2 = m.dot(f2);
  // ∫ (m·d) sin β dβ over the allowed β of the radial arc at φ. Each bound
  // is kept as its (sin, cos), compared by cross products, and turned into
  // an angle once, at the end: one atan2 per active bound, not per wall.
  // `bounds`, if given, gets which wall bounds the arc above and below
  // (−1: the rim, the axis), or −2 when the arc is empty.
  auto radial = [&](double phi, std::pair<int, int>* bounds = nullptr) {
    const double cf = std::cos(phi), sf = std::sin(phi);
    double slo = 0.0, clo = 1.0, shi = sa, chi = ca;
    bool lo_set = false, hi_set = false;
    int hi_k = -1, lo_k = -1;
    if (bounds) *bounds = {-2, -2};
    for (int k = 0; k < nc; ++k) {
      // w·d(β) = A cos β + B sin β ≥ 0 on β ∈ [0, π/2).
      const double A = cut[k].A, B = cut[k].B1 * cf + cut[k].B2 * sf;
      if (A >= 0) {
        // β ≤ atan2(A, −B) when B < 0; tighter than hi iff A cos hi < −B sin hi.
        if (B < 0 && A * chi < -B * shi) {
          const double n = std::sqrt(A * A + B * B);
          shi = A / n, chi = -B / n, hi_set = true, hi_k = k;
        }
      } else {
        if (B <= 0) return 0.0;
        // β ≥ atan2(−A, B); tighter than lo iff −A cos lo > B sin lo.
        if (-A * clo > B * slo) {
          const double n = std::sqrt(A * A + B * B);
          slo = -A / n, clo = B / n, lo_set = true, lo_k = k;
        }
      }
    }
    if (shi * clo - chi * slo <= 0) return 0.0;  // sin(hi − lo) ≤ 0: empty
    if (bounds) *bounds = {hi_k, lo_k};
    const double hi = hi_set ? std::atan2(shi, chi) : alpha, lo = lo_set ? std::atan2(slo, clo) : 0.0;
    const double me = m1 * cf + m2 * sf;
    return ma * 0.5 * (shi * shi - slo * slo) + me * (0.5 * (hi - lo) - 0.5 * (shi * chi - slo * clo));
  };
  // Each piece by Gauss at two orders, halved where they differ: near
  // grazing views (p close to the target's plane) a piece can hold a
  // near-singularity that no breakpoint marks (measured: 1e-5 off at 20
  // points, p 1e-3 from the plane).
  const GaussRule& g1 = gauss_legendre(kBallOrder / 2);
  const GaussRule& g2 = gauss_legendre(kBallOrder);
  const double goal = 1e-14 * (R * R / (d * d)) * m.norm();
  auto gauss = [&](const GaussRule& g, double pa, double pb) {
    double s = 0.0;
    for (size_t i = 0; i < g.x.size(); ++i) s += g.w[i] * radial(pa + g.x[i] * (pb - pa));
    return s * (pb - pa);
  };
  auto piece = [&](auto&& self, double pa, double pb, int depth) -> double {
    const double coarse = gauss(g1, pa, pb), fine = gauss(g2, pa, pb);
    if (std::abs(fine - coarse) <= goal || depth >= 30) return fine;
    const double mid = 0.5 * (pa + pb);
    return self(self, pa, mid, depth + 1) + self(self, mid, pb, depth + 1);
  };
  // Between breakpoints the same bounds hold throughout, and the piece is
  // exact: the sector from the axis to a bounding curve over [φa, φb] has
  // ∫ m·d dω = ½ m·∮ d × dd around it (as for a polygon, DESIGN.md §1):
  // radial great-circle arcs β ê_φ (ê_φ = cos φ f2 − sin φ f1), a wall's
  // minor arc γ (x_a × x_b)/|x_a × x_b|, or the rim's sa² a Δφ − sa ca (f1 Δsin
  // φ − f2 Δcos φ). Gauss only where the bounds differ at two inner points.
  auto dir = [&](double beta, double phi) {
    return Vec3(std::cos(beta) * a + std::sin(beta) * (std::cos(phi) * f1 + std::sin(phi) * f2));
  };
  auto beta_of = [&](int k, bool upper, double phi) {
    const double B = cut[k].B1 * std::cos(phi) + cut[k].B2 * std::sin(phi);
    return upper ? std::atan2(cut[k].A, -B) : std::atan2(-cut[k].A, B);
  };
  auto sector = [&](int k, bool upper, double pa, double pb) {
    const Vec3 ea = std::cos(pa) * f2 - std::sin(pa) * f1, eb = std::cos(pb) * f2 - std::sin(pb) * f1;
    if (k < 0 && !upper) return 0.0;  // the axis: an empty sector
    Vec3 arc;
    double ba = alpha, bb = alpha;
    if (k < 0) {
      arc = sa * sa * (pb - pa) * a - sa * ca * ((std::sin(pb) - std::sin(pa)) * f1 - (std::cos(pb) - std::cos(pa)) * f2);
    } else {
      ba = beta_of(k, upper, pa), bb = beta_of(k, upper, pb);
      const Vec3 xa = dir(ba, pa), xb = dir(bb, pb), c = xa.cross(xb);
      const double cn = c.norm();
      arc = cn > 0 ? Vec3(std::atan2(cn, xa.dot(xb)) / cn * c) : Vec3::Zero();
    }
    return 0.5 * m.dot(ba * ea + arc - bb * eb);
  };
  double total = 0.0;
  for (int k = 0; k + 1 < nb; ++k) {
    const double pa = br[k], pb = br[k + 1];
    if (!(pb > pa)) continue;
    std::pair<int, int> s1, s2;
    radial(pa + (pb - pa) / 3, &s1);
    radial(pa + 2 * (pb - pa) / 3, &s2);
    if (s1 != s2) total += piece(piece, pa, pb, 0);
    else if (s1.first != -2) total += sector(s1.first, true, pa, pb) - sector(s1.second, false, pa, pb);
  }
  out = total * std::numbers::inv_pi;
  return true;
}

}  // namespace vfs
