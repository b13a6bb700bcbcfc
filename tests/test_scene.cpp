// Scene file reader (io/scene): good scenes of every type, one test per kind
// of bad input, the validation cases and the examples.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/scene.h"

namespace fs = std::filesystem;
using vfs::InputError;
using vfs::Scene;
using vfs::Surface;
using vfs::Vec3;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

fs::path source_dir() {
#ifdef VFSOLVE_SOURCE_DIR
  return fs::path(VFSOLVE_SOURCE_DIR);
#else
  return fs::absolute(fs::path(__FILE__)).parent_path().parent_path();
#endif
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh empty directory under the system temp directory, removed at exit.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() /
           ("vfsolve_test_scene_" + std::string(info->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const Surface& by_name(const Scene& s, const std::string& name) {
  for (const auto& x : s.surfaces)
    if (x.name == name) return x;
  throw std::runtime_error("no surface " + name);
}

double pieces_area(const Surface& s) {
  double a = 0;
  for (const auto& p : s.pieces) a += p->area();
  return a;
}

// Radiating unit normal of piece k at the centre of its parameter box.
Vec3 front_normal(const Surface& s, int k = 0) {
  const auto d = s.pieces[k]->domain();
  const auto p = s.pieces[k]->eval(0.5 * (d.u0 + d.u1), 0.5 * (d.v0 + d.v1));
  return (s.normal_sign(k) * p.xu.cross(p.xv)).normalized();
}

Vec3 centre_point(const Surface& s, int k = 0) {
  const auto d = s.pieces[k]->domain();
  return s.pieces[k]->eval(0.5 * (d.u0 + d.u1), 0.5 * (d.v0 + d.v1)).x;
}

#define EXPECT_VEC_NEAR(a, b, tol) EXPECT_LT(((a) - (b)).norm(), tol) << (a).transpose()

const char* kEveryType = R"(# every surface type
solver:
  tolerance: 1.0e-8
  order: 6
  obstruction: off
  enforce: reciprocity
  enclosure: false
ambient_temperature: 293.15
surfaces:
  - name: rect
    type: rectangle
    origin: [0, 0, 0]
    u: [2, 0, 0]
    v: [0, 3, 0]
    patches: [4, 5]
    emissivity: 0.8
    temperature: 300
  - name: tri
    type: triangle
    vertices: [[0, 0, 1], [1, 0, 1], [0, 1, 1]]
    patches: [2, 3]
    flip: true
    heat_flux: -12.5
  - name: ell               # non-convex L shape, area 3
    type: polygon
    vertices: [[0, 0, 2], [2, 0, 2], [2, 1, 2], [1, 1, 2], [1, 2, 2], [0, 2, 2]]
    patches: [2, 2]
  - name: quad
    type: quad
    vertices: [[0, 0, 3], [2, 0, 3], [2, 1, 3], [0, 1, 3]]
  - name: annulus
    type: disk
    center: [0, 0, 4]
    normal: [0, 0, -2]
    radius: 2
    inner_radius: 1
    angles: [0, 90]
    ref: [1, 0, 5]
    patches: [2, 3]
  - name: cap
    type: sphere
    center: [5, 5, 5]
    radius: 2
    axis: [0, 0, 3]
    theta: [0, 60]
    phi: [0, 180]
  - name: tube
    type: cylinder
    center: [0, 0, 0]
    axis: [0, 0, 2]
    radius: 0.5
    height: 2
    ref: [0, 1, 0]
    patches: [3, 8]
  - name: spike
    type: cone
    center: [0, 0, 0]
    axis: [0, 0, 1]
    height: 1
    base_radius: 1
    top_radius: 0
  - name: shade
    type: cone
    center: [0, 0, 10]
    axis: [1, 0, 0]
    height: 3
    base_radius: 1
    top_radius: 2
    phi: [-90, 90]
    role: blocker
)";

}  // namespace

// ------------------------------------------------------------------ good input

TEST(Scene, EveryTypeParses) {
  const Scene s = vfs::parse_scene(kEveryType, "every.yaml");
  EXPECT_EQ(s.path, "every.yaml");
  EXPECT_EQ(s.text, kEveryType);
  ASSERT_EQ(s.surfaces.size(), 9u);

  EXPECT_EQ(s.solver.tolerance, 1e-8);
  EXPECT_EQ(s.solver.order, 6);
  EXPECT_EQ(s.solver.obstruction, vfs::Obstruction::off);
  EXPECT_EQ(s.solver.enforce, vfs::Enforce::reciprocity);
  EXPECT_EQ(s.solver.enclosure, vfs::Enclosure::no);
  ASSERT_TRUE(s.ambient_temperature);
  EXPECT_EQ(*s.ambient_temperature, 293.15);

  struct Want {
    const char* name;
    const char* type;
    size_t pieces;
    int nu, nv, patches;
    double area;
  };
  const Want want[] = {
      {"rect", "rectangle", 1, 4, 5, 20, 6.0},
      {"tri", "triangle", 1, 2, 3, 6, 0.5},
      {"ell", "polygon", 4, 2, 2, 16, 3.0},
      {"quad", "quad", 1, 1, 1, 1, 2.0},
      {"annulus", "disk", 1, 2, 3, 6, 0.75 * kPi},
      {"cap", "sphere", 1, 1, 1, 1, 2 * kPi},
      {"tube", "cylinder", 1, 3, 8, 24, 2 * kPi},
      {"spike", "cone", 1, 1, 1, 1, kPi * std::sqrt(2.0)},
      {"shade", "cone", 1, 1, 1, 0, 1.5 * kPi * std::sqrt(10.0)},
  };
  for (size_t i = 0; i < std::size(want); ++i) {
    SCOPED_TRACE(want[i].name);
    const Surface& x = s.surfaces[i];
    EXPECT_EQ(x.name, want[i].name);
    EXPECT_EQ(x.type, want[i].type);
    EXPECT_EQ(x.pieces.size(), want[i].pieces);
    EXPECT_EQ(x.nu, want[i].nu);
    EXPECT_EQ(x.nv, want[i].nv);
    EXPECT_EQ(x.patch_count(), want[i].patches);
    EXPECT_NEAR(pieces_area(x), want[i].area, 1e-12 * want[i].area);
    EXPECT_NEAR(x.area(), want[i].area, 1e-12 * want[i].area);
  }

  const Surface& rect = by_name(s, "rect");
  EXPECT_EQ(rect.emissivity, 0.8);
  EXPECT_EQ(rect.temperature, 300.0);
  EXPECT_FALSE(rect.heat_flux);
  EXPECT_FALSE(rect.flip);
  EXPECT_VEC_NEAR(front_normal(rect), Vec3(0, 0, 1), 1e-14);

  const Surface& tri = by_name(s, "tri");
  EXPECT_TRUE(tri.flip);
  EXPECT_EQ(tri.heat_flux, -12.5);
  EXPECT_FALSE(tri.temperature);
  EXPECT_FALSE(tri.emissivity);
  EXPECT_VEC_NEAR(front_normal(tri), Vec3(0, 0, -1), 1e-14);  // flipped

  // Every ear-clipped triangle keeps the polygon's winding.
  const Surface& ell = by_name(s, "ell");
  for (int k = 0; k < 4; ++k) EXPECT_VEC_NEAR(front_normal(ell, k), Vec3(0, 0, 1), 1e-14);

  EXPECT_VEC_NEAR(front_normal(by_name(s, "quad")), Vec3(0, 0, 1), 1e-14);

  // Normal normalised; ref projected perpendicular to it (angle 0 along +x).
  const Surface& annulus = by_name(s, "annulus");
  EXPECT_VEC_NEAR(front_normal(annulus), Vec3(0, 0, -1), 1e-14);
  EXPECT_VEC_NEAR(annulus.pieces[0]->eval(2.0, 0.0).x, Vec3(2, 0, 4), 1e-14);
  const auto ad = annulus.pieces[0]->domain();
  EXPECT_DOUBLE_EQ(ad.u0, 1.0);
  EXPECT_DOUBLE_EQ(ad.u1, 2.0);
  EXPECT_DOUBLE_EQ(ad.v0, 0.0);
  EXPECT_DOUBLE_EQ(ad.v1, kPi / 2);

  const auto cd = by_name(s, "cap").pieces[0]->domain();  // degrees -> radians
  EXPECT_DOUBLE_EQ(cd.u0, 0.0);
  EXPECT_DOUBLE_EQ(cd.u1, kPi / 3);
  EXPECT_DOUBLE_EQ(cd.v0, 0.0);
  EXPECT_DOUBLE_EQ(cd.v1, kPi);
  EXPECT_GT(front_normal(by_name(s, "cap")).z(), 0.0);  // outward, near the pole

  // Cylinder: angle 0 along ref, front away from the axis.
  const Surface& tube = by_name(s, "tube");
  EXPECT_VEC_NEAR(tube.pieces[0]->eval(0.0, 0.0).x, Vec3(0, 0.5, 0), 1e-14);
  const Vec3 c = centre_point(tube);
  const Vec3 radial = Vec3(c.x(), c.y(), 0).normalized();
  EXPECT_VEC_NEAR(front_normal(tube), radial, 1e-12);

  const Surface& shade = by_name(s, "shade");
  EXPECT_TRUE(shade.blocker);
  const auto sd = shade.pieces[0]->domain();
  EXPECT_DOUBLE_EQ(sd.v0, -kPi / 2);
  EXPECT_DOUBLE_EQ(sd.v1, kPi / 2);
}

TEST(Scene, Defaults) {
  const char* text = R"(surfaces:
  - name: ball
    type: sphere
    center: [0, 0, 0]
    radius: 2
)";
  const Scene s = vfs::parse_scene(text, "defaults.yaml");
  const vfs::SolverSettings d;
  EXPECT_EQ(s.solver.tolerance, d.tolerance);
  EXPECT_EQ(s.solver.order, 0);
  EXPECT_EQ(s.solver.obstruction, vfs::Obstruction::automatic);
  EXPECT_EQ(s.solver.enforce, vfs::Enforce::closure);
  EXPECT_EQ(s.solver.enclosure, vfs::Enclosure::automatic);
  EXPECT_FALSE(s.ambient_temperature);
  ASSERT_EQ(s.surfaces.size(), 1u);
  const Surface& b = s.surfaces[0];
  EXPECT_EQ(b.nu, 1);
  EXPECT_EQ(b.nv, 1);
  EXPECT_FALSE(b.flip);
  EXPECT_FALSE(b.blocker);
  EXPECT_FALSE(b.emissivity || b.temperature || b.heat_flux);
  EXPECT_NEAR(b.area(), 16 * kPi, 1e-12);  // whole sphere: theta [0,180], phi [0,360]
  const auto dom = b.pieces[0]->domain();
  EXPECT_DOUBLE_EQ(dom.u1, kPi);
  EXPECT_DOUBLE_EQ(dom.v1, 2 * kPi);
}

