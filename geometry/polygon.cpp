// Planar polygons: validation, area, and ear-clipping triangulation.
#include "geometry/polygon.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vfs {

namespace {

using P2 = Eigen::Vector2d;

[[noreturn]] void reject(const std::string& why) { throw std::invalid_argument("polygon: " + why); }

// Twice the signed area of (a, b, c): > 0 when counter-clockwise.
double orient(const P2& a, const P2& b, const P2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double point_segment_distance(const P2& p, const P2& a, const P2& b) {
  const P2 d = b - a;
  const double dd = d.squaredNorm();
  const double x = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (a + x * d)).norm();
}

// Closed segments meet (cross, or come within `tol` of touching).
bool segments_meet(const P2& p1, const P2& p2, const P2& q1, const P2& q2, double tol) {
  const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return std::min({point_segment_distance(p1, q1, q2), point_segment_distance(p2, q1, q2),
                   point_segment_distance(q1, p1, p2), point_segment_distance(q2, p1, p2)}) <= tol;
}

// Smallest interior angle of a triangle: the ear-choice quality measure
// (well-shaped triangles integrate better than slivers).
double min_angle(const P2& a, const P2& b, const P2& c) {
  auto ang = [](const P2& u, const P2& v) {
    return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
  };
  return std::min({ang(b - a, c - a), ang(a - b, c - b), ang(a - c, b - c)});
}

}  // namespace

double polygon_area(const std::vector<Vec3>& v) {
  if (v.size() < 3) return 0;
  // Vector shoelace about v0 (not the origin) to keep the digits.
  Vec3 s = Vec3::Zero();
  for (size_t i = 1; i + 1 < v.size(); ++i) s += (v[i] - v[0]).cross(v[i + 1] - v[0]);
  return 0.5 * s.norm();
}

