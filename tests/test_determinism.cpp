// Same scene, same bits: every dataset and every attribute except `seconds`
// is identical for 1, 2 and 3 threads and across repeated runs, compared
// through the reader (the file bytes differ only by the timing).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "tests/scratch_dir.h"
#include "io/result_file.h"

namespace fs = std::filesystem;

namespace {

int vfsolve(const std::string& args) {
  return vfs::testing::run_vfsolve(args, vfs::testing::temp_log("det")).status;
}

void expect_bit_identical(const vfs::RowMatrix& a, const vfs::RowMatrix& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size()))) << what;
}

void expect_bit_identical(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * a.size())) << what;
}

void expect_same_result(const vfs::ViewFactorResult& a, const vfs::ViewFactorResult& b) {
  EXPECT_EQ(a.scene_text, b.scene_text);
  EXPECT_EQ(a.surface_names, b.surface_names);
  EXPECT_EQ(a.first_patch, b.first_patch);
  EXPECT_EQ(a.patch_count, b.patch_count);
  EXPECT_EQ(a.patch_surface, b.patch_surface);
  expect_bit_identical(a.surface_area, b.surface_area, "surface_area");
  expect_bit_identical(a.patch_area, b.patch_area, "patch_area");
  expect_bit_identical(a.patch_centroid, b.patch_centroid, "patch_centroid");
  expect_bit_identical(a.patch_normal, b.patch_normal, "patch_normal");
  expect_bit_identical(a.view_factors, b.view_factors, "view_factors");
  expect_bit_identical(a.surface_view_factors, b.surface_view_factors, "surface_view_factors");
  expect_bit_identical(a.error_estimates, b.error_estimates, "error_estimates");
  expect_bit_identical(a.ambient_view_factors, b.ambient_view_factors, "ambient_view_factors");
  expect_bit_identical(a.surface_ambient_view_factors, b.surface_ambient_view_factors,
                       "surface_ambient_view_factors");
  const double da[] = {a.tolerance, a.max_reciprocity_error, a.max_closure_error,
                       a.max_error_estimate, a.raw_max_closure_error, a.closure_max_relative_change};
  const double db[] = {b.tolerance, b.max_reciprocity_error, b.max_closure_error,
                       b.max_error_estimate, b.raw_max_closure_error, b.closure_max_relative_change};
  EXPECT_EQ(0, std::memcmp(da, db, sizeof da)) << "float attributes";
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.enforce, b.enforce);
  EXPECT_EQ(a.enclosure, b.enclosure);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.pairs_hard, b.pairs_hard);
  EXPECT_EQ(a.kernel_evaluations, b.kernel_evaluations);
  EXPECT_EQ(a.closure_iterations, b.closure_iterations);
}

TEST(Determinism, SameBitsForAnyThreadCountAndAcrossRuns) {
  // A closed room (closure enforcement) and an open pair of a sphere and a
  // plate (back-facing splits): every code path that sums in parallel.
  const std::string dir = (fs::temp_directory_path() / ("vfsolve_det_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  for (const char* scene : {"examples/cube_room.yaml", "validation/cases/sphere_to_disk_coaxial.yaml"}) {
    const std::string in = std::string(VFSOLVE_SOURCE_DIR) + "/" + scene;
    std::vector<vfs::ViewFactorResult> runs;
    for (const char* threads : {"1", "2", "3", "2"}) {
      const std::string out = dir + "/t" + threads + "_" + std::to_string(runs.size()) + ".h5";
      ASSERT_EQ(vfsolve("run " + in + " -o " + out + " -q --threads " + threads), 0) << scene;
      runs.push_back(vfs::read_result(out));
    }
    for (size_t k = 1; k < runs.size(); ++k) {
      SCOPED_TRACE(std::string(scene) + ", run " + std::to_string(k));
      expect_same_result(runs[0], runs[k]);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
