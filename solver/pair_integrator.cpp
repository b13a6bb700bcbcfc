#include "solver/pair_integrator.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "solver/ball_clearance.h"
#include "solver/bilinear_self_view.h"
#include "solver/contour_view.h"
#include "solver/gauss_legendre.h"
#include "solver/generator_contact.h"
#include "solver/kernel.h"
#include "solver/line_cut.h"
#include "solver/min_sinusoid.h"
#include "solver/nearest_parameters.h"
#include "solver/point_set.h"
#include "solver/point_to_region.h"
#include "solver/polygon_edge_reach.h"
#include "solver/polygon_view.h"
#include "solver/sphere_patch_view.h"
#include "solver/sphere_view.h"
#include "solver/unresolved_parts.h"

namespace vfs {
namespace {

// Above these orders subdividing is cheaper: the smooth kernel costs n⁴
// evaluations; the cut-resolving one about n³ and loses its structure (a
// whole sphere's smooth visible cap) when split, so it goes higher.
constexpr int kMaxSmoothOrder = 8;
constexpr int kMaxPartialOrder = 32;
constexpr int kStartPartialOrder = 8;
constexpr double kBandFraction = 1.0 / 16;
constexpr int kMinInnerOrder = 12;
// The exact polygon inner integral: outer orders, and its cost in
// smooth-kernel evaluations (four atan2 and a clip).
constexpr int kStartExactOrder = 8;
constexpr int kMaxExactOrder = 16;
constexpr int kExactCost = 40;
constexpr double kRuleConstant = 10.0;
// The contour inner integral (pairs seen whole, touching or self-viewing):
// outer orders, the share of the budget left to the inner integrals, and
// its cost in smooth-kernel evaluations per shape evaluation.
constexpr int kStartContourOrder = 5;
constexpr int kMaxContourOrder = 16;
constexpr double kContourInnerShare = 0.05;
constexpr int kContourCost = 4;
// The widening of a nested estimate over a cell with a kink inside.
constexpr double kKinkSafety = 4.0;
// ... and over a cell whose order rule is beyond kMaxContourOrder.
constexpr double kBeyondRuleSafety = 16.0;

// Gauss order from the distance/size rule: error ≈ C ρ^(−2n) relative to the
// pair's magnitude, ρ = δ + √(1 + δ²), δ = 2 d / h.
// Size of the exchange area of two regions at distance ~gap.
double magnitude(const Region& a, const Region& b, double gap) {
  const double dc = std::max((a.center - b.center).norm(), gap);
  return a.area * b.area / (std::numbers::pi * dc * dc);
}

// The rule for one region seen from points at distance `gap`, to relative
// accuracy `rel`.
int inner_rule_order(const Region& r, double gap, double rel) {
  if (gap <= 0) return kMaxPartialOrder;
  const double delta = 2.0 * gap / std::max(r.len_u, r.len_v);
  const double rho = delta + std::sqrt(1.0 + delta * delta);
  const double ratio = kRuleConstant / rel;
  if (ratio <= 1.0) return 1;
  return int(std::ceil(std::log(ratio) / (2.0 * std::log(rho))));
}

// The rule along one direction of physical length `len` whose nearest
// singularity is `reach` away, to relative accuracy `rel`.
int order_for_length(double len, double reach, double rel) {
  if (reach <= 0) return kMaxPartialOrder;
  const double ratio = kRuleConstant / rel;
  if (ratio <= 1.0 || len <= 0) return 1;
  const double delta = 2.0 * reach / len;
  const double rho = delta + std::sqrt(1.0 + delta * delta);
  return int(std::ceil(std::log(ratio) / (2.0 * std::log(rho))));
}

int rule_order(const Region& a, const Region& b, double gap, double budget) {
  if (gap <= 0) return kMaxPartialOrder + 1;
  // h: the longest side of either region (Gauss runs along sides).
  const double h = std::max({a.len_u, a.len_v, b.len_u, b.len_v});
  const double delta = 2.0 * gap / h;
  const double rho = delta + std::sqrt(1.0 + delta * delta);
  const double ratio = kRuleConstant * magnitude(a, b, gap) / budget;
  if (ratio <= 1.0) return 1;
  return std::max(1, int(std::ceil(std::log(ratio) / (2.0 * std::log(rho)))));
}

double smooth_pair(const Region& a, const Region& b, int order, int64_t& evals) {
  // Per-thread scratch (a leaf: nothing below uses it): the hottest adaptive
  // path allocates nothing once grown.
  thread_local PointSet pa, pb;
  pa.clear(), pb.clear();
  sample_box(*a.shape, a.sign, a.box, order, order, pa);
  sample_box(*b.shape, b.sign, b.box, order, order, pb);
  evals += int64_t(pa.size()) * pb.size();
  return kernel_sum(pa, pb);
}

// How a pair is integrated: plain tensor Gauss when every point pair faces
// each other, else outer Gauss over one side and the cut-resolving inner
// integral over the other. The outer side is one whose own cosine never
// changes sign (then the outer integrand only varies smoothly), else the
// smaller one.
struct Plan {
  bool smooth = true;
  bool outer_is_a = true;
  bool outer_faces_all = false;  // the outer side's cosine never changes sign
  int inner_order = 8;            // of the cut-resolving inner integral
};

// front_sees_whole both ways for one pair, each computed at most once (the
// plan and the contour dispatch both ask; it costs shape evaluations).
class Sight {
 public:
  Sight(const Region& a, const Region& b) : a_(a), b_(b) {}
  bool a_sees_b() { return get(ab_, a_, b_); }
  bool b_sees_a() { return get(ba_, b_, a_); }