TEST(Scene, SolverKeywords) {
  const char* text = R"(solver:
  order: auto
  obstruction: on
  enforce: none
  enclosure: true
surfaces:
  - {name: a, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1}
)";
  const Scene s = vfs::parse_scene(text, "kw.yaml");
  EXPECT_EQ(s.solver.order, 0);
  EXPECT_EQ(s.solver.obstruction, vfs::Obstruction::on);
  EXPECT_EQ(s.solver.enforce, vfs::Enforce::none);
  EXPECT_EQ(s.solver.enclosure, vfs::Enclosure::yes);
  EXPECT_EQ(vfs::parse_scene("solver:\n  obstruction: auto\n  enclosure: auto\n"
                             "  enforce: closure\nsurfaces:\n"
                             "  - {name: a, type: disk, center: [0, 0, 0], normal: [0, 0, 1], "
                             "radius: 1}\n",
                             "kw.yaml")
                .solver.obstruction,
            vfs::Obstruction::automatic);
  EXPECT_EQ(vfs::parse_scene("solver:\nsurfaces:\n  - {name: a, type: disk, center: [0, 0, 0], "
                             "normal: [0, 0, 1], radius: 1}\n",
                             "empty_solver.yaml")
                .solver.tolerance,
            1e-6);
}

TEST(Scene, ToString) {
  EXPECT_STREQ(vfs::to_string(vfs::Enforce::none), "none");
  EXPECT_STREQ(vfs::to_string(vfs::Enforce::reciprocity), "reciprocity");
  EXPECT_STREQ(vfs::to_string(vfs::Enforce::closure), "closure");
  EXPECT_STREQ(vfs::to_string(vfs::Obstruction::automatic), "auto");
  EXPECT_STREQ(vfs::to_string(vfs::Obstruction::on), "on");
  EXPECT_STREQ(vfs::to_string(vfs::Obstruction::off), "off");
  EXPECT_STREQ(vfs::to_string(vfs::Enclosure::automatic), "auto");
  EXPECT_STREQ(vfs::to_string(vfs::Enclosure::yes), "true");
  EXPECT_STREQ(vfs::to_string(vfs::Enclosure::no), "false");
}

