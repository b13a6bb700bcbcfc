#pragma once
// How much of a tensor Gauss sum's unresolved part lies along u and along
// v: the last two Legendre coefficients of the integrand along each
// direction (on every line of nodes, weighted by the other direction's
// weights). `g` holds the order × order terms (u fastest) with the Gauss
// weights folded in, as sample_box makes them.
// Used to choose which direction to halve an outer cell in.
#include <vector>

namespace vfs {

struct Unresolved {
  double u = 0, v = 0;
};

Unresolved unresolved_parts(const std::vector<double>& g, int order);

}  // namespace vfs
