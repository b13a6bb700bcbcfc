#include "solver/obstructed_pair.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "solver/blocked_annulus_view.h"
#include "solver/blocked_cylinder_view.h"
#include "solver/blocked_polygon_view.h"
#include "solver/blocked_sphere_cap_view.h"
#include "solver/gauss_legendre.h"
#include "solver/point_set.h"
#include "solver/unresolved_parts.h"

namespace vfs {
namespace {

// Outer Gauss order, and n + 2 for the estimate: 3 on the polygon path's
// cells (smooth there, see cut_at_kinks), 4 on parameter boxes (whose outer
// integrand may have kinks inside).
template <class Cell>
constexpr int kStartOrder = 4;
constexpr int kGradedOrder = 8;       // (8, 10) on graded boxes (outer_sum)
constexpr int kMaxDepth = 24;         // outer halvings
// Work cap per pair (inner evaluations and shadow rays): beyond it leaves
// are accepted as they are and flagged hard, never silently.
constexpr int64_t kMaxWork = 400'000'000;
constexpr int kInnerOrder = 24;       // transition-resolved inner rule, per piece
// The nested difference is widened: kinks in the outer integrand (where a
// shadow edge crosses the inner side's edge) make convergence uneven.
constexpr double kSafety = 4.0;

struct Inner {
  const Region& target;
  const Occluders& occ;
  const std::vector<int>& cand;
  bool exact = false;
  ConvexOutline outline;
  std::vector<const std::vector<Vec3>*> blockers;
  RayCount& count;
  const Occluder* ball = nullptr;  // the one candidate, a whole sphere, over a polygon target
  // The one candidate, a whole cylinder, coaxial with a cylinder target
  // (blocked_cylinder_view.h); cyl_tol per unit of |m| for its contour.
  const Occluder* cyl = nullptr;
  CoaxialTarget coax;
  double cyl_tol = 0;
  // Or a disk/annulus target across its axis (blocked_annulus_view.h).
  bool annulus = false;
  AnnulusTarget ring;
  bool graded = false;  // outer Gauss graded towards the cell edges (outer_sum)
  // The one candidate, a whole ball, concentric with a target on the inside
  // of a sphere (blocked_sphere_cap_view.h); cyl_tol as above.
  const Occluder* cap_ball = nullptr;
  SphereTarget sphere;
  bool quad = false;  // a twisted quad among the candidates (graded, three orders)