TEST(Scene, JsonInput) {
  const char* text = R"({
  "solver": {"tolerance": 1e-7, "order": 4, "enclosure": false, "obstruction": "off"},
  "ambient_temperature": 280,
  "surfaces": [
    {"name": "floor", "type": "rectangle", "origin": [0, 0, 0], "u": [1, 0, 0],
     "v": [0, 1, 0], "patches": [2, 2], "flip": true, "emissivity": 0.5},
    {"name": "lid", "type": "disk", "center": [0.5, 0.5, 1], "normal": [0, 0, -1],
     "radius": 0.5, "angles": [0, 360], "role": "blocker"}
  ]
})";
  const Scene s = vfs::parse_scene(text, "scene.json");
  EXPECT_EQ(s.solver.tolerance, 1e-7);
  EXPECT_EQ(s.solver.order, 4);
  EXPECT_EQ(s.solver.enclosure, vfs::Enclosure::no);
  EXPECT_EQ(s.solver.obstruction, vfs::Obstruction::off);
  EXPECT_EQ(s.ambient_temperature, 280.0);
  ASSERT_EQ(s.surfaces.size(), 2u);
  EXPECT_EQ(s.surfaces[0].patch_count(), 4);
  EXPECT_TRUE(s.surfaces[0].flip);
  EXPECT_EQ(s.surfaces[0].emissivity, 0.5);
  EXPECT_TRUE(s.surfaces[1].blocker);
  EXPECT_EQ(s.surfaces[1].patch_count(), 0);
  EXPECT_NEAR(s.surfaces[1].area(), kPi / 4, 1e-14);
}

