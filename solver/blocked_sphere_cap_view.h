#pragma once
// The exact inner integral for a target on the inside of a sphere (centre C,
// radius R) hidden by a whole ball concentric with it (radius r < R), seen
// from a point p on that sphere facing its inside (the outer sphere's
// self-view in concentric spheres). The chord p → x meets the ball iff its
// midpoint, at R cos(γ/2) from C (γ the angle p̂, x̂), is within r: the
// hidden set is the cap x̂·ĉ ≥ 1 − 2 r²/R² about ĉ = −p̂. Inside a sphere
// the kernel is constant, cos θ_p cos θ_x / (π s²) = 1 / (4π R²), so the
// hidden view is |m| Ω(cap ∩ box) / (4π), Ω the solid angle of the target's
// (θ, φ) box inside the cap: ∫ sin θ L(θ) dθ with L the φ-measure of each
// latitude inside the cap, in closed form between the θ where a latitude
// touches the cap or the cap's circle crosses a box meridian (there L is
// α + β w(θ), and ∫ sin θ w is half a lens of two caps); Gauss through
// s(t) = 3t² − 2t³ only if a piece's branches differ inside. No ray.
#include <cstdint>

#include "solver/region.h"

namespace vfs {

// The target's sphere frame: x(θ, φ) = c + R (sin θ cos φ e1 + sin θ sin φ e2 + cos θ a).
struct SphereTarget {
  Vec3 c, a, e1, e2;
  double R = 0;
};

// Whether q lies on the inside of a sphere concentric with the ball (centre
// `bc`, radius `br`) and larger than it, with the parametrisation above
// (certain: centres within 1e-12 of the size, checked at two points).
bool concentric_sphere_target(const Region& q, const Vec3& bc, double br, SphereTarget& t);

// |m| · F(p → part of q hidden by the ball), to about `tol` absolute; false
// (out untouched) unless p lies on the target's sphere (1e-9 R) with m along
// its inward normal (1e-9).
bool ball_hidden_view_on_sphere(const Vec3& p, const Vec3& m, const Region& q, const SphereTarget& t, double br,
                                double tol, int64_t& evaluations, double& out);

}  // namespace vfs
