#pragma once
// The sides of a non-planar bilinear quad x = a + b s + c t + d s t. The map
// (s, t, w) → a + b s + c t + d w is affine and invertible ([b, c, d] ≠ 0),
// and the quad is the image of the graph w = s t: in those coordinates
// h(y) = σ (w − s t) is > 0 on its front side (σ = sign([b, c, d]) times the
// region's sign). Along a segment h is a quadratic,
//   h(λ) = (1 − λ) h(p) + λ h(q) − κ λ (1 − λ),  κ = −σ Δs Δt,
// so a segment whose ends have h ≥ 0 meets the surface (the quad or its
// extension beyond the box) only when κ > 0 and √h(p) + √h(q) < √κ, and a
// segment leaving a point of the quad towards its front (h(0) = 0,
// h'(0) > 0) only where h(q) < 0.
#include "geometry/shape.h"
#include "solver/region.h"

namespace vfs {

class BilinearFront {
 public:
  // `sign` turns x_s × x_t into the front normal.
  BilinearFront(const BilinearMap& map, double sign);
  // σ (w − s t) at y, in the map's own scale.
  double height(const Vec3& y) const;
  // The least h over `r`, a planar region bounded by its four corners (h
  // restricted to a plane is linear plus a product of two linear forms, never
  // positive definite, so its minimum is on the boundary, where each edge's
  // quadratic is minimised exactly); −∞ for any other region.
  double lowest_height(const Region& r) const;
  // Certain: h ≥ −slack on all of `r`.
  bool holds_in_front(const Region& r, double slack) const { return lowest_height(r) >= -slack; }
  // Certain: both regions on this side (h ≥ −slack) and no segment between
  // them dips below the surface: √min h(a) + √min h(b) ≥ √(max κ), κ from the
  // ranges of s and t over each region's hull points (equality, within
  // `slack`, is a tangency: a set of no measure).
  bool separates_nothing(const Region& a, const Region& b, double slack) const;

 private:
  Vec3 a_, row_s_, row_t_, row_w_;  // (s, t, w) = rows · (y − a)
  double sigma_ = 1.0;
};

}  // namespace vfs
