// Scene file reader (SPEC §2). Every bad input becomes an InputError of the
// form "FILE: surface 'NAME': field 'FIELD': what is wrong (line L)".
//
// Patches: `patches: [nu, nv]` splits every piece of a surface on its own
// parameter grid. A triangle's parameters are a collapsed square (see
// geometry/triangle.h), so its nu x nv patches are nu bands from vertex 0
// towards the opposite edge, each cut into nv; a polygon has one triangle
// piece per ear-clipped triangle, hence pieces x nu x nv patches.
//
// Structure: small located-value helpers (Where, Field, Map), readers for
// each kind of value (number, positive, vec3, direction, points, angles,
// counts, booleans, choices), one builder per surface type listed in a
// table with its allowed fields, then the solver block and the top level.
#include "io/scene.h"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string_view>
#include <utility>

#include "geometry/cone.h"
#include "geometry/disk.h"
#include "geometry/frame.h"
#include "geometry/polygon.h"
#include "geometry/quad.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle.h"
#include "io/mesh_file.h"
#include "io/vs3_scene.h"
#include "io/yaml_guard.h"

namespace vfs {

const char* to_string(Enforce e) {
  switch (e) {
    case Enforce::none: return "none";
    case Enforce::reciprocity: return "reciprocity";
    case Enforce::closure: return "closure";
  }
  return "?";
}

const char* to_string(Obstruction o) {
  switch (o) {
    case Obstruction::automatic: return "auto";
    case Obstruction::on: return "on";
    case Obstruction::off: return "off";
  }
  return "?";
}

const char* to_string(Enclosure e) {
  switch (e) {
    case Enclosure::automatic: return "auto";
    case Enclosure::yes: return "true";
    case Enclosure::no: return "false";
  }
  return "?";
}

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
// Relative thresholds below which geometry counts as degenerate.
constexpr double kDegenerate = 1e-12;  // |a × b| relative to |a| |b|
constexpr double kParallel = 1e-9;     // ref's part perpendicular to the axis, relative

// ---------------------------------------------------------------- messages

std::string num(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string join(const std::vector<std::string_view>& words) {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + std::string(words[i]);
  return s;
}

// A short description of a value, for "expected X, got Y".
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: return "nothing (empty value)";
    case YAML::NodeType::Scalar:
      return (n.Tag() == "!" ? "the string \"" : "'") + n.Scalar() +
             (n.Tag() == "!" ? "\"" : "'");
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map: return "a mapping";
  }
  return "something else";
}

// Where in the file we are: "solver", "surface 'floor'", "surface #3" or ""
// (top level).
struct Where {
  std::string file;
  std::string scope;

  [[noreturn]] void fail(std::string_view field, const std::string& what, int line) const {
    std::string m = file + ": ";
    if (!scope.empty()) m += scope + ": ";
    if (!field.empty()) m += "field '" + std::string(field) + "': ";
    m += what;
    if (line > 0) m += " (line " + std::to_string(line) + ")";
    throw InputError(m);
  }
};

int line_of(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return 0;  // null nodes carry no useful mark
  return n.Mark().is_null() ? 0 : n.Mark().line + 1;
}

// One value of a mapping, with what is needed to complain about it.
struct Field {
  const Where* where;
  std::string name;
  YAML::Node node;
  int line;  // of the key

  [[noreturn]] void fail(const std::string& what) const { where->fail(name, what, line); }
};

// A YAML mapping with unique scalar keys.
class Map {
 public:
  Map(const YAML::Node& node, const Where& where) : where_(where), line_(line_of(node)) {
    if (!node.IsMap()) return;  // null: an empty mapping
    for (const auto& kv : node) {
      const int line = line_of(kv.first) ? line_of(kv.first) : line_;
      if (!kv.first.IsScalar())
        where.fail("", "a field name must be a plain word, got " + describe(kv.first), line);
      const std::string key = kv.first.Scalar();
      for (const Field& f : fields_)
        if (f.name == key)
          where.fail(key, "given twice, on lines " + std::to_string(f.line) + " and " +
                              std::to_string(line), 0);
      fields_.push_back(Field{&where_, key, kv.second, line});
    }
  }

