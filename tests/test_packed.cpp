// The packed dense store (io/packed_rows.h, io/packed_view_factors.h,
// solver/packed_symmetric.h): rows, row sums, closure scaling, residuals
// and the written file, each against a straightforward dense computation
// written here (a full mirrored matrix, loops in index order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <string>

#include "io/packed_view_factors.h"
#include "io/result.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/enclosure.h"
#include "solver/packed_symmetric.h"
#include "tests/inward_cube.h"
#include "tests/scratch_dir.h"

namespace vfs {
namespace {

// A symmetric non-negative S (a fifth of it zero), its packed copy, areas
// and a scaling d near 1.
struct Symmetric {
  RowMatrix S;
  PackedSymmetric packed;
  std::vector<double> area, d;
};

Symmetric random_symmetric(int64_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Symmetric x;
  x.S.resize(n, n);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = i; j < n; ++j) {
      const double v = u(rng);
      x.S(i, j) = x.S(j, i) = v < 0.2 ? 0.0 : v / double(n);
    }
  x.packed.n = n;
  x.packed.upper.reset(new double[size_t(n * (n + 1) / 2)]);
  int64_t k = 0;
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = i; j < n; ++j) x.packed.upper[k++] = x.S(i, j);
  for (int64_t i = 0; i < n; ++i) x.area.push_back(0.5 + u(rng)), x.d.push_back(1.0 + 1e-3 * (u(rng) - 0.5));
  return x;
}

// F_ij = d_i S_ij d_j / A_i from the full matrix.
double reference_f(const Symmetric& x, int64_t i, int64_t j) {
  return x.d[size_t(i)] * x.S(i, j) * x.d[size_t(j)] / x.area[size_t(i)];
}

TEST(PackedRows, EveryBlockOfRowsIsTheMirroredMatrix) {
  const int64_t n = 37;
  const Symmetric x = random_symmetric(n, 1);
  const PackedViewFactors F(n, x.packed.upper, x.d, x.area);
  for (auto [i0, i1] : {std::pair<int64_t, int64_t>{0, n}, {0, 1}, {5, 6}, {3, 17}, {36, 37}, {20, 37}}) {
    std::vector<double> rows(size_t((i1 - i0) * n), -1.0);
    F.rows(i0, i1, rows.data());
    for (int64_t i = i0; i < i1; ++i)
      for (int64_t j = 0; j < n; ++j) {
        const double ref = reference_f(x, i, j);
        ASSERT_NEAR(rows[size_t((i - i0) * n + j)], ref, 1e-15 * std::abs(ref)) << i << ", " << j;
        ASSERT_EQ(rows[size_t((i - i0) * n + j)], F(i, j));
      }
  }
  const RowMatrix dense = F.dense();
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j) ASSERT_EQ(dense(i, j), F(i, j));
}

// Σ_j over the whole row in increasing j, as over the mirrored matrix: the
// same bits, for any thread count (n spans several column strips).
TEST(PackedRows, RowSumsAddEachRowInColumnOrder) {
  const int64_t n = 601;
  const Symmetric x = random_symmetric(n, 2);
  const PackedViewFactors F(n, x.packed.upper, x.d, x.area);
  std::vector<double> s_ref(static_cast<size_t>(n)), f_ref(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    double s = 0.0, f = 0.0;
    for (int64_t j = 0; j < n; ++j) s += x.S(i, j), f += F(i, j);
    s_ref[size_t(i)] = s, f_ref[size_t(i)] = f;
  }
  const int threads = omp_get_max_threads();
  for (int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    EXPECT_EQ(row_sums(x.packed), s_ref) << t << " threads";
    EXPECT_EQ(row_sums(F), f_ref) << t << " threads";
  }
  omp_set_num_threads(threads);
}

// Closure scaling of the packed S finds the scaling the dense one applies:
// rows of F sum to 1, reciprocity holds, and F is the dense result.
TEST(PackedClosure, ClosesAsTheDenseScalingDoes) {
  const int64_t n = 300;
  Symmetric x = random_symmetric(n, 3);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int64_t i = 0; i < n; ++i) x.area[size_t(i)] = x.S.row(i).sum() * (1.0 + 1e-6 * u(rng));
  RowMatrix dense = x.S;
  std::vector<double> dense_sums;
  const ClosureScaling a = closure_view_factors(dense, x.area, row_sums(dense), dense_sums);
  std::vector<double> f_sums, d;
  const ClosureScaling b = closure_scaling(x.packed, x.area, row_sums(x.packed), f_sums, d);
  EXPECT_TRUE(a.converged);
  EXPECT_TRUE(b.converged);
  EXPECT_EQ(a.iterations, b.iterations);
  const PackedViewFactors F(n, x.packed.upper, d, x.area);
  for (int64_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int64_t j = 0; j < n; ++j) {
      sum += F(i, j);
      ASSERT_NEAR(F(i, j), dense(i, j), 1e-14 * dense(i, j));
      ASSERT_NEAR(x.area[size_t(i)] * F(i, j), x.area[size_t(j)] * F(j, i), 1e-16);
    }
    ASSERT_NEAR(sum, 1.0, 1e-13);
    // f_sums come from d_i (S d)_i / A_i, not from the stored entries: the
    // same to round-off of a 300-term sum.
    ASSERT_NEAR(f_sums[size_t(i)], sum, 1e-14);
  }
}