 private:
  static bool get(int& cached, const Region& x, const Region& y) {
    if (cached < 0) cached = front_sees_whole(x, y) ? 1 : 0;
    return cached == 1;
  }
  const Region& a_;
  const Region& b_;
  int ab_ = -1, ba_ = -1;
};

// How the front side of `x` faces `y`: side_facing, sharpened by the convex
// body test (the inside of a cylinder faces all of a coaxial inner one even
// though their bounds overlap).
Facing facing_of(const Region& x, const Region& y, Sight& sight, bool x_is_a) {
  const Facing f = side_facing(x, y);
  return f == Facing::partial && (x_is_a ? sight.a_sees_b() : sight.b_sees_a()) ? Facing::all : f;
}

Plan plan_for(const Region& a, const Region& b, Sight& sight, Facing& overall) {
  const Facing ab = facing_of(a, b, sight, true);
  const Facing ba = ab == Facing::none ? Facing::none : facing_of(b, a, sight, false);
  Plan p;
  overall = (ab == Facing::none || ba == Facing::none) ? Facing::none
            : (ab == Facing::all && ba == Facing::all) ? Facing::all
                                                       : Facing::partial;
  p.smooth = overall == Facing::all;
  if (ab == Facing::all) p.outer_is_a = true, p.outer_faces_all = true;
  else if (ba == Facing::all) p.outer_is_a = false, p.outer_faces_all = true;
  else p.outer_is_a = a.area <= b.area;
  return p;
}

// Which side to split when a pair needs it. Smooth pairs: the larger. Partly
// back-facing pairs: keep the inner side whole where possible — its visible
// part is resolved exactly, and a whole closed inner surface (a sphere) makes
// the outer integrand smooth. So split the outer side, unless it faces all
// of the inner and is much smaller than it.
bool split_a_side(const Region& a, const Region& b, const Plan& plan) {
  if (plan.smooth) return a.radius >= b.radius;
  const Region& outer = plan.outer_is_a ? a : b;
  const Region& inner = plan.outer_is_a ? b : a;
  const bool split_outer = !plan.outer_faces_all || outer.radius >= 0.5 * inner.radius;
  return split_outer == plan.outer_is_a;
}

double pair_at_order(const Region& a, const Region& b, const Plan& plan, int order, int64_t& evals) {
  if (plan.smooth) return smooth_pair(a, b, order, evals);
  return plan.outer_is_a ? partial_pair(a, b, order, plan.inner_order, evals)
                         : partial_pair(b, a, order, plan.inner_order, evals);
}

// A region whose exact inner integral exists: planar, bounded by the four
// corners of its parameter box (rectangles, triangles, planar quads).
bool is_polygon(const Region& r) { return r.planar && r.hull_size == 4; }

Polygon4 polygon_of(const Region& r) {
  // hull holds (u0,v0), (u0,v1), (u1,v0), (u1,v1): reorder around the boundary.
  return {{r.hull[0], r.hull[2], r.hull[3], r.hull[1]}, r.cone.axis.normalized()};
}

// A region of a non-planar bilinear quad (a saddle).
bool is_twisted_quad(const Region& r) { return !r.planar && r.shape->bilinear_map() != nullptr; }

// Whether the part of `poly` that the points of a twisted quad's cell see
// changes shape inside the cell: where a point's tangent plane passes a
// polygon vertex, or the point crosses the polygon's plane. Both
// n(s, t) · (v − x(s, t)) and N · (x(s, t) − v) are bilinear in (s, t) on
// a bilinear map (n = x_s × x_t is affine, and n · x_s t, n · x_t s and
// the s² t, s t² terms cancel), so their sign over a box is read exactly
// at its corners. Across such a curve the outer integrand has a kink.
bool twisted_view_kinked(const Region& cell, const Polygon4& poly) {
  const double eps = 1e-12 * (cell.radius + (cell.center - poly.v[0]).norm());
  double lo[5], hi[5];
  std::fill(lo, lo + 5, 1e300), std::fill(hi, hi + 5, -1e300);
  for (double u : {cell.box.u0, cell.box.u1})
    for (double v : {cell.box.v0, cell.box.v1}) {
      const SurfacePoint sp = cell.shape->eval(u, v);
      const Vec3 n = sp.xu.cross(sp.xv);
      for (int k = 0; k < 5; ++k) {
        const double f = k < 4 ? n.dot(poly.v[k] - sp.x) : poly.normal.dot(sp.x - poly.v[0]);
        lo[k] = std::min(lo[k], f), hi[k] = std::max(hi[k], f);
      }
    }
  for (int k = 0; k < 5; ++k)
    if (lo[k] < -eps && hi[k] > eps) return true;
  return false;
}

// A region of the outside of a cylinder or cone (front outward).
bool is_cone_outside(const Region& r) {
  const ConvexBody body = r.shape->enclosing_body();
  return body.kind == ConvexBody::Kind::cone && r.sign * body.outward_sign > 0;
}

// The same for a cell of a cylinder or cone (u the height, v the angle φ):
// its tangent plane is one along each generator, so n · (v − x) at a fixed
// height is exactly A cos φ + B sin φ + C (fitted from three angles; for a
// cone (r̂ − k a) · (v − c − h a − ρ(h) r̂) = r̂ · (v − c) − k a · (v − c) − r0) and
// its sign over the cell follows from the sinusoid's extremes; the
// polygon's plane is crossed where the cell's extent along its normal
// straddles it.
bool cone_view_kinked(const Region& cell, const Polygon4& poly) {
  // Fitted at three angles a third of a turn apart (the form holds for every
  // φ, and so the fit stays well conditioned however thin the cell), at
  // the cell's middle height (never a cone's apex, where n vanishes).
  const double p0 = cell.box.v0, p1 = cell.box.v1, h = 0.5 * (cell.box.u0 + cell.box.u1);
  SurfacePoint sp[3];
  const double phis[3] = {0.0, 2 * std::numbers::pi / 3, 4 * std::numbers::pi / 3};
  for (int i = 0; i < 3; ++i) sp[i] = cell.shape->eval(h, phis[i]);
  const double reach = cell.radius + (cell.center - poly.v[0]).norm();
  const double eps = 1e-12 * reach * sp[0].xu.cross(sp[0].xv).norm();  // f is |n| times a length
  for (int k = 0; k < 4; ++k) {
    double f[3];
    for (int i = 0; i < 3; ++i) f[i] = sp[i].xu.cross(sp[i].xv).dot(poly.v[k] - sp[i].x);
    // f(φ_i) = A cos φ_i + B sin φ_i + C at those angles: C the mean,
    // (A, B) = (2/3) Σ f_i (cos φ_i, sin φ_i).
    double c[3] = {0, 0, (f[0] + f[1] + f[2]) / 3};
    for (int i = 0; i < 3; ++i) c[0] += 2.0 / 3 * f[i] * std::cos(phis[i]), c[1] += 2.0 / 3 * f[i] * std::sin(phis[i]);
    const double lo = c[2] + min_sinusoid(c[0], c[1], p0, p1), hi = c[2] - min_sinusoid(-c[0], -c[1], p0, p1);
    if (lo < -eps && hi > eps) return true;
  }
  const auto [lo, hi] = plane_offsets(poly.normal, poly.v[0], cell);
  const double tiny = 1e-12 * reach + 1e-13 * cell.center.norm();
  return lo < -tiny && hi > tiny;
}

// Whether the view of `poly` from the points of a curved cell changes
// shape inside the cell (a kink in the outer integrand), where that is
// known exactly: twisted quads, cylinders and cones.
bool polygon_view_kinked(const Region& cell, const Polygon4& poly) {
  if (is_cone_outside(cell)) return cone_view_kinked(cell, poly);
  if (is_twisted_quad(cell)) return twisted_view_kinked(cell, poly);
  return true;  // not located: assume a kink (a third order, widened)
}

// How far n · axis may be from lying (|cos| of a cylinder's axis against a
// plate's normal) for the plate to stay outer (its contour path, the rim's
// foot split as for a sphere): a pipe of radius 0.5 and length 2 resting
// on its rim, tilted by t: the curved side outer went uncertified for
// 1e-10 ≤ t ≤ 3e-3 (its integrand turns across a band of width ~t about
// the lowest generator), the plate
// outer is certified from lying to t = 0.05 at 1e-6 and 1e-8 but had a
// wrong estimate leaning at t = 3 (docs/accuracy.md, "A pipe tilted a
// little"); both agree at 0.03 and 0.05.
constexpr double kNearlyLying = 0.03;

// A polygon reaching into the body of a cylinder or cone region seen from
// outside (the infinite one): its points inside see the region's back, so
// the facing part is empty there and the outer integrand over the polygon
// jumps across the body's trace (a tube or a frustum standing on a plate:
// the rim circle through the plate's cells), which no split of the
// polygon's cells resolves. The other way round — the curved side outer,
// the polygon clipped by each point's tangent plane — the kinks lie along
// generators (cone_view_kinked). Taken where the polygon comes within the
// trace's largest radius of the point where the axis pierces its plane:
// R / |cos| of the axis against the polygon's normal for a cylinder, the
// circle's radius for a cone standing on its axis, anywhere for a tilted
// cone. A cylinder or cone nearly lying on the polygon along a generator
// (within kNearlyLying) keeps its contour path.
bool polygon_reaches_into_cone(const Region& body_region, const Region& poly_region) {
  if (!is_cone_outside(body_region) || !is_polygon(poly_region)) return false;
  const ConvexBody body = body_region.shape->enclosing_body();
  const Polygon4 poly = polygon_of(poly_region);
  const double cosine = body.axis.dot(poly.normal), along = std::abs(cosine);
  // Lying along a generator where n · axis = k/√(1 + k²) (generator_contact).
  const double k = body.slope;
  if (std::abs(cosine - k / std::sqrt(1 + k * k)) < kNearlyLying) return false;
  // A tilted cone's trace is a conic with no radius at hand: the curved
  // side outer wherever it is near (a frustum tilted by 0.3 resting on its
  // rim had been 6.7e-6 off with an estimate of 2.4e-9 at 1e-8 on the
  // plate's path).
  if (k != 0 && along < 1 - 1e-9) return true;
  const double t = poly.normal.dot(poly.v[0] - body.center) / cosine;  // the pierce point's height
  const Vec3 x = body.center + body.axis * t;
  const double reach = body.radius_at(t) / along;
  if (!(reach > 0)) return false;
  return distance_to_polygon(poly, x) < reach;  // x in the plane: 0 inside
}

double exact_inner_pair(const Region& outer, const Polygon4& inner, int order, int64_t& evals,
                        Unresolved* parts = nullptr);

// Splits `r` so that one half is as far from `other` as possible, by the
// distance measure `dist`: towards a shared edge or vertex this grades the
// cells geometrically, one direction at a time.
template <class Distance>
void split_away(const Region& r, const Region& other, Distance dist, Region& c1, Region& c2) {
  const double m = 0.5 * (r.box.u0 + r.box.u1), w = 0.5 * (r.box.v0 + r.box.v1);
  const Region u1 = make_region(*r.shape, r.sign, {r.box.u0, m, r.box.v0, r.box.v1});
  const Region u2 = make_region(*r.shape, r.sign, {m, r.box.u1, r.box.v0, r.box.v1});
  const Region v1 = make_region(*r.shape, r.sign, {r.box.u0, r.box.u1, r.box.v0, w});
  const Region v2 = make_region(*r.shape, r.sign, {r.box.u0, r.box.u1, w, r.box.v1});
  const double du = std::max(dist(u1, other), dist(u2, other));
  const double dv = std::max(dist(v1, other), dist(v2, other));
  const bool along_u = du > dv || (du == dv && r.len_u >= r.len_v);
  c1 = along_u ? u1 : v1;
  c2 = along_u ? u2 : v2;
}

// By the certain distance bound (planar pairs, whose bounds separate).
void split_away_from(const Region& r, const Region& other, Region& c1, Region& c2) {
  split_away(r, other, distance_lower_bound, c1, c2);
}

// Where a sinusoid's roots fall against the box's φ edges: positive all
// over, nowhere, or which of the two roots lie inside.
int sinusoid_layout(const FacingSinusoid& g, const ParamBox& b) {
  const auto [A, B, C] = g;
  const double rho = std::hypot(A, B);
  if (rho <= 1e-15 * std::abs(C) || C >= rho || -C >= rho) return C > 0 ? 1 : 2;
  const double psi = std::atan2(B, A), alpha = std::acos(std::clamp(-C / rho, -1.0, 1.0));
  const double period = 2 * std::numbers::pi;
  // A root on a box edge (to round-off) does not cross it: the silhouette
  // of a pipe's patch that ends at its contact generator lies exactly on
  // the edge for every plate point, and rounding put it on either side
  // (a false kink: a third order and ×4 on every such cell).
  const double edge = 1e-12 * period;
  const auto inside = [&](double phi) {
    const double k = std::floor((phi - b.v0) / period);
    const double t = phi - k * period;  // in [v0, v0 + 2π)
    return t > b.v0 + edge && t < b.v1 - edge;
  };
  return 4 + (inside(psi - alpha) ? 8 : 0) + (inside(psi + alpha) ? 16 : 0);
}

// Which of its two silhouette generators a point's facing part of a
// cylinder or cone patch ends at (the rest end at the box's φ edges), as in
// point_to_facing_part_contour: g(φ) = A cos φ + B sin φ + C > 0 where the
// patch faces p. Where a silhouette generator crosses a box edge inside an
// outer cell, or the patch turns wholly towards or away, the outer integrand
// has a kink (F ~ x₊² across it: the inner cosine vanishes linearly at the
// silhouette), and two Gauss orders can agree falsely. The interval is the
// one point_to_facing_part_contour integrates over (contour_view.h). With
// `cut`, the same for the cut generators of p's tangent plane.
int facing_part_layout(const Vec3& p, const Vec3& m, const Region& q, bool cut, int64_t& evaluations) {
  const int facing = sinusoid_layout(facing_sinusoid(p, q, evaluations), q.box);
  if (!cut) return facing;
  return facing + 32 * sinusoid_layout(front_sinusoid(p, m, q, evaluations), q.box);
}

// Whether `inner` is the outside of a cylinder and `outer` a parallel
// cylinder beside it (touching allowed): every outer point's tangent plane
// then runs along the inner generators and cuts the inner part it faces
// along one of them.
bool cut_along_generators(const Region& outer, const Region& inner) {
  if (!facing_part_is_phi_interval(inner) || outer.planar) return false;
  const ConvexBody body = inner.shape->enclosing_body();
  const ConvexBody own = outer.shape->enclosing_body();
  if (body.slope != 0 || own.kind != ConvexBody::Kind::cone || own.slope != 0 ||
      own.axis.cross(body.axis).norm() > 1e-12)
    return false;
  const Vec3 d = own.center - body.center;
  return (d - d.dot(body.axis) * body.axis).norm() >= (own.radius + body.radius) * (1 - 1e-12);
}

// What the contour inner integral covers: all of the inner region, all of it
// with the outer cell part of it (self-view), or its part facing each point
// (of a curved body, or of the outer point's own bilinear surface).
enum class Inner {
  whole, self, facing_part, cut_facing_part, whole_sphere, clipped_sphere, sphere_piece, bilinear_part
};

// Outer Gauss terms for a region of the inner region's own bilinear surface:
// each point's view of the quadrants it faces (bilinear_self_view.h), in
// sample_box's order (u fastest).
void bilinear_terms(const Region& outer, const Region& inner, int order, double per_area, int64_t& evals,
                    std::vector<double>& terms) {
  const GaussRule& g = gauss_legendre(order);
  const ParamBox& b = outer.box;
  const double scale = b.du() * b.dv();
  terms.resize(order * order);
  for (int j = 0; j < order; ++j)
    for (int i = 0; i < order; ++i) {
      const double u = b.u0 + g.x[i] * b.du(), v = b.v0 + g.x[j] * b.dv();
      const SurfacePoint s = outer.shape->eval(u, v);
      const double normal = s.xu.cross(s.xv).norm(), weight = scale * g.w[i] * g.w[j];
      terms[j * order + i] = weight * point_to_bilinear_part(inner, u, v, per_area * normal, evals);
    }
}

double exact_inner_pair(const Region& outer, const Polygon4& inner, int order, int64_t& evals,
                        Unresolved* parts) {
  PointSet pts;
  sample_box(*outer.shape, outer.sign, outer.box, order, order, pts);
  evals += pts.size();
  std::vector<double> terms(pts.size());
  for (int k = 0; k < pts.size(); ++k)
    terms[k] = point_to_polygon(Vec3(pts.x[k], pts.y[k], pts.z[k]), Vec3(pts.nx[k], pts.ny[k], pts.nz[k]),
                                inner);
  if (parts) *parts = unresolved_parts(terms, order);
  double sum = 0.0;
  for (double t : terms) sum += t;
  return sum;
}

// Outer Gauss over `outer`, the contour integral over `inner`; `parts`, if
// given, gets where the sum is unresolved.
// `kinked`, if given, is set when the outer points see a clipped sphere in
// different cases (whole, part, none): the outer integrand has a kink inside.
// `corner` (0–3, bit 0 the u1 side, bit 1 the v1 side), if given: the Duffy
// rule about that corner of the outer box instead (no `parts`); `line`, if
// given: the rule on each side of that line (no `parts`).
double contour_pair(const Region& outer, const Region& inner, Inner kind, int order, double budget,
                    int64_t& evals, Unresolved* parts = nullptr, bool* kinked = nullptr, int corner = -1,
                    const LineCut* line = nullptr) {
  PointSet pts;
  // Each point's inner value to a share of the budget, spread by weight.
  const double per_area = kContourInnerShare * budget / std::max(outer.area, 1e-300);
  std::vector<double> terms;
  if (kind == Inner::bilinear_part) {
    bilinear_terms(outer, inner, order, per_area, evals, terms);
  } else {
    if (corner >= 0) sample_box_duffy(*outer.shape, outer.sign, outer.box, corner & 1, corner & 2, order, pts);
    else if (line) sample_box_cut(*outer.shape, outer.sign, outer.box, *line, order, pts);
    else sample_box(*outer.shape, outer.sign, outer.box, order, order, pts);
    terms.resize(pts.size());
  }
  int cases_seen = 0;  // bit per SphereInView
  int first_layout = -1;
  bool layouts_differ = false;
  for (int k = 0; k < pts.size(); ++k) {
    const Vec3 m(pts.nx[k], pts.ny[k], pts.nz[k]);
    const Vec3 p(pts.x[k], pts.y[k], pts.z[k]);
    switch (kind) {
      case Inner::facing_part:
      case Inner::cut_facing_part: {
        const bool cut = kind == Inner::cut_facing_part;
        terms[k] = point_to_facing_part_contour(p, m, inner, per_area * m.norm(), evals, cut);
        const int layout = facing_part_layout(p, m, inner, cut, evals);
        if (first_layout < 0) first_layout = layout;
        layouts_differ = layouts_differ || layout != first_layout;
        break;
      }
      case Inner::whole_sphere:
        terms[k] = point_to_whole_sphere(p, m, inner);
        ++evals;
        break;
      case Inner::clipped_sphere: {
        SphereInView in_view;
        terms[k] = point_to_clipped_sphere(p, m, inner, &in_view);
        cases_seen |= 1 << int(in_view);
        ++evals;
        break;
      }
      case Inner::sphere_piece: {
        int layout;
        terms[k] = point_to_sphere_piece(p, m, inner, per_area * m.norm(), evals, &layout);
        if (first_layout < 0) first_layout = layout;
        layouts_differ = layouts_differ || layout != first_layout;
        break;
      }
      default:
        terms[k] = point_to_region_contour(p, m, inner, kind == Inner::self, per_area * m.norm(), evals);
    }
  }
  // Each term is |m| F(p → part of inner) ≥ 0; a contour around a sliver
  // the point barely sees can round to −1e-18 (a cone patch on a plate cell).
  for (double& t : terms) t = std::max(t, 0.0);
  if (parts && corner < 0 && !line) *parts = unresolved_parts(terms, order);
  if (kinked) *kinked = (cases_seen & (cases_seen - 1)) != 0 || layouts_differ;
  double sum = 0.0;
  for (double t : terms) sum += t;
  return sum;
}

// Splits a cell of a region's own box for its self-view: the outer
// integrand is smooth inside and only loses smoothness at the box's edges,
// so cut across the direction in which the cell touches an edge (strips
// graded towards the edge), else across the longer side.
void split_towards_edges(const Region& cell, const ParamBox& whole, Region& c1, Region& c2) {
  const ParamBox& b = cell.box;
  const bool touches_u = b.u0 == whole.u0 || b.u1 == whole.u1;
  const bool touches_v = b.v0 == whole.v0 || b.v1 == whole.v1;
  const bool along_u = touches_u != touches_v ? touches_u : cell.len_u >= cell.len_v;
  ParamBox x = b, y = b;
  if (along_u) x.u1 = y.u0 = 0.5 * (b.u0 + b.u1);
  else x.v1 = y.v0 = 0.5 * (b.v0 + b.v1);
  c1 = make_region(*cell.shape, cell.sign, x);
  c2 = make_region(*cell.shape, cell.sign, y);
}

// A parameter line of a cell: u = t, or v = t.
struct ParamLine {
  bool u;
  double t;
};

// Splits `r` at the first of `lines` strictly inside its box, by more than
// `margin` times the box's extent across it; false when none is.
bool split_at_first(const Region& r, std::initializer_list<ParamLine> lines, double margin, Region& c1,
                    Region& c2) {
  ParamBox x = r.box, y = r.box;
  const auto inside = [margin](double t, double lo, double hi) {
    return t > lo + margin * (hi - lo) && t < hi - margin * (hi - lo);
  };
  for (const ParamLine& l : lines) {
    if (l.u && inside(l.t, x.u0, x.u1)) {
      x.u1 = y.u0 = l.t;
    } else if (!l.u && inside(l.t, x.v0, x.v1)) {
      x.v1 = y.v0 = l.t;
    } else {
      continue;
    }
    c1 = make_region(*r.shape, r.sign, x);
    c2 = make_region(*r.shape, r.sign, y);
    return true;
  }
  return false;
}

// Splits `r` at the first of `lines`' u or v edges strictly inside its box;
// false when none is.
bool split_at_lines(const Region& r, const ParamBox& lines, Region& c1, Region& c2) {
  return split_at_first(r, {{true, lines.u0}, {true, lines.u1}, {false, lines.v0}, {false, lines.v1}}, 0.0, c1,
                        c2);
}

// Whether `r` comes so close to `other` that its cells should be graded
// towards the contact (a shared edge, a touching rim) rather than halved.
bool touches(const Region& r, const Region& other) {
  return distance_lower_bound(r, other) <= 0 &&
         sampled_distance(r, other) < 0.25 * std::max(r.len_u, r.len_v);
}

// Splits `r` (planar) exactly where the line of its plane through `point`
// with in-plane `normal` crosses it, when that line runs along one of its
// parameter directions (a rectangle under a pipe parallel to its side): the
// contact line (across it the outer integrand jumps or has a kink that no
// Gauss order resolves inside a cell) and the traces of the pipe's end
// planes. False when it does not cross strictly inside or is oblique.
bool split_at_line(const Region& r, const Vec3& point, const Vec3& normal, Region& c1, Region& c2) {
  const ParamBox& b = r.box;
  const auto s = [&](double u, double v) { return normal.dot(r.shape->eval(u, v).x - point); };
  const double s00 = s(b.u0, b.v0), s10 = s(b.u1, b.v0), s01 = s(b.u0, b.v1), s11 = s(b.u1, b.v1);
  const double eps = 1e-12 * (1 + r.radius);
  ParamBox x = b, y = b;
  if (std::abs(s10 - s00) <= eps && std::abs(s11 - s01) <= eps && s00 != s01) {
    const double t = s00 / (s00 - s01);
    if (!(t > 1e-9 && t < 1 - 1e-9)) return false;
    x.v1 = y.v0 = b.v0 + t * b.dv();
  } else if (std::abs(s01 - s00) <= eps && std::abs(s11 - s10) <= eps && s00 != s10) {
    const double t = s00 / (s00 - s10);
    if (!(t > 1e-9 && t < 1 - 1e-9)) return false;
    x.u1 = y.u0 = b.u0 + t * b.du();
  } else {
    return false;
  }
  c1 = make_region(*r.shape, r.sign, x);
  c2 = make_region(*r.shape, r.sign, y);
  return true;
}

// Whether the parametrisation is regular at (u, v): not at (or, to the
// contact's tolerance, next to) a disk's centre or a sphere's pole, where a
// whole parameter edge maps to the point and the (r, angle) box is already
// polar about it. (Splitting there would cut at an arbitrary angle, and
// again in each half: touching spheres with the contact at the poles ran
// minutes instead of 0.5 s.)
bool regular_at(const Shape& shape, double u, double v) {
  const SurfacePoint s = shape.eval(u, v);
  const double scale = std::max(s.xu.squaredNorm(), s.xv.squaredNorm());
  return s.xu.cross(s.xv).norm() > 1e-9 * scale;
}

// The corner of `r`'s box (as contour_pair numbers them) that lies at
// `point` where the parametrisation is regular, or −1.
int corner_at(const Region& r, const Vec3& point, double tol) {
  for (int c = 0; c < 4; ++c) {
    const double u = c & 1 ? r.box.u1 : r.box.u0, v = c & 2 ? r.box.v1 : r.box.v0;
    if ((r.shape->eval(u, v).x - point).norm() <= tol) return regular_at(*r.shape, u, v) ? c : -1;
  }
  return -1;
}

// (u, v) moved onto the edges of `box` that the point `at` = x(u, v) lies
// within `tol` of (by the parameter speeds there).
void snap_to_edges(const ParamBox& box, const SurfacePoint& at, double tol, double& u, double& v) {
  const double su = at.xu.norm(), sv = at.xv.norm();
  for (const double edge : {box.u0, box.u1})
    if (std::abs(u - edge) * su <= tol) u = edge;
  for (const double edge : {box.v0, box.v1})
    if (std::abs(v - edge) * sv <= tol) v = edge;
}

// Splits `r` at the parameter line u = u_at (or, if that is not strictly
// inside, v = v_at): a contact point there becomes a corner of both halves.
bool split_at_parameters(const Region& r, double u_at, double v_at, Region& c1, Region& c2) {
  return split_at_first(r, {{true, u_at}, {false, v_at}}, 1e-9, c1, c2);
}

struct Recursion {
  const PairLimits& limits;
  PairEstimate total;
  // Work done, in smooth-kernel evaluations: a cut-resolving evaluation
  // (a shape evaluation each) costs about eight of them.
  int64_t work = 0;

