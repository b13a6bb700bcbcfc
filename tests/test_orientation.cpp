// The reversed-normal diagnostics: a surface whose back side would see much
// more than its front is named; surfaces that are merely open are not.
#include <gtest/gtest.h>

#include "solver/compute.h"

namespace vfs {
namespace {

std::vector<std::string> suspects(const std::string& yaml) {
  const Scene scene = parse_scene(yaml, "flip.yaml");
  ComputeOptions opt;
  opt.solver.tolerance = 1e-4;
  ComputeReport rep;
  compute_view_factors(scene, opt, &rep);
  std::vector<std::string> names;
  for (const auto& f : rep.flip_suspects) names.push_back(f.name);
  return names;
}

// A large floor, a lamp just above it that faces up (away from the floor it
// is meant to light) and a small tile high above facing down: the lamp's
// front sees a little (the tile), its back would see almost all floor.
const char* kLamp = R"(
surfaces:
  - name: floor
    type: rectangle
    origin: [-5, -5, 0]
    u: [10, 0, 0]
    v: [0, 10, 0]
  - name: lamp
    type: rectangle
    origin: [-0.5, -0.5, 0.1]
    u: [1, 0, 0]
    v: [0, 1, 0]
  - name: tile
    type: rectangle
    origin: [-0.5, -0.5, 5]
    u: [0, 1, 0]
    v: [1, 0, 0]
)";

TEST(Orientation, NamesASurfaceWhoseBackSeesMore) {
  const auto names = suspects(kLamp);
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names[0], "lamp");
}

TEST(Orientation, LeavesCorrectScenesAlone) {
  std::string fixed = kLamp;
  // The same lamp facing down: nobody is suspect.
  fixed.replace(fixed.find("origin: [-0.5, -0.5, 0.1]\n    u: [1, 0, 0]\n    v: [0, 1, 0]"),
                std::string("origin: [-0.5, -0.5, 0.1]\n    u: [1, 0, 0]\n    v: [0, 1, 0]").size(),
                "origin: [-0.5, -0.5, 0.1]\n    u: [0, 1, 0]\n    v: [1, 0, 0]");
  EXPECT_TRUE(suspects(fixed).empty());
  // Two far-apart facing squares see little of each other, and their backs
  // see nothing: open, not reversed.
  EXPECT_TRUE(suspects(R"(
surfaces:
  - name: a
    type: rectangle
    origin: [0, 0, 0]
    u: [1, 0, 0]
    v: [0, 1, 0]
  - name: b
    type: rectangle
    origin: [0, 0, 10]
    u: [0, 1, 0]
    v: [1, 0, 0]
)").empty());
}

}  // namespace
}  // namespace vfs
