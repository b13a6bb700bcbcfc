#pragma once
// The far-field kernel over a run of patches: one patch's points against
// the points of many consecutive patches at once, vectorised across the
// patches (lane l of a vector is patch p0 + l), so a far pair costs its n⁴
// kernel evaluations and nothing per pair: no call, no reduction set-up, no
// horizontal sum, no copy. Far pairs face each other wholly: no clipping.
#include <vector>

#include "solver/point_set.h"

namespace vfs {

// The order-n Gauss points (q = n² each) of every patch, point-major: point
// k of patch p at [k * stride + p], with kLanes padding lanes past the last
// patch holding a point that contributes exactly zero.
class PatchPoints {
 public:
  static constexpr int kLanes = 8;  // one AVX-512 vector of doubles
  PatchPoints() = default;
  PatchPoints(int q, int count);
  PatchPoints(PatchPoints&&) = default;  // the pointers follow the moved buffer
  PatchPoints& operator=(PatchPoints&&) = default;
  PatchPoints(const PatchPoints&) = delete;
  PatchPoints& operator=(const PatchPoints&) = delete;
  void set(int p, const PointSet& s);  // patch p's q points
  void get(int p, PointSet& out) const;  // the same points back, exactly
  int q() const { return q_; }
  int stride() const { return stride_; }
  const double *x = nullptr, *y = nullptr, *z = nullptr;  // into data_
  const double *nx = nullptr, *ny = nullptr, *nz = nullptr;

 private:
  int q_ = 0, stride_ = 0;
  std::vector<double> data_;
};

// out[p − p0] = Σ_a Σ_k (m_a·r)(−n_k·r) / (π |r|⁴) for p in [p0, p1), r from
// point a of `a` to point k of patch p. Lanes past p1 are computed and
// dropped. Each lane sums in the same order whatever its position in the
// vector: a pair's value does not depend on how the run was cut.
void far_run_sum(const PointSet& a, const PatchPoints& b, int p0, int p1, double* out);

}  // namespace vfs
