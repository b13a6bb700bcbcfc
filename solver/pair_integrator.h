#pragma once
// Exchange area S = A_a F_ab of two regions to an absolute error budget, by
// the parametric differential method (2AI) with the order rule of DESIGN.md §1,
// a nested (n, n+2) estimate, and recursive subdivision where either is not
// enough. Partly back-facing pairs use the cut-resolving integral
// (point_to_region.h). Touching pairs and self-views are integrated to a
// bounded depth and flagged hard (their certified rules are a later step).
#include <cstdint>

#include "solver/region.h"

namespace vfs {

struct PairEstimate {
  double value = 0.0;     // exchange area
  double error = 0.0;     // estimated absolute error of `value`
  int64_t evaluations = 0;
  bool hard = false;      // a leaf could not be certified (touching, too close, self-view)
  void add(const PairEstimate& o) {
    value += o.value, error += o.error, evaluations += o.evaluations, hard = hard || o.hard;
  }
};

struct PairLimits {
  int max_depth = 40;          // subdivisions of a separated pair
  int max_touching_depth = 8;  // subdivisions once the pair touches or overlaps
  int max_exact_depth = 48;    // subdivisions of the outer side against an exact polygon
  int64_t max_evaluations = 400'000'000;  // per top-level pair, in smooth-kernel units
};

// Two different regions.
PairEstimate integrate_pair(const Region& a, const Region& b, double budget,
                            const PairLimits& limits = {});

// A region with itself (the self-view of a concave patch).
PairEstimate integrate_self(const Region& a, double budget, const PairLimits& limits = {});

// Plain fixed-order 2AI: order × order Gauss points on each side, back-face
// test per point pair, no subdivision (the seed method).
PairEstimate fixed_order_pair(const Region& a, const Region& b, int order);

}  // namespace vfs
