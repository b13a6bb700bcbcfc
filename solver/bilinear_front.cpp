#include "solver/bilinear_front.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfs {

BilinearFront::BilinearFront(const BilinearMap& m, double sign) : a_(m.a) {
  const double det = m.b.dot(m.c.cross(m.d));
  row_s_ = m.c.cross(m.d) / det;
  row_t_ = m.d.cross(m.b) / det;
  row_w_ = m.b.cross(m.c) / det;
  sigma_ = sign * det > 0 ? 1.0 : -1.0;
}

double BilinearFront::height(const Vec3& y) const {
  const Vec3 r = y - a_;
  return sigma_ * (row_w_.dot(r) - row_s_.dot(r) * row_t_.dot(r));
}

double BilinearFront::lowest_height(const Region& r) const {
  if (!(r.planar && r.hull_size == 4)) return -std::numeric_limits<double>::infinity();
  // hull holds (u0,v0), (u0,v1), (u1,v0), (u1,v1): around the boundary.
  const int order[4] = {0, 2, 3, 1};
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec3& p = r.hull[order[k]];
    const Vec3& q = r.hull[order[(k + 1) % 4]];
    const double hp = height(p), hq = height(q);
    const double kappa = -sigma_ * row_s_.dot(q - p) * row_t_.dot(q - p);
    lowest = std::min({lowest, hp, hq});
    if (kappa > 0) {  // convex along the edge: its vertex may be inside
      const double l = std::clamp((kappa + hp - hq) / (2 * kappa), 0.0, 1.0);
      lowest = std::min(lowest, (1 - l) * hp + l * hq - kappa * l * (1 - l));
    }
  }
  return lowest;
}

bool BilinearFront::separates_nothing(const Region& a, const Region& b, double slack) const {
  const double ha = lowest_height(a), hb = lowest_height(b);
  if (ha < -slack || hb < -slack) return false;
  // Ranges of s and t over each region (affine in y: its hull points).
  const auto range = [&](const Region& r, const Vec3& row, double& lo, double& hi) {
    lo = 1e300, hi = -1e300;
    for (int k = 0; k < r.hull_size; ++k) {
      const double x = row.dot(r.hull[k] - a_);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  };
  double as0, as1, at0, at1, bs0, bs1, bt0, bt1;
  range(a, row_s_, as0, as1), range(a, row_t_, at0, at1);
  range(b, row_s_, bs0, bs1), range(b, row_t_, bt0, bt1);
  // κ = −σ Δs Δt is bilinear in (Δs, Δt): its maximum at a corner.
  double kappa = 0;
  for (double ds : {bs0 - as1, bs1 - as0})
    for (double dt : {bt0 - at1, bt1 - at0}) kappa = std::max(kappa, -sigma_ * ds * dt);
  // Equality is a tangency (h ≥ 0 all along): a set of no measure.
  return std::sqrt(std::max(ha, 0.0)) + std::sqrt(std::max(hb, 0.0)) >= std::sqrt(kappa) - slack;
}

}  // namespace vfs
