#include "solver/visibility.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/patches.h"
#include "solver/region.h"

namespace vfs {
namespace {

struct Piece {
  int surface;
  Region region;
};

// Boxes around the pieces' hull points in a binary tree, to find the pieces
// that reach near or behind a plane without looking at every piece: on a
// closed convex mesh only a facet's neighbours do, so the all-pairs check
// costs about P log P instead of P².
class PieceTree {
 public:
  explicit PieceTree(const std::vector<Piece>& pieces) : pieces_(pieces) {
    order_.resize(pieces.size());
    for (size_t k = 0; k < order_.size(); ++k) order_[k] = int(k);
    if (!order_.empty()) build(0, int(order_.size()));
  }

  // Calls visit(k) for every piece k that may not pass: a hull point x at
  // n·(x − p0) ≤ limit (n a unit normal), except corner-hull pieces with
  // every corner at n·(x − p0) ≥ 0 (on the plane or in front: they pass, see
  // below). Returns false as soon as a visit does.
  // `whole_nodes`: whether a box's bound ≥ 0 may stand for its corners'
  // (the bound's round-off must stay below front_sees_whole's slack).
  template <class Visit>
  bool each_near_or_behind(const Vec3& n, const Vec3& p0, double limit, bool whole_nodes,
                           Visit&& visit) const {
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& node = nodes_[size_t(stack.back())];
      stack.pop_back();
      const Vec3 mid = 0.5 * (node.box.lo + node.box.hi), half = 0.5 * (node.box.hi - node.box.lo);
      const double low = n.dot(mid - p0) - n.cwiseAbs().dot(half);
      if (low > limit || (whole_nodes && low >= 0 && node.corner_hulls)) continue;  // wholly in front
      if (node.left < 0) {
        for (int i = node.first; i < node.first + node.count; ++i) {
          const Region& r = pieces_[size_t(order_[size_t(i)])].region;
          const double lo = lowest(r, n, p0);
          if (lo <= limit && !(lo >= 0 && r.shape->hull_is_corners()) && !visit(order_[size_t(i)]))
            return false;
        }
      } else {
        stack.push_back(node.left);
        stack.push_back(node.right);
      }
    }
    return true;
  }

  // The lowest n·(x − p0) over a region's hull points.
  static double lowest(const Region& r, const Vec3& n, const Vec3& p0) {
    double lo = 1e300;
    for (int k = 0; k < r.hull_size; ++k) lo = std::min(lo, n.dot(r.hull[size_t(k)] - p0));
    return lo;
  }

 private:
  struct Node {
    Bounds box;
    int first, count;
    bool corner_hulls;  // every piece's hull is its corners
    int left = -1, right = -1;
  };
  static constexpr int kLeafSize = 4;

