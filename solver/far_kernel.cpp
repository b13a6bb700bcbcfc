#include "solver/far_kernel.h"

#include <numbers>

namespace vfs {

PatchPoints::PatchPoints(int q, int count) : q_(q), stride_(count + kLanes) {
  const size_t n = size_t(q) * stride_;
  data_.assign(6 * n, 0.0);
  double* d = data_.data();
  x = d, y = d + n, z = d + 2 * n, nx = d + 3 * n, ny = d + 4 * n, nz = d + 5 * n;
  // Padding lanes: a point far away with a zero normal (its cosine is 0).
  for (size_t k = 0; k < size_t(q); ++k)
    for (size_t p = size_t(count); p < size_t(stride_); ++p) {
      const size_t at = k * stride_ + p;
      d[at] = d[n + at] = d[2 * n + at] = 1e3;
    }
}

void PatchPoints::set(int p, const PointSet& s) {
  const size_t n = size_t(q_) * stride_;
  double* d = data_.data();
  for (int k = 0; k < q_; ++k) {
    const size_t at = size_t(k) * stride_ + p;
    d[at] = s.x[k], d[n + at] = s.y[k], d[2 * n + at] = s.z[k];
    d[3 * n + at] = s.nx[k], d[4 * n + at] = s.ny[k], d[5 * n + at] = s.nz[k];
  }
}

void PatchPoints::get(int p, PointSet& out) const {
  out.x.resize(q_), out.y.resize(q_), out.z.resize(q_);
  out.nx.resize(q_), out.ny.resize(q_), out.nz.resize(q_);
  for (int k = 0; k < q_; ++k) {
    const size_t at = size_t(k) * stride_ + p;
    out.x[k] = x[at], out.y[k] = y[at], out.z[k] = z[at];
    out.nx[k] = nx[at], out.ny[k] = ny[at], out.nz[k] = nz[at];
  }
}

namespace {

// kLanes doubles as one value: a zmm register in the AVX-512 clone, two
// ymm in the AVX2 one. Written out so the compiler keeps the partial sums
// and the run's six coordinates in registers (the auto-vectorised loop over
// a plain array spilled both to the stack every point pair).
using Lanes = double __attribute__((vector_size(PatchPoints::kLanes * sizeof(double))));
// The same, at a double's alignment: runs start at any patch.
using UnalignedLanes = double
    __attribute__((vector_size(PatchPoints::kLanes * sizeof(double)), aligned(alignof(double))));

}  // namespace

// Built for AVX-512, AVX2 and baseline x86-64, chosen at load time; the same
// machine always runs the same clone (thread-count independence holds).
[[gnu::target_clones("avx512f", "avx2", "default")]]
void far_run_sum(const PointSet& a, const PatchPoints& b, int p0, int p1, double* out) {
  constexpr int L = PatchPoints::kLanes;
  const int m = a.size(), q = b.q(), stride = b.stride();
  const double* __restrict ax = a.x.data();
  const double* __restrict ay = a.y.data();
  const double* __restrict az = a.z.data();
  const double* __restrict anx = a.nx.data();
  const double* __restrict any = a.ny.data();
  const double* __restrict anz = a.nz.data();
  for (int c0 = p0; c0 < p1; c0 += L) {
    // Lane l sums its m × q point pairs in (k, i) order, whatever the cut.
    Lanes acc = {};
    for (int k = 0; k < q; ++k) {
      const size_t at = size_t(k) * stride + c0;
      // The run is read once per row in 6 q streams (one per coordinate and
      // point): more than the hardware prefetcher follows.
      constexpr int kAhead = 2 * L;
      __builtin_prefetch(b.x + at + kAhead), __builtin_prefetch(b.y + at + kAhead);
      __builtin_prefetch(b.z + at + kAhead), __builtin_prefetch(b.nx + at + kAhead);
      __builtin_prefetch(b.ny + at + kAhead), __builtin_prefetch(b.nz + at + kAhead);
      using V = const UnalignedLanes*;
      const Lanes bx = *V(b.x + at), by = *V(b.y + at), bz = *V(b.z + at);
      const Lanes bnx = *V(b.nx + at), bny = *V(b.ny + at), bnz = *V(b.nz + at);
      for (int i = 0; i < m; ++i) {
        const Lanes rx = bx - ax[i], ry = by - ay[i], rz = bz - az[i];
        const Lanes r2 = rx * rx + ry * ry + rz * rz;
        const Lanes ci = anx[i] * rx + any[i] * ry + anz[i] * rz;
        const Lanes cj = bnx * rx + bny * ry + bnz * rz;  // −cos at b, times |n_b|
        acc -= ci * cj / (r2 * r2);
      }
    }
    const int n = p1 - c0 < L ? p1 - c0 : L;
    for (int l = 0; l < n; ++l) out[c0 - p0 + l] = acc[l] * std::numbers::inv_pi;
  }
}

}  // namespace vfs
