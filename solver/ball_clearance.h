#pragma once
// How close a region's carrier surface — its plane, sphere, or infinite
// cylinder or cone — comes to a ball, from the two surfaces' geometry rather
// than bounding boxes (a patch of one sphere touching another has a box that
// overlaps the other ball, though every point of it is outside).
#include "geometry/convex_body.h"
#include "solver/region.h"

namespace vfs {

struct BallClearance {
  bool known = false;  // the carrier has a closed-form distance to the ball
  // A lower bound of the distance from every point of the region to the
  // ball's surface (negative: the carrier cuts into the open ball).
  double gap = 0;
  // The carrier's point nearest the ball's centre (the foot of a sphere
  // resting on a plane, the contact point of two touching spheres).
  Vec3 foot = Vec3::Zero();
};

BallClearance ball_clearance(const Region& r, const ConvexBody& ball);

}  // namespace vfs
