#pragma once
// The six faces of the unit cube, facing inwards, one flow-style YAML entry
// each (to follow "surfaces:"), shared by the visibility and obstruction
// tests. `floor_and_lid_fields` is added to z0 and z1, e.g. ", patches: [2, 2]".
#include <string>

namespace vfs::testing {

inline std::string inward_cube_faces(const std::string& floor_and_lid_fields = "") {
  const std::string& z = floor_and_lid_fields;
  return "\n"
         "  - {name: z0, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]" + z + "}\n"
         "  - {name: z1, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]" + z + "}\n"
         "  - {name: x0, type: rectangle, origin: [0, 0, 0], u: [0, 1, 0], v: [0, 0, 1]}\n"
         "  - {name: x1, type: rectangle, origin: [1, 0, 0], u: [0, 0, 1], v: [0, 1, 0]}\n"
         "  - {name: y0, type: rectangle, origin: [0, 0, 0], u: [0, 0, 1], v: [1, 0, 0]}\n"
         "  - {name: y1, type: rectangle, origin: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1]}\n";
}

}  // namespace vfs::testing
