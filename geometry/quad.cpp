// Bilinear quad x(s,t) = (1−s)(1−t) p0 + s(1−t) p1 + s t p2 + (1−s) t p3.
//
// With a = p1 − p0, c = p3 − p0, b = p0 − p1 + p2 − p3 (the twist):
// x_s = a + t b, x_t = c + s b, and since b × b = 0 the normal
// n = x_s × x_t = a×c + s a×b + t b×c is affine in (s, t). Everything below
// (validity, bounds, normal cone) leans on that.
#include "geometry/quad.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/detail.h"
#include "geometry/segment.h"

namespace vfs {

namespace {

// n-point Gauss–Legendre rule on [-1, 1] by Newton on P_n, in long double
// so nodes and weights come out correctly rounded. Private to the quad: the
// solver keeps its own (cached) rules, and geometry must not depend on it.
struct Rule {
  std::vector<double> x, w;
};

Rule legendre_rule(int n) {
  Rule r;
  r.x.resize(n);
  r.w.resize(n);
  const long double pi = 3.141592653589793238462643383279502884L;
  auto legendre = [n](long double z, long double& dp) {  // P_n(z), P_n'(z)
    long double p0 = 1, p1 = z;
    for (int j = 2; j <= n; ++j) {
      const long double p2 = ((2 * j - 1) * z * p1 - (j - 1) * p0) / j;
      p0 = p1;
      p1 = p2;
    }
    dp = n == 1 ? 1.0L : n * (z * p1 - p0) / (z * z - 1);
    return p1;
  };
  for (int i = 0; i < (n + 1) / 2; ++i) {
    long double z = std::cos(pi * (i + 0.75L) / (n + 0.5L)), dp = 0;  // Tricomi's guess
    for (int it = 0; it < 100; ++it) {
      const long double dz = legendre(z, dp) / dp;
      z -= dz;
      if (std::fabs(dz) <= 1e-18L) break;
    }
    if (2 * i + 1 == n) z = 0;  // the middle node of an odd rule
    legendre(z, dp);
    r.x[i] = double(-z);
    r.x[n - 1 - i] = double(z);
    r.w[i] = r.w[n - 1 - i] = double(2 / ((1 - z * z) * dp * dp));
  }
  return r;
}

struct Normal {
  Vec3 n0, ns, nt;  // n(s, t) = n0 + s ns + t nt
  Vec3 at(double s, double t) const { return n0 + s * ns + t * nt; }
};

// x_s × x_t = (b + t d) × (c + s d) for x = a + b s + c t + d s t.
Normal normal_of(const BilinearMap& m) { return {m.b.cross(m.c), m.b.cross(m.d), m.d.cross(m.c)}; }

// min over [0,1]² of |n0 + s A + t B|²: a convex quadratic, so the minimum is
// the unconstrained one if inside, else on an edge (a 1-D clamped minimum).
double min_norm2(const Normal& n) {
  auto f = [&](double s, double t) { return n.at(s, t).squaredNorm(); };
  double best = std::min({f(0, 0), f(1, 0), f(0, 1), f(1, 1)});
  const double aa = n.ns.dot(n.ns), ab = n.ns.dot(n.nt), bb = n.nt.dot(n.nt);
  const double det = aa * bb - ab * ab;
  if (det > 1e-300) {
    const double ra = -n.ns.dot(n.n0), rb = -n.nt.dot(n.n0);
    const double s = (ra * bb - rb * ab) / det, t = (rb * aa - ra * ab) / det;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) best = std::min(best, f(s, t));
  }
  // Edges: n = base + x dir, x ∈ [0,1].
  auto edge = [&](const Vec3& base, const Vec3& dir) {
    const double dd = dir.squaredNorm();
    const double x = dd > 0 ? std::clamp(-base.dot(dir) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, (base + x * dir).squaredNorm());
  };
  edge(n.n0, n.ns);                 // t = 0
  edge(n.n0 + n.nt, n.ns);          // t = 1
  edge(n.n0, n.nt);                 // s = 0
  edge(n.n0 + n.ns, n.nt);          // s = 1
  return best;
}

// ∫∫ |n| over a box by tensor Gauss–Legendre, refined by quadrisection until
// the box and its four children agree to ~1e-15 of the whole area. |n| is
// analytic (n never vanishes), so this converges fast; only strongly twisted
// quads subdivide at all.
class AreaIntegrator {
 public:
  explicit AreaIntegrator(const Normal& n) : n_(n), rule_(legendre_rule(kOrder)) {}