  bool out_of_evaluations() const { return work >= limits.max_evaluations; }
  void count(const Plan& plan, int64_t evaluations) { work += evaluations * (plan.smooth ? 1 : 8); }

  // A leaf that cannot be certified: best effort at the highest rule order,
  // its error estimated by the difference to a lower order.
  void uncertified_leaf(const Region& a, const Region& b, const Plan& plan) {
    PairEstimate e;
    const int n = kMaxSmoothOrder;
    const double hi = pair_at_order(a, b, plan, n, e.evaluations);
    const double lo = pair_at_order(a, b, plan, n - 2, e.evaluations);
    e.value = hi;
    // Nothing certifies this leaf: claim no digit of it.
    e.error = std::max(std::abs(hi - lo), std::abs(hi));
    e.hard = true;
    count(plan, e.evaluations);
    total.add(e);
  }

  void split_and_recurse(const Region& a, const Region& b, bool split_a, double budget, int depth,
                         int touching_depth) {
    Region c1, c2;
    split_region(split_a ? a : b, c1, c2);
    const Region& other = split_a ? b : a;
    run(c1, other, 0.5 * budget, depth + 1, touching_depth);
    run(c2, other, 0.5 * budget, depth + 1, touching_depth);
  }

  // Outer Gauss over `outer`, exact inner integral over the polygon `inner`;
  // only the outer side is ever split.
  void run_exact(const Region& outer, const Region& inner, const Polygon4& poly, double budget,
                 int depth) {
    if (side_facing(outer, inner) == Facing::none || side_facing(inner, outer) == Facing::none) return;
    const double gap = distance_lower_bound(outer, inner);
    const bool may_split = depth < limits.max_exact_depth && !out_of_evaluations();
    int n = kStartExactOrder;
    // Where the rule is out of reach: which direction lacks the most.
    bool rule_wants_u = outer.len_u >= outer.len_v;
    if (gap > 0) {
      // F(p → polygon) ≤ 1, so the cell's sum is at most its area.
      const double rel = budget / std::min(magnitude(outer, inner, gap), outer.area);
      if (outer.planar && side_facing(outer, inner) == Facing::all && side_facing(inner, outer) == Facing::all) {
        // Nothing clipped: the outer integrand is singular only near the
        // polygon's edges, not wherever the polygon is near (plates at a
        // thin gap: the middle of a patch is smooth).
        const EdgeReach reach = polygon_edge_reach(outer, poly);
        const int nu = order_for_length(outer.len_u, reach.u, rel);
        const int nv = order_for_length(outer.len_v, reach.v, rel);
        n = std::clamp(std::max(nu, nv), 2, kMaxExactOrder + 1);
        rule_wants_u = nu > nv || (nu == nv && outer.len_u >= outer.len_v);
      } else {
        n = std::clamp(inner_rule_order(outer, gap, rel), 2, kMaxExactOrder + 1);
      }
    }
    Unresolved parts;
    bool have_parts = false;
    // A touching cell long along the contact (the strip that grading across
    // a shared edge leaves) holds the contact's end points too, where the
    // integrand varies on the strip's width: Gauss along its length misses
    // them and two orders agree falsely (30° shared edge, 1 × 0.5 plates: a
    // 1.5e-5-wide strip off by 7e-12 with orders 8 and 10 9.8e-13 apart).
    // Keep touching cells within 4 : 1, so the ends are graded in both
    // directions.
    const bool sliver_at_contact =
        gap <= 0 && std::max(outer.len_u, outer.len_v) > 4 * std::min(outer.len_u, outer.len_v);
    if (n <= kMaxExactOrder) {
      PairEstimate e;
      const double lo = exact_inner_pair(outer, poly, n, e.evaluations);
      const double hi = exact_inner_pair(outer, poly, n + 2, e.evaluations, &parts);
      have_parts = true;
      work += kExactCost * e.evaluations;
      e.value = hi;
      e.error = std::abs(hi - lo);
      // A curved outer cell (twisted quad, cylinder or cone) crossed by a
      // kink curve: two orders can agree by accident, three hardly; widen
      // the larger difference.
      if (!outer.planar && polygon_view_kinked(outer, poly)) {
        const double higher = exact_inner_pair(outer, poly, n + 4, e.evaluations);
        e.error = kKinkSafety * std::max(e.error, std::abs(higher - hi));
        e.value = higher;
      }
      // A curved outer cell on the contact: the dihedral angle turns along
      // it, and graded cells converge algebraically there (a saddle's corner
      // patch on two walls at 1e-8: error 2.14e-11, estimate 2.17e-11).
      // Widen as for a kink (DESIGN.md §1).
      if (!outer.planar && gap <= 0) e.error *= kKinkSafety;
      if ((e.error <= budget && !sliver_at_contact) || !may_split) {
        e.hard = e.error > budget;
        total.add(e);
        return;
      }
      total.evaluations += e.evaluations;
    } else if (!may_split) {
      PairEstimate e;
      e.value = exact_inner_pair(outer, poly, kMaxExactOrder, e.evaluations);
      e.error = std::abs(e.value), e.hard = true;
      work += kExactCost * e.evaluations;
      total.add(e);
      return;
    }
    Region c1, c2;
    // Touching: grade towards the contact. Apart (parallel plates at a small
    // gap): across the direction the sum is least resolved, or, where the
    // rule's order was out of reach, across the longer side (which lowers
    // the rule's order). Splitting away from the polygon there only ever
    // thinned strips along its edge while their error lay along them (2 × 2
    // plates at gap 0.1: 8e7 evaluations, uncertified leaves).
    if (gap > 0) {
      if (have_parts) {
        ParamBox x = outer.box, y = outer.box;
        if (parts.u >= parts.v) x.u1 = y.u0 = 0.5 * (x.u0 + x.u1);
        else x.v1 = y.v0 = 0.5 * (x.v0 + x.v1);
        c1 = make_region(*outer.shape, outer.sign, x);
        c2 = make_region(*outer.shape, outer.sign, y);
      } else {
        ParamBox x = outer.box, y = outer.box;
        if (rule_wants_u) x.u1 = y.u0 = 0.5 * (x.u0 + x.u1);
        else x.v1 = y.v0 = 0.5 * (x.v0 + x.v1);
        c1 = make_region(*outer.shape, outer.sign, x);
        c2 = make_region(*outer.shape, outer.sign, y);
      }
    } else if (sliver_at_contact) {
      ParamBox x = outer.box, y = outer.box;
      if (outer.len_u >= outer.len_v) x.u1 = y.u0 = 0.5 * (x.u0 + x.u1);
      else x.v1 = y.v0 = 0.5 * (x.v0 + x.v1);
      c1 = make_region(*outer.shape, outer.sign, x);
      c2 = make_region(*outer.shape, outer.sign, y);
    } else {
      split_away_from(outer, inner, c1, c2);
    }
    run_exact(c1, inner, poly, 0.5 * budget, depth + 1);
    run_exact(c2, inner, poly, 0.5 * budget, depth + 1);
  }

