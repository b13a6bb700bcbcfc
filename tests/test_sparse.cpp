// Sparse storage and --drop against independent references: the closed
// cube's exact face-to-face factors (Howell C-11, C-14), the SPEC §3 CSR
// layout on disk, and the guarantees of dropping (reciprocity, closure,
// nothing below the threshold left).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"

namespace vfs {
namespace {

constexpr double kOpposite = 0.19982489569838738;
constexpr double kAdjacent = 0.20004377607540315;

std::string closed_cube(int patches, const char* extra = "") {
  struct Face { const char *name, *origin, *u, *v; };
  const Face faces[] = {{"floor", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"lid", "[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"wall_x0", "[0, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"wall_x1", "[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"wall_y0", "[0, 0, 0]", "[0, 0, 1]", "[1, 0, 0]"},
                        {"wall_y1", "[0, 1, 0]", "[1, 0, 0]", "[0, 0, 1]"}};
  std::string s = fmt::format("solver:\n  tolerance: 1.0e-6\n  enclosure: true\n{}surfaces:\n", extra);
  for (const Face& f : faces)
    s += fmt::format("  - name: {}\n    type: rectangle\n    origin: {}\n    u: {}\n    v: {}\n"
                     "    patches: [{}, {}]\n", f.name, f.origin, f.u, f.v, patches, patches);
  return s;
}

ViewFactorResult run(const std::string& text) {
  const Scene scene = parse_scene(text, "cube.yaml");
  ComputeOptions opt;
  opt.solver = scene.solver;
  return compute_view_factors(scene, opt);
}

TEST(SparseStorage, CubeFaceFactorsAreExactAndTheLayoutIsCsr) {
  const ViewFactorResult r = run(closed_cube(3, "  storage: sparse\n"));
  ASSERT_TRUE(r.sparse);
  EXPECT_EQ(r.view_factors.size(), 0);  // never dense
  const int64_t n = 6 * 9;
  ASSERT_EQ(r.view_factors_sparse.rows(), n);
  // Same-face pairs cannot see each other and are not stored.
  EXPECT_EQ(r.view_factors_sparse.nonZeros(), n * (n - 9));
  EXPECT_NEAR(r.surface_view_factors(0, 1), kOpposite, 1e-6);
  EXPECT_NEAR(r.surface_view_factors(0, 2), kAdjacent, 1e-6);
  EXPECT_LE(r.max_closure_error, 1e-12);

  const std::string path = ::testing::TempDir() + "sparse_cube.h5";
  write_result(path, r);
  const ViewFactorResult back = read_result(path);
  ASSERT_EQ(back.view_factors.rows(), n);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j) {
      EXPECT_EQ(back.view_factors(i, j), r.view_factors_sparse.coeff(i, j));
      EXPECT_EQ(back.error_estimates(i, j), r.error_estimates_sparse.coeff(i, j));
    }
  EXPECT_EQ(back.max_closure_error, r.max_closure_error);
}

// The cube at `tolerance` (closed_cube's 1e-6 replaced).
std::string closed_cube_at(int patches, const char* tolerance, const char* extra = "") {
  std::string s = closed_cube(patches, extra);
  const std::string from = "tolerance: 1.0e-6";
  s.replace(s.find(from), from.size(), std::string("tolerance: ") + tolerance);
  return s;
}

// Below the float floor (solver/packed_symmetric.h) dense holds S in double:
// the same factors as sparse to round-off.
TEST(SparseStorage, SameFactorsAsDense) {
  const ViewFactorResult d = run(closed_cube_at(2, "1.0e-8"));
  const ViewFactorResult s = run(closed_cube_at(2, "1.0e-8", "  storage: sparse\n"));
  EXPECT_EQ(d.exchange_precision_bits, 64);
  ASSERT_EQ(d.view_factors.rows(), s.view_factors_sparse.rows());
  for (int64_t i = 0; i < d.view_factors.rows(); ++i)
    for (int64_t j = 0; j < d.view_factors.cols(); ++j)
      // Closure scaling sums in a different order (Eigen's dense product).
      EXPECT_NEAR(d.view_factors(i, j), s.view_factors_sparse.coeff(i, j), 1e-15);
}

// At 1e-6 dense holds S in float32 (sparse never does): the two differ by
// the storage rounding, 2^-24 of F_ij, and what closure does with it (a few
// times that), which the dense estimate includes.
TEST(SparseStorage, DenseInFloatDiffersFromSparseByItsRounding) {
  const ViewFactorResult d = run(closed_cube(2));
  const ViewFactorResult s = run(closed_cube(2, "  storage: sparse\n"));
  EXPECT_EQ(d.exchange_precision_bits, 32);
  EXPECT_EQ(s.exchange_precision_bits, 64);
  ASSERT_EQ(d.view_factors.rows(), s.view_factors_sparse.rows());
  for (int64_t i = 0; i < d.view_factors.rows(); ++i)
    for (int64_t j = 0; j < d.view_factors.cols(); ++j) {
      const double f = d.view_factors(i, j), diff = std::abs(f - s.view_factors_sparse.coeff(i, j));
      EXPECT_LE(diff, 4 * 0x1p-24 * f + 1e-15) << i << ", " << j;
      EXPECT_LE(diff, d.error_estimates(i, j)) << i << ", " << j;
    }
}

// Dropping keeps reciprocity and (with closure enforcement) closure, leaves
// no factor below the threshold, and counts what it removed.
TEST(SparseStorage, DropKeepsReciprocityAndClosure) {
  const double X = 2e-3;
  const ViewFactorResult r = run(closed_cube(4, fmt::format("  storage: sparse\n  drop: {}\n", X).c_str()));
  const SparseRowMatrix& F = r.view_factors_sparse;
  EXPECT_GT(r.dropped_entries, 0);
  EXPECT_LT(r.dropped_max, X);
  EXPECT_EQ(r.dropped_entries + F.nonZeros(), 96 * 80);
  for (int64_t i = 0; i < F.rows(); ++i) {
    double row = 0;
    for (SparseRowMatrix::InnerIterator it(F, i); it; ++it) {
      const int64_t j = it.col();
      row += it.value();
      EXPECT_NEAR(r.patch_area[i] * it.value(), r.patch_area[j] * F.coeff(j, i), 1e-17);
      // Scaling may move a kept factor a little, never back below X / 2.
      EXPECT_GT(it.value(), X / 2);
    }
    EXPECT_NEAR(row, 1.0, 1e-12);
  }
  // Whole-face factors move by about what was dropped, no more.
  EXPECT_NEAR(r.surface_view_factors(0, 1), kOpposite, 5e-3);
}

}  // namespace
}  // namespace vfs