TEST(Scene, LoadSceneReadsFile) {
  TempDir dir;
  const fs::path p = dir.path / "room.yaml";
  std::ofstream(p) << kEveryType;
  const Scene s = vfs::load_scene(p.string());
  EXPECT_EQ(s.path, p.string());
  EXPECT_EQ(s.text, kEveryType);
  EXPECT_EQ(s.surfaces.size(), 9u);
}

// ------------------------------------------------------------------ bad input

namespace {

std::string error_of(const std::string& text, const std::string& file = "bad.yaml") {
  try {
    vfs::parse_scene(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

const std::string kRect =
    "  - name: r\n    type: rectangle\n    origin: [0, 0, 0]\n    u: [1, 0, 0]\n"
    "    v: [0, 1, 0]\n";

// Scene with one good rectangle and then `rest` (more surfaces or fields).
std::string with_rect(const std::string& rest) { return "surfaces:\n" + kRect + rest; }

struct BadCase {
  const char* label;
  std::string text;
  std::vector<std::string> expect;  // substrings of the message, besides "bad.yaml: "
};

// clang-format off
const std::vector<BadCase> kBad = {
  // File level.
  {"yaml_syntax", "surfaces:\n  - {name: a, type: rectangle\n", {"bad.yaml: line "}},
  {"yaml_bad_indent", "surfaces:\n  - name: a\n     type: disk\n", {"bad.yaml: line 3"}},
  {"not_a_mapping", "- a\n- b\n", {"expected a mapping"}},
  {"two_documents", with_rect("---\nsurfaces: []\n"), {"more than one YAML document"}},
  {"empty_file", "", {"field 'surfaces'", "missing"}},
  {"missing_surfaces", "solver:\n  tolerance: 1.0e-6\n", {"field 'surfaces'", "missing"}},
  {"empty_surfaces", "surfaces: []\n", {"field 'surfaces'", "no surfaces"}},
  {"surfaces_not_list", "surfaces: floor\n", {"field 'surfaces'", "expected a list"}},
  {"surfaces_twice", with_rect("surfaces: []\n"), {"field 'surfaces'", "given twice"}},
  {"unknown_top_field", with_rect("colour: red\n"), {"field 'colour'", "unknown field"}},
  {"only_blockers", with_rect("    role: blocker\n"), {"field 'surfaces'", "blocker"}},
  {"ambient_negative", with_rect("ambient_temperature: -5\n"),
   {"field 'ambient_temperature'", ">= 0"}},
  {"ambient_string", with_rect("ambient_temperature: warm\n"),
   {"field 'ambient_temperature'", "expected a number"}},

  // Solver block.
  {"solver_not_mapping", with_rect("solver: fast\n"), {"field 'solver'", "expected a mapping"}},
  {"solver_unknown_field", with_rect("solver:\n  speed: 3\n"),
   {"solver: field 'speed'", "unknown field"}},
  {"tolerance_zero", with_rect("solver:\n  tolerance: 0\n"), {"solver: field 'tolerance'", "from 1e-15 to below 1"}},
  {"tolerance_negative", with_rect("solver:\n  tolerance: -1e-6\n"),
   {"solver: field 'tolerance'", "from 1e-15 to below 1"}},
  {"tolerance_one", with_rect("solver:\n  tolerance: 1\n"), {"solver: field 'tolerance'", "got 1"}},
  {"tolerance_below_double", with_rect("solver:\n  tolerance: 1e-16\n"),
   {"solver: field 'tolerance'", "from 1e-15"}},
  {"drop_one", with_rect("solver:\n  drop: 1\n"), {"solver: field 'drop'", "from 0 to below 1"}},
  {"tolerance_string", with_rect("solver:\n  tolerance: tight\n"),
   {"solver: field 'tolerance'", "expected a number"}},
  {"tolerance_nan", with_rect("solver:\n  tolerance: .nan\n"), {"solver: field 'tolerance'", "NaN"}},
  {"order_zero", with_rect("solver:\n  order: 0\n"), {"solver: field 'order'", ">= 1"}},
  {"order_fraction", with_rect("solver:\n  order: 2.5\n"),
   {"solver: field 'order'", "'auto' or an integer"}},
  {"order_word", with_rect("solver:\n  order: high\n"),
   {"solver: field 'order'", "'auto' or an integer"}},
  {"obstruction_bad", with_rect("solver:\n  obstruction: maybe\n"),
   {"solver: field 'obstruction'", "'auto', 'on'"}},
  {"enforce_bad", with_rect("solver:\n  enforce: both\n"),
   {"solver: field 'enforce'", "'none', 'reciprocity' or 'closure'"}},
  {"enclosure_bad", with_rect("solver:\n  enclosure: sometimes\n"),
   {"solver: field 'enclosure'", "'auto', 'true' or 'false'"}},

  // Names and types.
  {"surface_not_mapping", "surfaces:\n  - floor\n", {"surface #1", "expected a mapping"}},
  {"missing_name", with_rect("  - type: disk\n    center: [0, 0, 0]\n"),
   {"surface #2", "field 'name'", "missing"}},
  {"empty_name", "surfaces:\n  - name: ''\n    type: disk\n",
   {"surface #1", "field 'name'", "must not be empty"}},
  {"name_not_string", "surfaces:\n  - name: [a, b]\n    type: disk\n",
   {"surface #1", "field 'name'", "expected a string"}},
  {"duplicate_names", with_rect(kRect), {"surface 'r'", "field 'name'", "duplicate name"}},
  {"missing_type", "surfaces:\n  - name: a\n    radius: 1\n",
   {"surface 'a'", "field 'type'", "missing"}},
  {"unknown_type", "surfaces:\n  - name: a\n    type: box\n",
   {"surface 'a'", "field 'type'", "unknown type 'box'"}},
  {"mesh_not_supported", "surfaces:\n  - name: m\n    type: mesh\n    file: part.stl\n",
   {"surface 'm'", "field 'file'", "part.stl"}},

  // Fields.
  {"unknown_field", with_rect("    colour: red\n"),
   {"surface 'r'", "field 'colour'", "unknown field"}},
  {"field_of_other_type", with_rect("    radius: 1\n"),
   {"surface 'r'", "field 'radius'", "unknown field for type 'rectangle'"}},
  {"missing_required_field",
   "surfaces:\n  - name: r\n    type: rectangle\n    origin: [0, 0, 0]\n    u: [1, 0, 0]\n",
   {"surface 'r'", "field 'v'", "missing"}},
  {"duplicate_field", with_rect("    u: [2, 0, 0]\n"), {"surface 'r'", "field 'u'", "given twice"}},

  // Kinds of value.
  {"string_for_number", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: big}\n", {"surface 'd'", "field 'radius'", "expected a number"}},
  {"quoted_number", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: '1'}\n", {"surface 'd'", "field 'radius'", "the string \"1\""}},
  {"empty_value", "surfaces:\n  - name: d\n    type: disk\n    center: [0, 0, 0]\n"
   "    normal: [0, 0, 1]\n    radius:\n", {"surface 'd'", "field 'radius'", "got nothing"}},
  {"mapping_for_number", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: {value: 1}}\n", {"surface 'd'", "field 'radius'", "a mapping"}},
  {"scalar_for_list", "surfaces:\n  - {name: d, type: disk, center: 0, normal: [0, 0, 1], "
   "radius: 1}\n", {"surface 'd'", "field 'center'", "list of 3 numbers"}},
  {"list_too_short", "surfaces:\n  - {name: r, type: rectangle, origin: [0, 0, 0], u: [1, 0], "
   "v: [0, 1, 0]}\n", {"surface 'r'", "field 'u'", "list of 3 numbers", "a list of 2"}},
  {"component_not_number", "surfaces:\n  - {name: r, type: rectangle, origin: [0, 0, 0], "
   "u: [1, x, 0], v: [0, 1, 0]}\n", {"surface 'r'", "field 'u'", "component 2"}},
  {"nan", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], normal: [0, 0, 1], "
   "radius: .nan}\n", {"surface 'd'", "field 'radius'", "NaN"}},
  {"infinite", "surfaces:\n  - {name: d, type: disk, center: [0, .inf, 0], normal: [0, 0, 1], "
   "radius: 1}\n", {"surface 'd'", "field 'center'", "infinite"}},
  {"negative_infinite", "surfaces:\n  - {name: c, type: cylinder, center: [0, 0, 0], "
   "axis: [0, 0, 1], radius: 1, height: -.inf}\n", {"surface 'c'", "field 'height'", "infinite"}},

  // Rectangle, triangle, polygon, quad geometry.
  {"rectangle_zero_edge", "surfaces:\n  - {name: r, type: rectangle, origin: [0, 0, 0], "
   "u: [0, 0, 0], v: [0, 1, 0]}\n", {"surface 'r'", "field 'u'", "zero vector"}},
  {"rectangle_parallel_edges", "surfaces:\n  - {name: r, type: rectangle, origin: [0, 0, 0], "
   "u: [1, 0, 0], v: [-2, 0, 0]}\n", {"surface 'r'", "field 'v'", "zero area"}},
  {"triangle_collinear", "surfaces:\n  - {name: t, type: triangle, "
   "vertices: [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}\n", {"surface 't'", "field 'vertices'", "degenerate"}},
  {"triangle_repeated_vertex", "surfaces:\n  - {name: t, type: triangle, "
   "vertices: [[0, 0, 0], [0, 0, 0], [1, 0, 0]]}\n", {"surface 't'", "field 'vertices'", "degenerate"}},
  {"triangle_four_points", "surfaces:\n  - {name: t, type: triangle, "
   "vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}\n",
   {"surface 't'", "field 'vertices'", "3 points"}},
  {"triangle_bad_point", "surfaces:\n  - {name: t, type: triangle, "
   "vertices: [[0, 0, 0], [1, 0], [0, 1, 0]]}\n", {"surface 't'", "field 'vertices'", "point 2"}},
  {"polygon_two_points", "surfaces:\n  - {name: p, type: polygon, "
   "vertices: [[0, 0, 0], [1, 0, 0]]}\n", {"surface 'p'", "field 'vertices'", "at least 3"}},
  {"polygon_not_coplanar", "surfaces:\n  - {name: p, type: polygon, "
   "vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]]}\n", {"surface 'p'", "field 'vertices'"}},
  {"polygon_self_intersecting", "surfaces:\n  - {name: p, type: polygon, "
   "vertices: [[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]}\n", {"surface 'p'", "field 'vertices'"}},
  {"polygon_zero_area", "surfaces:\n  - {name: p, type: polygon, "
   "vertices: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}\n", {"surface 'p'", "field 'vertices'"}},
  {"quad_bow_tie", "surfaces:\n  - {name: q, type: quad, "
   "vertices: [[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]}\n",
   {"surface 'q'", "field 'vertices'", "degenerate quad"}},
  {"quad_repeated_vertex", "surfaces:\n  - {name: q, type: quad, "
   "vertices: [[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0]]}\n",
   {"surface 'q'", "field 'vertices'", "degenerate quad"}},
  {"quad_three_points", "surfaces:\n  - {name: q, type: quad, "
   "vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}\n", {"surface 'q'", "field 'vertices'", "4 points"}},

  // Disk.
  {"disk_zero_radius", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 0}\n", {"surface 'd'", "field 'radius'", "> 0"}},
  {"disk_negative_radius", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: -1}\n", {"surface 'd'", "field 'radius'", "> 0"}},
  {"disk_inner_not_less", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, inner_radius: 1}\n",
   {"surface 'd'", "field 'inner_radius'", "less than radius"}},
  {"disk_inner_negative", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, inner_radius: -0.5}\n",
   {"surface 'd'", "field 'inner_radius'", ">= 0"}},
  {"disk_zero_normal", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 0], radius: 1}\n", {"surface 'd'", "field 'normal'", "zero vector"}},
  {"disk_missing_normal", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], radius: 1}\n",
   {"surface 'd'", "field 'normal'", "missing"}},
  {"disk_ref_parallel", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, ref: [0, 0, -3]}\n", {"surface 'd'", "field 'ref'", "parallel"}},
  {"disk_ref_zero", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, ref: [0, 0, 0]}\n", {"surface 'd'", "field 'ref'", "zero vector"}},
  {"angles_reversed", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, angles: [90, 0]}\n", {"surface 'd'", "field 'angles'", "less than"}},
  {"angles_empty_range", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, angles: [10, 10]}\n",
   {"surface 'd'", "field 'angles'", "less than"}},
  {"angles_over_360", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, angles: [-90, 271]}\n",
   {"surface 'd'", "field 'angles'", "more than 360"}},
  {"angles_one_value", "surfaces:\n  - {name: d, type: disk, center: [0, 0, 0], "
   "normal: [0, 0, 1], radius: 1, angles: [0]}\n",
   {"surface 'd'", "field 'angles'", "[start, end]"}},

  // Sphere, cylinder, cone.
  {"sphere_theta_negative", "surfaces:\n  - {name: s, type: sphere, center: [0, 0, 0], "
   "radius: 1, theta: [-10, 90]}\n", {"surface 's'", "field 'theta'", "within [0, 180]"}},
  {"sphere_theta_over_180", "surfaces:\n  - {name: s, type: sphere, center: [0, 0, 0], "
   "radius: 1, theta: [0, 190]}\n", {"surface 's'", "field 'theta'", "within [0, 180]"}},
  {"sphere_phi_reversed", "surfaces:\n  - {name: s, type: sphere, center: [0, 0, 0], "
   "radius: 1, phi: [180, 0]}\n", {"surface 's'", "field 'phi'", "less than"}},
  {"sphere_zero_axis", "surfaces:\n  - {name: s, type: sphere, center: [0, 0, 0], "
   "radius: 1, axis: [0, 0, 0]}\n", {"surface 's'", "field 'axis'", "zero vector"}},
  {"sphere_missing_radius", "surfaces:\n  - {name: s, type: sphere, center: [0, 0, 0]}\n",
   {"surface 's'", "field 'radius'", "missing"}},
  {"cylinder_zero_height", "surfaces:\n  - {name: c, type: cylinder, center: [0, 0, 0], "
   "axis: [0, 0, 1], radius: 1, height: 0}\n", {"surface 'c'", "field 'height'", "> 0"}},
  {"cylinder_missing_axis", "surfaces:\n  - {name: c, type: cylinder, center: [0, 0, 0], "
   "radius: 1, height: 1}\n", {"surface 'c'", "field 'axis'", "missing"}},
  {"cylinder_ref_parallel", "surfaces:\n  - {name: c, type: cylinder, center: [0, 0, 0], "
   "axis: [1, 0, 0], radius: 1, height: 1, ref: [2, 0, 0]}\n",
   {"surface 'c'", "field 'ref'", "parallel"}},
  {"cone_both_radii_zero", "surfaces:\n  - {name: k, type: cone, center: [0, 0, 0], "
   "axis: [0, 0, 1], height: 1, base_radius: 0, top_radius: 0}\n",
   {"surface 'k'", "field 'top_radius'", "both 0"}},
  {"cone_negative_radius", "surfaces:\n  - {name: k, type: cone, center: [0, 0, 0], "
   "axis: [0, 0, 1], height: 1, base_radius: -1, top_radius: 0}\n",
   {"surface 'k'", "field 'base_radius'", ">= 0"}},
  {"cone_missing_top_radius", "surfaces:\n  - {name: k, type: cone, center: [0, 0, 0], "
   "axis: [0, 0, 1], height: 1, base_radius: 1}\n", {"surface 'k'", "field 'top_radius'", "missing"}},

  // Common fields.
  {"patches_zero", with_rect("    patches: [0, 2]\n"), {"surface 'r'", "field 'patches'", "nu: must be >= 1"}},
  {"patches_negative", with_rect("    patches: [2, -1]\n"), {"surface 'r'", "field 'patches'", "nv: must be >= 1"}},
  {"patches_fraction", with_rect("    patches: [1.5, 2]\n"),
   {"surface 'r'", "field 'patches'", "positive integer"}},
  {"patches_scalar", with_rect("    patches: 4\n"), {"surface 'r'", "field 'patches'", "[nu, nv]"}},
  {"patches_three", with_rect("    patches: [1, 2, 3]\n"), {"surface 'r'", "field 'patches'", "[nu, nv]"}},
  {"patches_too_many", with_rect("    patches: [100000, 100000]\n"),
   {"surface 'r'", "field 'patches'", "too many"}},
  {"patches_too_many_pieces", "surfaces:\n  - {name: p, type: polygon, "
   "vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], patches: [32768, 32768]}\n",
   {"surface 'p'", "field 'patches'", "too many"}},
  {"patches_overflow", with_rect("    patches: [99999999999999999999, 1]\n"),
   {"surface 'r'", "field 'patches'", "too large"}},
  {"flip_not_boolean", with_rect("    flip: yes\n"), {"surface 'r'", "field 'flip'", "true or false"}},
  {"flip_quoted", with_rect("    flip: 'true'\n"), {"surface 'r'", "field 'flip'", "true or false"}},
  {"role_unknown", with_rect("    role: shield\n"), {"surface 'r'", "field 'role'", "'blocker'"}},
  {"blocker_with_patches", with_rect("    role: blocker\n    patches: [2, 2]\n"),
   {"surface 'r'", "field 'patches'", "blocker"}},
  {"blocker_with_temperature", with_rect("    role: blocker\n    temperature: 300\n"),
   {"surface 'r'", "field 'temperature'", "blocker"}},
  {"emissivity_zero", with_rect("    emissivity: 0\n"), {"surface 'r'", "field 'emissivity'", "(0, 1]"}},
  {"emissivity_above_one", with_rect("    emissivity: 1.5\n"),
   {"surface 'r'", "field 'emissivity'", "(0, 1]"}},
  {"temperature_zero", with_rect("    temperature: 0\n"), {"surface 'r'", "field 'temperature'", "> 0"}},
  {"temperature_negative", with_rect("    temperature: -20\n"),
   {"surface 'r'", "field 'temperature'", "> 0"}},
  {"temperature_and_heat_flux", with_rect("    temperature: 300\n    heat_flux: 10\n"),
   {"surface 'r'", "field 'heat_flux'", "not both"}},
  {"heat_flux_nan", with_rect("    heat_flux: .NaN\n"), {"surface 'r'", "field 'heat_flux'", "NaN"}},
  {"heat_flux_string", with_rect("    heat_flux: lots\n"),
   {"surface 'r'", "field 'heat_flux'", "expected a number"}},
};
// clang-format on

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, IsRefusedWithALocatedMessage) {
  const BadCase& c = GetParam();
  SCOPED_TRACE(c.text);
  std::string msg;
  EXPECT_THROW(
      {
        try {
          vfs::parse_scene(c.text, "bad.yaml");
        } catch (const InputError& e) {
          msg = e.what();
          throw;
        }
      },
      InputError);
  EXPECT_EQ(msg.rfind("bad.yaml: ", 0), 0u) << msg;
  for (const auto& s : c.expect) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
}

