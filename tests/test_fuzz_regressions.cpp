// Inputs found by scripts/fuzz.sh (tests/data/fuzz/), kept as regressions:
// each once made a library under vfsolve run without end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "tests/scratch_dir.h"
#include "io/scene.h"

namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) {
  return std::string(VFSOLVE_SOURCE_DIR) + "/tests/data/fuzz/" + name;
}

std::string refusal(const std::string& text) {
  try {
    vfs::parse_scene(text, "s.yaml");
  } catch (const vfs::InputError& e) {
    return e.what();
  }
  return "";
}

// yaml-cpp 0.7 created nodes without end for a ',' where a root node starts.
TEST(FuzzRegressions, SceneStartingWithAFlowEntryIsRefused) {
  auto slurp = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string found = slurp(data("scene_leading_flow_entry.yaml"));
  const std::string dedented = slurp(data("scene_flow_entry_left_of_root.yaml"));
  const std::string after_scalar = slurp(data("scene_flow_entry_after_root_scalar.yaml"));
  ASSERT_FALSE(found.empty());
  ASSERT_FALSE(dedented.empty());
  ASSERT_FALSE(after_scalar.empty());
  for (const std::string& text : {found, dedented, after_scalar, std::string(",\n"), std::string("\n\n  , 1]\n"),
                                  std::string("a: 1\n---\n, x\n"), std::string("# c\n,1}\n")}) {
    const std::string m = refusal(text);
    EXPECT_NE(m.find("cannot start with ','"), std::string::npos) << text << " -> " << m;
  }
  // A comma leading a continuation line inside a flow collection is fine,
  // and so are commas in quotes and comments.
  const vfs::Scene s = vfs::parse_scene(
      "# a, b\nsurfaces:\n  - {name: 'a, [b', type: rectangle, origin: [0, 0, 0], u: [1\n"
      "      , 0, 0], v: [0, 1, 0]}  # [\n", "s.yaml");
  EXPECT_EQ(s.surfaces.size(), 1u);
}

// libhdf5 1.10.8 spun in its metadata cache on this corrupted global heap:
// the reader's watchdog ends `check` with exit 2 and a message.
TEST(FuzzRegressions, ResultThatMakesLibhdf5SpinIsRefusedByTheWatchdog) {
  const vfs::testing::CommandResult r = vfs::testing::run_vfsolve(
      "check " + data("result_global_heap_loop.h5"), vfs::testing::temp_log("fuzzreg"), "VFSOLVE_READ_TIMEOUT=3");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("result_global_heap_loop.h5: corrupt HDF5 file"), std::string::npos) << r.output;
  EXPECT_LT(r.seconds, 30.0);
}

}  // namespace
