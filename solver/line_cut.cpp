#include "solver/line_cut.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "solver/gauss_legendre.h"
#include "solver/illinois_root.h"

namespace vfs {
namespace {

// Signed distance of the point at (u, v) from the line.
double side(const Shape& shape, const LineCut& cut, double u, double v) {
  return cut.normal.dot(shape.eval(u, v).x - cut.point);
}

// The root of `f` in [a, b]; the nearer end when rounding left no sign
// change.
template <class F>
double root_between(const F& f, double a, double b) {
  const double fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  if ((fa < 0) == (fb < 0)) return std::abs(fa) <= std::abs(fb) ? a : b;
  return illinois_root(f, a, b, fa, fb);
}

}  // namespace

LineCrossing line_crossing(const Region& r, const Vec3& point, const Vec3& normal, LineCut& cut, Region& c1,
                           Region& c2) {
  cut.point = point, cut.normal = normal;
  const ParamBox& b = r.box;
  const Shape& shape = *r.shape;
  // Corner sides, zero within rounding (a corner on the line after a split).
  const double eps = 1e-12 * (1 + r.radius + point.norm());
  const auto sign = [&](double u, double v) {
    const double s = side(shape, cut, u, v);
    return s > eps ? 1 : s < -eps ? -1 : 0;
  };
  const int s00 = sign(b.u0, b.v0), s10 = sign(b.u1, b.v0), s01 = sign(b.u0, b.v1), s11 = sign(b.u1, b.v1);
  const int hi = std::max({s00, s10, s01, s11}), lo = std::min({s00, s10, s01, s11});
  if (!(hi > 0 && lo < 0)) return LineCrossing::none;
  const auto crossed = [](int a, int c) { return a * c <= 0; };
  if (crossed(s00, s10) && crossed(s01, s11)) {
    cut.solve_u = true;
    return LineCrossing::cut;
  }
  if (crossed(s00, s01) && crossed(s10, s11)) {
    cut.solve_u = false;
    return LineCrossing::cut;
  }
  // Adjacent edges: split at the crossing on the crossed u edge (u0 or u1).
  const double u = crossed(s00, s01) ? b.u0 : b.u1;
  const double v = root_between([&](double t) { return side(shape, cut, u, t); }, b.v0, b.v1);
  ParamBox x = b, y = b;
  x.v1 = y.v0 = v;
  c1 = make_region(shape, r.sign, x);
  c2 = make_region(shape, r.sign, y);
  return LineCrossing::split;
}

void sample_box_cut(const Shape& shape, double sign, const ParamBox& box, const LineCut& cut, int n,
                    PointSet& out) {
  const GaussRule& g = gauss_legendre(n);
  const bool su = cut.solve_u;
  // a: the parameter the nodes run along; b: the one split at the line.
  const double a0 = su ? box.v0 : box.u0, da = su ? box.dv() : box.du();
  const double b0 = su ? box.u0 : box.v0, b1 = su ? box.u1 : box.v1;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + g.x[i] * da;
    const auto at = [&](double s) { return su ? shape.eval(s, a) : shape.eval(a, s); };
    const double root = root_between([&](double s) { return su ? side(shape, cut, s, a) : side(shape, cut, a, s); },
                                     b0, b1);
    // The layer's width at this node line, in the split parameter (from the
    // parameter speed there), a sixteenth of it to be safe; 0 without one.
    double width = 0;
    if (cut.layer_radius > 0) {
      const SurfacePoint r = at(root);
      const double y = cut.across.dot(r.x - cut.contact);
      width = y * y / (2 * cut.layer_radius) / 16 / std::max((su ? r.xu : r.xv).norm(), 1e-300);
    }
    const auto piece = [&](double lo, double hi) {
      const double scale = sign * da * (hi - lo) * g.w[i];
      for (int k = 0; k < n; ++k) {
        const SurfacePoint p = at(lo + g.x[k] * (hi - lo));
        out.push(p.x, (scale * g.w[k]) * p.xu.cross(p.xv));
      }
    };
    // Each side: pieces [w (2^k − 1), w (2^(k+1) − 1)] away from the root
    // (at most 48), the last one out to the box edge.
    for (const double end : {b0, b1}) {
      const double len = std::abs(end - root), dir = end > root ? 1 : -1;
      if (!(len > 0)) continue;
      double from = 0, step = std::max(width, len * 0x1p-48);
      while (from + 2 * step < len && width > 0) {
        piece(std::min(root + dir * from, root + dir * (from + step)), std::max(root + dir * from, root + dir * (from + step)));
        from += step, step *= 2;
      }
      piece(std::min(root + dir * from, end), std::max(root + dir * from, end));
    }
  }
}

}  // namespace vfs
