// Where no third surface could ever block a line of sight.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "solver/region.h"
#include "solver/visibility.h"
#include "tests/inward_cube.h"

namespace vfs {
namespace {

std::string cube_faces() { return testing::inward_cube_faces(); }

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

// The check as it was, every piece against every other (P² front_sees_whole).
bool every_piece_sees_every_other(const Scene& scene) {
  std::vector<Region> pieces;
  for (const Surface& s : scene.surfaces)
    for (size_t p = 0; p < s.pieces.size(); ++p)
      pieces.push_back(make_region(*s.pieces[p], s.normal_sign(int(p)), s.pieces[p]->domain()));
  for (size_t a = 0; a < pieces.size(); ++a)
    for (size_t b = 0; b < pieces.size(); ++b)
      if (a != b && !front_sees_whole(pieces[a], pieces[b])) return false;
  return true;
}

// A UV sphere (m bands, 2m meridians) as ASCII STL, facing inwards or out,
// with vertex (band, meridian) = (m / 2, 0) moved to `dent` × its radius.
std::string sphere_stl(int m, bool inwards, double dent) {
  auto point = [&](int band, int meridian) {
    const double t = std::numbers::pi * band / m, p = std::numbers::pi * meridian / m;
    const double r = band == m / 2 && meridian % (2 * m) == 0 ? dent : 1.0;
    char text[128];
    std::snprintf(text, sizeof text, "%.17g %.17g %.17g", r * std::sin(t) * std::cos(p),
                  r * std::sin(t) * std::sin(p), r * std::cos(t));
    return std::string(text);
  };
  std::string stl = "solid s\n";
  auto facet = [&](const std::string& a, const std::string& b, const std::string& c) {
    stl += "facet normal 0 0 0\nouter loop\nvertex " + a + "\nvertex " + (inwards ? b : c) +
           "\nvertex " + (inwards ? c : b) + "\nendloop\nendfacet\n";
  };
  for (int band = 0; band < m; ++band)
    for (int j = 0; j < 2 * m; ++j) {
      if (band > 0) facet(point(band, j), point(band, j + 1), point(band + 1, j));
      if (band < m - 1) facet(point(band, j + 1), point(band + 1, j + 1), point(band + 1, j));
    }
  return stl + "endsolid s\n";
}

// The tree search asks only the pieces near or behind each facet's plane:
// the same answers as every pair on closed convex meshes (true) and on
// meshes with a dent or a bump, facing in or out (false).
TEST(Visibility, LargeMeshesAnswerAsEveryPairDoes) {
  const std::string dir = ::testing::TempDir();
  struct Case { const char* name; bool inwards; double dent; bool expected; };
  for (const Case c : {Case{"in", true, 1.0, true}, Case{"out", false, 1.0, false},
                       Case{"dent", true, 0.9, false}, Case{"bump", true, 1.1, false},
                       Case{"out_dent", false, 0.9, false}}) {
    std::ofstream(dir + "vis_sphere_" + c.name + ".stl") << sphere_stl(8, c.inwards, c.dent);
    const Scene scene = parse_scene(std::string("surfaces:\n  - {name: m, type: mesh, file: vis_sphere_") +
                                        c.name + ".stl}\n", dir + "sphere.yaml");
    EXPECT_EQ(every_piece_sees_every_other(scene), c.expected) << c.name;
    EXPECT_EQ(nothing_can_block(scene), c.expected) << c.name;
  }
  // A finely meshed box: many coplanar facets, which pass on their corners
  // without front_sees_whole; in (true), out, and with one vertex moved off
  // a face, inwards or out (false).
  auto box_stl = [](bool inwards, double moved) {
    std::string stl = "solid b\n";
    const int k = 4;
    const double faces[6][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}},
                                   {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                   {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}};
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          std::string p[4];
          for (int c = 0; c < 4; ++c) {
            const int a = i + (c & 1), b = j + (c >> 1);
            double x[3];
            for (int d = 0; d < 3; ++d) x[d] = faces[f][0][d] + a * faces[f][1][d] / k + b * faces[f][2][d] / k;
            if (f == 0 && a == 2 && b == 2) x[2] += moved;  // an inner vertex of the floor
            p[c] = std::to_string(x[0]) + " " + std::to_string(x[1]) + " " + std::to_string(x[2]);
          }
          for (auto [a, b, c] : {std::tuple{0, 1, 3}, std::tuple{0, 3, 2}})
            stl += "facet normal 0 0 0\nouter loop\nvertex " + p[a] + "\nvertex " + (inwards ? p[b] : p[c]) +
                   "\nvertex " + (inwards ? p[c] : p[b]) + "\nendloop\nendfacet\n";
        }
    return stl + "endsolid b\n";
  };
  for (const Case c : {Case{"box_in", true, 0.0, true}, Case{"box_out", false, 0.0, false},
                       Case{"box_pit", true, -0.01, false}, Case{"box_hump", true, 0.01, false}}) {
    std::ofstream(dir + "vis_" + c.name + ".stl") << box_stl(c.inwards, c.dent);
    const Scene scene = parse_scene(std::string("surfaces:\n  - {name: m, type: mesh, file: vis_") + c.name +
                                        ".stl}\n", dir + "box.yaml");
    EXPECT_EQ(every_piece_sees_every_other(scene), c.expected) << c.name;
    EXPECT_EQ(nothing_can_block(scene), c.expected) << c.name;
  }
  // Several surfaces: the inward cube's faces.
  const Scene cube = parse_scene("surfaces:" + cube_faces(), dir + "cube.yaml");
  EXPECT_TRUE(every_piece_sees_every_other(cube) && nothing_can_block(cube));
}

}  // namespace
}  // namespace vfs