  // Outer Gauss over cells of `outer`, the exact contour integral over the
  // whole `inner` or its facing part (in front of every outer point's
  // tangent plane); only the outer side is split.
  double run_contour(const Region& outer, const Region& inner, Inner kind, double budget, int depth) {
    const bool self = kind == Inner::self;
    const bool may_split = depth < limits.max_exact_depth && !out_of_evaluations();
    // A piece of a sphere nearly touching the outer side (a sphere 1e-3
    // above a plate, or beside another sphere): near the foot f (the outer
    // surface's point nearest the sphere) the outer integrand changes within
    // a few gaps g of f, where a larger cell's Gauss nodes never fall, so two
    // orders agree falsely (plate at gap 1e-3, tol 1e-6: 6.6e-7 off,
    // estimate 1.4e-7). Cells within 4 g of f are split, nearer half last,
    // until they are 4 g small; beyond a few gaps the integrand varies on
    // the distance to f, as around a touching contact, which the nested
    // estimates see.
    // A cell that holds the contact point of a touching sphere (the outer
    // integrand has a cone point there, F − F₀ ~ |x − x₀|) converges
    // algebraically, and two orders agreed falsely on it (touching spheres
    // whose contact is a corner of four patches: rows 6.5e-7 off, estimates
    // 5.6e-7): it is widened as for a kink.
    bool at_contact = false;
    int contact_corner = -1;      // the corner of the cell at a touching ball's contact
    bool clear_of_ball = false;  // the cell's gap to the ball at least a quarter of its size
    BallClearance clear;         // of a sphere piece's ball from the outer carrier, or a pipe rim's foot
    const auto box_to = [](const Region& c, const Vec3& p) {
      return ((c.aabb.lo - p).cwiseMax(p - c.aabb.hi).cwiseMax(0.0)).norm();
    };
    const auto to_foot = [&](const Region& c) { return box_to(c, clear.foot); };
    if (kind == Inner::sphere_piece) {
      clear = ball_clearance(outer, inner.shape->enclosing_body());
      clear_of_ball = clear.known && clear.gap >= 0.25 * std::max(outer.len_u, outer.len_v);
    } else if (kind == Inner::facing_part && outer.planar) {
      // A pipe tilted a little over a plate comes nearest it at one point of
      // a rim, where the plate's integrand changes as near a sphere's foot
      // (tilted by 1e-3, gap 2.5e-7: 4.8e-6 off at 1e-6, estimate 2.1e-7;
      // resting on the rim, tilted by 2e-2: 2.6e-6 off, estimate 2.9e-7).
      const RimFoot rim = rim_foot(outer, inner);
      clear.known = rim.known, clear.gap = rim.gap, clear.foot = rim.foot;
    }
    if (clear.known) {
      const double g = clear.gap;
      const Vec3 foot = clear.foot;
      const double off = to_foot(outer);
      at_contact = g <= 0 && off <= 1e-12 * (1 + foot.norm());
      // There the outer integrand's limit depends on the direction from
      // the contact (F → F₀(direction) where the two bodies' curvatures
      // differ: a ball against a cylinder's side), which no tensor rule
      // resolves: halving the cell halves its error as it halves the budget
      // (a ball against a cylinder's side: cells thinned to 3e-5 × 4e-10 at
      // the depth limit, 1.2e-5 estimated, uncertified). Cut the cell at the
      // contact so that it is a corner, and take the Duffy rule about it.
      if (at_contact) {
        const double tol = 1e-12 * (1 + foot.norm());
        contact_corner = corner_at(outer, foot, tol);
        double u, v;
        Region c1, c2;
        if (contact_corner < 0 && may_split && nearest_parameters(*outer.shape, outer.box, foot, tol, u, v) &&
            regular_at(*outer.shape, u, v) && split_at_parameters(outer, u, v, c1, c2))
          return run_halves(c1, c2, inner, kind, budget, depth);
      }
      if (may_split && g > 0 && std::max(outer.len_u, outer.len_v) > 4 * g && off < 4 * g) {
        Region c1, c2;
        split_region(outer, c1, c2);
        if (to_foot(c1) < to_foot(c2)) std::swap(c1, c2);
        return run_halves(c1, c2, inner, kind, budget, depth);
      }
    }
    // The same along the contact line of parallel cylinders (F − F₀ ~ the
    // distance to it; rows 9.8e-7 off with estimates 2.3e-7): cells whose
    // bounds reach the other cylinder.
    if (kind == Inner::cut_facing_part) at_contact = distance_lower_bound(outer, inner) <= 0;
    // A pipe lying on a plate, the plate outer: cut the cell at the contact
    // line where it runs along a parameter line (a jump there when the pipe's
    // patch ends at the contact generator; a kink otherwise), keep the cells
    // holding an end of it within 4 : 1 (the outer integrand depends on the
    // direction from the end there, so a thin cell beside it varies across
    // its length on its width: graded only in u, 1-patch pipe at 1e-6 ran
    // into the work cap with strips 750 : 1), and widen cells on the line.
    LineCut line_cut;
    bool line_cut_found = false;
    GeneratorContact line;  // of a pipe lying on the plate: its ends' cells split last
    // Whether cell c's box holds the point x of the contact line.
    const auto cell_holds = [&](const Region& c, const Vec3& x) {
      return segment_meets_box(x, x, c.aabb, 1e-12 * (1 + c.radius + line.a.norm()));
    };
    if (kind == Inner::facing_part && outer.planar) {
      line = generator_contact(outer, inner);
      if (line.touching) {
        const double slack = 1e-12 * (1 + outer.radius + line.a.norm());
        at_contact = segment_meets_box(line.a, line.b, outer.aabb, slack);
        Region c1, c2;
        const auto holds = [&](const Vec3& x) { return cell_holds(outer, x); };
        // The end planes' traces (through the ends, across the line): at
        // distance y from the line F changes within ~y²/2 of them (the strip
        // a point sees is that high), a layer no cell straddling them
        // resolves (a cone on a plate, ends at u = 0.19 and 0.70: cells
        // graded to the depth limit there).
        const Vec3 along = (line.b - line.a).normalized();
        // An end inside the cell: cut there first (its parameters by
        // Gauss–Newton), so that it is a corner of the cells around it (a
        // disk with the end 3e-3 off a dyadic corner, cells holding it
        // inside: orders agreed falsely, F 1.9e-9 off, estimate 1.6e-9).
        // Parameters within the tolerance of an edge are that edge: Gauss–Newton
        // from a neighbour's box put the end 1e-12 off the corner its first
        // cut made, and each cell at the corner was cut again 1e-12 from its
        // edge (120°: slivers thinned to zero width, split to the depth limit,
        // the work cap spent there).
        const auto split_at_end = [&](const Vec3& end) {
          const double tol = 1e-12 * (1 + end.norm());
          double u, v;
          if (!holds(end) || !nearest_parameters(*outer.shape, outer.box, end, tol, u, v)) return false;
          const SurfacePoint at = outer.shape->eval(u, v);
          if (!((at.x - end).norm() <= tol) || !regular_at(*outer.shape, u, v)) return false;
          snap_to_edges(outer.box, at, tol, u, v);
          return split_at_parameters(outer, u, v, c1, c2);
        };
        const bool cut = (at_contact && split_at_line(outer, line.a, line.across, c1, c2)) ||
                         split_at_line(outer, line.a, along, c1, c2) ||
                         split_at_line(outer, line.b, along, c1, c2) || split_at_end(line.a) ||
                         split_at_end(line.b);
        const bool square = !cut && at_contact && (holds(line.a) || holds(line.b)) &&
                            std::max(outer.len_u, outer.len_v) > 4 * std::min(outer.len_u, outer.len_v);
        if (square) split_region(outer, c1, c2);
        if (may_split && (cut || square)) {
          return run_halves(c1, c2, inner, kind, budget, depth);
        }
        // The same lines oblique to the parameter lines (a chord of a disk):
        // integrate each side of the first one crossing the cell by its own
        // rule. The contact line only where F jumps across it (the pipe's
        // patch ends there); where it only kinks, the cells are graded: the
        // cut rule's nodes crowd the line where it is tangent to a circle of
        // the disk, and points within ~1e-8 R of the contact see a facing
        // part whose silhouette (a near double root of the facing sinusoid)
        // is rounding noise (pipe patch [-1, 0] x the third about the
        // contact, disk quarter, 1e-8: orders 3-25 scattered by 4 % on cells
        // 1e-7 wide, the work cap spent). A cell holding an end (at a corner
        // after the cut above) is cut only if the contact line alone enters
        // it, else graded: the contact line tangent to a circle of the disk
        // at the corner and left uncut put a sliver of the jump between the
        // edge and the first nodes (pipe patch [0, 0.5] x half, disk quarter
        // ring, 1e-6: 9.3e-7 off, estimate 2.8e-7).
        if (!cut) {
          const bool at_end = holds(line.a) || holds(line.b);
          const std::pair<Vec3, Vec3> lines[] = {{line.a, line.across}, {line.a, along}, {line.b, along}};
          int first = -1;
          LineCrossing crossing = LineCrossing::none;
          for (int k = at_contact && line.patch_edge ? 0 : 1; k < 3; ++k) {
            LineCut c;
            Region d1, d2;
            const LineCrossing x = line_crossing(outer, lines[k].first, lines[k].second, c, d1, d2);
            if (x == LineCrossing::none) continue;
            if (first >= 0) {  // at an end: a second line through the cell
              first = -1;
              break;
            }
            first = k, crossing = x, line_cut = c, c1 = d1, c2 = d2;
            if (!at_end) break;
          }
          // At an end only the contact line: a trace's layer, y²/(2ρ) wide,
          // shrinks to the end there, faster than the pieces graded towards
          // it (pipe patch [-1, -0.5] x half, disk ring [1, 2] quarter, the
          // trace the diagonal of a corner cell: 8.2e-7 off, estimate 1.2e-7).
          if (at_end && first > 0) first = -1;
          if (crossing == LineCrossing::split && first >= 0 && may_split)
            return run_halves(c1, c2, inner, kind, budget, depth);
          line_cut_found = first >= 0 && crossing == LineCrossing::cut;
          if (line_cut_found && first > 0) {
            const ConvexBody body = inner.shape->enclosing_body();
            line_cut.layer_radius = body.radius_at(first == 1 ? inner.box.u0 : inner.box.u1);
            line_cut.contact = line.a, line_cut.across = line.across;
          }
        }
      }
    }
    const LineCut* oblique = line_cut_found ? &line_cut : nullptr;
    // The inner box's parameter lines through the outer cell: across them
    // the quadrants' parts of it change shape (a kink). Cut there first.
    if (kind == Inner::bilinear_part && may_split) {
      Region c1, c2;
      if (split_at_lines(outer, inner.box, c1, c2)) return run_halves(c1, c2, inner, kind, budget, depth);
    }
    int n = kStartContourOrder;
    bool beyond_rule = false;  // the rule's order is above the cap
    if (!self) {
      const double gap = distance_lower_bound(outer, inner);
      if (gap > 0) {
        const int rule = inner_rule_order(outer, gap, budget / magnitude(outer, inner, gap));
        beyond_rule = rule > kMaxContourOrder;
        n = std::clamp(rule, kStartContourOrder, kMaxContourOrder);
      }
    }
    // The rule is pessimistic for these smooth outer integrands: try its
    // order (capped) before splitting.
    PairEstimate e;
    Unresolved parts;
    bool kinked = false;
    double lo = contour_pair(outer, inner, kind, n, budget, e.evaluations, nullptr, nullptr, contact_corner, oblique);
    double hi =
        contour_pair(outer, inner, kind, n + 2, budget, e.evaluations, &parts, &kinked, contact_corner, oblique);
    double diff = std::abs(hi - lo);
    // The Duffy rule at the contact converges geometrically (the integrand
    // is smooth in its variables): raise its order to the cap before
    // splitting, which would halve the error only as it halves the budget.
    while (contact_corner >= 0 && kKinkSafety * diff + kContourInnerShare * budget > budget &&
           n + 4 <= kMaxContourOrder) {
      n += 2;
      lo = hi;
      hi = contour_pair(outer, inner, kind, n + 2, budget, e.evaluations, &parts, &kinked, contact_corner);
      diff = std::abs(hi - lo);
    }
    e.value = hi;
    // A silhouette generator of a cylinder or cone crossing the inner box's
    // edge inside the cell (F ~ x₊² across that curve) makes convergence
    // algebraic and uneven: orders 5 and 7 agreed to 1e-9 on a cell 7e-7
    // off (coaxial cylinders at × 2, 1e-6). Two orders can agree by
    // accident, three hardly: the next order too, and the larger of the
    // two differences. The same for a kinked sphere-piece cell, whose
    // silhouette circle grazes a box edge or crosses a corner inside the
    // cell (F ~ x₊^(5/2), x₊³): orders 12 and 14 agreed to 3.9e-9 on a
    // cell 4.7e-8 off, orders 14 and 16 3.0e-8 apart (sphere in a cube at
    // × 2, 1e-6; tests/test_certified_entries.cpp). Only for cells clear of
    // the ball by a quarter of their size, whose kinks are those box-edge
    // ones: cells near a touching sphere see the layout change all over
    // (the silhouette circle shrinks to the contact), and there the third
    // order kept the graded cells from converging (a sphere on a disk with
    // patch grids at 1e-8 hit the work cap, rows 1.3e-4 off).
    const bool facing = kind == Inner::facing_part || kind == Inner::cut_facing_part;
    // A cell that does not hold the ball's foot sees the silhouette as a
    // regular curve too, however near the ball: a ball 1e-3 over a plate,
    // a 2 × 1.33 plate cell 0.2 from the foot and 0.04 from the ball had
    // orders 16 and 18 7.7e-10 apart and was 1.7e-8 off (1e-6).
    const bool foot_away =
        kind == Inner::sphere_piece && clear.known &&
        (is_polygon(outer) ? distance_to_polygon(polygon_of(outer), clear.foot) : to_foot(outer)) >
            1e-9 * std::max(outer.len_u, outer.len_v);
    if (kinked && (facing || (kind == Inner::sphere_piece && (clear_of_ball || foot_away)))) {
      const double higher =
          contour_pair(outer, inner, kind, n + 4, budget, e.evaluations, nullptr, nullptr, contact_corner, oblique);
      diff = std::max(diff, std::abs(higher - hi));
      e.value = higher;
    }
    work += kContourCost * e.evaluations;
    // A kink inside the cell (the tangent plane grazing the sphere's rim
    // circle: F − F_whole ~ x^(5/2)) makes convergence algebraic and uneven,
    // so two orders can agree falsely: widen (DESIGN.md §1).
    // A cell whose order rule asks for more than the cap (a partner nearer
    // than the cell is long: the inside of a cone of height 1e-3 over a
    // neighbouring sector of its base) converges geometrically at a rate
    // close to 1, where two orders' difference underestimates the error by
    // about 1/(1 − ρ⁻⁴): orders 16 and 18 1.8e-9 apart on cells whose sum
    // was 1.3e-7 off. Widen it as for a kink across the cell (DESIGN.md §1).
    // A cell cut at an oblique line likewise (the layer along an end plane's
    // trace is graded, not removed).
    const double safety = kinked || at_contact || oblique ? kKinkSafety : beyond_rule ? kBeyondRuleSafety : 1.0;
    e.error = safety * diff + kContourInnerShare * budget;
    if (e.error <= budget || !may_split) {
      e.hard = e.error > budget;
      total.add(e);
      return e.error;
    }
    total.evaluations += e.evaluations;
    Region c1, c2;
    // A self-view: towards the box edges. Otherwise across the direction in
    // which the sum is least resolved: towards a contact that direction is
    // the one across it, and along a thin strip it is the long one. (Chosen
    // by sampled distances, a strip 0.25 away from a cylinder's rim kept
    // being thinned across its width while its error sat along its length,
    // down to the depth limit: 2^10 uncertified leaves per pair.)
    if (self) {
      split_towards_edges(outer, inner.box, c1, c2);
    } else if (oblique) {
      // No parts from the cut rule: across the longer side, the farther half first.
      split_region(outer, c1, c2);
      if (touches(outer, inner) && sampled_distance(c1, inner) < sampled_distance(c2, inner)) std::swap(c1, c2);
    } else if (contact_corner >= 0) {
      // Across the longer side, so that the contact cell stays square (its
      // rule's error scales with its area); the contact's half last.
      split_region(outer, c1, c2);
      const double cu = contact_corner & 1 ? outer.box.u1 : outer.box.u0;
      const double cv = contact_corner & 2 ? outer.box.v1 : outer.box.v0;
      const ParamBox& b1 = c1.box;
      if (b1.u0 <= cu && cu <= b1.u1 && b1.v0 <= cv && cv <= b1.v1) std::swap(c1, c2);
    } else {
      ParamBox x = outer.box, y = outer.box;
      if (parts.u >= parts.v) x.u1 = y.u0 = 0.5 * (x.u0 + x.u1);
      else x.v1 = y.v0 = 0.5 * (x.v0 + x.v1);
      c1 = make_region(*outer.shape, outer.sign, x);
      c2 = make_region(*outer.shape, outer.sign, y);
      // The farther half first: it needs less of the budget. Towards a
      // touching sphere's contact point by the distance to it (samples of a
      // large sphere's patch lie far from a small cell that holds it).
      // Towards an end of a pipe's contact line likewise (sampled distances
      // see the whole line: the end's half ran first, with half the budget,
      // at every level).
      const bool point_contact = clear.known && clear.gap <= 0;
      const auto holds_end = [&](const Region& c) {
        return line.touching && (cell_holds(c, line.a) || cell_holds(c, line.b));
      };
      const bool end_first = holds_end(c1) && !holds_end(c2), end_last = holds_end(c2) && !holds_end(c1);
      if (point_contact ? to_foot(c1) < to_foot(c2)
                        : end_first || (!end_last && touches(outer, inner) &&
                                        sampled_distance(c1, inner) < sampled_distance(c2, inner)))
        std::swap(c1, c2);
    }
    return run_halves(c1, c2, inner, kind, budget, depth);
  }

