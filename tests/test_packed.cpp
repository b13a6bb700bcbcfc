// The packed dense store (io/packed_rows.h, io/packed_view_factors.h,
// solver/packed_symmetric.h): rows, row sums, closure scaling, residuals
// and the written file, each against a straightforward dense computation
// written here (a full mirrored matrix, loops in index order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "io/packed_view_factors.h"
#include "io/result.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/enclosure.h"
#include "solver/packed_symmetric.h"
#include "bench/closed_forms.h"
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

// Σ_j over the whole row, against the sum over the mirrored matrix, and the
// same bits for any thread count (n spans several row blocks).
TEST(PackedRows, RowSumsAreTheWholeRowsForAnyThreadCount) {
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
  omp_set_num_threads(1);
  const std::vector<double> s1 = row_sums(x.packed), f1 = row_sums(F);
  for (int64_t i = 0; i < n; ++i) {
    EXPECT_NEAR(s1[size_t(i)], s_ref[size_t(i)], 1e-13 * std::abs(s_ref[size_t(i)])) << i;
    EXPECT_NEAR(f1[size_t(i)], f_ref[size_t(i)], 1e-13 * std::abs(f_ref[size_t(i)])) << i;
  }
  for (int t : {2, 3}) {
    omp_set_num_threads(t);
    EXPECT_EQ(row_sums(x.packed), s1) << t << " threads";
    EXPECT_EQ(row_sums(F), f1) << t << " threads";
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

// A result of one surface over x's patches, without its view factors.
ViewFactorResult one_surface_result(const Symmetric& x) {
  const int64_t n = int64_t(x.area.size());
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
  return r;
}

class PackedResult : public testing::ScratchDir {};

// A packed result written and read back is the matrix of its F_ij, in each
// of the writer's layouts (contiguous, raw 4 KiB-aligned, chunked).
TEST_F(PackedResult, WritesTheMirroredMatrixInEveryLayout) {
  for (int64_t n : {20, 150, 300}) {
    const Symmetric x = random_symmetric(n, unsigned(n));
    ViewFactorResult r = one_surface_result(x);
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

// The writer refuses a packed result with a NaN or ±∞ F_ij, naming the
// first one in row-major order (F_ji of a stored S_ij counts too), and
// leaves no file behind; every finite one is written.
TEST_F(PackedResult, RefusesANonFiniteEntryNamingTheFirst) {
  const int64_t n = 150;
  for (const double bad : {double(NAN), double(INFINITY), -double(INFINITY)}) {
    Symmetric x = random_symmetric(n, 7);
    const int64_t i = 40, j = 97;  // stored at (i, j); F_ji = F(97, 40) is bad too
    x.packed.upper[size_t(packed_base(n, i) + j)] = bad;
    ViewFactorResult r = one_surface_result(x);
    r.view_factors_packed = PackedViewFactors(n, x.packed.upper, x.d, x.area);
    const std::string file = path("bad.h5");
    try {
      write_result(file, r);
      ADD_FAILURE() << bad << ": written";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("/view_factors[40, 97]"), std::string::npos) << m;
      EXPECT_NE(m.find("NaN or infinite"), std::string::npos) << m;
    }
    EXPECT_FALSE(std::filesystem::exists(file));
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

// Float storage (solver/packed_symmetric.h): at the tolerance floor and
// above, dense runs of the adaptive method with sane areas; otherwise double.
TEST(PackedSingle, TheRuleIsTheToleranceFloorTheMethodAndTheAreas) {
  SolverSettings s;
  const std::vector<double> unit(10, 1.0);
  s.tolerance = 1e-6;
  EXPECT_TRUE(dense_single_precision(s, unit));
  s.tolerance = 0x1p-20;
  EXPECT_TRUE(dense_single_precision(s, unit));
  s.tolerance = std::nextafter(0x1p-20, 0.0);
  EXPECT_FALSE(dense_single_precision(s, unit));
  s.tolerance = 1e-8;
  EXPECT_FALSE(dense_single_precision(s, unit));
  s.tolerance = 1e-4;
  EXPECT_TRUE(dense_single_precision(s, unit));
  EXPECT_FALSE(dense_single_precision(s, {1.0, 0x1p-61}));
  EXPECT_FALSE(dense_single_precision(s, {1.0, 0x1p61}));
  s.order = 4;  // the fixed-order seed method: no estimates to carry the rounding
  EXPECT_FALSE(dense_single_precision(s, unit));
}

std::string cube_scene_at(int patches, const char* tolerance) {
  return std::string("solver: {tolerance: ") + tolerance + "}\nsurfaces:" +
         testing::inward_cube_faces(", patches: [" + std::to_string(patches) + ", " +
                                    std::to_string(patches) + "]");
}

double exact_cube_factor(const ViewFactorResult& r, int64_t i, int64_t j, double h) {
  return bench::cube_patch_factor(&r.patch_centroid(i, 0), &r.patch_normal(i, 0), &r.patch_centroid(j, 0),
                                  &r.patch_normal(j, 0), h);
}

// The cube with 8 × 8 patches on its floor and lid (side 1/8) and whole
// walls: at 1e-6 S is held in float32, and still every estimate covers
// |F − exact| (floor and lid pairs, exact by the rectangle closed forms),
// every estimate includes the storage rounding, reciprocity and closure
// hold to round-off (S symmetric, closure on the stored values), and the
// result is the same on 1 and 2 threads.
TEST(PackedSingle, AFloatStoreKeepsEstimatesReciprocityAndClosure) {
  const Scene scene = parse_scene(cube_scene_at(8, "1.0e-6"), "cube.yaml");
  ComputeOptions one, two;
  one.solver = two.solver = scene.solver;
  one.threads = 1, two.threads = 2;
  const ViewFactorResult r = compute_view_factors(scene, one);
  const ViewFactorResult q = compute_view_factors(scene, two);
  EXPECT_EQ(r.exchange_precision_bits, 32);
  const int64_t n = int64_t(r.patch_area.size());
  ASSERT_EQ(r.view_factors.rows(), n);
  ASSERT_EQ(r.error_estimates.rows(), n);
  EXPECT_TRUE(q.view_factors == r.view_factors);
  EXPECT_TRUE(q.error_estimates == r.error_estimates);
  EXPECT_LE(r.max_reciprocity_error, 1e-14);
  EXPECT_LE(r.max_closure_error, 1e-13);
  // Floor and lid patches: the first 2 × 64 rows and columns.
  const int64_t grid = 2 * 64;
  double worst = 0, worst_ratio = 0;
  for (int64_t i = 0; i < grid; ++i)
    for (int64_t j = 0; j < grid; ++j) {
      const double f = r.view_factors(i, j), e = r.error_estimates(i, j);
      if (f != 0) {
        ASSERT_GE(e, 0x1p-24 * f) << i << ", " << j;  // the rounding is in it
      }
      if (r.patch_surface[size_t(i)] == r.patch_surface[size_t(j)]) continue;  // coplanar: 0
      const double err = std::abs(f - exact_cube_factor(r, i, j, 1.0 / 8));
      ASSERT_LE(err, e) << i << ", " << j;
      worst = std::max(worst, err);
      worst_ratio = std::max(worst_ratio, err / e);
    }
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(r.error_estimates.maxCoeff(), r.max_error_estimate);
  EXPECT_LT(worst_ratio, 1.0);
}

// Below the floor the store is double, at the floor float; both hold
// reciprocity and closure to round-off.
TEST(PackedSingle, BelowTheFloorTheStoreIsDouble) {
  for (const char* tol : {"1.0e-8", "1.0e-6"}) {
    const Scene scene = parse_scene(cube_scene_at(4, tol), "cube.yaml");
    ComputeOptions options;
    options.solver = scene.solver;
    const ViewFactorResult r = compute_view_factors(scene, options);
    EXPECT_EQ(r.exchange_precision_bits, std::string(tol) == "1.0e-8" ? 64 : 32) << tol;
    EXPECT_LE(r.max_reciprocity_error, 1e-14) << tol;
    EXPECT_LE(r.max_closure_error, 1e-13) << tol;
  }
}

// A packed F over a float S is formed in double from the stored values,
// and is written float64 as such (the same F as the matrix of those values),
// with the precision recorded as an attribute.
TEST_F(PackedResult, AFloatPackedResultWritesItsValuesAsDoubles) {
  const int64_t n = 150;
  const Symmetric x = random_symmetric(n, 7);
  std::shared_ptr<float[]> single(new float[size_t(packed_size(n))]);
  for (int64_t k = 0; k < packed_size(n); ++k) single[k] = float(x.packed.upper[k]);
  ViewFactorResult r = one_surface_result(x);
  r.view_factors_packed = PackedViewFactors(n, std::shared_ptr<const float[]>(single), x.d, x.area);
  r.exchange_precision_bits = 32;
  EXPECT_TRUE(r.view_factors_packed.single_precision());
  write_result(path("single.h5"), r);
  const ViewFactorResult back = read_result(path("single.h5"));
  EXPECT_EQ(back.exchange_precision_bits, 32);
  ASSERT_EQ(back.view_factors.rows(), n);
  const auto sums = row_sums(r.view_factors_packed);
  for (int64_t i = 0; i < n; ++i) {
    double s = 0;
    for (int64_t j = 0; j < n; ++j) {
      const int64_t k = i <= j ? packed_base(n, i) + j : packed_base(n, j) + i;
      const double v = double(single[k]);
      const double ref = v == 0 ? 0.0 : v * (x.d[size_t(i)] * x.d[size_t(j)]) / x.area[size_t(i)];
      ASSERT_NEAR(back.view_factors(i, j), ref, 1e-15 * std::abs(ref)) << i << ", " << j;
      ASSERT_EQ(back.view_factors(i, j), r.F(i, j));
      s += r.F(i, j);
    }
    EXPECT_NEAR(sums[size_t(i)], s, 1e-14 * std::abs(s)) << i;
  }
}

}  // namespace
}  // namespace vfs