INSTANTIATE_TEST_SUITE_P(Scene, BadInput, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.label); });

}  // namespace

TEST(Scene, MessageGivesTheLine) {
  const std::string msg = error_of(
      "surfaces:\n  - name: d\n    type: disk\n    center: [0, 0, 0]\n    normal: [0, 0, 1]\n"
      "    radius: -2\n");
  EXPECT_EQ(msg, "bad.yaml: surface 'd': field 'radius': must be > 0, got -2 (line 6)");
}

TEST(Scene, MissingFile) {
  TempDir dir;
  const std::string p = (dir.path / "nope.yaml").string();
  try {
    vfs::load_scene(p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(p + ": cannot read: ", 0), 0u) << msg;
  }
  EXPECT_THROW(vfs::load_scene(dir.path.string()), InputError);  // a directory
}

TEST(Scene, LoadErrorNamesTheFile) {
  TempDir dir;
  const fs::path p = dir.path / "broken.yaml";
  std::ofstream(p) << "surfaces:\n  - name: a\n    type: sphere\n    center: [0, 0]\n    radius: 1\n";
  try {
    vfs::load_scene(p.string());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(p.string() + ": surface 'a': field 'center': ", 0), 0u) << msg;
  }
}

// ------------------------------------------------------------------ shipped scenes

