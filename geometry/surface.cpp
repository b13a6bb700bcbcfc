// Surface: the whole area is the sum over its pieces.
#include "geometry/surface.h"

namespace vfs {

double Surface::area() const {
  double a = 0;
  for (const auto& p : pieces) a += p->area();
  return a;
}

}  // namespace vfs
