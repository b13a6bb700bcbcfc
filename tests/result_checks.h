#pragma once
// Checks on a computed result shared by the accuracy tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "io/result.h"

namespace vfs::testing {

// Surface factor s → t within tol of `exact`, the area-weighted estimate
// not below the actual error.
inline void expect_surface(const ViewFactorResult& r, int s, int t, long double exact, double tol) {
  const double err = std::abs(r.surface_view_factors(s, t) - double(exact));
  EXPECT_LE(err, tol) << s << " -> " << t << ": " << r.surface_view_factors(s, t) << " exact "
                      << double(exact);
  double est = 0, area = 0;
  for (int64_t i = r.first_patch[s]; i < r.first_patch[s] + r.patch_count[s]; ++i) {
    area += r.patch_area[i];
    for (int64_t j = r.first_patch[t]; j < r.first_patch[t] + r.patch_count[t]; ++j)
      est += r.patch_area[i] * r.error_estimates(i, j);
  }
  EXPECT_GE(est / area, err) << s << " -> " << t << ": estimate below the actual error";
}

}  // namespace vfs::testing
