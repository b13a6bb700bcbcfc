#include "solver/point_set.h"

#include "solver/gauss_legendre.h"

namespace vfs {

void PointSet::clear() {
  x.clear(), y.clear(), z.clear();
  nx.clear(), ny.clear(), nz.clear();
}

void PointSet::reserve(size_t n) {
  x.reserve(n), y.reserve(n), z.reserve(n);
  nx.reserve(n), ny.reserve(n), nz.reserve(n);
}

void PointSet::push(const Vec3& p, const Vec3& n) {
  x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
  nx.push_back(n.x()), ny.push_back(n.y()), nz.push_back(n.z());
}

void sample_box(const Shape& shape, double sign, const ParamBox& box, int nu, int nv,
                PointSet& out) {
  const GaussRule& ru = gauss_legendre(nu);
  const GaussRule& rv = gauss_legendre(nv);
  const double scale = sign * box.du() * box.dv();
  out.reserve(size_t(out.size()) + size_t(nu) * nv);
  for (int b = 0; b < nv; ++b) {
    const double v = box.v0 + rv.x[b] * box.dv();
    for (int a = 0; a < nu; ++a) {
      const double u = box.u0 + ru.x[a] * box.du();
      const SurfacePoint s = shape.eval(u, v);
      out.push(s.x, (scale * ru.w[a] * rv.w[b]) * s.xu.cross(s.xv));
    }
  }
}

void sample_box_duffy(const Shape& shape, double sign, const ParamBox& box, bool high_u, bool high_v,
                      int n, PointSet& out) {
  const GaussRule& r = gauss_legendre(n);
  // From the corner, signed edge lengths along u and v (fractions of them).
  const double cu = high_u ? box.u1 : box.u0, cv = high_v ? box.v1 : box.v0;
  const double eu = high_u ? -box.du() : box.du(), ev = high_v ? -box.dv() : box.dv();
  const double scale = sign * box.du() * box.dv();
  out.reserve(size_t(out.size()) + 2 * size_t(n) * n);
  for (int tri = 0; tri < 2; ++tri)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const double s = r.x[a], t = r.x[b] * s;  // along the diagonal, across it
        const double fu = tri == 0 ? s : t, fv = tri == 0 ? t : s;
        const SurfacePoint p = shape.eval(cu + fu * eu, cv + fv * ev);
        out.push(p.x, (scale * r.w[a] * r.w[b] * s) * p.xu.cross(p.xv));
      }
}

}  // namespace vfs
