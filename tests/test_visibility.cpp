// Where no third surface could ever block a line of sight.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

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

TEST(Visibility, ClosedCylinderIsOneConvexEnclosure) {
  // The inside of a cylinder with both end disks (tilted axis): every piece
  // lies in every other's front body, so no patch pair can be shadowed; a
  // ball inside, or a disk facing out, breaks it.
  const std::string closed = R"(
surfaces:
  - {name: wall, type: cylinder, center: [0, 0, 0], axis: [0.6, 0, 0.8], radius: 1, height: 2, flip: true, patches: [2, 2]}
  - {name: bottom, type: disk, center: [0, 0, 0], normal: [0.6, 0, 0.8], radius: 1}
  - {name: top, type: disk, center: [1.2, 0, 1.6], normal: [-0.6, 0, -0.8], radius: 1}
)";
  EXPECT_TRUE(nothing_can_block(parse_scene(closed, "closed.yaml")));
  EXPECT_FALSE(nothing_can_block(parse_scene(
      closed + "  - {name: ball, type: sphere, center: [0.6, 0, 0.8], radius: 0.3}\n", "ball.yaml")));
  std::string open = closed;
  open.replace(open.find("normal: [-0.6, 0, -0.8]"), 23, "normal: [0.6, 0, 0.8]");
  EXPECT_FALSE(nothing_can_block(parse_scene(open, "outward.yaml")));
  // The inside of a sphere with a plane cutting off a cap is one too; a
  // small disk inside is not (it shadows the shell from itself).
  const std::string cap = R"(
surfaces:
  - {name: shell, type: sphere, center: [0, 0, 0], radius: 1, theta: [60, 180], flip: true, patches: [2, 3]}
  - {name: lid, type: disk, center: [0, 0, 0.5], normal: [0, 0, -1], radius: 0.8660254037844386}
)";
  EXPECT_TRUE(nothing_can_block(parse_scene(cap, "cap.yaml")));
  EXPECT_FALSE(nothing_can_block(parse_scene(
      cap + "  - {name: shelf, type: disk, center: [0, 0, -0.9], normal: [0, 0, 1], radius: 0.1}\n",
      "shelf.yaml")));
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

// One mesh surface with a facet between two others: pieces of one surface
// can shadow each other, so they are compared too.
TEST(Visibility, AFacetOfTheSameMeshCanBlock) {
  const std::string dir = ::testing::TempDir();
  auto facet = [](const char* n, const char* a, const char* b, const char* c) {
    return std::string("facet normal ") + n + "\nouter loop\nvertex " + a + "\nvertex " + b + "\nvertex " + c +
           "\nendloop\nendfacet\n";
  };
  std::ofstream(dir + "vis_three.stl") << "solid three\n"
                                       << facet("0 0 1", "0 0 0", "1 0 0", "0 1 0")          // floor, up
                                       << facet("0 0 -1", "0 0 1", "0 1 1", "1 0 1")         // lid, down
                                       << facet("0 0 1", "0.1 0.1 0.5", "0.4 0.1 0.5", "0.1 0.4 0.5")
                                       << "endsolid three\n";
  std::ofstream(dir + "vis_two.stl") << "solid two\n"
                                     << facet("0 0 1", "0 0 0", "1 0 0", "0 1 0")
                                     << facet("0 0 -1", "0 0 1", "0 1 1", "1 0 1") << "endsolid two\n";
  const std::string scene = "surfaces:\n  - {name: m, type: mesh, file: ";
  EXPECT_FALSE(nothing_can_block(parse_scene(scene + "vis_three.stl}\n", dir + "three.yaml")));
  EXPECT_TRUE(nothing_can_block(parse_scene(scene + "vis_two.stl}\n", dir + "two.yaml")));
}

}  // namespace
}  // namespace vfs
