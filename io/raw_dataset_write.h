#pragma once
// Writing the raw contents of large contiguous HDF5 datasets straight into
// the file, after HDF5 has created them (space allocated early, never
// filled) and closed the file.
//
// Why: through H5Dwrite the bytes go through the kernel's page cache, and
// on this kind of VM allocating and copying into fresh page-cache pages costs
// ~3 s of CPU per GB (docs/performance.md, "HDF5 write"). Here the bytes are
// staged in small aligned buffers and written with O_DIRECT from two
// threads, disjoint block ranges, falling back to ordinary writes where the
// file system refuses O_DIRECT. The caller still fsyncs the file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vfs {

using RawBytes = std::function<void(uint64_t first, size_t n, char* out)>;

struct RawDataset {
  std::string name;           // for error messages, e.g. "/view_factors"
  uint64_t file_offset = 0;   // from H5Dget_offset
  uint64_t size = 0;          // bytes
  // Puts bytes [first, first + n) of the dataset's file representation
  // into `out`. Called from several threads at once on disjoint ranges.
  RawBytes bytes;
};

// Rows i0 .. i1 − 1 of a matrix, as doubles, one after the other into out.
using RowBlockFill = std::function<void(int64_t i0, int64_t i1, double* out)>;

// The bytes of a float64 or float32 dataset with `cols` columns whose rows
// come as doubles from `fill` (kept by reference: it must outlive the
// result), asked for once per block of bytes (the rows it touches). Blocks
// may start and end inside rows. float32 (the error estimates of large
// runs) rounds up, by float_at_or_above.
RawBytes float64_bytes_of_rows(uint64_t cols, const RowBlockFill& fill);
RawBytes float32_bytes_of_rows(uint64_t cols, const RowBlockFill& fill);

// The smallest float32 at or above x (beyond FLT_MAX: +∞; NaN stays NaN):
// an error estimate stored in single precision is never below the computed
// one (HDF5's conversion, and a cast, round to nearest).
float float_at_or_above(double x);

// Alignment of the datasets' file offsets for O_DIRECT (H5Pset_alignment).
constexpr uint64_t kRawAlignment = 4096;

// Writes every dataset into the existing file `path`. Throws
// std::runtime_error naming the dataset and the system's reason.
void write_raw_datasets(const std::string& path, const std::vector<RawDataset>& sets);

}  // namespace vfs