// Reciprocity and closure residuals of packed F are those of the same F as
// a matrix.
TEST(PackedResiduals, AreThoseOfTheMatrix) {
  const int64_t n = 130;
  const Symmetric x = random_symmetric(n, 5);
  const PackedViewFactors F(n, x.packed.upper, x.d, x.area);
  RowMatrix M(n, n);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j) M(i, j) = reference_f(x, i, j);
  const Residuals a = residuals(M, x.area), b = residuals(F, x.area, row_sums(F));
  EXPECT_NEAR(a.max_reciprocity, b.max_reciprocity, 1e-16);
  EXPECT_NEAR(a.max_closure, b.max_closure, 1e-14);
  EXPECT_EQ(a.worst_closure_row, b.worst_closure_row);
}

class PackedResult : public testing::ScratchDir {};

// A packed result written and read back is the matrix of its F_ij, in each
// of the writer's layouts (contiguous, raw 4 KiB-aligned, chunked).
TEST_F(PackedResult, WritesTheMirroredMatrixInEveryLayout) {
  for (int64_t n : {20, 150, 300}) {
    const Symmetric x = random_symmetric(n, unsigned(n));
    ViewFactorResult r;
    r.scene_text = "packed\n";
    r.surface_names = {"all"};
    r.surface_area = {1.0};
    r.first_patch = {0};
    r.patch_count = {n};
    r.patch_surface.assign(size_t(n), 0);
    r.patch_area = x.area;
    r.patch_centroid = RowMatrix::Zero(n, 3);
    r.patch_normal = RowMatrix::Zero(n, 3);
    r.surface_view_factors = RowMatrix::Zero(1, 1);
    r.view_factors_packed = PackedViewFactors(n, x.packed.upper, x.d, x.area);
    const std::string file = path("p" + std::to_string(n) + ".h5");
    write_result(file, r);
    const ViewFactorResult back = read_result(file);
    ASSERT_EQ(back.view_factors.rows(), n);
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < n; ++j) {
        const double ref = reference_f(x, i, j);
        ASSERT_NEAR(back.view_factors(i, j), ref, 1e-15 * std::abs(ref)) << n << ": " << i << ", " << j;
        ASSERT_EQ(back.view_factors(i, j), r.F(i, j));
      }
  }
}

std::string cube_scene(int patches) {
  return "solver: {tolerance: 1.0e-6}\nsurfaces:" +
         testing::inward_cube_faces(", patches: [" + std::to_string(patches) + ", " +
                                    std::to_string(patches) + "]");
}

// A run kept packed (as every `vfsolve run` is) holds no N × N matrix
// and has the very F, estimates, sums and residuals of the same run as
// matrices, for any thread count, and writes the same datasets.
TEST_F(PackedResult, ARunKeptPackedIsTheRunAsMatrices) {
  const Scene scene = parse_scene(cube_scene(12), "cube.yaml");  // 2 × 144 + 4 patches
  ComputeOptions as_matrix, packed1, packed2;
  packed1.matrix_up_to_bytes = packed2.matrix_up_to_bytes = 0;
  packed1.threads = 1, packed2.threads = 2;
  const ViewFactorResult m = compute_view_factors(scene, as_matrix);
  const ViewFactorResult p = compute_view_factors(scene, packed1);
  const ViewFactorResult q = compute_view_factors(scene, packed2);
  const int64_t n = int64_t(m.patch_area.size());
  ASSERT_EQ(m.view_factors.rows(), n);
  EXPECT_EQ(p.view_factors.size(), 0);
  ASSERT_EQ(p.view_factors_packed.size(), n);
  EXPECT_TRUE(p.dense_view_factors() == m.view_factors);
  EXPECT_TRUE(q.dense_view_factors() == m.view_factors);
  EXPECT_TRUE(p.error_estimates == m.error_estimates);  // a matrix up to 64 MiB either way
  EXPECT_TRUE(p.surface_view_factors == m.surface_view_factors);
  EXPECT_EQ(p.ambient_view_factors, m.ambient_view_factors);
  EXPECT_EQ(p.max_reciprocity_error, m.max_reciprocity_error);
  EXPECT_EQ(p.max_closure_error, m.max_closure_error);
  write_result(path("m.h5"), m);
  write_result(path("p.h5"), p);
  const ViewFactorResult a = read_result(path("m.h5")), b = read_result(path("p.h5"));
  EXPECT_TRUE(a.view_factors == b.view_factors);
  EXPECT_TRUE(a.view_factors == m.view_factors);
  EXPECT_TRUE(a.error_estimates == b.error_estimates);
}

}  // namespace
}  // namespace vfs
