#include "solver/polygon_edge_reach.h"

#include <algorithm>
#include <cmath>

#include "geometry/segment.h"

namespace vfs {
namespace {

// A planar convex quadrilateral q[0..3] (in order around its boundary).
struct Quad {
  Vec3 q[4];
  Vec3 n;  // unit normal (zero when degenerate)
};

double point_quad_distance(const Vec3& x, const Quad& c) {
  double best = 1e300;
  for (int k = 0; k < 4; ++k) best = std::min(best, segment::distance_to(x, c.q[k], c.q[(k + 1) % 4]));
  if (c.n.squaredNorm() == 0) return best;
  // Inside the quad's outline: the height above its plane.
  const double h = c.n.dot(x - c.q[0]);
  const Vec3 y = x - h * c.n;
  bool inside = true;
  for (int k = 0; k < 4 && inside; ++k) {
    const Vec3 e = c.q[(k + 1) % 4] - c.q[k];
    if (e.squaredNorm() == 0) continue;
    inside = c.n.dot(e.cross(y - c.q[k])) >= 0;
  }
  return inside ? std::min(best, std::abs(h)) : best;
}

bool segment_crosses_quad(const Vec3& a, const Vec3& b, const Quad& c) {
  if (c.n.squaredNorm() == 0) return false;
  const double ha = c.n.dot(a - c.q[0]), hb = c.n.dot(b - c.q[0]);
  if ((ha > 0 && hb > 0) || (ha < 0 && hb < 0) || ha == hb) return false;
  const Vec3 x = a + (b - a) * (ha / (ha - hb));
  return point_quad_distance(x, c) == 0.0;
}

// Between the filled quad and a segment: zero where the segment pierces it,
// else attained on the quad's outline or at a segment end.
double quad_segment_distance(const Quad& c, const Vec3& a, const Vec3& b) {
  if (segment_crosses_quad(a, b, c)) return 0.0;
  double best = std::min(point_quad_distance(a, c), point_quad_distance(b, c));
  for (int k = 0; k < 4; ++k) best = std::min(best, segment_distance(c.q[k], c.q[(k + 1) % 4], a, b));
  return best;
}

// Lower bound of the distance from the quad to a line (a, unit t): the
// smallest distance of its corners' projections onto the plane across t,
// exact unless the line passes between the corners (then 0).
double quad_line_distance(const Quad& c, const Vec3& a, const Vec3& t) {
  // Project onto the plane normal to t: the quad becomes a convex polygon
  // (possibly degenerate); the line becomes the point a.
  Vec3 p[4];
  for (int k = 0; k < 4; ++k) {
    const Vec3 r = c.q[k] - a;
    p[k] = r - t * t.dot(r);
  }
  double best = 1e300, span = 0, area = 0;
  for (int k = 0; k < 4; ++k) {
    best = std::min(best, segment::distance_to(Vec3::Zero(), p[k], p[(k + 1) % 4]));
    span = std::max(span, (p[(k + 1) % 4] - p[k]).norm());
    area += t.dot((p[k] - p[0]).cross(p[(k + 1) % 4] - p[0]));
  }
  // Flat projection (the line parallel to the quad's plane): a segment,
  // whose distance is that of its pieces.
  if (std::abs(area) <= 1e-12 * span * span) return best;
  // The origin inside the projected outline: the projected corners wind
  // around it one way.
  bool pos = true, neg = true;
  for (int k = 0; k < 4; ++k) {
    const double s = t.dot(p[k].cross(p[(k + 1) % 4]));
    pos = pos && s >= 0, neg = neg && s <= 0;
  }
  return (pos || neg) ? 0.0 : best;
}

}  // namespace

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  // Closest points by clamped parameters; the end-point distances cover
  // every case where the clamp bites.
  double best = std::min({segment::distance_to(p0, q0, q1), segment::distance_to(p1, q0, q1),
                          segment::distance_to(q0, p0, p1), segment::distance_to(q1, p0, p1)});
  if (a == 0 || e == 0) return best;
  const double b = d1.dot(d2), c = d1.dot(r), den = a * e - b * b;
  if (den <= 1e-14 * a * e) return best;  // parallel: an end point is closest
  const double s = (b * f - c * e) / den, t = (a * f - b * c) / den;
  if (s > 0 && s < 1 && t > 0 && t < 1) best = std::min(best, (p0 + s * d1 - (q0 + t * d2)).norm());
  return best;
}

EdgeReach polygon_edge_reach(const Region& cell, const Polygon4& poly) {
  EdgeReach out{1e300, 1e300};
  if (cell.hull_size != 4) {
    for (int k = 0; k < 4; ++k) {
      const double d =
          std::max(0.0, segment::distance_to(cell.center, poly.v[k], poly.v[(k + 1) % 4]) - cell.radius);
      out.u = std::min(out.u, d), out.v = std::min(out.v, d);
    }
    return out;
  }
  // hull holds (u0,v0), (u0,v1), (u1,v0), (u1,v1).
  Quad c;
  c.q[0] = cell.hull[0], c.q[1] = cell.hull[2], c.q[2] = cell.hull[3], c.q[3] = cell.hull[1];
  const Vec3 nu = (c.q[1] - c.q[0]) + (c.q[2] - c.q[3]), nv = (c.q[3] - c.q[0]) + (c.q[2] - c.q[1]);
  const Vec3 n = nu.cross(nv);
  c.n = n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
  const Vec3 dir[2] = {nu.squaredNorm() > 0 ? Vec3(nu.normalized()) : Vec3::Zero(),
                       nv.squaredNorm() > 0 ? Vec3(nv.normalized()) : Vec3::Zero()};
  double* reach[2] = {&out.u, &out.v};
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = poly.v[k];
    const Vec3& b = poly.v[(k + 1) % 4];
    const double seg = quad_segment_distance(c, a, b);
    if ((b - a).squaredNorm() == 0) {  // a repeated vertex: a corner only
      out.u = std::min(out.u, seg), out.v = std::min(out.v, seg);
      continue;
    }
    const Vec3 t = (b - a).normalized();
    const double line = quad_line_distance(c, a, t);
    const double ends = std::min(point_quad_distance(a, c), point_quad_distance(b, c));
    for (int d = 0; d < 2; ++d) {
      const double sine = dir[d].cross(t).norm();
      const double across = sine > 0 ? line / sine : 1e300;
      *reach[d] = std::min(*reach[d], std::max(seg, std::min(across, ends)));
    }
  }
  return out;
}

double distance_to_polygon(const Polygon4& poly, const Vec3& p) {
  const Vec3 foot = p - poly.normal.dot(p - poly.v[0]) * poly.normal;
  bool left = false, right = false;  // the foot against each edge, whatever the polygon's orientation
  double nearest = 1e300;
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = poly.v[k];
    const Vec3& b = poly.v[(k + 1) % 4];
    const double side = (b - a).cross(foot - a).dot(poly.normal);
    left = left || side > 0, right = right || side < 0;
    nearest = std::min(nearest, segment::distance_to(p, a, b));
  }
  return left && right ? nearest : (p - foot).norm();
}

}  // namespace vfs
