#pragma once
// Small helpers shared by the shape implementations. Internal: not part of
// the interface the solver or io see.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/frame.h"
#include "geometry/shape.h"

namespace vfs::detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// Slack added to analytic normal-cone half-angles. The extremal angle itself
// is exact; this only covers rounding in it and in the caller's normals.
constexpr double kAngleMargin = 1e-12;

// Bad input: plain-words reason, prefixed by the shape type.
[[noreturn]] inline void fail(const char* shape, const std::string& why) {
  throw std::invalid_argument(std::string(shape) + ": " + why);
}

inline bool finite(const Vec3& v) { return v.allFinite(); }
inline bool finite(double x) { return std::isfinite(x); }

// Axis-aligned box of a set of points on the surface.
class BoxBuilder {
 public:
  void add(const Vec3& p) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  // The extremes found analytically are exact up to rounding; `scale` is the
  // magnitude of the terms eval() sums (|centre| + size), so a few rounding
  // units of it cover any point eval() itself computes inside the region.
  Bounds finish(double scale) const {
    const double pad = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    return {lo_ - Vec3::Constant(pad), hi_ + Vec3::Constant(pad)};
  }

 private:
  Vec3 lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi_ = Vec3::Constant(-std::numeric_limits<double>::infinity());
};

// Angle between two nonzero vectors. acos of the dot product loses half the
// digits for small angles (error ~1e-8 at angle 0), which would make a tight
// normal cone too small; the half-chord form is accurate everywhere.
inline double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 ua = a.normalized(), ub = b.normalized();
  return 2.0 * std::atan2((ua - ub).norm(), (ua + ub).norm());
}

// Calls f(x) for every x = psi + m·π lying in [lo, hi]: where a sinusoid
// A cos(x − psi) reaches its extremes. Clamped so rounding cannot push a
// candidate outside the region.
template <class F>
void for_each_half_turn(double psi, double lo, double hi, F&& f) {
  const double m0 = std::ceil((lo - psi) / kPi), m1 = std::floor((hi - psi) / kPi);
  int guard = 0;
  for (double m = m0; m <= m1 && guard < 8; m += 1.0, ++guard)
    f(std::clamp(psi + m * kPi, lo, hi));
}

// Appends the angles in [lo, hi] where d · (cos φ e1 + sin φ e2) peaks.
inline void add_arc_peaks(const Frame& f, const Vec3& d, double lo, double hi, std::vector<double>& phis) {
  const double a = d.dot(f.e1), b = d.dot(f.e2);
  if (a != 0 || b != 0) for_each_half_turn(std::atan2(b, a), lo, hi, [&](double p) { phis.push_back(p); });
}

// The angles in [lo, hi] where some world coordinate of the circle
// cos φ e1 + sin φ e2 peaks, plus the ends: with them, the extremes of any
// coordinate over an arc are among finitely many evaluated points.
inline std::vector<double> arc_extreme_angles(const Frame& f, double lo, double hi) {
  std::vector<double> phis{lo, hi};
  for (int k = 0; k < 3; ++k) add_arc_peaks(f, Vec3::Unit(k), lo, hi, phis);
  return phis;
}

// The same for one direction d only, without allocating (extent() runs
// on every step of the pair recursion): f(φ) for the ends and the peaks.
template <class F>
void for_each_arc_extreme_along(const Frame& f, const Vec3& d, double lo, double hi, F&& fn) {
  fn(lo), fn(hi);
  const double a = d.dot(f.e1), b = d.dot(f.e2);
  if (a != 0 || b != 0) for_each_half_turn(std::atan2(b, a), lo, hi, fn);
}

// The range of d · x over points found analytically, padded like BoxBuilder.
class RangeBuilder {
 public:
  void add(double s) { lo_ = std::min(lo_, s), hi_ = std::max(hi_, s); }
  std::pair<double, double> finish(double scale) const {
    const double pad = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    return {lo_ - pad, hi_ + pad};
  }

 private:
  double lo_ = std::numeric_limits<double>::infinity();
  double hi_ = -std::numeric_limits<double>::infinity();
};

// A frame handed to a shape must be the right-handed orthonormal kind
// make_frame builds; a left-handed one would silently flip the front side.
inline void check_frame(const char* shape, const Frame& f) {
  const double tol = 1e-9;
  if (!finite(f.e1) || !finite(f.e2) || !finite(f.axis)) fail(shape, "frame is not finite");
  if (std::abs(f.e1.norm() - 1) > tol || std::abs(f.e2.norm() - 1) > tol ||
      std::abs(f.axis.norm() - 1) > tol || std::abs(f.e1.dot(f.e2)) > tol ||
      std::abs(f.e1.dot(f.axis)) > tol || std::abs(f.e2.dot(f.axis)) > tol ||
      f.e1.cross(f.e2).dot(f.axis) < 0)
    fail(shape, "frame is not right-handed orthonormal");
}

// a0 < a1 and a1 − a0 ≤ 2π (with slack for a degree→radian conversion of 360).
inline void check_angle_range(const char* shape, const char* what, double a0, double a1) {
  if (!finite(a0) || !finite(a1)) fail(shape, std::string(what) + " is not finite");
  if (!(a0 < a1)) fail(shape, std::string(what) + " must be increasing (a0 < a1)");
  if (a1 - a0 > kTwoPi * (1 + 1e-12)) fail(shape, std::string(what) + " spans more than a full turn");
}

}  // namespace vfs::detail