TEST(Scene, ValidationCasesLoad) {
  TempDir dir;
  int n = 0;
  for (const auto& entry : fs::directory_iterator(source_dir() / "validation" / "cases")) {
    if (entry.path().extension() != ".yaml") continue;
    const fs::path copy = dir.path / entry.path().filename();
    fs::copy_file(entry.path(), copy);
    SCOPED_TRACE(copy.string());
    Scene s;
    ASSERT_NO_THROW(s = vfs::load_scene(copy.string()));
    EXPECT_EQ(s.text, read_text(entry.path()));
    EXPECT_FALSE(s.surfaces.empty());
    for (const auto& x : s.surfaces) {
      EXPECT_GE(x.patch_count(), 1) << x.name;
      EXPECT_GT(x.area(), 0.0) << x.name;
    }
    ++n;
  }
  EXPECT_GE(n, 30);
}

namespace {
// Every rectangle of `s` faces `inside` (its front normal points at it).
void expect_faces_point(const Scene& s, const Vec3& inside) {
  for (const auto& x : s.surfaces) {
    if (x.type != "rectangle") continue;
    const Vec3 to_inside = (inside - centre_point(x)).normalized();
    EXPECT_NEAR(front_normal(x).dot(to_inside), 1.0, 1e-14) << x.name;
  }
}
}  // namespace

