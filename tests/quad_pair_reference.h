#pragma once
// A_a F_ab between two quads far apart, for the far-field rule's checks
// (tests/test_far_field.cpp, bench/far_rule_ratios.cpp): a Gauss–Legendre
// product of `order` points per direction on each, in long double, from the
// corners alone (bilinear from corner 0 along 0→1 and 0→3, front by the
// right-hand rule, as SPEC's quad). −1 when some point pair does not face
// (then the pair is no far pair and the integrand not smooth). None of the
// solver's code.
#include <array>
#include <numbers>
#include <vector>

#include "tests/hard_pair_references.h"

namespace vfs::reference {

using QuadCorners = std::array<std::array<double, 3>, 4>;

inline LD quad_pair_exchange(const QuadCorners& a, const QuadCorners& b, int order) {
  std::vector<LD> x, w;
  gauss_legendre(order, x, w);
  struct Pt { LD x[3], n[3]; };
  auto points = [&](const QuadCorners& q) {
    std::vector<Pt> out;
    for (size_t i = 0; i < x.size(); ++i)
      for (size_t j = 0; j < x.size(); ++j) {
        const LD s = x[i], t = x[j];
        Pt p;
        LD xs[3], xt[3];
        for (int k = 0; k < 3; ++k) {
          p.x[k] = (1 - s) * (1 - t) * q[0][k] + s * (1 - t) * q[1][k] + s * t * q[2][k] + (1 - s) * t * q[3][k];
          xs[k] = (1 - t) * (q[1][k] - q[0][k]) + t * (q[2][k] - q[3][k]);
          xt[k] = (1 - s) * (q[3][k] - q[0][k]) + s * (q[2][k] - q[1][k]);
        }
        const LD wt = w[i] * w[j];
        p.n[0] = wt * (xs[1] * xt[2] - xs[2] * xt[1]);
        p.n[1] = wt * (xs[2] * xt[0] - xs[0] * xt[2]);
        p.n[2] = wt * (xs[0] * xt[1] - xs[1] * xt[0]);
        out.push_back(p);
      }
    return out;
  };
  const std::vector<Pt> pa = points(a), pb = points(b);
  LD sum = 0;
  for (const Pt& u : pa)
    for (const Pt& v : pb) {
      const LD r[3] = {v.x[0] - u.x[0], v.x[1] - u.x[1], v.x[2] - u.x[2]};
      const LD r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      const LD ci = u.n[0] * r[0] + u.n[1] * r[1] + u.n[2] * r[2];
      const LD cj = -(v.n[0] * r[0] + v.n[1] * r[1] + v.n[2] * r[2]);
      if (!(ci > 0 && cj > 0)) return LD(-1);
      sum += ci * cj / (r2 * r2);
    }
  return sum / std::numbers::pi_v<LD>;
}

}  // namespace vfs::reference
