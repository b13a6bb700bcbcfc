#include "solver/polygon_view.h"

#include <cmath>
#include <numbers>

namespace vfs {

double point_to_polygon(const Vec3& p, const Vec3& m, const Polygon4& poly) {
  // p must see the polygon's front.
  if (poly.normal.dot(p - poly.v[0]) <= 0) return 0.0;
  // Clip by the half-space in front of p (Sutherland–Hodgman, one plane).
  Vec3 r[8];
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3 a = poly.v[k] - p, b = poly.v[(k + 1) % 4] - p;
    const double da = m.dot(a), db = m.dot(b);
    if (da >= 0) r[n++] = a;
    if ((da >= 0) != (db >= 0)) r[n++] = a + (b - a) * (da / (da - db));
  }
  if (n < 3) return 0.0;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const Vec3& a = r[k];
    const Vec3& b = r[(k + 1) % n];
    const Vec3 c = a.cross(b);
    const double cn = c.norm();
    if (cn == 0.0) continue;  // degenerate or collinear edge: no solid angle
    sum += std::atan2(cn, a.dot(b)) * m.dot(c) / cn;
  }
  return std::abs(sum) * (0.5 * std::numbers::inv_pi);
}

}  // namespace vfs
