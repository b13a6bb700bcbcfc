// Where no third surface could ever block a line of sight.
#include <gtest/gtest.h>

#include "solver/visibility.h"

namespace vfs {
namespace {

std::string cube_faces() {
  // Inward-facing unit cube.
  return R"(
  - {name: z0, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: z1, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]}
  - {name: x0, type: rectangle, origin: [0, 0, 0], u: [0, 1, 0], v: [0, 0, 1]}
  - {name: x1, type: rectangle, origin: [1, 0, 0], u: [0, 0, 1], v: [0, 1, 0]}
  - {name: y0, type: rectangle, origin: [0, 0, 0], u: [0, 0, 1], v: [1, 0, 0]}
  - {name: y1, type: rectangle, origin: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1]}
)";
}

TEST(Visibility, ConvexEnclosureNeedsNoShadowTests) {
  EXPECT_TRUE(nothing_can_block(parse_scene("surfaces:" + cube_faces(), "cube.yaml")));
}

TEST(Visibility, APlateOrASphereInsideCanBlock) {
  EXPECT_FALSE(nothing_can_block(parse_scene(
      "surfaces:" + cube_faces() +
          "  - {name: plate, type: rectangle, origin: [0.25, 0.25, 0.5], u: [0.5, 0, 0], v: [0, 0.5, 0]}\n",
      "plate.yaml")));
  EXPECT_FALSE(nothing_can_block(parse_scene(
      "surfaces:" + cube_faces() + "  - {name: ball, type: sphere, center: [0.5, 0.5, 0.5], radius: 0.2}\n",
      "ball.yaml")));
}

TEST(Visibility, TwoSurfacesHaveNoThird) {
  EXPECT_TRUE(nothing_can_block(parse_scene(R"(
surfaces:
  - {name: ball, type: sphere, center: [0, 0, 3], radius: 1}
  - {name: floor, type: rectangle, origin: [-3, -3, 0], u: [6, 0, 0], v: [0, 6, 0]}
)",
                                            "two.yaml")));
}

}  // namespace
}  // namespace vfs
