#pragma once
// A dense result shaped like the closed cube with n × n patches per face
// (6 surfaces, N = 6n²), filled with reproducible pseudo-random numbers, for
// timing the HDF5 write without the computation. Like a large dense run, F
// is packed (S, d, A) and the error estimates come in blocks of rows
// (RowSource) from a float32 upper triangle.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "io/result.h"

namespace bench {

inline vfs::ViewFactorResult synthetic_cube_result(int n) {
  vfs::ViewFactorResult r;
  const int64_t per_face = int64_t(n) * n, N = 6 * per_face;
  r.scene_text = "synthetic cube result, " + std::to_string(n) + " x " + std::to_string(n) + " per face\n";
  for (int s = 0; s < 6; ++s) {
    r.surface_names.push_back("face_" + std::to_string(s));
    r.surface_area.push_back(1.0);
    r.first_patch.push_back(s * per_face);
    r.patch_count.push_back(per_face);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  r.patch_surface.resize(N);
  r.patch_area.assign(N, 1.0 / double(per_face));
  r.patch_centroid.resize(N, 3);
  r.patch_normal.resize(N, 3);
  for (int64_t i = 0; i < N; ++i) {
    r.patch_surface[i] = i / per_face;
    for (int k = 0; k < 3; ++k) {
      r.patch_centroid(i, k) = u(rng);
      r.patch_normal(i, k) = k == 2 ? 1.0 : 0.0;
    }
  }
  // As compute_view_factors leaves a large dense run: S packed, a closure
  // scaling d, F formed from them as the writer asks for rows.
  std::shared_ptr<double[]> s(new double[size_t(vfs::packed_size(N))]);
  for (int64_t k = 0; k < vfs::packed_size(N); ++k) s[k] = u(rng) * 2.0 / double(N) * r.patch_area[0];
  std::vector<double> d(static_cast<size_t>(N));
  for (double& x : d) x = 1.0 + 1e-9 * u(rng);
  r.view_factors_packed = vfs::PackedViewFactors(N, s, d, r.patch_area);
  r.surface_view_factors = vfs::RowMatrix::Constant(6, 6, 0.2);
  r.ambient_view_factors.assign(N, 0.0);
  r.surface_ambient_view_factors.assign(6, 0.0);
  auto upper = std::make_shared<std::vector<float>>(size_t(N * (N + 1) / 2));
  for (float& e : *upper) e = float(u(rng) * 1e-9);
  r.error_rows.rows = r.error_rows.cols = N;
  const std::vector<double> area = r.patch_area;
  r.error_rows.fill = [upper, area, N](int64_t i0, int64_t i1, double* out) {
    vfs::expand_packed_rows(N, i0, i1, out, upper->data(),
                            [&](int64_t i, int64_t, int64_t k) { return double((*upper)[k]) / area[i]; });
  };
  r.tolerance = 1e-6;
  r.enforce = "closure";
  r.enclosure = 1;
  return r;
}

}  // namespace bench