TEST(Scene, ExampleSphereSquare) {
  const Scene s = vfs::load_scene((source_dir() / "examples" / "seed_sphere_square.yaml").string());
  ASSERT_EQ(s.surfaces.size(), 2u);
  EXPECT_NE(s.text.find("0.06409421684897493"), std::string::npos);
  const Surface& ball = by_name(s, "sphere");
  EXPECT_NEAR(ball.area(), 4 * kPi, 1e-12);
  EXPECT_VEC_NEAR(ball.pieces[0]->eval(0.0, 0.0).x, Vec3(0, 0, 7), 1e-14);  // north pole
  const Surface& sq = by_name(s, "square");
  EXPECT_NEAR(sq.area(), 36.0, 1e-12);
  expect_faces_point(s, Vec3(0, 0, 6));
}

TEST(Scene, ExampleSphereInCube) {
  const Scene s = vfs::load_scene((source_dir() / "examples" / "seed_sphere_in_cube.yaml").string());
  ASSERT_EQ(s.surfaces.size(), 7u);
  int rects = 0;
  for (const auto& x : s.surfaces)
    if (x.type == "rectangle") {
      ++rects;
      EXPECT_NEAR(x.area(), 144.0, 1e-12) << x.name;
    }
  EXPECT_EQ(rects, 6);
  expect_faces_point(s, Vec3(0, 0, 0));
  EXPECT_FALSE(by_name(s, "sphere").flip);  // outward
}

TEST(Scene, ExampleCubeRoom) {
  const Scene s = vfs::load_scene((source_dir() / "examples" / "cube_room.yaml").string());
  EXPECT_EQ(s.solver.tolerance, 1e-6);
  ASSERT_EQ(s.surfaces.size(), 6u);
  int patches = 0;
  for (const auto& x : s.surfaces) {
    EXPECT_EQ(x.nu, 4);
    EXPECT_EQ(x.nv, 4);
    EXPECT_NEAR(x.area(), 1.0, 1e-14);
    patches += x.patch_count();
  }
  EXPECT_EQ(patches, 96);
  expect_faces_point(s, Vec3(0.5, 0.5, 0.5));
}
