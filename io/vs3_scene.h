#pragma once
// NIST View3D input files (`.vs3`, geometry format F = 3) read as scenes:
// V lines are vertices, S lines radiating surfaces (triangles when the
// fourth vertex is 0, else planar convex quadrilaterals), O lines
// obstruction-only surfaces (`role: blocker`). See docs/usage.md for what
// maps to what and what is refused.
#include <string>

#include "io/scene.h"

namespace vfs {

// Whether `path` names a View3D file (extension .vs3, any case).
bool is_vs3_path(const std::string& path);
// Whether a scene's text is View3D input rather than YAML (its first line
// that is not blank or a comment is one of View3D's one-letter records),
// for scenes read back from a result's `scene` attribute.
bool looks_like_vs3(const std::string& text);

// Throws InputError naming the file, the line and the field at fault.
Scene parse_vs3(const std::string& text, const std::string& path);

}  // namespace vfs