  double at(const Vec3& p, const Vec3& m) const {
    double v;
    if (cap_ball && ball_hidden_view_on_sphere(p, m, target, sphere, cap_ball->ball_radius, cyl_tol * m.norm(),
                                               count.evaluations, v)) {
      ++count.evaluations;
      return v;
    }
    if (cyl && annulus &&
        cylinder_hidden_view_of_annulus(p, m, target, ring, cyl->cyl, cyl_tol * m.norm(), count.evaluations, v)) {
      ++count.evaluations;
      return v;
    }
    if (cyl && !annulus && cylinder_hidden_view_of_coaxial(p, m, target, coax, cyl->cyl, cyl_tol * m.norm(),
                                               count.evaluations, v)) {
      ++count.evaluations;
      return v;
    }
    if (ball && ball_hidden_view_of_polygon(p, m, outline, ball->ball_center, ball->ball_radius, v)) {
      ++count.evaluations;
      return v;
    }
    if (exact) {
      ++count.evaluations;
      return blocked_view_of_polygon(p, m, outline, blockers);
    }
    return blocked_view_of_region(p, m, target, occ, cand, kInnerOrder, count);
  }
};

// A planar convex quadrilateral cell of the outer side (a, b, c, d in
// order) with its front unit normal; a triangle has d == a.
struct Quad {
  Vec3 a, b, c, d, n;
  bool triangle() const { return d == a; }
};

template <>
constexpr int kStartOrder<Quad> = 3;

void split_cell(const Region& r, Region& first, Region& second) { split_region(r, first, second); }
std::tuple<double, double, double> key(const Region& r) { return {r.box.u0, r.box.v0, 0.0}; }

// A quadrilateral is halved between the midpoints of its longer pair of
// opposite edges, a triangle across its longest edge.
void split_cell(const Quad& q, Quad& first, Quad& second) {
  if (q.triangle()) {
    Vec3 a = q.a, b = q.b, c = q.c;
    const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
    if (bc >= ab && bc >= ca) std::tie(a, b, c) = std::make_tuple(b, c, a);
    else if (ca >= ab && ca >= bc) std::tie(a, b, c) = std::make_tuple(c, a, b);
    const Vec3 m = 0.5 * (a + b);  // ab is now the longest
    first = {a, m, c, a, q.n}, second = {m, b, c, m, q.n};
    return;
  }
  if ((q.b - q.a).squaredNorm() + (q.d - q.c).squaredNorm() >= (q.c - q.b).squaredNorm() + (q.a - q.d).squaredNorm()) {
    const Vec3 m1 = 0.5 * (q.a + q.b), m2 = 0.5 * (q.c + q.d);
    first = {q.a, m1, m2, q.d, q.n}, second = {m1, q.b, q.c, m2, q.n};
  } else {
    const Vec3 m1 = 0.5 * (q.b + q.c), m2 = 0.5 * (q.d + q.a);
    first = {q.a, q.b, m1, m2, q.n}, second = {m2, m1, q.c, q.d, q.n};
  }
}
std::tuple<double, double, double> key(const Quad& q) {
  const Vec3 c = q.a + q.b + q.c + q.d;
  return {c.x(), c.y(), c.z()};
}

// Tensor Gauss through the bilinear map of the cell, x = (1−s)(1−t) a +
// s(1−t) b + s t c + (1−s) t d, weight |x_s × x_t|; for a triangle (d = a)
// that is the collapsed (Duffy) rule, its Jacobian ∝ s.
double outer_sum(const Quad& q, const Inner& in, int order) {
  const GaussRule& g = gauss_legendre(order);
  double sum = 0.0;
  for (int i = 0; i < order; ++i)
    for (int j = 0; j < order; ++j) {
      const double s = g.x[i], t = g.x[j];
      const Vec3 x = (1 - s) * (1 - t) * q.a + s * (1 - t) * q.b + s * t * q.c + (1 - s) * t * q.d;
      const Vec3 xs = (1 - t) * (q.b - q.a) + t * (q.c - q.d), xt = (1 - s) * (q.d - q.a) + s * (q.c - q.b);
      sum += in.at(x, q.n * (g.w[i] * g.w[j] * xs.cross(xt).norm()));
    }
  return sum;
}

double outer_sum(const Region& o, const Inner& in, int order, Unresolved* parts = nullptr) {
  PointSet pts;
  if (in.graded) {
    // Gauss through s(t) = 3t² − 2t³ in both directions: an outer side that
    // touches the blocker (an end annulus at the inner cylinder's rim) sees
    // its hidden part change like √(d − r) there, which the map makes smooth.
    const GaussRule& g = gauss_legendre(order);
    const ParamBox& b = o.box;
    const double scale = o.sign * b.du() * b.dv();
    for (int j = 0; j < order; ++j) {
      const double tv = g.x[j], v = b.v0 + tv * tv * (3 - 2 * tv) * b.dv(), wv = g.w[j] * 6 * tv * (1 - tv);
      for (int i = 0; i < order; ++i) {
        const double tu = g.x[i], u = b.u0 + tu * tu * (3 - 2 * tu) * b.du(), wu = g.w[i] * 6 * tu * (1 - tu);
        const SurfacePoint sp = o.shape->eval(u, v);
        pts.push(sp.x, (scale * wu * wv) * sp.xu.cross(sp.xv));
      }
    }
  } else {
    sample_box(*o.shape, o.sign, o.box, order, order, pts);
  }
  std::vector<double> terms(pts.size());
  for (int k = 0; k < pts.size(); ++k)
    terms[k] = in.at(Vec3(pts.x[k], pts.y[k], pts.z[k]), Vec3(pts.nx[k], pts.ny[k], pts.nz[k]));
  if (parts) *parts = unresolved_parts(terms, order);
  double sum = 0.0;
  for (double t : terms) sum += t;
  return sum;
}

// Global adaptivity: keep halving the leaf with the largest estimate until
// their sum meets the budget. (Halving the budget with the cell instead
// would refine a cell crossed by a kink line far beyond need: its error
// falls like h³ while an equal share of the budget falls like h².)
// Cell: a Region (parameter box) or a Quad (planar cell).
template <class Cell>
struct Leaf {
  Cell cell;
  double value, error;
  int depth;
  int across = -1;  // halve across u (0) or v (1); −1: the cell's own rule
};

template <class Cell>
Leaf<Cell> evaluate(const Cell& o, const Inner& in, int depth) {
  const double lo = outer_sum(o, in, kStartOrder<Cell>);
  const double hi = outer_sum(o, in, kStartOrder<Cell> + 2);
  return {o, hi, kSafety * std::abs(hi - lo), depth};
}

// On graded parameter boxes the cell is halved across the direction whose
// last Legendre coefficients are larger (no extra evaluation): the longer
// side is the wrong one when the integrand varies only across a short one
// (an annulus ring, uniform around it, singular at its rim).
template <>
Leaf<Region> evaluate(const Region& o, const Inner& in, int depth) {
  Unresolved parts;
  // Graded cells are smooth up to their edges: higher orders pay there.
  const int n = in.graded ? kGradedOrder : kStartOrder<Region>;
  const double lo = outer_sum(o, in, n);
  const double hi = outer_sum(o, in, n + 2, in.graded ? &parts : nullptr);
  double diff = std::abs(hi - lo), value = hi;
  if (in.quad) {
    // Behind a twisted quad the hidden view ends along curves through the
    // cell (where h(p) reaches the largest κ): two orders can agree by
    // accident, three hardly (a saddle h = 0.5 in its box: orders 8 and 10
    // over a wall's triangle agreed to 8e-10, 5.1e-7 off).
    value = outer_sum(o, in, n + 4);
    diff = std::max(diff, std::abs(value - hi));
  }
  return {o, value, kSafety * diff, depth, in.graded ? (parts.u >= parts.v ? 0 : 1) : -1};
}

void split_leaf(const Leaf<Quad>& l, Quad& first, Quad& second) { split_cell(l.cell, first, second); }
void split_leaf(const Leaf<Region>& l, Region& first, Region& second) {
  if (l.across < 0) return split_cell(l.cell, first, second);
  ParamBox b1 = l.cell.box, b2 = l.cell.box;
  if (l.across == 0) b1.u1 = b2.u0 = 0.5 * (l.cell.box.u0 + l.cell.box.u1);
  else b1.v1 = b2.v0 = 0.5 * (l.cell.box.v0 + l.cell.box.v1);
  first = make_region(*l.cell.shape, l.cell.sign, b1);
  second = make_region(*l.cell.shape, l.cell.sign, b2);
}

template <class Cell>
void adapt(const std::vector<Cell>& start, const Inner& in, double budget, PairEstimate& total) {
  auto less = [](const Leaf<Cell>& x, const Leaf<Cell>& y) { return x.error < y.error; };
  std::vector<Leaf<Cell>> heap;
  double error = 0.0;
  for (const Cell& o : start) {
    heap.push_back(evaluate(o, in, 0));
    error += heap.back().error;
  }
  std::make_heap(heap.begin(), heap.end(), less);
  bool capped = false;
  while (error > budget && !heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), less);
    const Leaf<Cell> worst = heap.back();
    if (worst.depth >= kMaxDepth || in.count.evaluations + in.count.rays > kMaxWork) {
      std::push_heap(heap.begin(), heap.end(), less);
      capped = true;
      break;
    }
    heap.pop_back();
    Cell c1, c2;
    split_leaf(worst, c1, c2);
    error -= worst.error;
    for (const Cell* c : {&c1, &c2}) {
      heap.push_back(evaluate(*c, in, worst.depth + 1));
      error += heap.back().error;
      std::push_heap(heap.begin(), heap.end(), less);
    }
  }
  // Sum in a fixed order (by position), independent of heap history.
  std::sort(heap.begin(), heap.end(), [](const Leaf<Cell>& x, const Leaf<Cell>& y) { return key(x.cell) < key(y.cell); });
  for (const auto& l : heap) total.value += l.value, total.error += l.error;
  total.hard = capped && total.error > budget;
}