  double integrate() {
    const double whole = rule(0, 1, 0, 1);
    tol_ = 1e-15 * whole;
    return double(refine(0, 1, 0, 1, whole, 0));
  }

 private:
  static constexpr int kOrder = 24;
  static constexpr int kMaxDepth = 10;
  static constexpr int kMaxCalls = 4096;

  double rule(double s0, double s1, double t0, double t1) const {
    const double hs = 0.5 * (s1 - s0), ht = 0.5 * (t1 - t0);
    long double sum = 0;  // long double: 576 terms must not cost the last digit
    for (int i = 0; i < kOrder; ++i)
      for (int j = 0; j < kOrder; ++j) {
        const double s = s0 + hs * (1 + rule_.x[i]), t = t0 + ht * (1 + rule_.x[j]);
        sum += (long double)(rule_.w[i] * rule_.w[j]) * n_.at(s, t).norm();
      }
    return double(sum * hs * ht);
  }

  long double refine(double s0, double s1, double t0, double t1, double coarse, int depth) {
    const double sm = 0.5 * (s0 + s1), tm = 0.5 * (t0 + t1);
    const double q[4] = {rule(s0, sm, t0, tm), rule(sm, s1, t0, tm), rule(s0, sm, tm, t1),
                         rule(sm, s1, tm, t1)};
    const long double fine = (long double)q[0] + q[1] + q[2] + q[3];
    // Local share of the tolerance: proportional to the box's parameter area,
    // but never below the rounding noise of the box's own sum, and with a cap
    // on the work, so an unreachable target cannot make this run away.
    calls_ += 4;
    const double share =
        std::max(tol_ * (s1 - s0) * (t1 - t0), 2e-15 * std::abs(double(fine)));
    if (std::abs(double(fine - coarse)) <= share || depth >= kMaxDepth || calls_ > kMaxCalls)
      return fine;
    return refine(s0, sm, t0, tm, q[0], depth + 1) + refine(sm, s1, t0, tm, q[1], depth + 1) +
           refine(s0, sm, tm, t1, q[2], depth + 1) + refine(sm, s1, tm, t1, q[3], depth + 1);
  }

  Normal n_;
  Rule rule_;
  double tol_ = 0;
  int calls_ = 0;
};

}  // namespace

Quad::Quad(const std::array<Vec3, 4>& p)
    : p_(p), map_{p[0], p[1] - p[0], p[3] - p[0], p[0] - p[1] + p[2] - p[3]}, planar_(false), area_(0) {
  for (const Vec3& v : p)
    if (!detail::finite(v)) detail::fail("quad", "vertices must be finite");
  double size = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) size = std::max(size, (p[i] - p[j]).norm());
  if (!(size > 0)) detail::fail("quad", "all vertices coincide");

  // A bilinear patch whose normal vanishes somewhere collapses (repeated or
  // collinear vertices) or folds over (a non-convex planar quad): no
  // consistent front side. The normal is affine, so its smallest length over
  // the square is found exactly.
  const Normal n = normal_of(map_);
  double nmax = 0;
  for (double s : {0.0, 1.0})
    for (double t : {0.0, 1.0}) nmax = std::max(nmax, n.at(s, t).norm());
  if (!(std::sqrt(min_norm2(n)) > 1e-9 * nmax))
    detail::fail("quad", "degenerate: the bilinear patch collapses or folds over "
                         "(repeated vertices, or a non-convex planar quad)");

  // Vector area ∫ n = n(½, ½) = (p2 − p0) × (p3 − p1) / 2. Planar when every
  // vertex is within rounding of the plane through the vertex mean with that
  // normal; then |∫ n| = ∫ |n| because n never changes direction.
  const Vec3 va = 0.5 * (p[2] - p[0]).cross(p[3] - p[1]);
  const Vec3 m = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  const Vec3 u = va.normalized();
  double off = 0;
  for (const Vec3& v : p) off = std::max(off, std::abs(u.dot(v - m)));
  planar_ = off <= 1e-12 * size;
  area_ = planar_ ? va.norm() : AreaIntegrator(n).integrate();
}

