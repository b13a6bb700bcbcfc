#include "solver/unresolved_parts.h"

#include <cmath>

#include "solver/gauss_legendre.h"

namespace vfs {

Unresolved unresolved_parts(const std::vector<double>& g, int order) {
  const GaussRule& r = gauss_legendre(order);
  // P_m(2x − 1) at the nodes for m = order − 2, order − 1 (recurrence).
  std::vector<double> p1(order), p2(order);
  for (int a = 0; a < order; ++a) {
    const double t = 2 * r.x[a] - 1;
    double pm = 1, p = t;  // P_0, P_1
    for (int m = 1; m < order - 1; ++m) {
      const double next = ((2 * m + 1) * t * p - m * pm) / (m + 1);
      pm = p, p = next;
    }
    p2[a] = order >= 2 ? pm : 1, p1[a] = p;  // P_{order−2}, P_{order−1}
  }
  const double k1 = 2 * order - 1, k2 = 2 * order - 3;
  Unresolved out;
  for (int line = 0; line < order; ++line) {
    double cu1 = 0, cu2 = 0, cv1 = 0, cv2 = 0;
    for (int a = 0; a < order; ++a) {
      // Term (a, line) along u and (line, a) along v, weights removed except
      // the one of the direction being expanded.
      const double fu = g[line * order + a] / r.w[line];
      const double fv = g[a * order + line] / r.w[line];
      cu1 += p1[a] * fu, cu2 += p2[a] * fu;
      cv1 += p1[a] * fv, cv2 += p2[a] * fv;
    }
    out.u += r.w[line] * (k1 * std::abs(cu1) + k2 * std::abs(cu2));
    out.v += r.w[line] * (k1 * std::abs(cv1) + k2 * std::abs(cv2));
  }
  return out;
}

}  // namespace vfs
