#pragma once
// Shared by the radiate and export tests: result files built by hand from exact view
// factors (so radiate is tested apart from the view-factor solver).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/result.h"
#include "io/result_file.h"
#include "tests/scratch_dir.h"

namespace vfs::testing {

// One patch per surface; `F` exact; the scene text carries the radiative data.
inline ViewFactorResult one_patch_per_surface(const std::vector<std::string>& names,
                                              const std::vector<double>& area, const RowMatrix& F,
                                              const std::string& scene_text, bool enclosure) {
  ViewFactorResult r;
  const size_t S = names.size();
  r.scene_text = scene_text;
  r.surface_names = names;
  r.surface_area = area;
  r.patch_area = area;
  for (size_t s = 0; s < S; ++s) {
    r.first_patch.push_back(int64_t(s));
    r.patch_count.push_back(1);
    r.patch_surface.push_back(int64_t(s));
  }
  r.patch_centroid = RowMatrix::Zero(Eigen::Index(S), 3);
  r.patch_normal = RowMatrix::Zero(Eigen::Index(S), 3);
  r.view_factors = F;
  r.surface_view_factors = F;
  for (size_t s = 0; s < S; ++s) {
    r.ambient_view_factors.push_back(1.0 - F.row(Eigen::Index(s)).sum());
    r.surface_ambient_view_factors.push_back(r.ambient_view_factors.back());
  }
  r.enclosure = enclosure ? 1 : 0;
  r.tolerance = 1e-12;
  return r;
}

}  // namespace vfs::testing