  // Node for order_[first, first + count), split at the median of the
  // longest side; returns its index.
  int build(int first, int count) {
    Bounds box{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
    bool corner_hulls = true;
    for (int i = first; i < first + count; ++i) {
      const Region& r = pieces_[size_t(order_[size_t(i)])].region;
      corner_hulls = corner_hulls && r.shape->hull_is_corners();
      for (int k = 0; k < r.hull_size; ++k) {
        box.lo = box.lo.cwiseMin(r.hull[size_t(k)]);
        box.hi = box.hi.cwiseMax(r.hull[size_t(k)]);
      }
    }
    const int at = int(nodes_.size());
    nodes_.push_back({box, first, count, corner_hulls});
    if (count <= kLeafSize) return at;
    int axis = 0;
    (box.hi - box.lo).maxCoeff(&axis);
    const auto begin = order_.begin() + first, middle = begin + count / 2, end = begin + count;
    std::nth_element(begin, middle, end, [&](int a, int b) {
      return pieces_[size_t(a)].region.center[axis] < pieces_[size_t(b)].region.center[axis];
    });
    const int left = build(first, count / 2);
    const int right = build(first + count / 2, count - count / 2);
    nodes_[size_t(at)].left = left;
    nodes_[size_t(at)].right = right;
    return at;
  }

  const std::vector<Piece>& pieces_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace

bool nothing_can_block(const Scene& scene) {
  // With two surfaces there is no third for a pair between them; but a
  // surface that sees itself (the inside of a sphere around another) has
  // its self-pairs shadowed by the other one, and a blocker is a third.
  bool blockers = false, self_views = false;
  for (const Surface& s : scene.surfaces) {
    blockers = blockers || s.blocker;
    self_views = self_views || surface_sees_itself(s);
  }
  if (scene.surfaces.size() == 1 && !blockers) {
    // One surface alone: a chord of a sphere, cylinder or cone never crosses
    // it again, and a planar one sees nothing of itself.
    const Surface& s = scene.surfaces[0];
    const bool convex_solid = s.type == "sphere" || s.type == "cylinder" || s.type == "cone";
    if (!surface_sees_itself(s) || (convex_solid && s.pieces.size() == 1)) return true;
  }
  if (scene.surfaces.size() == 2 && !blockers && !self_views) return true;
  // Whole pieces rather than patches: as conclusive (a piece lies in one
  // plane, or on one convex body) and far fewer.
  std::vector<Piece> pieces;
  size_t piece_count = 0;
  for (const Surface& s : scene.surfaces) piece_count += s.pieces.size();
  pieces.reserve(piece_count);
  for (size_t k = 0; k < scene.surfaces.size(); ++k)
    for (size_t p = 0; p < scene.surfaces[k].pieces.size(); ++p) {
      const Shape& shape = *scene.surfaces[k].pieces[p];
      pieces.push_back({int(k), make_region(shape, scene.surfaces[k].normal_sign(int(p)), shape.domain())});
    }
  // Every surface on or in front of every tangent plane of every other one
  // (planar faces, or the inside of a cylinder, cone or sphere holding the
  // rest — front_sees_whole is certain): all of them lie on the boundary of
  // one convex body, and a segment between two points that face each other
  // runs through its interior, where no surface is.
  // Pieces of one surface too: one mesh or polygon set can hold a facet
  // between two others.
  //
  // For a planar piece, every piece whose hull points all lie clearly in
  // front of its plane passes (front_sees_whole is true for it: its side
  // test sees them all in front), so only the pieces near or behind the
  // plane are asked, found through the tree. "Clearly": beyond 1e-9 of the
  // scene's size, far above the side test's 1e-12 round-off allowance.
  // Pieces whose hull is their corners (rectangles, triangles, quads) with
  // every corner on or in front of the plane (≥ 0 exactly) pass too:
  // front_sees_whole then falls back to Shape::inside, which tests the same
  // corners against the same plane with a slack (shapes that override
  // inside() — disks, spheres, cones — have no corner hull). That keeps
  // the coplanar facets of a finely meshed box face out of the P² count.
  Bounds all{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
  for (const Piece& p : pieces)
    for (int k = 0; k < p.region.hull_size; ++k) {
      all.lo = all.lo.cwiseMin(p.region.hull[size_t(k)]);
      all.hi = all.hi.cwiseMax(p.region.hull[size_t(k)]);
    }
  const double clear = pieces.empty() ? 0.0 : 1e-9 * (all.hi - all.lo).norm();
  // A box bound's round-off is ~1e-15 of the coordinates' magnitude; the
  // corner test's slack 1e-9 of the facet's size.
  const double magnitude = pieces.empty() ? 0.0 : std::max(all.lo.cwiseAbs().maxCoeff(), all.hi.cwiseAbs().maxCoeff());
  const PieceTree tree(pieces);
  for (size_t a = 0; a < pieces.size(); ++a) {
    const Region& ra = pieces[a].region;
    auto sees = [&](int b) { return size_t(b) == a || front_sees_whole(ra, pieces[size_t(b)].region); };
    if (ra.planar) {
      const bool whole_nodes = ra.radius >= 1e-6 * magnitude;
      if (!tree.each_near_or_behind(ra.cone.axis.normalized(), ra.anchor, clear, whole_nodes, sees))
        return false;
    } else {
      for (size_t b = 0; b < pieces.size(); ++b)
        if (!sees(int(b))) return false;
    }
  }
  // Blockers would have to be planar and outside too, and then block nothing.
  return true;
}

}  // namespace vfs
