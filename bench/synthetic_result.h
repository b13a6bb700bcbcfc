#pragma once
// A dense result shaped like the closed cube with n × n patches per face
// (6 surfaces, N = 6n²), filled with reproducible pseudo-random numbers, for
// timing the HDF5 write without the computation. Like a large dense run, the
// error estimates come row by row (RowSource) from a float32 upper triangle.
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
  r.view_factors.resize(N, N);
  double* f = r.view_factors.data();
  for (int64_t k = 0; k < N * N; ++k) f[k] = u(rng) * 2.0 / double(N);
  r.surface_view_factors = vfs::RowMatrix::Constant(6, 6, 0.2);
  r.ambient_view_factors.assign(N, 0.0);
  r.surface_ambient_view_factors.assign(6, 0.0);
  auto upper = std::make_shared<std::vector<float>>(size_t(N * (N + 1) / 2));
  for (float& e : *upper) e = float(u(rng) * 1e-9);
  r.error_rows.rows = r.error_rows.cols = N;
  const std::vector<double> area = r.patch_area;
  r.error_rows.fill = [upper, area, N](int64_t i, double* out) {
    const auto at = [&](int64_t a, int64_t b) { return (*upper)[a * N - a * (a - 1) / 2 + (b - a)]; };
    for (int64_t j = 0; j < N; ++j) out[j] = double(j >= i ? at(i, j) : at(j, i)) / area[i];
  };
  r.tolerance = 1e-6;
  r.enforce = "closure";
  r.enclosure = 1;
  return r;
}

}  // namespace bench
