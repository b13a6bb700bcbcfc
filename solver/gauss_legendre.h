#pragma once
// Gauss–Legendre rules of any order on [0, 1], computed (Newton on the
// Legendre recurrence) and cached; safe to call from many threads.
#include <vector>

namespace vfs {

struct GaussRule {
  std::vector<double> x;  // nodes in (0, 1), increasing
  std::vector<double> w;  // weights, summing to 1
};

constexpr int kMaxGaussOrder = 256;

// Rule with n points, 1 <= n <= kMaxGaussOrder.
const GaussRule& gauss_legendre(int n);

}  // namespace vfs
