// Raw dataset bytes written into an existing file (io/raw_dataset_write.h).
#include "io/raw_dataset_write.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/scratch_dir.h"

namespace {

class RawDatasetWrite : public vfs::testing::ScratchDir {};

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Byte k of a dataset tagged `tag`: a pattern that shows shifted or lost blocks.
char pattern(uint64_t k, int tag) { return char((k * 131 + k / 4096 + uint64_t(tag)) % 251); }

vfs::RawDataset patterned(const char* name, uint64_t offset, uint64_t size, int tag) {
  return {name, offset, size, [tag](uint64_t first, size_t n, char* out) {
            for (size_t k = 0; k < n; ++k) out[k] = pattern(first + k, tag);
          }};
}

// Several 8 MiB blocks with an unaligned tail at an aligned offset (O_DIRECT
// where the file system allows it), one dataset at an unaligned offset
// (ordinary writes); the bytes between and after them stay as they were.
TEST_F(RawDatasetWrite, BlocksLandAtTheirOffsetsAndNothingElseChanges) {
  const uint64_t a_at = 4096, a_size = (uint64_t(17) << 20) + 123;
  const uint64_t b_at = a_at + a_size + 1000, b_size = 70001;
  const uint64_t file_size = b_at + b_size + 5000;
  {
    std::ofstream out(path("f.bin"), std::ios::binary);
    out << std::string(file_size, '\xab');
  }
  vfs::write_raw_datasets(path("f.bin"), {patterned("/a", a_at, a_size, 1), patterned("/b", b_at, b_size, 2)});
  const std::string got = slurp(path("f.bin"));
  ASSERT_EQ(got.size(), file_size);
  for (uint64_t k = 0; k < file_size; ++k) {
    char want = '\xab';
    if (k >= a_at && k < a_at + a_size) want = pattern(k - a_at, 1);
    if (k >= b_at && k < b_at + b_size) want = pattern(k - b_at, 2);
    ASSERT_EQ(got[k], want) << "byte " << k;
  }
}

TEST_F(RawDatasetWrite, AFailingSourceIsReportedByName) {
  {
    std::ofstream out(path("f.bin"), std::ios::binary);
    out << std::string(1 << 16, '\0');
  }
  vfs::RawDataset bad{"/view_factors", 0, 1 << 16, [](uint64_t, size_t, char*) {
                        throw std::runtime_error("no rows");
                      }};
  try {
    vfs::write_raw_datasets(path("f.bin"), {bad});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'/view_factors': no rows"), std::string::npos) << e.what();
  }
}

// Blocks that start and end inside rows (as 4 MiB blocks do on large
// estimates) get every entry once, as the float32 at or above it.
TEST(RawFloat32Rows, BlocksSplitInsideRowsGetEveryEntryOnce) {
  constexpr uint64_t rows = 7, cols = 13;
  auto value = [](int64_t i, uint64_t j) { return 1e-9 * double(i) + 1.000001e-13 * double(j); };
  const vfs::RowBlockFill fill = [&](int64_t i0, int64_t i1, double* out) {
    for (int64_t i = i0; i < i1; ++i)
      for (uint64_t j = 0; j < cols; ++j) *out++ = value(i, j);
  };
  const vfs::RawBytes bytes = vfs::float32_bytes_of_rows(cols, fill);
  std::vector<float> whole(rows * cols, -1.0f);
  for (uint64_t first = 0, step = 5 * sizeof(float); first < rows * cols * sizeof(float); first += step)
    bytes(first, std::min<uint64_t>(step, rows * cols * sizeof(float) - first),
          reinterpret_cast<char*>(whole.data()) + first);
  for (uint64_t i = 0; i < rows; ++i)
    for (uint64_t j = 0; j < cols; ++j) {
      const double v = value(int64_t(i), j);
      const float f = whole[i * cols + j];
      ASSERT_GE(double(f), v) << i << ", " << j;
      ASSERT_LT(double(std::nextafter(f, -HUGE_VALF)), v) << i << ", " << j;  // the smallest such
    }
}

// The same for float64 rows: the bytes are the doubles themselves.
TEST(RawFloat64Rows, BlocksSplitInsideRowsGetEveryEntryOnce) {
  constexpr uint64_t rows = 9, cols = 11;
  auto value = [](int64_t i, uint64_t j) { return 0.1 * double(i) + 1e-7 * double(j) + 1e-17; };
  int calls = 0;
  const vfs::RowBlockFill fill = [&](int64_t i0, int64_t i1, double* out) {
    ++calls;
    for (int64_t i = i0; i < i1; ++i)
      for (uint64_t j = 0; j < cols; ++j) *out++ = value(i, j);
  };
  const vfs::RawBytes bytes = vfs::float64_bytes_of_rows(cols, fill);
  std::vector<double> whole(rows * cols, -1.0);
  const uint64_t total = rows * cols * sizeof(double), step = 17 * sizeof(double);
  for (uint64_t first = 0; first < total; first += step)
    bytes(first, std::min(step, total - first), reinterpret_cast<char*>(whole.data()) + first);
  EXPECT_EQ(calls, int((total + step - 1) / step));  // one block of rows per call
  for (uint64_t i = 0; i < rows; ++i)
    for (uint64_t j = 0; j < cols; ++j) ASSERT_EQ(whole[i * cols + j], value(int64_t(i), j));
}

// An estimate is an upper bound: stored in float32 it rounds up, never
// to nearest (0.1 and 1 + 2⁻³⁰ would go down), beyond FLT_MAX to +∞.
TEST(RawFloat32Rows, EstimatesRoundUp) {
  EXPECT_EQ(vfs::float_at_or_above(1e300), HUGE_VALF);
  EXPECT_EQ(vfs::float_at_or_above(double(FLT_MAX) * (1 + 1e-12)), HUGE_VALF);  // a cast gives FLT_MAX
  EXPECT_EQ(vfs::float_at_or_above(-1e300), -FLT_MAX);
  EXPECT_EQ(vfs::float_at_or_above(0.1), 0.1f);  // 0.1f is above 0.1
  EXPECT_EQ(vfs::float_at_or_above(1 + 0x1p-30), 1.0f + 0x1p-23f);
  EXPECT_EQ(vfs::float_at_or_above(1.0), 1.0f);
  EXPECT_EQ(vfs::float_at_or_above(0.0), 0.0f);
  EXPECT_EQ(vfs::float_at_or_above(1e-320), std::numeric_limits<float>::denorm_min());
  EXPECT_TRUE(std::isnan(vfs::float_at_or_above(NAN)));
}

TEST_F(RawDatasetWrite, AMissingFileIsAnError) {
  EXPECT_THROW(vfs::write_raw_datasets(path("none.bin"), {patterned("/a", 0, 10, 1)}), std::runtime_error);
}

}  // namespace
