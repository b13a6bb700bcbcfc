// Resource limits (solver/resource_estimate.h, io/available_memory.h): a run
// that cannot fit in memory is refused with the estimate, in milliseconds and
// before anything is allocated; patch counts that overflow are refused by
// the parser.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/scratch_dir.h"
#include "io/available_memory.h"
#include "io/scene.h"
#include "solver/resource_estimate.h"

namespace fs = std::filesystem;

namespace {

std::string square(const std::string& patches) {
  return "surfaces:\n  - {name: huge, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], "
         "v: [0, 1, 0], patches: " + patches + "}\n"
         "  - {name: lid, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]}\n";
}

using vfs::testing::CommandResult;

class Resources : public vfs::testing::ScratchDir {};

TEST_F(Resources, BillionPatchesAreRefusedInMillisecondsWithTheEstimate) {
  const std::string scene = write("huge.yaml", square("[31623, 31623]"));  // 1.0e9 patches
  const std::string out = (dir_ / "out.h5").string();
  const CommandResult r = vfsolve("run " + scene + " -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_LT(r.seconds, 2.0) << "refusal must come before any patch is made";
  for (const char* piece : {"too large for this machine", "1000014130 patches", "EiB",
                            "available", "surface 'huge'", "field 'patches'", "--storage sparse"})
    EXPECT_NE(r.output.find(piece), std::string::npos) << piece << " in " << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Resources, MemoryLimitRefusesAModestSceneAndAllowsItWhenItFits) {
  // 2 x 40 x 40 = 3200 patches: 0.8 x 3200^2 x 8 bytes = 66 MB of matrices.
  std::string text = square("[40, 40]");
  text.replace(text.find("v: [1, 0, 0]}"), 13, "v: [1, 0, 0], patches: [40, 40]}");
  const std::string scene = write("modest.yaml", text);
  const std::string out = (dir_ / "out.h5").string();
  const CommandResult refused = vfsolve("run " + scene + " -o " + out, "VFSOLVE_MEMORY_LIMIT=50000000");
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("3200 patches need about 6"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("47.7 MiB available"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(out));

  const vfs::Scene s = vfs::parse_scene(text, "modest.yaml");
  const vfs::ResourceEstimate e = vfs::estimate_resources(s, 2);
  EXPECT_EQ(e.patches, 3200);
  EXPECT_DOUBLE_EQ(e.pairs, 3200.0 * 3201 / 2);
  // 3200² doubles are 78 MiB, over the 64 MiB below which the estimates
  // are a matrix too: the large-run factor.
  EXPECT_GT(e.bytes, vfs::kDenseMatricesAtPeak * 8.0 * 3200 * 3200);
  EXPECT_LT(e.bytes, (vfs::kDenseMatricesAtPeak + 0.1) * 8.0 * 3200 * 3200);
  setenv("VFSOLVE_MEMORY_LIMIT", "100000000", 1);
  EXPECT_NO_THROW(vfs::refuse_if_too_large(s, e));
  setenv("VFSOLVE_MEMORY_LIMIT", "50000000", 1);
  EXPECT_THROW(vfs::refuse_if_too_large(s, e), vfs::InputError);
  unsetenv("VFSOLVE_MEMORY_LIMIT");
}

TEST_F(Resources, PatchCountsThatOverflowAreRefusedByTheParser) {
  for (const char* patches : {"[100000, 100000]", "[2147483647, 2]", "[99999999999999999999, 1]"}) {
    const std::string scene = write("overflow.yaml", square(patches));
    const CommandResult r = vfsolve("run " + scene + " -o " + (dir_ / "out.h5").string());
    EXPECT_EQ(r.status, 2) << patches << ": " << r.output;
    EXPECT_NE(r.output.find("surface 'huge'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'patches'"), std::string::npos) << r.output;
    EXPECT_LT(r.seconds, 2.0) << patches;
  }
}

TEST(AvailableMemory, KnownOnLinuxAndCappedByTheEnvironment) {
  EXPECT_GT(vfs::available_memory_bytes(), uint64_t(1) << 20);
  EXPECT_LT(vfs::available_memory_bytes(), UINT64_MAX);
  setenv("VFSOLVE_MEMORY_LIMIT", "12345", 1);
  EXPECT_EQ(vfs::available_memory_bytes(), 12345u);
  unsetenv("VFSOLVE_MEMORY_LIMIT");
  EXPECT_EQ(vfs::format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(vfs::format_bytes(100), "100 B");
}

}  // namespace

// The time note's model against runs measured on the 2-core machine
// (docs/performance.md, 1e-6): the cube with 40 × 40 patches a face (planar
// pairs, 2.2 s of CPU) prints no note (under a minute); the inside of a closed
// cylinder with 12 288 patches (288 s of CPU on 2 threads) is estimated
// within a factor of 3 of that.
TEST(ResourceTime, PlanarAndCurvedScenesAreEstimatedNearWhatTheyCost) {
  std::string cube = "surfaces:\n";
  const char* faces[] = {"{origin: [0, 0, 0], u: [0, 1, 0], v: [1, 0, 0]",
                         "{origin: [0, 0, 1], u: [1, 0, 0], v: [0, 1, 0]",
                         "{origin: [0, 0, 0], u: [1, 0, 0], v: [0, 0, 1]",
                         "{origin: [0, 1, 0], u: [0, 0, 1], v: [1, 0, 0]",
                         "{origin: [0, 0, 0], u: [0, 0, 1], v: [0, 1, 0]",
                         "{origin: [1, 0, 0], u: [0, 1, 0], v: [0, 0, 1]"};
  for (int k = 0; k < 6; ++k)
    cube += "  - " + std::string(faces[k]) + ", name: f" + std::to_string(k) +
            ", type: rectangle, patches: [40, 40]}\n";
  const vfs::ResourceEstimate c = vfs::estimate_resources(vfs::parse_scene(cube, "cube.yaml"), 2);
  EXPECT_EQ(c.patches, 9600);
  EXPECT_LT(c.seconds, 60.0);
  EXPECT_GT(c.seconds, 2.2 / 2 / 3);

  const std::string cylinder =
      "surfaces:\n"
      "  - {name: wall, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 1, height: 2,"
      " flip: true, patches: [64, 128]}\n"
      "  - {name: bottom, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1,"
      " patches: [16, 128]}\n"
      "  - {name: top, type: disk, center: [0, 0, 2], normal: [0, 0, -1], radius: 1,"
      " patches: [16, 128]}\n";
  const vfs::ResourceEstimate y = vfs::estimate_resources(vfs::parse_scene(cylinder, "cyl.yaml"), 2);
  EXPECT_EQ(y.patches, 12288);
  EXPECT_GT(y.seconds, 288.0 / 2 / 3);
  EXPECT_LT(y.seconds, 288.0 / 2 * 3);
}