  std::optional<Field> get(std::string_view key) const {
    for (const Field& f : fields_)
      if (f.name == key) return f;
    return std::nullopt;
  }

  Field need(std::string_view key, const std::string& why = "") const {
    if (auto f = get(key)) return *f;
    where_.fail(key, "missing" + why, line_);
  }

  // Every field must be one of `allowed`.
  void only(const std::vector<std::string_view>& allowed, const std::string& what) const {
    for (const Field& f : fields_) {
      bool ok = false;
      for (auto a : allowed) ok = ok || f.name == a;
      if (!ok) f.fail("unknown field " + what + " (allowed: " + join(allowed) + ")");
    }
  }

  const Where& where() const { return where_; }
  int line() const { return line_; }

 private:
  const Where& where_;
  int line_;
  std::vector<Field> fields_;
};

// ----------------------------------------------------------------- scalars

// YAML 1.2 core-schema float (also ints); nullopt if `s` is not a number.
std::optional<double> parse_double(std::string s) {
  std::string lower;
  for (char c : s) lower += char(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan") return std::numeric_limits<double>::quiet_NaN();
  if (lower == ".inf" || lower == "+.inf") return std::numeric_limits<double>::infinity();
  if (lower == "-.inf") return -std::numeric_limits<double>::infinity();
  if (!s.empty() && s[0] == '+') {
    s.erase(0, 1);
    if (!s.empty() && s[0] == '-') return std::nullopt;
  }
  double v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// A finite number. `pre` locates an element inside the field ("point 2: ").
double number(const Field& f, const YAML::Node& n, const std::string& pre = "") {
  if (!n.IsScalar() || n.Tag() == "!") f.fail(pre + "expected a number, got " + describe(n));
  const auto v = parse_double(n.Scalar());
  if (!v) f.fail(pre + "expected a number, got " + describe(n));
  if (std::isnan(*v)) f.fail(pre + "NaN is not allowed");
  if (std::isinf(*v)) f.fail(pre + "infinite values are not allowed");
  return *v;
}
double number(const Field& f) { return number(f, f.node); }

double positive(const Field& f) {
  const double v = number(f);
  if (!(v > 0)) f.fail("must be > 0, got " + num(v));
  return v;
}

double nonnegative(const Field& f) {
  const double v = number(f);
  if (!(v >= 0)) f.fail("must be >= 0, got " + num(v));
  return v;
}

// A positive integer that fits an int.
int count(const Field& f, const YAML::Node& n, const std::string& pre = "",
          const std::string& form = "a positive integer") {
  const std::string expected = pre + "expected " + form + ", got ";
  if (!n.IsScalar() || n.Tag() == "!") f.fail(expected + describe(n));
  std::string s = n.Scalar();
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  long long v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ptr != s.data() + s.size() ||
      (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    f.fail(expected + describe(n));
  if (r.ec == std::errc::result_out_of_range || v > INT_MAX)
    f.fail(pre + "too large: " + n.Scalar());
  if (v < 1) f.fail(pre + "must be >= 1, got " + n.Scalar());
  return int(v);
}

// YAML 1.2 core booleans only (not yes/no/on/off, not quoted).
bool boolean(const Field& f) {
  const YAML::Node& n = f.node;
  if (n.IsScalar() && n.Tag() != "!") {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  f.fail("expected true or false, got " + describe(n));
}

std::string text(const Field& f) {
  if (!f.node.IsScalar()) f.fail("expected a string, got " + describe(f.node));
  return f.node.Scalar();
}

// One of `choices` (quoted or not).
std::string choice(const Field& f, const std::vector<std::string_view>& choices) {
  if (f.node.IsScalar())
    for (auto c : choices)
      if (f.node.Scalar() == c) return f.node.Scalar();
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i)
    list += std::string(i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + "'" +
            std::string(choices[i]) + "'";
  f.fail("expected " + list + ", got " + describe(f.node));
}

// ----------------------------------------------------------------- vectors

// A list of exactly `n` elements.
void expect_list(const Field& f, const YAML::Node& node, size_t n, const std::string& pre,
                 const std::string& form) {
  if (!node.IsSequence() || node.size() != n)
    f.fail(pre + "expected " + form + ", got " + describe(node));
}

Vec3 vec3(const Field& f, const YAML::Node& n, const std::string& pre = "") {
  expect_list(f, n, 3, pre, "a list of 3 numbers [x, y, z]");
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    v[i] = number(f, n[i], pre + "component " + std::to_string(i + 1) + ": ");
  return v;
}
Vec3 vec3(const Field& f) { return vec3(f, f.node); }

// A nonzero vector, normalised.
Vec3 direction(const Field& f) {
  const Vec3 v = vec3(f);
  const double len = v.norm();
  if (!(len > 0) || !std::isfinite(len)) f.fail("a zero vector has no direction");
  return v / len;
}

std::vector<Vec3> points(const Field& f, size_t min, size_t max) {
  const YAML::Node& n = f.node;
  const std::string form = min == max ? "a list of " + std::to_string(min) + " points"
                                      : "a list of at least " + std::to_string(min) + " points";
  if (!n.IsSequence() || n.size() < min || n.size() > max)
    f.fail("expected " + form + " [[x, y, z], ...], got " + describe(n));
  std::vector<Vec3> p;
  for (size_t i = 0; i < n.size(); ++i)
    p.push_back(vec3(f, n[i], "point " + std::to_string(i + 1) + ": "));
  return p;
}

// [a0, a1] in degrees (default [d0, d1]) with a0 < a1, a1 - a0 <= 360 and
// both within [lo, hi]; returned in radians.
std::array<double, 2> angles(const Map& m, std::string_view key, double d0, double d1,
                             double lo = -std::numeric_limits<double>::infinity(),
                             double hi = std::numeric_limits<double>::infinity()) {
  auto to_rad = [](double deg) { return deg / 180.0 * kPi; };
  const auto f = m.get(key);
  if (!f) return {to_rad(d0), to_rad(d1)};
  expect_list(*f, f->node, 2, "", "[start, end] in degrees");
  const double a0 = number(*f, f->node[0], "start: ");
  const double a1 = number(*f, f->node[1], "end: ");
  if (!(a0 < a1)) f->fail("start (" + num(a0) + ") must be less than end (" + num(a1) + ")");
  if (a1 - a0 > 360) f->fail("spans " + num(a1 - a0) + " degrees, more than 360");
  if (a0 < lo || a1 > hi)
    f->fail("must lie within [" + num(lo) + ", " + num(hi) + "] degrees, got [" + num(a0) +
            ", " + num(a1) + "]");
  return {to_rad(a0), to_rad(a1)};
}

// The frame of an axisymmetric shape: `axis_key` (or `def` when absent) and
// the optional `ref` (direction of angle 0).
Frame frame(const Map& m, std::string_view axis_key, std::optional<Vec3> def) {
  const auto fa = m.get(axis_key);
  const Vec3 axis = fa ? direction(*fa) : def ? *def : direction(m.need(axis_key));
  std::optional<Vec3> ref;
  const auto fr = m.get("ref");
  if (fr) {
    const Vec3 r = vec3(*fr);
    if (!(r.norm() > 0)) fr->fail("a zero vector has no direction");
    if ((r - r.dot(axis) * axis).norm() <= kParallel * r.norm())
      fr->fail("parallel to '" + std::string(axis_key) +
               "': it must have a part perpendicular to it");
    ref = r;
  }
  try {
    return make_frame(axis, ref);
  } catch (const std::invalid_argument& e) {
    if (fr) fr->fail(e.what());
    m.where().fail(axis_key, e.what(), fa ? fa->line : m.line());
  }
}

// ----------------------------------------------------------------- geometry

void check_triangle(const Field& f, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double scale = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(),
                                 (a - c).squaredNorm()});
  if (!((b - a).cross(c - a).norm() > kDegenerate * scale))
    f.fail("degenerate triangle: zero area (vertices coincide or are collinear)");
}

// The bilinear normal n(s,t) = x_s × x_t is affine in s and t, so if every
// corner normal has a positive component along their sum, n never vanishes
// or turns over inside the quad.
void check_quad(const Field& f, const std::array<Vec3, 4>& p) {
  std::array<Vec3, 4> n;
  for (int k = 0; k < 4; ++k)
    n[k] = (p[(k + 1) % 4] - p[k]).cross(p[(k + 3) % 4] - p[k]);
  const Vec3 mean = n[0] + n[1] + n[2] + n[3];
  double scale = 0;
  for (int k = 0; k < 4; ++k) scale = std::max(scale, (p[(k + 1) % 4] - p[k]).squaredNorm());
  for (int k = 0; k < 4; ++k)
    if (!(n[k].norm() > kDegenerate * scale) ||
        !(n[k].dot(mean) > kDegenerate * n[k].norm() * mean.norm()))
      f.fail("degenerate quad at vertex " + std::to_string(k + 1) +
             ": zero area, repeated or collinear vertices, or a folded (bow-tie) outline");
}

using Pieces = std::vector<std::shared_ptr<const Shape>>;

Pieces build_rectangle(const Map& m) {
  const Vec3 origin = vec3(m.need("origin"));
  const Field fu = m.need("u"), fv = m.need("v");
  const Vec3 u = vec3(fu), v = vec3(fv);
  if (!(u.norm() > 0)) fu.fail("zero vector: the rectangle has no area");
  if (!(v.norm() > 0)) fv.fail("zero vector: the rectangle has no area");
  if (!(u.cross(v).norm() > kDegenerate * u.norm() * v.norm()))
    fv.fail("parallel to 'u': the rectangle has zero area");
  return {std::make_shared<Rectangle>(origin, u, v)};
}

Pieces build_triangle(const Map& m) {
  const Field f = m.need("vertices");
  const auto p = points(f, 3, 3);
  check_triangle(f, p[0], p[1], p[2]);
  return {std::make_shared<Triangle>(p[0], p[1], p[2])};
}

Pieces build_polygon(const Map& m) {
  const Field f = m.need("vertices");
  const auto p = points(f, 3, std::numeric_limits<size_t>::max());
  std::vector<std::array<Vec3, 3>> tris;
  try {
    tris = triangulate_polygon(p);
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
  if (tris.empty()) f.fail("polygon has zero area");
  Pieces pieces;
  for (const auto& t : tris) pieces.push_back(std::make_shared<Triangle>(t[0], t[1], t[2]));
  return pieces;
}

Pieces build_quad(const Map& m) {
  const Field f = m.need("vertices");
  const auto v = points(f, 4, 4);
  const std::array<Vec3, 4> p{v[0], v[1], v[2], v[3]};
  check_quad(f, p);
  return {std::make_shared<Quad>(p)};
}

Pieces build_disk(const Map& m) {
  const Vec3 center = vec3(m.need("center"));
  const Frame fr = frame(m, "normal", std::nullopt);
  const double radius = positive(m.need("radius"));
  double inner = 0;
  if (const auto f = m.get("inner_radius")) {
    inner = nonnegative(*f);
    if (!(inner < radius))
      f->fail("must be less than radius (" + num(radius) + "), got " + num(inner));
  }
  const auto a = angles(m, "angles", 0, 360);
  return {std::make_shared<Disk>(center, fr, radius, inner, a[0], a[1])};
}

Pieces build_sphere(const Map& m) {
  const Vec3 center = vec3(m.need("center"));
  const double radius = positive(m.need("radius"));
  const Frame fr = frame(m, "axis", Vec3(0, 0, 1));
  const auto t = angles(m, "theta", 0, 180, 0, 180);
  const auto p = angles(m, "phi", 0, 360);
  return {std::make_shared<Sphere>(center, fr, radius, t[0], t[1], p[0], p[1])};
}

Pieces build_cylinder(const Map& m) {
  const Vec3 center = vec3(m.need("center"));
  const Frame fr = frame(m, "axis", std::nullopt);
  const double radius = positive(m.need("radius"));
  const double height = positive(m.need("height"));
  const auto p = angles(m, "phi", 0, 360);
  return {std::make_shared<Cone>(center, fr, height, radius, radius, p[0], p[1])};
}

Pieces build_cone(const Map& m) {
  const Vec3 center = vec3(m.need("center"));
  const Frame fr = frame(m, "axis", std::nullopt);
  const double height = positive(m.need("height"));
  const double r0 = nonnegative(m.need("base_radius"));
  const Field ftop = m.need("top_radius");
  const double r1 = nonnegative(ftop);
  if (r0 == 0 && r1 == 0) ftop.fail("base_radius and top_radius are both 0: the cone has no area");
  const auto p = angles(m, "phi", 0, 360);
  return {std::make_shared<Cone>(center, fr, height, r0, r1, p[0], p[1])};
}

// One patch per facet: a triangle, a planar convex quad, or (other polygons)
// the ear-clipped triangles of the facet.
Pieces facet_pieces(const std::vector<Vec3>& f) {
  if (f.size() == 3) return {std::make_shared<Triangle>(f[0], f[1], f[2])};
  if (f.size() == 4) {
    try {
      auto q = std::make_shared<Quad>(std::array<Vec3, 4>{f[0], f[1], f[2], f[3]});
      if (q->planar()) return {q};
    } catch (const std::invalid_argument&) {  // non-convex: triangulated below
    }
  }
  Pieces pieces;
  for (const auto& t : triangulate_polygon(f)) pieces.push_back(std::make_shared<Triangle>(t[0], t[1], t[2]));
  if (pieces.empty()) throw std::invalid_argument("zero area");
  return pieces;
}

// The groups of a mesh file as pieces, after `scale` and `translate`; the
// file is relative to the scene file's folder (`read`: the path opened).
struct MeshPieces {
  std::string group;  // "" for the whole file
  Pieces pieces;
};
std::vector<MeshPieces> build_mesh(const Map& m, std::string& read) {
  const Field ffile = m.need("file");
  const std::string name = text(ffile);
  if (name.empty()) ffile.fail("must not be empty");
  std::filesystem::path file(name);
  if (file.is_relative()) file = std::filesystem::path(m.where().file).parent_path() / file;
  double scale = 1.0;
  if (const auto f = m.get("scale")) scale = positive(*f);
  Vec3 shift = Vec3::Zero();
  if (const auto f = m.get("translate")) shift = vec3(*f);
  std::vector<MeshGroup> groups;
  read = file.string();
  try {
    groups = read_mesh_file(file.string());
  } catch (const MeshError& e) {
    ffile.fail(e.what());
  }
  std::vector<MeshPieces> out;
  for (MeshGroup& g : groups) {
    MeshPieces mp{g.name, {}};
    for (size_t k = 0; k < g.facets.size(); ++k) {
      std::vector<Vec3>& f = g.facets[k];
      for (Vec3& p : f) p = scale * p + shift;
      try {
        Pieces p = facet_pieces(f);
        mp.pieces.insert(mp.pieces.end(), p.begin(), p.end());
      } catch (const std::invalid_argument& e) {
        ffile.fail("'" + file.string() + "': facet " + std::to_string(k + 1) +
                   (g.name.empty() ? "" : " of group '" + g.name + "'") + ": " + e.what());
      }
    }
    if (mp.pieces.empty()) ffile.fail("'" + file.string() + "': no facets");
    out.push_back(std::move(mp));
  }
  return out;
}

struct TypeInfo {
  std::string_view name;
  std::vector<std::string_view> fields;  // besides the common ones
  Pieces (*build)(const Map&);           // nullptr: not supported yet
};

const std::vector<std::string_view> kCommonFields = {
    "name", "type", "patches", "flip", "role", "emissivity", "temperature", "heat_flux"};

const std::vector<TypeInfo> kTypes = {
    {"rectangle", {"origin", "u", "v"}, build_rectangle},
    {"triangle", {"vertices"}, build_triangle},
    {"polygon", {"vertices"}, build_polygon},
    {"quad", {"vertices"}, build_quad},
    {"disk", {"center", "normal", "radius", "inner_radius", "angles", "ref"}, build_disk},
    {"sphere", {"center", "radius", "axis", "theta", "phi", "ref"}, build_sphere},
    {"cylinder", {"center", "axis", "radius", "height", "phi", "ref"}, build_cylinder},
    {"cone", {"center", "axis", "height", "base_radius", "top_radius", "phi", "ref"}, build_cone},
    {"mesh", {"file", "scale", "translate"}, nullptr},  // build_mesh: may give several surfaces
};

// ----------------------------------------------------------------- surfaces

// One surface, or for a mesh with several OBJ groups/objects one surface per
// group, named "NAME/GROUP".
std::vector<Surface> parse_surface(const YAML::Node& node, size_t index, const std::string& file,
                                   std::map<std::string, int>& names) {
  Where where{file, "surface #" + std::to_string(index + 1)};
  if (!node.IsMap())
    where.fail("", "expected a mapping with 'name', 'type', ..., got " + describe(node),
               line_of(node));
  // Name the surface in messages as early as possible (even a duplicate-key
  // complaint from the Map below should say which surface it is about).
  for (const auto& kv : node)
    if (kv.first.IsScalar() && kv.first.Scalar() == "name" && kv.second.IsScalar() &&
        !kv.second.Scalar().empty())
      where.scope = "surface '" + kv.second.Scalar() + "'";
  Map m(node, where);
  Surface s;

  const Field fname = m.need("name");
  s.name = text(fname);
  if (s.name.empty()) fname.fail("must not be empty");
  if (auto it = names.find(s.name); it != names.end())
    fname.fail("duplicate name: '" + s.name + "' is already used on line " +
               std::to_string(it->second));
  names[s.name] = fname.line;
  where.scope = "surface '" + s.name + "'";

  const Field ftype = m.need("type");
  s.type = text(ftype);
  const TypeInfo* info = nullptr;
  for (const auto& t : kTypes)
    if (t.name == s.type) info = &t;
  if (!info) {
    std::vector<std::string_view> all;
    for (const auto& t : kTypes) all.push_back(t.name);
    ftype.fail("unknown type '" + s.type + "' (expected one of " + join(all) + ")");
  }
  const bool is_mesh = s.type == "mesh";

  std::vector<std::string_view> allowed = kCommonFields;
  allowed.insert(allowed.end(), info->fields.begin(), info->fields.end());
  m.only(allowed, "for type '" + s.type + "'");

  // Role first: a blocker takes no patches and no radiative properties.
  if (const auto f = m.get("role")) s.blocker = choice(*f, {"blocker"}) == "blocker";
  if (const auto f = m.get("flip")) s.flip = boolean(*f);
  if (s.blocker)
    for (auto key : {"patches", "emissivity", "temperature", "heat_flux"})
      if (const auto f = m.get(key))
        f->fail("a blocker (role: blocker) only blocks lines of sight: it has no " +
                std::string(key));

  const auto fpatches = m.get("patches");
  if (fpatches) {
    expect_list(*fpatches, fpatches->node, 2, "", "a list of 2 positive integers [nu, nv]");
    s.nu = count(*fpatches, fpatches->node[0], "nu: ");
    s.nv = count(*fpatches, fpatches->node[1], "nv: ");
  }
  if (const auto f = m.get("emissivity")) {
    const double e = number(*f);
    if (!(e > 0 && e <= 1)) f->fail("must be in (0, 1], got " + num(e));
    s.emissivity = e;
  }
  const auto ftemp = m.get("temperature");
  const auto fflux = m.get("heat_flux");
  if (ftemp && fflux) fflux->fail("give either temperature or heat_flux, not both");
  if (ftemp) s.temperature = positive(*ftemp);
  if (fflux) s.heat_flux = number(*fflux);

  std::vector<MeshPieces> mesh_groups;
  try {
    if (is_mesh) {
      mesh_groups = build_mesh(m, s.source_file);
      for (const MeshPieces& g : mesh_groups) s.pieces.insert(s.pieces.end(), g.pieces.begin(), g.pieces.end());
    } else {
      s.pieces = info->build(m);
    }
  } catch (const std::invalid_argument& e) {  // a shape constructor refused
    ftype.fail(std::string("invalid geometry: ") + e.what());
  }

  const long long per_piece = (long long)s.nu * s.nv;
  if (per_piece > INT_MAX / (long long)s.pieces.size())
    where.fail("patches",
               "too many patches: " + std::to_string(s.nu) + " x " + std::to_string(s.nv) +
                   (s.pieces.size() > 1
                        ? " on each of " + std::to_string(s.pieces.size()) + " pieces"
                        : std::string()) +
                   " is more than " + std::to_string(INT_MAX),
               fpatches ? fpatches->line : m.line());
  if (mesh_groups.size() <= 1) return {s};
  std::vector<Surface> out;
  for (const MeshPieces& g : mesh_groups) {
    Surface part = s;
    part.name = s.name + "/" + (g.group.empty() ? "default" : g.group);
    if (auto it = names.find(part.name); it != names.end())
      fname.fail("mesh group surface '" + part.name + "' clashes with the name on line " +
                 std::to_string(it->second));
    names[part.name] = fname.line;
    part.pieces = g.pieces;
    out.push_back(std::move(part));
  }
  return out;
}

// ----------------------------------------------------------------- solver

SolverSettings parse_solver(const Field& block, const std::string& file) {
  const Where where{file, "solver"};
  if (!block.node.IsMap() && !block.node.IsNull())
    block.fail("expected a mapping (tolerance, order, obstruction, enforce, enclosure), got " +
               describe(block.node));
  const Map m(block.node, where);
  m.only({"tolerance", "order", "obstruction", "enforce", "enclosure", "storage", "drop"},
         "in solver");
  SolverSettings s;
  if (const auto f = m.get("tolerance")) {
    s.tolerance = number(*f);
    if (const std::string p = tolerance_problem(s.tolerance); !p.empty()) f->fail(p);
  }
  if (const auto f = m.get("order")) {
    const bool is_auto = f->node.IsScalar() && f->node.Scalar() == "auto";
    s.order = is_auto ? 0 : count(*f, f->node, "", "'auto' or an integer >= 1");
  }
  if (const auto f = m.get("obstruction")) {
    const std::string v = choice(*f, {"auto", "on", "off", "true", "false"});
    s.obstruction = v == "auto"                 ? Obstruction::automatic
                    : v == "on" || v == "true" ? Obstruction::on
                                               : Obstruction::off;
  }
  if (const auto f = m.get("enforce")) {
    const std::string v = choice(*f, {"none", "reciprocity", "closure"});
    s.enforce = v == "none" ? Enforce::none : v == "reciprocity" ? Enforce::reciprocity
                                                                 : Enforce::closure;
  }
  if (const auto f = m.get("enclosure")) {
    const std::string v = choice(*f, {"auto", "true", "false"});
    s.enclosure = v == "auto" ? Enclosure::automatic : v == "true" ? Enclosure::yes
                                                                   : Enclosure::no;
  }
  // Extensions (docs/usage.md): result storage and dropping of small factors.
  if (const auto f = m.get("storage"))
    s.storage = choice(*f, {"dense", "sparse"}) == "sparse" ? Storage::sparse : Storage::dense;
  if (const auto f = m.get("drop")) {
    s.drop = number(*f);
    if (const std::string p = drop_problem(s.drop); !p.empty()) f->fail(p);
  }
  return s;
}

}  // namespace

// ----------------------------------------------------------------- entry points

Scene parse_scene(const std::string& text, const std::string& path) {
  Scene scene;
  scene.path = path;
  scene.text = text;
  const Where top{path, ""};

  if (const int line = leading_flow_entry_line(text))  // yaml-cpp would never return
    throw InputError(path + ": line " + std::to_string(line) +
                     ": a node cannot start with ',' here (a flow entry outside [ ] or { })");

  YAML::Node root;
  try {
    const auto docs = YAML::LoadAll(text);
    if (docs.size() > 1)
      throw InputError(path + ": line " + std::to_string(line_of(docs[1])) +
                       ": more than one YAML document: a scene is a single document");
    if (!docs.empty()) root = docs[0];
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }

  try {
    if (!root.IsMap() && !root.IsNull())
      top.fail("", "expected a mapping with 'surfaces' (and optional 'solver'), got " +
                       describe(root), line_of(root));
    const Map m(root, top);
    m.only({"solver", "surfaces", "ambient_temperature"}, "at the top level");

    if (const auto f = m.get("solver")) scene.solver = parse_solver(*f, path);
    // 0 K is allowed: black surroundings that emit nothing (deep space).
    if (const auto f = m.get("ambient_temperature")) scene.ambient_temperature = nonnegative(*f);

    const Field fs = m.need("surfaces", ": a scene needs a list of surfaces");
    if (!fs.node.IsSequence()) fs.fail("expected a list of surfaces, got " + describe(fs.node));
    if (fs.node.size() == 0) fs.fail("no surfaces: a scene needs at least one");

    std::map<std::string, int> names;
    long long total = 0;
    for (size_t k = 0; k < fs.node.size(); ++k) {
      for (Surface& surf : parse_surface(fs.node[k], k, path, names)) {
        total += surf.patch_count();
        scene.surfaces.push_back(std::move(surf));
      }
    }
    if (total == 0) fs.fail("every surface is a blocker: there is nothing to compute");
    if (total > INT_MAX)
      fs.fail("too many patches in total (" + std::to_string(total) + ")");
  } catch (const YAML::Exception& e) {  // should not happen: every access is checked
    throw InputError(path + ": " +
                     (e.mark.is_null() ? "" : "line " + std::to_string(e.mark.line + 1) + ": ") +
                     e.msg);
  }
  return scene;
}

Scene load_scene(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read: " + std::strerror(errno));
  if (is_vs3_path(path)) return parse_vs3(ss.str(), path);
  return parse_scene(ss.str(), path);
}

std::string tolerance_problem(double t) {
  if (!(t >= 1e-15 && t < 1))
    return "must be a number from 1e-15 to below 1, got " + num(t);
  return "";
}

std::string drop_problem(double d) {
  if (!(d >= 0 && d < 1)) return "must be a number from 0 to below 1, got " + num(d);
  return "";
}

Scene parse_stored_scene(const std::string& text, const std::string& label) {
  return looks_like_vs3(text) ? parse_vs3(text, label) : parse_scene(text, label);
}

}  // namespace vfs