  // The two halves of a split outer cell, c1 first: the first half gets half
  // the budget, the second what the first left (graded towards a contact,
  // nearly all of it goes down to the contact).
  double run_halves(const Region& c1, const Region& c2, const Region& inner, Inner kind, double budget,
                    int depth) {
    const double spent = run_contour(c1, inner, kind, 0.5 * budget, depth + 1);
    return spent + run_contour(c2, inner, kind, std::max(budget - spent, 0.5 * budget), depth + 1);
  }

  // Touching pairs seen whole: which side is the inner one. The outer
  // integrand is singular along the contact; where the contact is a whole
  // edge of the outer box (a wall quarter's rim on the lid it stands on)
  // cells graded towards that edge resolve it, where it ends inside an edge
  // (the whole lid, touched by a quarter of its rim) the ends need grading
  // in both directions too (a frustum's top lid with a quarter of the wall:
  // 1.9 s at 1e-8, 0.03 s the other way round). So take the orientation
  // whose first nested pair (n, n + 2) is the better resolved; the larger
  // side inner where they tie.
  bool touching_inner_is_b(const Region& a, const Region& b, double budget) {
    PairEstimate e;
    const int n = kStartContourOrder;
    const double ab = std::abs(contour_pair(a, b, Inner::whole, n, budget, e.evaluations) -
                               contour_pair(a, b, Inner::whole, n + 2, budget, e.evaluations));
    const double ba = std::abs(contour_pair(b, a, Inner::whole, n, budget, e.evaluations) -
                               contour_pair(b, a, Inner::whole, n + 2, budget, e.evaluations));
    work += kContourCost * e.evaluations;
    total.evaluations += e.evaluations;
    if (ab == ba) return b.area >= a.area;
    return ab < ba;
  }

