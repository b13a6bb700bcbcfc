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

std::string closed_cylinder() {
  return R"(
  - {name: wall, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 1, height: 2, flip: true}
  - {name: bottom, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1}
  - {name: top, type: disk, center: [0, 0, 2], normal: [0, 0, -1], radius: 1}
)";
}

// The inside of a cylinder closed by its end disks is one convex body's
// boundary: chords between front-facing points run through the inside.
TEST(Visibility, ClosedCylinderNeedsNoShadowTests) {
  EXPECT_TRUE(nothing_can_block(parse_scene("surfaces:" + closed_cylinder(), "cyl.yaml")));
}

TEST(Visibility, ADiskInsideTheCylinderOrItsOutsideCanBlock) {
  // A disk across the middle: the wall lies on both sides of its plane.
  EXPECT_FALSE(nothing_can_block(parse_scene(
      "surfaces:" + closed_cylinder() +
          "  - {name: mid, type: disk, center: [0, 0, 1], normal: [0, 0, 1], radius: 0.5}\n",
      "mid.yaml")));
  // The outside of the wall faces away from its own body: not an enclosure.
  EXPECT_FALSE(nothing_can_block(parse_scene(R"(
surfaces:
  - {name: wall, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 1, height: 2}
  - {name: floor, type: rectangle, origin: [-3, -3, 0], u: [6, 0, 0], v: [0, 6, 0]}
  - {name: side, type: rectangle, origin: [3, -3, 0], u: [0, 6, 0], v: [0, 0, 6]}
)",
                                             "outside.yaml")));
}

}  // namespace
}  // namespace vfs
