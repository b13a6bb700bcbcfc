#pragma once
// What third surfaces can do to a pair's line of sight. (Shadow rays live in
// occluders.h; this decides where none could ever be needed.)
#include "io/scene.h"

namespace vfs {

// True when no surface can stand between two others: two surfaces neither of
// which sees itself and neither a blocker, one sphere, cylinder or cone (or
// planar surface) alone, or every surface lies on or in front of every
// tangent plane of every other (the faces of a convex enclosure, or any part
// of them; the inside of a closed cylinder with its end disks). Then a
// segment between two front-facing points never crosses a third surface.
bool nothing_can_block(const Scene& scene);

}  // namespace vfs
