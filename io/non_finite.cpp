#include "io/non_finite.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace vfs {

namespace {

// "surface[k]" when the layout allows it, else "patch i".
std::string patch_label(const ViewFactorResult& r, Eigen::Index i) {
  if (i < 0 || size_t(i) >= r.patch_surface.size()) return fmt::format("patch {}", i);
  const int64_t s = r.patch_surface[size_t(i)];
  if (s < 0 || size_t(s) >= r.surface_names.size() || size_t(s) >= r.first_patch.size())
    return fmt::format("patch {}", i);
  return fmt::format("{}[{}]", r.surface_names[size_t(s)], i - r.first_patch[size_t(s)]);
}

std::string surface_label(const ViewFactorResult& r, size_t k) {
  return k < r.surface_names.size() ? "surface '" + r.surface_names[k] + "'"
                                    : fmt::format("surface {}", k);
}

template <class Label>
std::string in_vector(const char* name, const std::vector<double>& v, Label label) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return fmt::format("{}[{}] ({}) is {}", name, i, label(i), v[i]);
  return "";
}

template <class Label>
std::string in_matrix(const char* name, const RowMatrix& m, Label label) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        return fmt::format("{}[{}, {}] ({}) is {}", name, i, j, label(i, j), m(i, j));
  return "";
}

// Packed F: one pass over the triangle for F_ij and F_ji together; only
// when something is not finite are rows formed to name the first one in
// row-major order, as for a matrix. Each row's check is one vector sum of
// x · 0, which is 0 for every finite x and NaN for NaN or ±∞.
template <class Label>
std::string in_packed(const char* name, const PackedViewFactors& F, Label label) {
  const int64_t n = F.size();
  bool finite = true;
  F.with_upper([&](const auto* upper) {
#pragma omp parallel for schedule(dynamic, 64) reduction(&& : finite)
    for (int64_t i = 0; i < n; ++i) {
      const auto* __restrict row = upper + packed_base(n, i);
      double zero = 0.0;
#pragma omp simd reduction(+ : zero)
      for (int64_t j = i; j < n; ++j) {
        const double v = row[j];
        zero += F.from_exchange(i, j, v) * 0.0 + F.from_exchange(j, i, v) * 0.0;
      }
      finite = finite && zero == 0.0;
    }
  });
  if (finite) return "";
  std::vector<double> row(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    F.rows(i, i + 1, row.data());
    for (int64_t j = 0; j < n; ++j)
      if (!std::isfinite(row[size_t(j)]))
        return fmt::format("{}[{}, {}] ({}) is {}", name, i, j, label(i, j), row[size_t(j)]);
  }
  return "";
}

}  // namespace

std::string first_non_finite(const ViewFactorResult& r) {
  auto patch = [&](size_t i) { return patch_label(r, Eigen::Index(i)); };
  auto surface = [&](size_t k) { return surface_label(r, k); };
  auto pair = [&](Eigen::Index i, Eigen::Index j) {
    return "F[" + patch_label(r, i) + " -> " + patch_label(r, j) + "]";
  };
  auto surface_pair = [&](Eigen::Index i, Eigen::Index j) {
    return surface_label(r, size_t(i)) + " -> " + surface_label(r, size_t(j));
  };
  auto patch_row = [&](Eigen::Index i, Eigen::Index) { return patch_label(r, i); };
  std::string w;
  if (!(w = in_vector("/surfaces/area", r.surface_area, surface)).empty()) return w;
  if (!(w = in_vector("/patches/area", r.patch_area, patch)).empty()) return w;
  if (!(w = in_matrix("/patches/centroid", r.patch_centroid, patch_row)).empty()) return w;
  if (!(w = in_matrix("/patches/normal", r.patch_normal, patch_row)).empty()) return w;
  if (!(w = in_matrix("/view_factors", r.view_factors, pair)).empty()) return w;
  if (!(w = in_packed("/view_factors", r.view_factors_packed, pair)).empty()) return w;
  if (!(w = in_matrix("/surface_view_factors", r.surface_view_factors, surface_pair)).empty()) return w;
  if (!(w = in_matrix("/error_estimates", r.error_estimates, pair)).empty()) return w;
  if (!(w = in_vector("/ambient_view_factors", r.ambient_view_factors, patch)).empty()) return w;
  if (!(w = in_vector("/surface_ambient_view_factors", r.surface_ambient_view_factors, surface)).empty())
    return w;
  const std::pair<const char*, double> attributes[] = {
      {"tolerance", r.tolerance},
      {"max_reciprocity_error", r.max_reciprocity_error},
      {"max_closure_error", r.max_closure_error},
      {"seconds", r.seconds},
      {"max_error_estimate", r.max_error_estimate},
      {"raw_max_closure_error", r.raw_max_closure_error},
      {"closure_max_relative_change", r.closure_max_relative_change}};
  for (auto [name, v] : attributes)
    if (!std::isfinite(v)) return fmt::format("attribute '{}' of /view_factors is {}", name, v);
  return "";
}

}  // namespace vfs