// A region bounded by its four corners in one plane: its convex outline.
bool polygon_outline(const Region& r, ConvexOutline& out) {
  if (!(r.planar && r.hull_size == 4)) return false;
  out.v.clear();
  for (int k : {0, 2, 3, 1}) {
    const Vec3& x = r.hull[k];
    if (out.v.empty() || (x - out.v.back()).norm() > 1e-14 * (1 + x.norm())) out.v.push_back(x);
  }
  if ((out.v.front() - out.v.back()).norm() <= 1e-14 * (1 + out.v.front().norm())) out.v.pop_back();
  out.normal = r.cone.axis.normalized();
  return out.v.size() >= 3;
}

// The cells below are cut by half-space clipping, which needs a convex
// outline (a planar bilinear quad may be a dart).
bool is_convex(const ConvexOutline& o) {
  const size_t n = o.v.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec3 e1 = o.v[(k + 1) % n] - o.v[k], e2 = o.v[(k + 2) % n] - o.v[(k + 1) % n];
    if (e1.cross(e2).dot(o.normal) * (o.v[1] - o.v[0]).cross(o.v[2] - o.v[1]).dot(o.normal) < 0) return false;
  }
  return true;
}

// Keeps the part of the convex polygon `poly` where w·x ≥ c.
std::vector<Vec3> clip_plane(const std::vector<Vec3>& poly, const Vec3& w, double c) {
  std::vector<Vec3> out;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec3& a = poly[k];
    const Vec3& b = poly[(k + 1) % poly.size()];
    const double da = w.dot(a) - c, db = w.dot(b) - c;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

double polygon_area(const std::vector<Vec3>& poly) {
  Vec3 s = Vec3::Zero();
  for (size_t k = 0; k < poly.size(); ++k) s += poly[k].cross(poly[(k + 1) % poly.size()]);
  return 0.5 * s.norm();
}

// The outer side cut where its integrand has kinks, as triangles. With p on
// a planar outer side, the hidden polygon changes shape where the shadow of
// a blocker vertex crosses the line of a target (or other blocker's) edge,
// or the shadow of a blocker edge a target vertex: p on the plane through
// that vertex and edge. Where a blocker edge is parallel to a target edge
// (the plate in a box) the hidden area's slope jumps there; elsewhere a
// higher derivative does. Cut along every such plane that crosses the side,
// the integrand is smooth on each cell and the nested Gauss estimate can be
// trusted; uncut, halving towards each kink line converges only
// algebraically (n = 4 of the plate benchmark: 26.6 s uncut).
std::vector<Quad> cut_at_kinks(const ConvexOutline& outer, const ConvexOutline& target,
                              const std::vector<const std::vector<Vec3>*>& blockers) {
  constexpr size_t kMaxCells = 64;
  // What the outer side's points see: the target in front of the outer
  // plane, the blockers in front of the target's.
  const Vec3& on = outer.normal;
  std::vector<std::vector<Vec3>> polys{clip_plane(target.v, on, on.dot(outer.v[0]))};
  for (const std::vector<Vec3>* b : blockers)
    polys.push_back(clip_plane(*b, target.normal, target.normal.dot(target.v[0])));
  std::vector<std::pair<Vec3, double>> planes;
  const double size = std::sqrt(polygon_area(outer.v));
  for (size_t i = 0; i < polys.size(); ++i)
    for (size_t j = 0; j < polys.size(); ++j) {
      if (i == j || (i > 0 && j > 0 && blockers.size() < 2)) continue;
      const auto& pv = polys[i];  // vertices
      const auto& pe = polys[j];  // edges
      for (const Vec3& x : pv)
        for (size_t k = 0; k < pe.size(); ++k) {
          const Vec3 w = (pe[k] - x).cross(pe[(k + 1) % pe.size()] - pe[k]);
          const double wn = w.norm();
          if (wn > 0) planes.push_back({w / wn, w.dot(x) / wn});
        }
    }
  std::vector<std::vector<Vec3>> cells{outer.v};
  const double tiny = 1e-9 * size * size;
  for (const auto& [w, c] : planes) {
    std::vector<std::vector<Vec3>> next;
    for (const auto& cell : cells) {
      double lo = 1e300, hi = -1e300;
      for (const Vec3& x : cell) lo = std::min(lo, w.dot(x) - c), hi = std::max(hi, w.dot(x) - c);
      if (lo < -1e-12 * size && hi > 1e-12 * size && cells.size() + next.size() < kMaxCells) {
        std::vector<Vec3> a = clip_plane(cell, w, c), b = clip_plane(cell, -w, -c);
        // A sliver cut off is not worth its own quadrature.
        if (a.size() >= 3 && b.size() >= 3 && polygon_area(a) > tiny && polygon_area(b) > tiny) {
          next.push_back(std::move(a)), next.push_back(std::move(b));
          continue;
        }
      }
      next.push_back(cell);
    }
    cells.swap(next);
  }
  // Each convex cell as a fan of quadrilaterals (and a last triangle).
  std::vector<Quad> quads;
  for (const auto& cell : cells)
    for (size_t k = 1; k + 1 < cell.size(); k += 2) {
      const Vec3& d = k + 2 < cell.size() ? cell[k + 2] : cell[0];
      quads.push_back({cell[0], cell[k], cell[k + 1], d, outer.normal});
    }
  return quads;
}

}  // namespace

