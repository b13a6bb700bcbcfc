#pragma once
// Right-handed orthonormal frame (e1, e2, axis) built from an axis and an
// optional reference direction for angle 0.
#include <optional>

#include "geometry/vec3.h"

namespace vfs {

struct Frame {
  Vec3 e1, e2, axis;  // e1 × e2 = axis
};

// `axis` need not be unit. `ref` (if given) is projected perpendicular to the
// axis and normalised; throws std::invalid_argument if it is (nearly) parallel
// to the axis. Without `ref` some perpendicular unit vector is chosen
// deterministically.
Frame make_frame(const Vec3& axis, const std::optional<Vec3>& ref);

}  // namespace vfs
