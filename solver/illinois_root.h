#pragma once
// The root of a function in a bracket by the Illinois variant of regula
// falsi: superlinear where plain regula falsi stalls at one fixed end.
#include <cmath>

namespace vfs {

// The root of `f` in [a, b] (a < b), given fa = f(a) and fb = f(b) of
// opposite signs, to rounding.
template <class F>
double illinois_root(const F& f, double a, double b, double fa, double fb) {
  int side = 0;
  for (int it = 0; it < 100 && b - a > 1e-15 * (std::abs(a) + std::abs(b) + 1e-300); ++it) {
    const double t = fa == fb ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa), ft = f(t);
    if (ft == 0) return t;
    if ((ft > 0) == (fa > 0)) {
      a = t, fa = ft;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = t, fb = ft;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace vfs
