#pragma once
// The scene file (SPEC §2): solver settings and surfaces.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/surface.h"

namespace vfs {

// Bad input: the message names the file, the surface and the field.
// Mapped to exit status 2 by the command line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Enforce { none, reciprocity, closure };
enum class Obstruction { automatic, on, off };
enum class Enclosure { automatic, yes, no };
enum class Storage { dense, sparse };  // of the result's view factors

// What is wrong with a tolerance, or "" when it is usable: a finite number
// from 1e-15 (below it double precision cannot certify a view factor) to
// below 1 (view factors lie in [0, 1]). Scene files and --tol alike.
std::string tolerance_problem(double tolerance);
// The same for a drop threshold: finite, >= 0 and below 1.
std::string drop_problem(double drop);

struct SolverSettings {
  double tolerance = 1e-6;
  int order = 0;  // 0 = auto (adaptive to `tolerance`); N > 0 = fixed Gauss order
  Obstruction obstruction = Obstruction::automatic;
  Enforce enforce = Enforce::closure;
  Enclosure enclosure = Enclosure::automatic;
  Storage storage = Storage::dense;
  double drop = 0.0;  // view factors below this are dropped (0: none)
};

struct Scene {
  std::string path;  // as given
  std::string text;  // the file's text, stored in the result
  SolverSettings solver;
  std::vector<Surface> surfaces;
  std::optional<double> ambient_temperature;  // top-level, optional (for `radiate`)
};

// Parses and validates a scene file. Throws InputError on any bad input:
// unknown type or field, missing field, wrong kind of value, NaN/inf,
// non-positive sizes, degenerate geometry, non-coplanar polygon, duplicate
// names, bad angles. Message form: "FILE: surface 'NAME': field 'FIELD': what".
Scene load_scene(const std::string& path);
// Same, from text; `path` is used in messages and to resolve relative files.
Scene parse_scene(const std::string& text, const std::string& path);
// A scene stored in a result's `scene` attribute: YAML/JSON or View3D text.
Scene parse_stored_scene(const std::string& text, const std::string& label);

const char* to_string(Enforce e);
const char* to_string(Obstruction o);
const char* to_string(Enclosure e);

}  // namespace vfs
