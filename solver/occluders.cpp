#include "solver/occluders.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/convex_body.h"
#include "geometry/segment.h"

#include "solver/bilinear_front.h"
#include "solver/patches.h"

namespace vfs {
namespace {

// Range of n·(x − o) over a region's hull points.
void side_range(const Region& r, const Vec3& n, const Vec3& o, double& lo, double& hi) {
  for (int k = 0; k < r.hull_size; ++k) {
    const double s = n.dot(r.hull[k] - o);
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
}

// x (in the outline's plane) inside the convex outline by at least `margin`.
bool inside_outline(const Occluder& o, const Vec3& x, double margin) {
  const size_t n = o.outline.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec3& a = o.outline[k];
    const Vec3 e = o.outline[(k + 1) % n] - a;
    const double len = e.norm();
    if (len == 0) continue;
    if (e.cross(x - a).dot(o.normal) < margin * len) return false;
  }
  return true;
}

// Every segment from a's hull to b's hull crosses the outline's interior:
// the crossings of segments between two convex sets on opposite sides of a
// plane form the convex hull of the crossings of their vertex pairs.
bool blocks_every_segment(const Occluder& o, const Region& a, const Region& b, double eps) {
  for (int i = 0; i < a.hull_size; ++i)
    for (int j = 0; j < b.hull_size; ++j) {
      const double sa = o.normal.dot(a.hull[i] - o.outline[0]);
      const double sb = o.normal.dot(b.hull[j] - o.outline[0]);
      const Vec3 x = a.hull[i] + (b.hull[j] - a.hull[i]) * (sa / (sa - sb));
      if (!inside_outline(o, x, eps)) return false;
    }
  return true;
}

struct P2 {
  double x, y;
};

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Convex hull (counter-clockwise, Andrew's monotone chain) of pts[0, n),
// written to hull; returns its size (1 or 2 for degenerate sets).
int convex_hull(P2* pts, int n, P2* hull) {
  std::sort(pts, pts + n, [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (n <= 1) {
    if (n == 1) hull[0] = pts[0];
    return n;
  }
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (int i = n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  return k - 1;
}

// All of `pts` strictly right of the directed line s → e by more than
// `margin` (times the edge length).
bool all_right_of(const P2& s, const P2& e, const P2* pts, int n, double margin) {
  const double len = std::hypot(e.x - s.x, e.y - s.y);
  if (len == 0) return false;
  for (int k = 0; k < n; ++k)
    if (cross2(s, e, pts[k]) > -margin * len) return false;
  return true;
}

// No segment between a point of `a` and a point of `b` meets the occluder's
// convex outline. Certain: the convex hull of both regions' hull points
// holds every such segment, and its section by the outline's plane is the
// hull of the points on the plane and of the crossings of every hull-point
// pair on opposite sides; that convex set and the outline are tested for a
// separating line (the edges of either, Minkowski/SAT), with a margin.
bool shaft_misses_outline(const Occluder& o, const Region& a, const Region& b, double eps) {
  std::array<Vec3, 16> h;
  std::array<double, 16> s;
  int nh = 0;
  for (const Region* r : {&a, &b})
    for (int k = 0; k < r->hull_size; ++k) h[nh++] = r->hull[k];
  const Vec3& o0 = o.outline[0];
  for (int k = 0; k < nh; ++k) s[k] = o.normal.dot(h[k] - o0);
  std::array<P2, 16 + 64> pts;
  std::array<P2, 2 * (16 + 64)> hull;  // the monotone chain writes up to 2n entries
  int np = 0;
  auto add = [&](const Vec3& x) { pts[np++] = P2{o.e1.dot(x - o0), o.e2.dot(x - o0)}; };
  for (int k = 0; k < nh; ++k) {
    if (std::abs(s[k]) <= eps) add(h[k]);
    for (int l = k + 1; l < nh; ++l)
      if ((s[k] > eps && s[l] < -eps) || (s[k] < -eps && s[l] > eps))
        add(h[k] + (h[l] - h[k]) * (s[k] / (s[k] - s[l])));
  }
  if (np == 0) return true;  // no hull point on or across the plane
  const int nc = convex_hull(pts.data(), np, hull.data());
  std::array<P2, 8> poly;
  const int nv = int(o.outline.size());
  if (nv > int(poly.size())) return false;
  for (int k = 0; k < nv; ++k) poly[k] = P2{o.e1.dot(o.outline[k] - o0), o.e2.dot(o.outline[k] - o0)};
  // The section right of an outline edge (outside the counter-clockwise outline).
  for (int k = 0; k < nv; ++k)
    if (all_right_of(poly[k], poly[(k + 1) % nv], hull.data(), nc, eps)) return true;
  // The outline right of an edge of the section (both directions for a segment).
  for (int k = 0; k < nc && nc >= 2; ++k) {
    const P2& p = hull[k];
    const P2& q = hull[(k + 1) % nc];
    if (all_right_of(p, q, poly.data(), nv, eps)) return true;
    if (nc == 2 && all_right_of(q, p, poly.data(), nv, eps)) return true;
  }
  return false;
}

bool same_outline(const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
  if (x.size() != y.size() || x.empty()) return false;
  for (const Vec3& p : x) {
    bool found = false;
    for (const Vec3& q : y) found = found || (p - q).norm() <= 1e-14 * (1 + p.norm());
    if (!found) return false;
  }
  return true;
}

}  // namespace

Occluders::Occluders(const Scene& scene) {
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surf = scene.surfaces[s];
    const bool convex_solid = surf.type == "sphere" || surf.type == "cylinder" || surf.type == "cone";
    can_shadow_own_pairs_.push_back(surface_sees_itself(surf));
    // A bilinear quad is an affine image of w = s t: a chord's point at λ
    // is off the surface over its own (s, t) by λ (1 − λ) Δs Δt along the
    // twist, so no chord between two of its points crosses it (one along a
    // ruling lies in it and hides nothing).
    chords_never_cross_.push_back(surf.pieces.size() == 1 &&
                                  (convex_solid || surf.pieces[0]->bilinear_map() != nullptr));
    for (size_t p = 0; p < surf.pieces.size(); ++p) {
      Occluder o;
      o.shape = surf.pieces[p].get();
      o.surface = int(s);
      o.whole = make_region(*o.shape, 1.0, o.shape->domain());
      o.planar = o.shape->planar();
      if (surf.type == "sphere") {
        const ParamBox d = o.shape->domain();
        const ConvexBody body = o.shape->enclosing_body();
        if (body.kind == ConvexBody::Kind::ball && d.u0 <= 1e-12 && d.u1 >= std::numbers::pi - 1e-12 &&
            d.dv() >= 2 * std::numbers::pi - 1e-12) {
          o.ball = true, o.ball_center = body.center, o.ball_radius = body.radius;
        }
      }
      if (surf.type == "cylinder") {
        const ParamBox d = o.shape->domain();
        const ConvexBody body = o.shape->enclosing_body();
        if (body.kind == ConvexBody::Kind::cone && body.slope == 0 && d.u0 == 0 && d.u1 > 0 &&
            d.dv() >= 2 * std::numbers::pi - 1e-12) {
          o.cylinder = true;
          o.cyl = {body.center, body.axis.normalized(), body.radius, d.u1};
        }
      }
      if (o.planar) {
        o.normal = o.whole.cone.axis.normalized();
        if (o.whole.hull_size == 4) {
          // hull holds (u0,v0), (u0,v1), (u1,v0), (u1,v1): go around it, and
          // drop a repeated corner (a triangle's collapsed edge).
          for (int k : {0, 2, 3, 1}) {
            const Vec3& x = o.whole.hull[k];
            if (o.outline.empty() || (x - o.outline.back()).norm() > 1e-14 * (1 + x.norm()))
              o.outline.push_back(x);
          }
          if ((o.outline.front() - o.outline.back()).norm() <= 1e-14 * (1 + o.outline.front().norm()))
            o.outline.pop_back();
          // Orient the normal with the outline (counter-clockwise about it).
          Vec3 newell = Vec3::Zero();
          for (size_t k = 0; k < o.outline.size(); ++k)
            newell += o.outline[k].cross(o.outline[(k + 1) % o.outline.size()]);
          if (newell.dot(o.normal) < 0) o.normal = -o.normal;
          o.e1 = o.normal.unitOrthogonal();
          o.e2 = o.normal.cross(o.e1);
          // Only convex outlines (a planar bilinear quad may be a dart).
          for (size_t k = 0; k < o.outline.size(); ++k) {
            const Vec3& a = o.outline[k];
            const Vec3& b = o.outline[(k + 1) % o.outline.size()];
            const Vec3& c = o.outline[(k + 2) % o.outline.size()];
            if ((b - a).cross(c - b).dot(o.normal) < 0) {
              o.outline.clear();
              break;
            }
          }
        }
      }
      for (size_t k = 0; k < items_.size() && o.duplicate_of < 0; ++k)
        if (items_[k].duplicate_of < 0 && same_outline(items_[k].outline, o.outline)) o.duplicate_of = int(k);
      items_.push_back(std::move(o));
    }
  }
}

ShaftResult Occluders::classify(const Region& a, int sa, const Region& b, int sb) const {
  ShaftResult out;
  const Vec3 lo = a.aabb.lo.cwiseMin(b.aabb.lo), hi = a.aabb.hi.cwiseMax(b.aabb.hi);
  const double scale = a.radius + b.radius + (a.center - b.center).norm();
  const double eps = 1e-12 * scale;
  const double reach = std::max(a.radius, b.radius);
  for (size_t k = 0; k < items_.size(); ++k) {
    const Occluder& o = items_[k];
    if (o.duplicate_of >= 0) continue;  // its twin decides
    if (o.surface == sa || o.surface == sb) {
      if (!can_shadow_own_pairs_[o.surface]) continue;
      if (sa == sb && chords_never_cross_[o.surface]) continue;
      // A bilinear quad's segments to a polygon wholly on its front side
      // (bilinear_front.h) never meet it again: a saddle in a box.
      const BilinearMap* map = o.shape->bilinear_map();
      if (sa != sb && chords_never_cross_[o.surface] && map && !o.planar) {
        const Region& own = o.surface == sa ? a : b;
        const Region& other = o.surface == sa ? b : a;
        if (BilinearFront(*map, own.sign).holds_in_front(other, 1e-12)) continue;
      }
    }
    // A bilinear quad between two polygons on one side of it whose
    // segments cannot dip below it (bilinear_front.h): a wall and the lid
    // over a saddle.
    if (const BilinearMap* map = o.shape->bilinear_map(); map && !o.planar && o.surface != sa && o.surface != sb &&
                                                         (BilinearFront(*map, 1.0).separates_nothing(a, b, 1e-12) ||
                                                          BilinearFront(*map, -1.0).separates_nothing(a, b, 1e-12)))
      continue;
    // Bounding volumes: the union box, then the capsule around the centres.
    const Bounds& ob = o.whole.aabb;
    if ((ob.lo.array() > hi.array() + eps).any() || (ob.hi.array() < lo.array() - eps).any()) continue;
    if (segment::distance_to(o.whole.center, a.center, b.center) > o.whole.radius + reach + eps) continue;
    if (!o.planar) {
      // Both regions inside the convex solid whose boundary holds the piece
      // (a ball; the infinite cylinder or cone of a lateral surface): a
      // segment between them stays in the solid and meets its boundary at
      // its ends only, so it crosses the piece nowhere between them (an
      // outer cylinder around the pair, whose ends and inner surfaces it
      // encloses).
      const ConvexBody body = o.shape->enclosing_body();
      if ((body.kind == ConvexBody::Kind::ball || body.kind == ConvexBody::Kind::cone) &&
          a.shape->inside(body, a.box, eps) && b.shape->inside(body, b.box, eps))
        continue;
    }
    if (o.planar) {
      // Both regions on one closed side of the plane: no segment crosses it.
      const Vec3& origin = o.whole.anchor;
      double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
      side_range(a, o.normal, origin, alo, ahi);
      side_range(b, o.normal, origin, blo, bhi);
      const double l = std::min(alo, blo), h = std::max(ahi, bhi);
      if (l >= -eps || h <= eps) continue;
      // The same by the shapes' own exact half-space test (a hull of box
      // corners overshoots a tilted cylinder's end planes).
      ConvexBody front{ConvexBody::Kind::halfspace, origin, o.normal}, back = front;
      back.axis = -o.normal;
      if ((a.shape->inside(front, a.box, eps) && b.shape->inside(front, b.box, eps)) ||
          (a.shape->inside(back, a.box, eps) && b.shape->inside(back, b.box, eps)))
        continue;
      // One region in the plane itself: its segments start there and cross
      // the plane nowhere else.
      if ((alo >= -eps && ahi <= eps) || (blo >= -eps && bhi <= eps)) continue;
      const bool opposite = (alo > eps && bhi < -eps) || (ahi < -eps && blo > eps);
      if (opposite && !o.outline.empty() && blocks_every_segment(o, a, b, eps)) {
        out.kind = Shadowing::hidden;
        out.candidates.clear();
        return out;
      }
      if (!o.outline.empty() && shaft_misses_outline(o, a, b, eps)) continue;
    }
    out.candidates.push_back(int(k));
  }
  out.kind = out.candidates.empty() ? Shadowing::unobstructed : Shadowing::partial;
  return out;
}

}  // namespace vfs
