#include "solver/point_set.h"

#include "solver/gauss_legendre.h"

namespace vfs {

void PointSet::clear() {
  x.clear(), y.clear(), z.clear();
  nx.clear(), ny.clear(), nz.clear();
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
  for (int b = 0; b < nv; ++b) {
    const double v = box.v0 + rv.x[b] * box.dv();
    for (int a = 0; a < nu; ++a) {
      const double u = box.u0 + ru.x[a] * box.du();
      const SurfacePoint s = shape.eval(u, v);
      out.push(s.x, (scale * ru.w[a] * rv.w[b]) * s.xu.cross(s.xv));
    }
  }
}

}  // namespace vfs
