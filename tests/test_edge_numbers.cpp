// Numbers at the edge of double precision (tests/data/edge/*.yaml): every
// scene either gives the right view factors, all finite, or is refused with
// exit 2 naming the surface and the field; a NaN or an infinity never
// reaches a result file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scratch_dir.h"
#include "io/result_file.h"
#include "io/scene.h"

namespace fs = std::filesystem;

namespace {

using vfs::testing::CommandResult;

CommandResult vfsolve(const std::string& args) {
  return vfs::testing::run_vfsolve(args, vfs::testing::temp_log("edge"));
}

std::string edge_scene(const std::string& name) {
  return std::string(VFSOLVE_SOURCE_DIR) + "/tests/data/edge/" + name + ".yaml";
}

struct Computed {
  std::string scene;
  double f01, f10;     // surface view factors 0 -> 1 and 1 -> 0
  double tolerance;    // absolute, on f01 (f10 is checked relative to its size)
};

// Test names show the scene, not the bytes of the parameter.
void PrintTo(const Computed& c, std::ostream* os) { *os << c.scene; }

class EdgeNumbers : public ::testing::TestWithParam<Computed> {};

TEST_P(EdgeNumbers, CorrectAndFinite) {
  const Computed& c = GetParam();
  const fs::path out = fs::temp_directory_path() / ("vfsolve_edge_" + std::to_string(::getpid()) + ".h5");
  const CommandResult r = vfsolve("run " + edge_scene(c.scene) + " -o " + out.string() + " -q");
  ASSERT_EQ(r.status, 0) << r.output;
  // The reader refuses any NaN or infinity: reading it back proves all are finite.
  const vfs::ViewFactorResult res = vfs::read_result(out.string());
  fs::remove(out);
  EXPECT_NEAR(res.surface_view_factors(0, 1), c.f01, c.tolerance) << c.scene;
  EXPECT_NEAR(res.surface_view_factors(1, 0), c.f10, std::abs(c.f10) * 1e-5 + 1e-300) << c.scene;
  for (Eigen::Index i = 0; i < res.view_factors.rows(); ++i)
    for (Eigen::Index j = 0; j < res.view_factors.cols(); ++j)
      ASSERT_GE(res.view_factors(i, j), 0.0) << c.scene;
}

constexpr double kSquares = 0.19982489569838738;  // aligned unit squares, unit distance
const double kDisks = (3.0 - std::sqrt(5.0)) / 2;  // coaxial unit disks, unit distance

INSTANTIATE_TEST_SUITE_P(
    Scenes, EdgeNumbers,
    ::testing::Values(Computed{"scale_1e12", kSquares, kSquares, 1e-6},
                      Computed{"scale_1e-12", kSquares, kSquares, 1e-6},
                      Computed{"patches_1000_vs_1", kSquares, kSquares, 1e-6},
                      Computed{"sector_359.999", kDisks, kDisks * 359.999 / 360, 1e-6},
                      // The cap is a point: F = 1/2 to the disk; back by reciprocity,
                      // A_cap / A_disk = 2 (1 - cos t) = 4 sin^2(t / 2) (no cancellation).
                      Computed{"cap_1e-6deg", 0.5,
                               0.5 * 4 * std::pow(std::sin(0.5e-6 * M_PI / 180), 2), 1e-6},
                      Computed{"sizes_1e9_apart", 0.5, 0.5 * 1e-18, 1e-6}),
    [](const auto& info) {
      std::string n = info.param.scene;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

struct Refused {
  std::string scene;
  std::vector<std::string> message;  // pieces the message must hold
};

void PrintTo(const Refused& c, std::ostream* os) { *os << c.scene; }

class EdgeRefusals : public ::testing::TestWithParam<Refused> {};

TEST_P(EdgeRefusals, Exit2NamingSurfaceAndFieldAndNothingWritten) {
  const Refused& c = GetParam();
  const fs::path out = fs::temp_directory_path() / ("vfsolve_edge_r_" + std::to_string(::getpid()) + ".h5");
  const CommandResult r = vfsolve("run " + edge_scene(c.scene) + " -o " + out.string() + " -q");
  EXPECT_EQ(r.status, 2) << r.output;
  for (const std::string& piece : c.message)
    EXPECT_NE(r.output.find(piece), std::string::npos) << "missing '" << piece << "' in " << r.output;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, EdgeRefusals,
    ::testing::Values(
        Refused{"far_from_origin", {"surface 'lower'", "field 'origin'", "double precision", "tolerance"}},
        Refused{"scale_1e-200", {"surface 'lower'", "field 'u'"}}),
    [](const auto& info) {
      std::string n = info.param.scene;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// The writer is the last guard: a result holding NaN or inf is refused
// before anything touches the disk, naming the dataset and the patches.
TEST(NonFiniteGuard, WriterRefusesNaNAndInfAndWritesNothing) {
  vfs::ViewFactorResult r;
  r.surface_names = {"a", "b"};
  r.surface_area = {1, 1};
  r.first_patch = {0, 1};
  r.patch_count = {1, 1};
  r.patch_surface = {0, 1};
  r.patch_area = {1, 1};
  r.patch_centroid = vfs::RowMatrix::Zero(2, 3);
  r.patch_normal = vfs::RowMatrix::Zero(2, 3);
  r.view_factors = vfs::RowMatrix::Zero(2, 2);
  r.surface_view_factors = vfs::RowMatrix::Zero(2, 2);
  const fs::path out = fs::temp_directory_path() / ("vfsolve_nan_" + std::to_string(::getpid()) + ".h5");
  std::ofstream(out) << "existing";
  auto refused = [&](const char* what) {
    try {
      vfs::write_result(out.string(), r);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << what << ": written";
    return std::string();
  };
  r.view_factors(0, 1) = NAN;
  std::string m = refused("NaN view factor");
  EXPECT_NE(m.find("/view_factors[0, 1]"), std::string::npos) << m;
  EXPECT_NE(m.find("F[a[0] -> b[0]]"), std::string::npos) << m;
  EXPECT_NE(m.find("NaN or infinite"), std::string::npos) << m;
  r.view_factors(0, 1) = 0;
  r.patch_area[1] = INFINITY;
  m = refused("infinite area");
  EXPECT_NE(m.find("/patches/area[1] (b[0]) is inf"), std::string::npos) << m;
  r.patch_area[1] = 1;
  r.max_closure_error = NAN;
  m = refused("NaN attribute");
  EXPECT_NE(m.find("max_closure_error"), std::string::npos) << m;
  std::ifstream in(out);
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "existing");
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".tmp"), std::string::npos);
  fs::remove(out);
}

}  // namespace
