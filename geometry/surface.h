#pragma once
// A named surface of the scene: one or more shape pieces (a polygon has one
// triangle piece per ear-clipped triangle; every other type has one piece),
// split into patches on each piece's parameter grid.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/shape.h"

namespace vfs {

struct Surface {
  std::string name;
  std::string type;                           // the scene's `type`
  std::vector<std::shared_ptr<const Shape>> pieces;
  int nu = 1, nv = 1;                         // `patches: [nu, nv]` per piece
  bool flip = false;                          // front side swapped
  bool blocker = false;                       // `role: blocker`: no patches
  std::optional<double> emissivity;
  std::optional<double> temperature;
  std::optional<double> heat_flux;
  std::string source_file;                    // the mesh file read (type mesh), else empty

  double area() const;
  int patch_count() const { return blocker ? 0 : int(pieces.size()) * nu * nv; }
  // ±1 that turns x_u × x_v of `piece` into the radiating normal.
  double normal_sign(int piece) const {
    return pieces[piece]->orientation() * (flip ? -1.0 : 1.0);
  }
};

}  // namespace vfs