std::vector<std::array<Vec3, 3>> triangulate_polygon(const std::vector<Vec3>& v) {
  const int n = int(v.size());
  if (n < 3) reject("fewer than 3 vertices");
  for (const Vec3& p : v)
    if (!p.allFinite()) reject("a vertex is not finite");

  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double size = (hi - lo).norm();
  const double tol_len = 1e-12 * size;  // repeats, touching, collinearity
  const double tol_plane = 1e-9 * size;  // coplanarity (as documented)

  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((v[i] - v[j]).norm() <= tol_len)
        reject("repeated vertices (" + std::to_string(i) + " and " + std::to_string(j) + ")");

  // All on one line: zero area. a, b: far apart; c: farthest from line ab.
  int ib = 0, ic = 0;
  for (int i = 0; i < n; ++i)
    if ((v[i] - v[0]).norm() > (v[ib] - v[0]).norm()) ib = i;
  const Vec3 dir = (v[ib] - v[0]).normalized();
  auto line_dist = [&](const Vec3& p) { return (p - v[0] - (p - v[0]).dot(dir) * dir).norm(); };
  for (int i = 0; i < n; ++i)
    if (line_dist(v[i]) > line_dist(v[ic])) ic = i;
  if (line_dist(v[ic]) <= tol_len) reject("vertices are collinear (zero area)");

  // Plane normal: Newell's (the vector area), exact for any planar simple
  // polygon; if it cancels (a figure-eight) the plane of three spread
  // vertices still lets the checks below say what is wrong.
  Vec3 nv = Vec3::Zero();
  for (int i = 0; i < n; ++i) nv += (v[i] - v[0]).cross(v[(i + 1) % n] - v[0]);
  Vec3 normal = nv.norm() > 1e-12 * size * size ? nv.normalized()
                                                 : (v[ib] - v[0]).cross(v[ic] - v[0]).normalized();
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : v) mean += p;
  mean /= n;
  for (int i = 0; i < n; ++i)
    if (std::abs(normal.dot(v[i] - mean)) > tol_plane)
      reject("vertices are not coplanar (vertex " + std::to_string(i) + " is off the plane)");

  // 2-D coordinates in the plane, (e1, e2, normal) right-handed.
  const Vec3 e1 = (dir - dir.dot(normal) * normal).normalized(), e2 = normal.cross(e1);
  std::vector<P2> p(n);
  for (int i = 0; i < n; ++i) p[i] = P2((v[i] - mean).dot(e1), (v[i] - mean).dot(e2));

  // Simple: no two non-adjacent edges meet, and no edge doubles back on the
  // one before it.
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n, i2 = (i + 2) % n;
    if (point_segment_distance(p[i2], p[i], p[i1]) <= tol_len ||
        point_segment_distance(p[i], p[i1], p[i2]) <= tol_len)
      reject("self-intersecting (edge " + std::to_string(i1) + " doubles back)");
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_meet(p[i], p[i1], p[j], p[(j + 1) % n], tol_len))
        reject("self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(j) +
               " meet)");
    }
  }

  double twice_area = 0;
  for (int i = 0; i < n; ++i) twice_area += orient(P2::Zero(), p[i], p[(i + 1) % n]);
  if (!(std::abs(twice_area) > 2e-12 * size * size)) reject("zero area");
  const double sgn = twice_area > 0 ? 1.0 : -1.0;  // work as if counter-clockwise
  const double tol_area = 1e-14 * size * size;

  // Ear clipping. An ear is a convex vertex whose triangle with its two
  // neighbours holds no other remaining vertex (inside or on the boundary).
  // Of all ears the best-shaped is clipped; ear status is kept per vertex and
  // only the two neighbours of a clipped ear are re-tested: O(n²) overall.
  // Triangles keep the polygon's vertex order, so their winding is its.
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  auto turn = [&](int b) { return sgn * orient(p[prev[b]], p[b], p[next[b]]); };
  // Quality of vertex b as an ear (its triangle's smallest angle), or −1.
  auto ear_quality = [&](int b) {
    const int a = prev[b], c = next[b];
    if (turn(b) <= tol_area) return -1.0;  // reflex or straight
    for (int j = next[c]; j != a; j = next[j])
      if (sgn * orient(p[a], p[b], p[j]) >= -tol_area &&
          sgn * orient(p[b], p[c], p[j]) >= -tol_area &&
          sgn * orient(p[c], p[a], p[j]) >= -tol_area)
        return -1.0;
    return min_angle(p[a], p[b], p[c]);
  };
  std::vector<double> q(n);
  std::vector<bool> alive(n, true);
  for (int i = 0; i < n; ++i) q[i] = ear_quality(i);
  std::vector<std::array<Vec3, 3>> out;
  auto remove = [&](int b) {
    alive[b] = false;
    next[prev[b]] = next[b];
    prev[next[b]] = prev[b];
    q[prev[b]] = ear_quality(prev[b]);
    q[next[b]] = ear_quality(next[b]);
  };
  for (int left = n; left > 3; --left) {
    int best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      // Clipping an ear changes only its neighbours' status; the second pass
      // re-tests everything, insurance against rounding in that argument.
      if (pass == 1)
        for (int i = 0; i < n; ++i)
          if (alive[i]) q[i] = ear_quality(i);
      for (int i = 0; i < n; ++i)
        if (alive[i] && q[i] >= 0 && (best < 0 || q[i] > q[best])) best = i;
    }
    if (best >= 0) {
      out.push_back({v[prev[best]], v[best], v[next[best]]});
    } else {
      // No ear: only a straight (180°) vertex can block; dropping it changes
      // no area. Anything else means the polygon was not simple after all.
      for (int i = 0; i < n && best < 0; ++i)
        if (alive[i] && std::abs(turn(i)) <= tol_area) best = i;
      if (best < 0) reject("ear clipping found no ear (is it simple?)");
    }
    remove(best);
  }
  int last = 0;
  while (!alive[last]) ++last;
  if (turn(last) > tol_area) out.push_back({v[prev[last]], v[last], v[next[last]]});
  return out;
}

}  // namespace vfs
