#pragma once
// The edge integrals of the contour inner integral (contour_view.h),
//   ∫ m·(R × dR)/|R|²,  R = x − p,
// in closed form where an edge is a straight segment or an arc of a circle:
// every edge of a disk, annulus or sector patch (radial segments, arcs at
// constant ρ) and of a cylinder or cone patch (generators, arcs at constant
// height). Touching pairs put p next to such an edge, where the adaptive
// rule needs hundreds of evaluations per point; these cost a few.
#include <cstdint>

#include "geometry/shape.h"

namespace vfs {

// A straight segment a → b. False (nothing written) when p lies on it.
bool segment_term(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& m, double& out);

// The arc c + ρ (cos φ e1 + sin φ e2) (e1, e2 orthonormal) from φ = f_from
// to f_to, either way round. False when p lies on its circle.
bool arc_term(const Vec3& c, const Vec3& e1, const Vec3& e2, double rho, double f_from, double f_to,
              const Vec3& p, const Vec3& m, double& out, int64_t& evaluations);

// Whether the edges of `shape`'s parameter boxes are segments along u and
// arcs along v (a disk or a cone frustum, cylinders included).
bool has_line_arc_edges(const Shape& shape);

// For such a shape: the integral along the parameter segment from (u0, v0)
// to (u0 + du, v0 + dv), du = 0 or dv = 0. Returns false (nothing written)
// where the closed form is not safe: p on the edge's circle.
bool line_arc_edge(const Shape& shape, double u0, double v0, double du, double dv, const Vec3& p,
                   const Vec3& m, double& out, int64_t& evaluations);

}  // namespace vfs