ParamBox Quad::domain() const { return {0, 1, 0, 1}; }

SurfacePoint Quad::eval(double s, double t) const {
  // The point by corner weights (exact at the corners); x_s = b + t d,
  // x_t = c + s d from the map's coefficients.
  const double w0 = (1 - s) * (1 - t), w1 = s * (1 - t), w2 = s * t, w3 = (1 - s) * t;
  return {w0 * p_[0] + w1 * p_[1] + w2 * p_[2] + w3 * p_[3], map_.b + t * map_.d, map_.c + s * map_.d};
}

double Quad::area() const { return area_; }

Bounds Quad::bounds(const ParamBox& box) const {
  // Bilinear over any sub-box too: the corner images' hull contains it.
  detail::BoxBuilder bb;
  for (double s : {box.u0, box.u1})
    for (double t : {box.v0, box.v1}) bb.add(eval(s, t).x);
  double scale = 0;
  for (const Vec3& v : p_) scale = std::max(scale, v.norm());
  return bb.finish(scale);
}

NormalCone Quad::normal_cone(const ParamBox& box) const {
  const Normal n = normal_of(map_);
  if (planar_) return {(0.5 * (p_[2] - p_[0]).cross(p_[3] - p_[1])).normalized(), 0.0};
  // n is affine, so over the box every n is a convex combination of the four
  // corner normals. A circular cone of half-angle < 90° is convex: containing
  // the corners, it contains them all. Past 90° that fails, so give up (π).
  Vec3 corner[4];
  Vec3 sum = Vec3::Zero();
  int i = 0;
  for (double s : {box.u0, box.u1})
    for (double t : {box.v0, box.v1}) {
      corner[i] = n.at(s, t).normalized();
      sum += corner[i++];
    }
  const Vec3 axis = sum.normalized();
  double half = 0;
  for (const Vec3& c : corner) half = std::max(half, detail::angle_between(axis, c));
  half += detail::kAngleMargin;
  if (!(half < 0.5 * detail::kPi)) return {axis, detail::kPi};
  return {axis, half};
}


bool Quad::blocks_segment(const Vec3& p, const Vec3& q) const {
  // x(s,t) = p0 + s a + t c + s t b. Dotting x(s,t) = p + τ d with two
  // directions e1, e2 ⟂ d removes τ: two bilinear equations in (s, t),
  // whose elimination leaves a quadratic in t.
  const Vec3 d = q - p;
  const Vec3 a = p_[1] - p_[0], c = p_[3] - p_[0], b = p_[0] - p_[1] + p_[2] - p_[3];
  const Vec3 e1 = d.unitOrthogonal(), e2 = d.cross(e1);
  const Vec3 o = p_[0] - p;
  const double A1 = e1.dot(b), B1 = e1.dot(a), C1 = e1.dot(c), D1 = e1.dot(o);
  const double A2 = e2.dot(b), B2 = e2.dot(a), C2 = e2.dot(c), D2 = e2.dot(o);
  double ts[2];
  const int n = segment::quadratic_roots(A1 * C2 - A2 * C1, A1 * D2 - A2 * D1 + B1 * C2 - B2 * C1,
                                         B1 * D2 - B2 * D1, ts);
  const double eps = 1e-12;
  for (int k = 0; k < n; ++k) {
    const double t = ts[k];
    if (t < -eps || t > 1 + eps) continue;
    const double den1 = A1 * t + B1, den2 = A2 * t + B2;
    const double s = std::abs(den1) >= std::abs(den2) ? -(C1 * t + D1) / den1 : -(C2 * t + D2) / den2;
    if (!std::isfinite(s) || s < -eps || s > 1 + eps) continue;
    const Vec3 x = o + s * a + t * c + s * t * b;
    if (segment::inside(x.dot(d) / d.dot(d))) return true;
  }
  return false;
}

}  // namespace vfs
