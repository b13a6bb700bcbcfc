#pragma once
// What third surfaces can do to a pair's line of sight. (Shadow rays live in
// occluders.h; this decides where none could ever be needed.)
#include "io/scene.h"

namespace vfs {

// True when no surface can stand between two others: two surfaces neither of
// which sees itself and neither a blocker, one sphere, cylinder or cone (or
// planar surface) alone, or every surface is
// planar and lies on or in front of every other surface's plane (the faces
// of a convex enclosure, or any part of them), or, with curved pieces,
// every piece lies in every other piece's front body (a closed cylinder or
// cone with its end disks, the inside of a sphere). Then a segment between
// two front-facing points never crosses a third surface.
bool nothing_can_block(const Scene& scene);

}  // namespace vfs
