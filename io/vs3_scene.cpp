#include "io/vs3_scene.h"

#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "geometry/quad.h"
#include "geometry/triangle.h"

namespace vfs {
namespace {

struct Line {
  const std::string& file;
  int number;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file + ": line " + std::to_string(number) + ": " +
                     (field.empty() ? "" : "field '" + field + "': ") + what);
  }
};

double to_number(const Line& at, const std::string& field, const std::string& word) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0') at.fail(field, "expected a number, got '" + word + "'");
  if (!std::isfinite(v)) at.fail(field, "NaN or infinite values are not allowed");
  return v;
}

long to_index(const Line& at, const std::string& field, const std::string& word) {
  const double v = to_number(at, field, word);
  if (v != std::floor(v) || v < 0 || v > 1e9) at.fail(field, "expected a non-negative integer, got '" + word + "'");
  return long(v);
}

// Tokens of a line with its comment (from '!' or a token starting with '/') removed.
std::vector<std::string> tokens(const std::string& raw) {
  std::istringstream in(raw.substr(0, raw.find('!')));
  std::vector<std::string> out;
  for (std::string w; in >> w;) {
    if (w[0] == '/') break;
    out.push_back(w);
  }
  return out;
}

}  // namespace

bool is_vs3_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".vs3";
}

bool looks_like_vs3(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) continue;
    // A YAML scene's first token is a mapping key ("surfaces:"), a comment or JSON.
    return t[0].size() == 1 && std::string("TCFVSOE").find(t[0][0]) != std::string::npos;
  }
  return false;
}

Scene parse_vs3(const std::string& text, const std::string& path) {
  Scene scene;
  scene.path = path;
  scene.text = text;
  std::map<long, Vec3> vertices;
  std::map<std::string, int> names;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  bool format_seen = false;
  while (std::getline(in, raw)) {
    ++number;
    const Line at{path, number};
    const auto t = tokens(raw);
    if (t.empty()) continue;
    const char kind = char(std::toupper(static_cast<unsigned char>(t[0][0])));
    if (t[0].size() != 1 && kind != 'E' && kind != 'T' && kind != '*')
      at.fail("", "unknown line '" + t[0] + "' (expected T, C, F, V, S, O or End)");
    if (kind == 'T') continue;  // title
    if (kind == '*' || kind == 'E') break;
    if (kind == 'F') {
      if (t.size() < 2 || t[1] != "3")
        at.fail("F", "only geometry format 3 (V and S lines) is supported, got '" +
                         (t.size() > 1 ? t[1] : "") + "'");
      format_seen = true;
    } else if (kind == 'C') {
      for (size_t k = 1; k < t.size(); ++k) {
        std::string key = t[k], value;
        if (auto eq = key.find('='); eq != std::string::npos) {
          value = key.substr(eq + 1), key = key.substr(0, eq);
        } else if (k + 2 < t.size() && t[k + 1] == "=") {
          value = t[k + 2], k += 2;  // "name = value"
        }
        for (char& c : key) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (value.empty()) at.fail(key, "expected name=value");
        if (key == "eps") {
          const double eps = to_number(at, key, value);
          if (!(eps > 0)) at.fail(key, "must be > 0");
          scene.solver.tolerance = eps;
        } else if (key == "encl") {
          scene.solver.enclosure = to_index(at, key, value) == 1 ? Enclosure::yes : Enclosure::no;
        } else if (key == "maxu" || key == "maxo" || key == "mino" || key == "row" || key == "col" ||
                   key == "emit" || key == "out" || key == "list" || key == "epsu" || key == "epso") {
          to_number(at, key, value);  // View3D's own controls: checked, not used
        } else {
          at.fail(key, "unknown control parameter");
        }
      }
    } else if (kind == 'V') {
      if (t.size() != 5) at.fail("V", "expected 'V number x y z'");
      const long id = to_index(at, "vertex number", t[1]);
      if (id == 0 || vertices.count(id)) at.fail("vertex number", "must be > 0 and unique, got " + t[1]);
      vertices[id] = Vec3(to_number(at, "x", t[2]), to_number(at, "y", t[3]), to_number(at, "z", t[4]));
    } else if (kind == 'S' || kind == 'O') {
      if (t.size() != 10) at.fail("", "expected '" + std::string(1, kind) + " number v1 v2 v3 v4 base cmb emit name'");
      if (to_index(at, "base", t[6]) != 0) at.fail("base", "subsurfaces are not supported");
      if (to_index(at, "cmb", t[7]) != 0) at.fail("cmb", "combining surfaces is not supported");
      Surface s;
      s.name = t[9];
      if (names.count(s.name))
        at.fail("name", "duplicate name '" + s.name + "' (first on line " + std::to_string(names[s.name]) + ")");
      names[s.name] = number;
      std::vector<Vec3> p;
      for (int k = 0; k < 4; ++k) {
        const std::string field = "v" + std::to_string(k + 1);
        const long id = to_index(at, field, t[2 + k]);
        if (id == 0 && k == 3) break;  // a triangle
        auto it = vertices.find(id);
        if (it == vertices.end()) at.fail(field, "vertex " + t[2 + k] + " is not defined above");
        p.push_back(it->second);
      }
      try {
        if (p.size() == 3) {
          s.type = "triangle";
          s.pieces.push_back(std::make_shared<Triangle>(p[0], p[1], p[2]));
        } else {
          s.type = "quad";
          auto q = std::make_shared<Quad>(std::array<Vec3, 4>{p[0], p[1], p[2], p[3]});
          if (!q->planar()) at.fail("v4", "the quadrilateral is not planar");
          s.pieces.push_back(q);
        }
      } catch (const std::invalid_argument& e) {
        at.fail("v1", std::string("invalid geometry: ") + e.what());
      }
      if (kind == 'O') {
        s.blocker = true;
      } else {
        const double e = to_number(at, "emit", t[8]);
        if (!(e > 0 && e <= 1)) at.fail("emit", "must be in (0, 1], got " + t[8]);
        s.emissivity = e;
      }
      scene.surfaces.push_back(std::move(s));
    } else if (kind == 'M' || kind == 'N') {
      at.fail("", "mask (M) and null (N) surfaces are not supported");
    } else {
      at.fail("", "unknown line '" + t[0] + "' (expected T, C, F, V, S, O or End)");
    }
  }
  (void)format_seen;  // F 3 is the default
  int total = 0;
  for (const Surface& s : scene.surfaces) total += s.patch_count();
  if (total == 0) throw InputError(path + ": no radiating surfaces (S lines)");
  return scene;
}

}  // namespace vfs