  void run(const Region& a, const Region& b, double budget, int depth, int touching_depth) {
    // Two regions of one non-planar bilinear surface: which point pairs
    // face each other is known exactly, and so is each point's view.
    if (same_bilinear_surface(a, b)) {
      if (bilinear_facing(a, b) == Facing::none) return;
      return void(run_contour(a, b, Inner::bilinear_part, budget, 0));
    }
    Facing facing;
    Sight sight(a, b);
    Plan plan = plan_for(a, b, sight, facing);
    if (facing == Facing::none) return;
    // Every point of each side in front of every tangent plane of the other
    // (touching allowed): no cut anywhere, so the integrand is smooth where
    // the pair is apart, and the contour inner integral is exact where not.
    // (Planar pairs with a polygon side have the cheaper polygon formula.)
    if (!(a.planar && b.planar && (is_polygon(a) || is_polygon(b)))) {
      const bool ab = sight.a_sees_b(), ba = sight.b_sees_a();
      const double bound = distance_lower_bound(a, b);
      if (ab && ba) {
        plan.smooth = true;
        if (bound <= 0 || rule_order(a, b, bound, budget) > kMaxSmoothOrder) {
          const bool inner_is_b = bound <= 0 ? touching_inner_is_b(a, b, budget) : b.area >= a.area;
          return void(run_contour(inner_is_b ? a : b, inner_is_b ? b : a, Inner::whole, budget, 0));
        }
      } else if (!plan.smooth || bound <= 0) {
        // A whole sphere in front of every tangent plane of the other side.
        if (ab && is_whole_sphere_outside(b)) return void(run_contour(a, b, Inner::whole_sphere, budget, 0));
        if (ba && is_whole_sphere_outside(a)) return void(run_contour(b, a, Inner::whole_sphere, budget, 0));
        // A polygon reaching into a cylinder's or cone's body (a tube
        // standing on a plate): the curved side outer, the polygon clipped
        // by each of its points' tangent planes (before the next path, whose
        // facing part vanishes across the body's trace over the polygon).
        if (polygon_reaches_into_cone(a, b)) return void(run_exact(a, b, polygon_of(b), budget, 0));
        if (polygon_reaches_into_cone(b, a)) return void(run_exact(b, a, polygon_of(a), budget, 0));
        // One side in front of every tangent plane of the other, which
        // faces back along generators (a cylinder seen from outside):
        // exact over the facing part.
        if (ab && facing_part_is_phi_interval(b)) return void(run_contour(a, b, Inner::facing_part, budget, 0));
        if (ba && facing_part_is_phi_interval(a)) return void(run_contour(b, a, Inner::facing_part, budget, 0));
        // A whole sphere partly behind the other side's tangent planes
        // (two spheres side by side): its clipped view is exact too.
        if (is_whole_sphere_outside(b) && outside_ball(a, b))
          return void(run_contour(a, b, Inner::clipped_sphere, budget, 0));
        if (is_whole_sphere_outside(a) && outside_ball(b, a))
          return void(run_contour(b, a, Inner::clipped_sphere, budget, 0));
        // A piece of a sphere not all facing the other side's points, or
        // partly behind their tangent planes (a refined sphere over a plate,
        // or beside another sphere): the part each point sees is exact too.
        if (is_sphere_piece_outside(b) && outside_ball(a, b))
          return void(run_contour(a, b, Inner::sphere_piece, budget, 0));
        if (is_sphere_piece_outside(a) && outside_ball(b, a))
          return void(run_contour(b, a, Inner::sphere_piece, budget, 0));
        // The outside of a cylinder beside a parallel one: each point's
        // view is cut along generators, exact too.
        if (cut_along_generators(a, b)) return void(run_contour(a, b, Inner::cut_facing_part, budget, 0));
        if (cut_along_generators(b, a)) return void(run_contour(b, a, Inner::cut_facing_part, budget, 0));
      }
    }
    // Near or partly back-facing planar pairs with a polygon side: its inner
    // integral is exact, so only the other side needs quadrature. A curved
    // outer side sees the polygon clipped differently from every point,
    // which puts kinks into the outer integrand: the cut-resolving path below
    // keeps the curved side inner instead — except for a twisted quad, whose
    // kink curves are located exactly (polygon_view_kinked): a saddle's
    // patch and a wall along its straight edge.
    const bool flat = a.planar && b.planar && (is_polygon(a) || is_polygon(b));
    const bool twisted = (is_twisted_quad(a) && is_polygon(b)) || (is_twisted_quad(b) && is_polygon(a));
    if ((flat || twisted) &&
        (!plan.smooth || rule_order(a, b, distance_lower_bound(a, b), budget) > kMaxSmoothOrder)) {
      const bool inner_is_b = is_polygon(b) && (!is_polygon(a) || b.area >= a.area);
      const Region& inner = inner_is_b ? b : a;
      return run_exact(inner_is_b ? a : b, inner, polygon_of(inner), budget, 0);
    }
    const bool split_a = split_a_side(a, b, plan);
    const double bound = distance_lower_bound(a, b);
    // Where the bounds overlap (touching, or one region around the other)
    // the samples tell touching from merely enclosing.
    const double gap = bound > 0 ? bound : 0.8 * sampled_distance(a, b);
    if (bound <= 0) ++touching_depth;
    const bool may_split = depth < limits.max_depth &&
                           touching_depth <= limits.max_touching_depth && !out_of_evaluations();
    // Both sides partly back-facing: the outer integrand has kinks along
    // curves (where the outer point's tangent plane grazes the inner side),
    // which no order resolves. Split the outer side until its parts face all
    // of the inner side, or are small against their distance.
    if (!plan.smooth && !plan.outer_faces_all && may_split) {
      const Region& outer = plan.outer_is_a ? a : b;
      if (outer.radius > kBandFraction * (a.center - b.center).norm())
        return split_and_recurse(a, b, split_a, budget, depth, touching_depth);
    }
    // A partial pair is split before trying only when the rule's order is
    // far beyond what raising the order can reach.
    const int max_order = plan.smooth ? kMaxSmoothOrder : 2 * kMaxPartialOrder;
    const int n = std::max(plan.smooth ? 1 : 4, rule_order(a, b, gap, budget));
    if (n > max_order) {
      if (may_split) return split_and_recurse(a, b, split_a, budget, depth, touching_depth);
      return uncertified_leaf(a, b, plan);
    }
    // The inner integral is held to a tenth of the budget by the rule alone,
    // so that the nested estimate below measures the outer rule's error.
    if (!plan.smooth) {
      const Region& inner = plan.outer_is_a ? b : a;
      // +4: the cut's substitutions cost the inner rule some of its rate.
      const int rule = inner_rule_order(inner, gap, budget / (10.0 * magnitude(a, b, gap))) + 4;
      plan.inner_order = std::clamp(rule, kMinInnerOrder, kMaxPartialOrder);
    }
    PairEstimate e;
    // Smooth pairs: the rule's order and the next but one. Partly
    // back-facing pairs: the rule is pessimistic for them (a whole visible
    // cap is smooth), so start lower and raise the order until two agree.
    const int step = plan.smooth ? 2 : 4;
    int order = plan.smooth ? n : std::min(n, kStartPartialOrder);
    double lo = pair_at_order(a, b, plan, order, e.evaluations);
    double hi = pair_at_order(a, b, plan, order + step, e.evaluations);
    while (!plan.smooth && 16.0 * std::abs(hi - lo) > budget && order + 2 * step <= kMaxPartialOrder) {
      order += step;
      lo = hi;
      hi = pair_at_order(a, b, plan, order + step, e.evaluations);
    }
    // Smooth pairs of curved patches: the rule takes physical lengths, but
    // along an arc the map itself limits the integrand's analyticity in the
    // parameter (a wedge of a quarter turn near a disk's centre, 1.1 from
    // its partner: order 3 off by 1.3e-6 relative where the rule promised
    // 1e-7). Raise the order up to the cap before splitting, which only
    // halves the arc while the budget halves too (120° and 180° sectors of
    // coaxial disks at h = 1: the work cap on 4 pairs, 57 s, uncertified).
    while (plan.smooth && std::abs(hi - lo) > budget && order + 2 * step <= kMaxSmoothOrder &&
           !(a.planar && b.planar && is_polygon(a) && is_polygon(b))) {
      order += step;
      lo = hi;
      hi = pair_at_order(a, b, plan, order + step, e.evaluations);
    }
    e.value = hi;
    // The nested difference bounds a smooth pair's error well. Kinks left in
    // a partly back-facing pair's outer integrand make convergence uneven
    // (DESIGN.md §1: a difference test alone can pass falsely): widen it.
    const double safety = plan.smooth ? 1.0 : plan.outer_faces_all ? 4.0 : 16.0;
    e.error = safety * std::abs(hi - lo);
    count(plan, e.evaluations);
    if (e.error > budget && may_split) {
      total.evaluations += e.evaluations;
      return split_and_recurse(a, b, split_a, budget, depth, touching_depth);
    }
    e.hard = e.error > budget;
    total.add(e);
  }
};

}  // namespace

PairEstimate integrate_pair(const Region& a, const Region& b, double budget,
                            const PairLimits& limits) {
  Recursion r{limits, {}};
  r.run(a, b, budget, 0, 0);
  return r.total;
}

PairEstimate integrate_self(const Region& a, double budget, const PairLimits& limits) {
  // The inside of a sphere, cylinder or cone sees itself whole: exact
  // contour; a non-planar bilinear patch sees its quadrants, exactly too.
  const bool bilinear = same_bilinear_surface(a, a);
  if (bilinear || front_sees_whole(a, a)) {
    Recursion r{limits, {}};
    r.run_contour(a, a, bilinear ? Inner::bilinear_part : Inner::self, budget, 0);
    return r.total;
  }
  // S(P, P) = S(P1, P1) + S(P2, P2) + 2 S(P1, P2), down to a few levels; the
  // leaves' self terms by Gauss with coincident nodes skipped.
  constexpr int kSelfLevels = 3;
  // Self-views are not certified yet: keep their cost bounded.
  PairLimits cross_limits = limits;
  cross_limits.max_touching_depth = std::min(limits.max_touching_depth, 4);
  cross_limits.max_evaluations = limits.max_evaluations / 10;
  PairEstimate total;
  struct Item { Region r; int level; };
  std::vector<Item> stack{{a, 0}};
  const double leaf_budget = budget / (1 << kSelfLevels);
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (it.level == kSelfLevels) {
      PairEstimate e;
      const double hi = smooth_pair(it.r, it.r, kMaxSmoothOrder, e.evaluations);
      const double lo = smooth_pair(it.r, it.r, kMaxSmoothOrder - 2, e.evaluations);
      e.value = hi, e.error = std::abs(hi - lo), e.hard = true;
      total.add(e);
      continue;
    }
    Region c1, c2;
    split_region(it.r, c1, c2);
    PairEstimate cross = integrate_pair(c1, c2, 0.25 * leaf_budget, cross_limits);
    cross.value *= 2, cross.error *= 2, cross.hard = true;
    total.add(cross);
    stack.push_back({c1, it.level + 1});
    stack.push_back({c2, it.level + 1});
  }
  return total;
}

PairEstimate fixed_order_pair(const Region& a, const Region& b, int order) {
  PairEstimate e;
  e.value = smooth_pair(a, b, order, e.evaluations);
  return e;
}

}  // namespace vfs