PairEstimate hidden_exchange(const Region& a, const Region& b, const Occluders& occ,
                             const std::vector<int>& candidates, double budget, RayCount& count) {
  // A whole cylinder alone, coaxial with a cylinder target whose axial range
  // is inside its own: exact over the hidden φ-interval. The target is the
  // inner side; per outer point the conditions are checked again (else the
  // transition-resolved integral).
  if (candidates.size() == 1 && occ.items()[candidates[0]].cylinder) {
    const Occluder& c = occ.items()[candidates[0]];
    CoaxialTarget t;
    AnnulusTarget ring;
    const Region* inner = coaxial_cylinder_target(b, c.cyl, t) ? &b : coaxial_cylinder_target(a, c.cyl, t) ? &a : nullptr;
    const Region* ring_side = inner                                    ? nullptr
                              : coaxial_annulus_target(b, c.cyl, ring) ? &b
                              : coaxial_annulus_target(a, c.cyl, ring) ? &a
                                                                       : nullptr;
    if (!inner) inner = ring_side;
    if (inner) {
      const Region& outer = inner == &b ? a : b;
      Inner in{*inner, occ, candidates, false, {}, {}, count, nullptr, nullptr, {}, 0, false, {}, false, nullptr, {}};
      in.cyl = &c, in.coax = t, in.annulus = ring_side != nullptr, in.ring = ring, in.graded = true;
      // A tenth of the budget, spread over the outer side by |m|.
      in.cyl_tol = 0.1 * budget / std::max(outer.area, 1e-300);
      PairEstimate total;
      adapt(std::vector<Region>{outer}, in, budget, total);
      return total;
    }
  }
  // A whole ball alone, concentric with a target on the inside of a larger
  // sphere: exact over the hidden cap for outer points on that sphere.
  if (candidates.size() == 1 && occ.items()[candidates[0]].ball) {
    const Occluder& o = occ.items()[candidates[0]];
    SphereTarget st;
    const Region* inner = concentric_sphere_target(b, o.ball_center, o.ball_radius, st)   ? &b
                          : concentric_sphere_target(a, o.ball_center, o.ball_radius, st) ? &a
                                                                                          : nullptr;
    if (inner) {
      const Region& outer = inner == &b ? a : b;
      Inner in{*inner, occ, candidates, false, {}, {}, count, nullptr, nullptr, {}, 0, false, {}, false, nullptr, {}};
      in.cap_ball = &o, in.sphere = st;
      in.cyl_tol = 0.1 * budget / std::max(outer.area, 1e-300);
      PairEstimate total;
      adapt(std::vector<Region>{outer}, in, budget, total);
      return total;
    }
  }
  bool blockers_polygons = true;
  for (int k : candidates) blockers_polygons = blockers_polygons && !occ.items()[k].outline.empty();
  // The inner side: a polygon when the exact inner integral applies, else
  // the larger side (the outer integrand is then the smoother).
  // A whole sphere alone: exact over a polygon target too.
  const Occluder* ball =
      candidates.size() == 1 && occ.items()[candidates[0]].ball ? &occ.items()[candidates[0]] : nullptr;
  ConvexOutline outline;
  const bool b_poly = (blockers_polygons || ball) && polygon_outline(b, outline);
  const bool a_poly = !b_poly && (blockers_polygons || ball) && polygon_outline(a, outline);
  const bool inner_is_b = b_poly || (!a_poly && b.area >= a.area);
  const Region& inner = inner_is_b ? b : a;
  const Region& outer = inner_is_b ? a : b;
  const bool exact = blockers_polygons && (b_poly || a_poly);
  Inner in{inner, occ, candidates, exact, outline, {}, count, exact ? nullptr : ball, nullptr, {}, 0, false, {}, false, nullptr, {}};
  if (!(b_poly || a_poly)) in.ball = nullptr;
  for (int k : candidates) in.blockers.push_back(&occ.items()[k].outline);
  // A twisted quad standing on the outer side's edge (a saddle in a box)
  // hides a part that grows like √ of the distance from it: graded.
  for (int k : candidates)
    in.quad = in.quad || (!occ.items()[k].planar && occ.items()[k].shape->bilinear_map() != nullptr);
  in.graded = in.graded || in.quad;
  PairEstimate total;
  ConvexOutline outer_outline;
  if (in.exact && polygon_outline(outer, outer_outline) && is_convex(outer_outline))
    adapt(cut_at_kinks(outer_outline, outline, in.blockers), in, budget, total);
  else
    adapt(std::vector<Region>{outer}, in, budget, total);
  return total;
}

double hidden_exchange_fixed(const Region& a, const Region& b, const Occluders& occ,
                             const std::vector<int>& candidates, int order, RayCount& count) {
  PointSet pa, pb;
  sample_box(*a.shape, a.sign, a.box, order, order, pa);
  sample_box(*b.shape, b.sign, b.box, order, order, pb);
  double sum = 0.0;
  for (int i = 0; i < pa.size(); ++i) {
    const Vec3 x(pa.x[i], pa.y[i], pa.z[i]), n(pa.nx[i], pa.ny[i], pa.nz[i]);
    for (int j = 0; j < pb.size(); ++j) {
      const Vec3 y(pb.x[j], pb.y[j], pb.z[j]), nb(pb.nx[j], pb.ny[j], pb.nz[j]);
      const Vec3 r = y - x;
      const double c1 = n.dot(r), c2 = -nb.dot(r), r2 = r.squaredNorm();
      if (!(c1 > 0 && c2 > 0 && r2 > 0)) continue;
      ++count.rays;
      if (occ.blocked(x, y, candidates)) sum += c1 * c2 / (std::numbers::pi * r2 * r2);
    }
  }
  return sum;
}

}  // namespace vfs
