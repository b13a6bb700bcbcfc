// HDF5 result files (SPEC §3), through the HDF5 C API.
//
// Writing: the result is checked first (sizes, patch ranges), before anything
// touches the disk; then it goes to "<path>.tmp.<pid>" in the same folder,
// which is flushed, closed, fsync'ed and renamed over `path`. On any failure
// the temporary is removed and `path` is left as it was. The large
// uncompressed matrices are created with their space allocated, and their
// bytes written after HDF5 has closed the file (io/raw_dataset_write.h).
//
// Reading: accepts files written by other tools (h5py, ...): fixed or
// variable-length strings, any integer width for integer datasets, any
// numeric type for float datasets (HDF5 converts to the native memory type),
// dense /view_factors or the CSR group /view_factors_csr. Anything not in the
// layout throws InputError naming the file and the dataset.
#include "io/result_file.h"

#include <unistd.h>

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/available_memory.h"
#include "io/fsync_path.h"
#include "io/hdf5_crash_guard.h"
#include "io/hdf5_handle.h"
#include "io/interrupt_safe_file.h"
#include "io/non_finite.h"
#include "io/raw_dataset_write.h"
#include "io/scene.h"

namespace vfs {
namespace {

constexpr int64_t kFormatVersion = 1;
constexpr hsize_t kDenseChunkThreshold = 256;  // N above this: chunked + deflate
constexpr hsize_t kChunkSide = 256;            // 256 x 256 doubles = 512 KiB
// Light compression: level 1 keeps most of the gain on view-factor matrices
// (runs of zeros, shuffled exponents) at several times the speed of level 4.
constexpr unsigned kDeflateLevel = 1;
// Above this many values a dataset is written uncompressed and contiguous:
// deflate runs at ~100 MB/s, which would dominate large runs' time.
constexpr hsize_t kCompressUpTo = hsize_t(1) << 24;  // 16 Mi values = 128 MiB
// Uncompressed matrices from this size on are written raw, after HDF5
// (io/raw_dataset_write.h), and aligned in the file for O_DIRECT.
constexpr hsize_t kRawWriteFrom = hsize_t(64) << 10;  // bytes

// ---------------------------------------------------------------------------
// Small RAII helpers (io/hdf5_handle.h).

using hdf5::Handle;

// The most specific message on HDF5's error stack (then cleared), shortened
// to the system's error text when HDF5 reports one; "" when the stack is empty.
std::string hdf5_error_text() {
  const std::string innermost = hdf5::error_text();
  const std::string key = "error message = '";
  if (auto p = innermost.find(key); p != std::string::npos) {
    auto q = innermost.find('\'', p + key.size());
    if (q != std::string::npos) return innermost.substr(p + key.size(), q - p - key.size());
  }
  return innermost;
}

std::string with_reason(std::string msg) {
  std::string reason = hdf5_error_text();
  if (!reason.empty()) msg += ": " + reason;
  return msg;
}

void set_file_locking_tolerant(hid_t fapl) {
  // Use locking, but do not fail on file systems where it is unavailable.
#if (H5_VERSION_GE(1, 10, 7) && !H5_VERSION_GE(1, 12, 0)) || H5_VERSION_GE(1, 12, 1)
  H5Pset_file_locking(fapl, true, true);
#else
  (void)fapl;
#endif
}

herr_t reclaim_vlen(hid_t type, hid_t space, void* buf) {
#if H5_VERSION_GE(1, 12, 0)
  return H5Treclaim(type, space, H5P_DEFAULT, buf);
#else
  return H5Dvlen_reclaim(type, space, H5P_DEFAULT, buf);
#endif
}

std::string dims_text(const std::vector<hsize_t>& d) {
  if (d.empty()) return "scalar";
  std::string s = "[";
  for (size_t i = 0; i < d.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(d[i]);
  }
  return s + "]";
}

// ---------------------------------------------------------------------------
// Writing.

class WriteFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks that `r` is self-consistent; throws std::runtime_error naming `path`.
void validate_for_write(const std::string& path, const ViewFactorResult& r) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": cannot write result: " + what);
  };
  const size_t S = r.surface_names.size();
  const size_t N = r.patch_area.size();
  auto per_surface = [&](const char* name, size_t n) {
    if (n != S)
      fail(std::string(name) + " has " + std::to_string(n) + " entries, expected S = " +
           std::to_string(S) + " (one per surface name)");
  };
  per_surface("surface_area", r.surface_area.size());
  per_surface("first_patch", r.first_patch.size());
  per_surface("patch_count", r.patch_count.size());
  if (r.patch_surface.size() != N)
    fail("patch_surface has " + std::to_string(r.patch_surface.size()) +
         " entries, expected N = " + std::to_string(N) + " (one per patch area)");
  auto matrix = [&](const char* name, const RowMatrix& m, size_t rows, size_t cols,
                    const char* pattern) {
    const bool empty_ok = rows * cols == 0 && m.size() == 0;
    if (!empty_ok && (size_t(m.rows()) != rows || size_t(m.cols()) != cols))
      fail(std::string(name) + " is " + std::to_string(m.rows()) + " x " +
           std::to_string(m.cols()) + ", expected " + pattern + " = " + std::to_string(rows) +
           " x " + std::to_string(cols));
  };
  matrix("patch_centroid", r.patch_centroid, N, 3, "N x 3");
  matrix("patch_normal", r.patch_normal, N, 3, "N x 3");
  if (r.sparse) {
    auto csr = [&](const char* name, const SparseRowMatrix& m) {
      if (size_t(m.rows()) != N || size_t(m.cols()) != N)
        fail(std::string(name) + " is " + std::to_string(m.rows()) + " x " +
             std::to_string(m.cols()) + ", expected N x N = " + std::to_string(N) + " x " +
             std::to_string(N));
      if (!m.isCompressed()) fail(std::string(name) + " is not compressed");
    };
    csr("view_factors_sparse", r.view_factors_sparse);
    if (r.error_estimates_sparse.size() != 0) csr("error_estimates_sparse", r.error_estimates_sparse);
  } else if (r.view_factors_packed) {
    if (size_t(r.view_factors_packed.size()) != N)
      fail("view_factors_packed is " + std::to_string(r.view_factors_packed.size()) + " x " +
           std::to_string(r.view_factors_packed.size()) + ", expected N x N = " + std::to_string(N) +
           " x " + std::to_string(N));
  } else {
    matrix("view_factors", r.view_factors, N, N, "N x N");
  }
  matrix("surface_view_factors", r.surface_view_factors, S, S, "S x S");
  if (r.error_estimates.size() != 0)
    matrix("error_estimates", r.error_estimates, N, N, "N x N");
  if (r.error_rows && (size_t(r.error_rows.rows) != N || size_t(r.error_rows.cols) != N))
    fail("error_rows is " + std::to_string(r.error_rows.rows) + " x " +
         std::to_string(r.error_rows.cols) + ", expected N x N");
  if (!r.ambient_view_factors.empty() && r.ambient_view_factors.size() != N)
    fail("ambient_view_factors has " + std::to_string(r.ambient_view_factors.size()) +
         " entries, expected N = " + std::to_string(N));
  if (!r.surface_ambient_view_factors.empty() && r.surface_ambient_view_factors.size() != S)
    fail("surface_ambient_view_factors has " +
         std::to_string(r.surface_ambient_view_factors.size()) + " entries, expected S = " +
         std::to_string(S));

  int64_t total = 0;
  for (size_t s = 0; s < S; ++s) {
    const int64_t a = r.first_patch[s], c = r.patch_count[s];
    if (a < 0 || c < 0 || a > int64_t(N) || c > int64_t(N) - a)
      fail("surface '" + r.surface_names[s] + "': patch range first_patch = " +
           std::to_string(a) + ", patch_count = " + std::to_string(c) +
           " is outside [0, N = " + std::to_string(N) + ")");
    for (int64_t k = a; k < a + c; ++k)
      if (r.patch_surface[size_t(k)] != int64_t(s))
        fail("patch " + std::to_string(k) + " lies in the range of surface '" +
             r.surface_names[s] + "' (index " + std::to_string(s) +
             ") but patch_surface says " + std::to_string(r.patch_surface[size_t(k)]));
    total += c;
  }
  if (total != int64_t(N))
    fail("the surfaces' patch_count values add up to " + std::to_string(total) +
         ", expected N = " + std::to_string(N));
  auto no_nul = [&](const std::string& s, const std::string& what) {
    if (s.find('\0') != std::string::npos) fail(what + " contains a NUL character");
  };
  if (const std::string where = first_non_finite(r); !where.empty())
    fail(where + ": refusing to write a result with NaN or infinite values");
  no_nul(r.scene_text, "scene_text");
  no_nul(r.enforce, "enforce");
  for (const auto& n : r.surface_names) no_nul(n, "surface name '" + n + "'");
}

// The raw path writes memory as the file's bytes: only when the native
// types are the file's (little-endian IEEE, as on x86-64 and arm64).
bool native_types_are_file_types() {
  return H5Tequal(H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE) > 0 &&
         H5Tequal(H5T_NATIVE_FLOAT, H5T_IEEE_F32LE) > 0;
}

class Writer {
 public:
  explicit Writer(const std::string& tmp) : tmp_(tmp), raw_ok_(native_types_are_file_types()) {}

  void check(herr_t rc, const std::string& what) const {
    if (rc < 0) throw WriteFailure(with_reason(what));
  }
  Handle make(hid_t id, Handle::Closer closer, const std::string& what) const {
    if (id < 0) throw WriteFailure(with_reason(what));
    return Handle(id, closer);
  }

  Handle vlen_string_type() const {
    Handle t = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
    check(H5Tset_size(t.get(), H5T_VARIABLE), "cannot create a string type");
    check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "cannot create a string type");
    return t;
  }

  Handle group(hid_t loc, const char* name) const {
    return make(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                std::string("cannot create group '") + name + "'");
  }

  void attr_string(hid_t obj, const char* name, const std::string& value) const {
    const std::string what = std::string("cannot write attribute '") + name + "'";
    Handle type = vlen_string_type();
    Handle space = make(H5Screate(H5S_SCALAR), H5Sclose, what);
    Handle a = make(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, what);
    const char* p = value.c_str();
    check(H5Awrite(a.get(), type.get(), &p), what);
  }

  // A scalar attribute stored as `file_type`, written from `mem_type`.
  void attr_scalar(hid_t obj, const char* name, hid_t file_type, hid_t mem_type,
                   const void* value) const {
    const std::string what = std::string("cannot write attribute '") + name + "'";
    Handle space = make(H5Screate(H5S_SCALAR), H5Sclose, what);
    Handle a = make(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, what);
    check(H5Awrite(a.get(), mem_type, value), what);
  }

  void attr_i64(hid_t obj, const char* name, int64_t value) const {
    attr_scalar(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
  }

  void attr_f64(hid_t obj, const char* name, double value) const {
    attr_scalar(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
  }

  // Creates and fills a dataset; returns it open (for attributes).
  Handle dataset(hid_t loc, const char* name, const std::string& full, hid_t file_type,
                 hid_t mem_type, const void* data, const std::vector<hsize_t>& dims,
                 bool compress = false) const {
    const std::string what = "cannot write dataset '" + full + "'";
    Handle space = make(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, what);
    Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    if (compress && n > 0) {
      std::vector<hsize_t> chunk(dims.size());
      for (size_t i = 0; i < dims.size(); ++i)
        chunk[i] = std::min(dims[i], dims.size() == 1 ? kChunkSide * kChunkSide : kChunkSide);
      check(H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()), what);
      if (H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0) check(H5Pset_shuffle(dcpl.get()), what);
      if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) check(H5Pset_deflate(dcpl.get(), kDeflateLevel), what);
    }
    Handle ds = make(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                                H5P_DEFAULT),
                     H5Dclose, what);
    if (n > 0) check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
    return ds;
  }

  // A contiguous dataset whose space is allocated now and never filled by
  // HDF5: its `size` bytes are written by write_raw_datasets after the file
  // is closed (queued in raw_).
  Handle raw_dataset(hid_t loc, const char* name, const std::string& full, hid_t file_type,
                     const std::vector<hsize_t>& dims, uint64_t size,
                     RawBytes bytes) {
    const std::string what = "cannot write dataset '" + full + "'";
    Handle space = make(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, what);
    Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    check(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), what);
    check(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), what);
    check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), what);
    Handle ds = make(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                                H5P_DEFAULT),
                     H5Dclose, what);
    const haddr_t at = H5Dget_offset(ds.get());
    if (at == HADDR_UNDEF) throw WriteFailure(with_reason(what + ": no file space allocated"));
    raw_.push_back({full, uint64_t(at), size, std::move(bytes)});
    return ds;
  }

  // Raw float64 [N, N] from a row-major matrix in memory.
  Handle raw_f64(hid_t loc, const char* name, const std::string& full, const RowMatrix& m) {
    const hsize_t rows = hsize_t(m.rows()), cols = hsize_t(m.cols());
    const char* data = reinterpret_cast<const char*>(m.data());
    return raw_dataset(loc, name, full, H5T_IEEE_F64LE, {rows, cols}, rows * cols * sizeof(double),
                       [data](uint64_t first, size_t n, char* out) { std::memcpy(out, data + first, n); });
  }

  // Raw float64 or float32 [rows, cols] from blocks of rows of doubles
  // (`src` must outlive the write: its fill is kept by reference).
  Handle raw_rows(hid_t loc, const char* name, const std::string& full, const RowSource& src,
                  bool float32) {
    const hsize_t rows = hsize_t(src.rows), cols = hsize_t(src.cols);
    return float32 ? raw_dataset(loc, name, full, H5T_IEEE_F32LE, {rows, cols}, rows * cols * sizeof(float),
                                 float32_bytes_of_rows(cols, src.fill))
                   : raw_dataset(loc, name, full, H5T_IEEE_F64LE, {rows, cols},
                                 rows * cols * sizeof(double), float64_bytes_of_rows(cols, src.fill));
  }

  // A dense [rows, cols] dataset of `file_type` filled from `src` in blocks of
  // rows (one chunk high), so only one block is ever held in memory.
  // float32 (the estimates of large runs) rounds up, as the raw path does.
  Handle rows_dataset(hid_t loc, const char* name, const std::string& full, hid_t file_type,
                      const RowSource& src, bool compress) const {
    const std::string what = "cannot write dataset '" + full + "'";
    const hsize_t dims[2] = {hsize_t(src.rows), hsize_t(src.cols)};
    Handle space = make(H5Screate_simple(2, dims, nullptr), H5Sclose, what);
    Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    const hsize_t block = compress ? std::min(dims[0], kChunkSide) : std::min<hsize_t>(dims[0], 64);
    if (compress && dims[0] * dims[1] > 0) {
      const hsize_t chunk[2] = {block, std::min(dims[1], kChunkSide)};
      check(H5Pset_chunk(dcpl.get(), 2, chunk), what);
      if (H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0) check(H5Pset_shuffle(dcpl.get()), what);
      if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) check(H5Pset_deflate(dcpl.get(), kDeflateLevel), what);
    }
    Handle ds = make(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                                H5P_DEFAULT),
                     H5Dclose, what);
    std::vector<double> buf;
    std::vector<float> single;
    for (hsize_t r0 = 0; r0 < dims[0]; r0 += block) {
      const hsize_t rows = std::min(block, dims[0] - r0);
      buf.resize(rows * dims[1]);
      src.fill(int64_t(r0), int64_t(r0 + rows), buf.data());
      const hsize_t start[2] = {r0, 0}, count[2] = {rows, dims[1]};
      Handle mem = make(H5Screate_simple(2, count, nullptr), H5Sclose, what);
      check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), what);
      if (H5Tequal(file_type, H5T_IEEE_F32LE) > 0) {  // estimates: rounded up, not to nearest
        single.resize(buf.size());
        std::transform(buf.begin(), buf.end(), single.begin(), float_at_or_above);
        check(H5Dwrite(ds.get(), H5T_NATIVE_FLOAT, mem.get(), space.get(), H5P_DEFAULT, single.data()),
              what);
      } else {
        check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, buf.data()),
              what);
      }
    }
    return ds;
  }

  // SPEC §3 CSR group: indptr [N+1], indices [nnz], data [nnz], attribute shape.
  Handle csr(hid_t loc, const char* name, const SparseRowMatrix& m) const {
    const std::string g = std::string("/") + name;
    Handle grp = group(loc, name);
    const hsize_t nnz = hsize_t(m.nonZeros());
    const bool compress = nnz > kDenseChunkThreshold * kDenseChunkThreshold && nnz <= kCompressUpTo;
    dataset(grp.get(), "indptr", g + "/indptr", H5T_STD_I64LE, H5T_NATIVE_INT64,
            m.outerIndexPtr(), {hsize_t(m.rows()) + 1});
    dataset(grp.get(), "indices", g + "/indices", H5T_STD_I64LE, H5T_NATIVE_INT64,
            m.innerIndexPtr(), {nnz}, compress);
    f64(grp.get(), "data", g + "/data", m.valuePtr(), {nnz}, compress);
    const std::string what = "cannot write attribute 'shape' of '" + g + "'";
    const hsize_t two = 2;
    const int64_t shape[2] = {int64_t(m.rows()), int64_t(m.cols())};
    Handle space = make(H5Screate_simple(1, &two, nullptr), H5Sclose, what);
    Handle a = make(H5Acreate2(grp.get(), "shape", H5T_STD_I64LE, space.get(), H5P_DEFAULT,
                               H5P_DEFAULT),
                    H5Aclose, what);
    check(H5Awrite(a.get(), H5T_NATIVE_INT64, shape), what);
    return grp;
  }

  Handle f64(hid_t loc, const char* name, const std::string& full, const double* data,
             const std::vector<hsize_t>& dims, bool compress = false) const {
    return dataset(loc, name, full, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, dims, compress);
  }
  Handle i64(hid_t loc, const char* name, const std::string& full, const int64_t* data,
             hsize_t n) const {
    return dataset(loc, name, full, H5T_STD_I64LE, H5T_NATIVE_INT64, data, {n});
  }
  void strings(hid_t loc, const char* name, const std::string& full,
               const std::vector<std::string>& values) const {
    Handle type = vlen_string_type();
    std::vector<const char*> p;
    p.reserve(values.size());
    for (const auto& v : values) p.push_back(v.c_str());
    dataset(loc, name, full, type.get(), type.get(), p.data(), {hsize_t(values.size())});
  }

  void write(const ViewFactorResult& r) {
    const hsize_t S = r.surface_names.size();
    const hsize_t N = r.patch_area.size();
    const bool big = N > kDenseChunkThreshold && N * N <= kCompressUpTo;  // chunked + deflate
    // Dense, uncompressed [N, N] of at least kRawWriteFrom bytes in float32: raw.
    const bool raw = raw_ok_ && !r.sparse && !big && N * N * sizeof(float) >= kRawWriteFrom;

    Handle fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file properties");
    set_file_locking_tolerant(fapl.get());
    if (raw)  // (not otherwise: it would pad every large compressed chunk too)
      check(H5Pset_alignment(fapl.get(), kRawWriteFrom, kRawAlignment), "cannot set file properties");
    // STRONG: closing the file also closes anything left open (on errors).
    check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "cannot set file properties");
    Handle file = make(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                       H5Fclose, "cannot create temporary file '" + tmp_ + "'");
    {
      const hid_t f = file.get();
      attr_string(f, "format", "vfsolve");
      attr_i64(f, "format_version", kFormatVersion);
      attr_string(f, "scene", r.scene_text);

      Handle surfaces = group(f, "surfaces");
      strings(surfaces.get(), "name", "/surfaces/name", r.surface_names);
      f64(surfaces.get(), "area", "/surfaces/area", r.surface_area.data(), {S});
      i64(surfaces.get(), "first_patch", "/surfaces/first_patch", r.first_patch.data(), S);
      i64(surfaces.get(), "patch_count", "/surfaces/patch_count", r.patch_count.data(), S);

      Handle patches = group(f, "patches");
      i64(patches.get(), "surface", "/patches/surface", r.patch_surface.data(), N);
      f64(patches.get(), "area", "/patches/area", r.patch_area.data(), {N});
      f64(patches.get(), "centroid", "/patches/centroid", r.patch_centroid.data(), {N, 3});
      f64(patches.get(), "normal", "/patches/normal", r.patch_normal.data(), {N, 3});

      // Packed F (large dense runs): formed a block of rows at a time.
      packed_rows_ = {};
      if (!r.sparse && r.view_factors_packed) {
        packed_rows_.rows = packed_rows_.cols = int64_t(N);
        packed_rows_.fill = [&p = r.view_factors_packed](int64_t i0, int64_t i1, double* out) {
          p.rows(i0, i1, out);
        };
      }
      Handle vf = r.sparse      ? csr(f, "view_factors_csr", r.view_factors_sparse)
                  : packed_rows_ ? (raw ? raw_rows(f, "view_factors", "/view_factors", packed_rows_, false)
                                        : rows_dataset(f, "view_factors", "/view_factors", H5T_IEEE_F64LE,
                                                       packed_rows_, big))
                  : raw ? raw_f64(f, "view_factors", "/view_factors", r.view_factors)
                        : f64(f, "view_factors", "/view_factors", r.view_factors.data(), {N, N}, big);
      const hid_t v = vf.get();
      attr_f64(v, "tolerance", r.tolerance);
      attr_i64(v, "order", r.order);
      attr_string(v, "enforce", r.enforce);
      attr_i64(v, "enclosure", r.enclosure ? 1 : 0);
      attr_f64(v, "max_reciprocity_error", r.max_reciprocity_error);
      attr_f64(v, "max_closure_error", r.max_closure_error);
      attr_f64(v, "seconds", r.seconds);
      attr_i64(v, "pairs", r.pairs);
      attr_i64(v, "pairs_hard", r.pairs_hard);
      attr_i64(v, "kernel_evaluations", r.kernel_evaluations);
      attr_f64(v, "max_error_estimate", r.max_error_estimate);
      attr_string(v, "obstruction", r.obstruction);
      attr_i64(v, "obstruction_computed", r.obstruction_computed);
      attr_i64(v, "pairs_unobstructed", r.pairs_unobstructed);
      attr_i64(v, "pairs_hidden", r.pairs_hidden);
      attr_i64(v, "pairs_partly_obstructed", r.pairs_partly_obstructed);
      attr_i64(v, "shadow_rays", r.shadow_rays);
      attr_f64(v, "raw_max_closure_error", r.raw_max_closure_error);
      attr_i64(v, "closure_iterations", r.closure_iterations);
      attr_f64(v, "closure_max_relative_change", r.closure_max_relative_change);
      attr_i64(v, "exchange_precision_bits", r.exchange_precision_bits);

      f64(f, "surface_view_factors", "/surface_view_factors", r.surface_view_factors.data(),
          {S, S}, S > kDenseChunkThreshold);
      if (r.error_estimates.size() != 0 && raw)
        raw_f64(f, "error_estimates", "/error_estimates", r.error_estimates);
      else if (r.error_estimates.size() != 0)
        f64(f, "error_estimates", "/error_estimates", r.error_estimates.data(), {N, N}, big);
      else if (r.error_rows && raw)
        // Large runs: estimates in float32 (what the solver keeps of them),
        // half the bytes of the largest dataset after the factors.
        raw_rows(f, "error_estimates", "/error_estimates", r.error_rows, true);
      else if (r.error_rows)
        rows_dataset(f, "error_estimates", "/error_estimates", H5T_IEEE_F32LE, r.error_rows, big);
      else if (r.sparse && r.error_estimates_sparse.size() != 0)
        csr(f, "error_estimates_csr", r.error_estimates_sparse);
      if (r.drop_threshold > 0) {
        attr_f64(v, "drop_threshold", r.drop_threshold);
        attr_i64(v, "dropped_entries", r.dropped_entries);
        attr_f64(v, "dropped_max", r.dropped_max);
      }
      if (!r.ambient_view_factors.empty())
        f64(f, "ambient_view_factors", "/ambient_view_factors", r.ambient_view_factors.data(),
            {N});
      if (!r.surface_ambient_view_factors.empty())
        f64(f, "surface_ambient_view_factors", "/surface_ambient_view_factors",
            r.surface_ambient_view_factors.data(), {S});

      check(H5Fflush(f, H5F_SCOPE_GLOBAL), "cannot flush '" + tmp_ + "'");
    }  // every object handle closed here, before the file
    check(file.close(), "cannot close '" + tmp_ + "'");
    write_raw_datasets(tmp_, raw_);
  }

 private:
  std::string tmp_;
  bool raw_ok_;
  std::vector<RawDataset> raw_;  // allocated, to be written after the close
  RowSource packed_rows_;         // rows of a packed F, for raw_ and rows_dataset
};

// ---------------------------------------------------------------------------
// Reading.

const char* class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "float";
    case H5T_TIME: return "time";
    case H5T_STRING: return "string";
    case H5T_BITFIELD: return "bitfield";
    case H5T_OPAQUE: return "opaque";
    case H5T_COMPOUND: return "compound";
    case H5T_REFERENCE: return "reference";
    case H5T_ENUM: return "enum";
    case H5T_VLEN: return "variable-length";
    case H5T_ARRAY: return "array";
    default: return "unknown";
  }
}

enum class Kind { floating, integer };

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }
  [[noreturn]] void fail_ds(const std::string& ds, const std::string& what) const {
    fail("dataset '" + ds + "': " + what);
  }

  void open() {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) fail("cannot open result file: no such file");
    if (std::filesystem::is_directory(path_, ec))
      fail("cannot open result file: it is a directory");
    if (FILE* fp = std::fopen(path_.c_str(), "rb")) {
      std::fclose(fp);
    } else {
      fail(std::string("cannot open result file: ") + std::strerror(errno));
    }
    htri_t is = H5Fis_hdf5(path_.c_str());
    H5Eclear2(H5E_DEFAULT);
    if (is == 0) fail("not an HDF5 file");
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.valid()) fail(with_reason("cannot open HDF5 file"));
    set_file_locking_tolerant(fapl.get());
    H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
    file_ = Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    if (!file_.valid()) fail(with_reason(is > 0 ? "cannot open HDF5 file" : "not an HDF5 file"));
  }

  hid_t file() const { return file_.get(); }

  // True when every component of the absolute `p` exists as a link.
  bool exists(const std::string& p) const {
    size_t pos = 0;
    while (true) {
      pos = p.find('/', pos + 1);
      std::string prefix = p.substr(0, pos);
      htri_t e = H5Lexists(file(), prefix.c_str(), H5P_DEFAULT);
      if (e <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
      if (pos == std::string::npos) return true;
    }
  }

  Handle open_dataset(const std::string& p) const {
    if (!exists(p)) fail_ds(p, "missing");
    Handle ds(H5Dopen2(file(), p.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail_ds(p, with_reason("not a dataset"));
    return ds;
  }

  static std::vector<hsize_t> dims_of_space(hid_t space) {
    int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> d(rank > 0 ? size_t(rank) : 0);
    if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
    return d;
  }

  std::vector<hsize_t> dims(hid_t ds, const std::string& p) const {
    Handle space(H5Dget_space(ds), H5Sclose);
    if (!space.valid()) fail_ds(p, with_reason("cannot read its dataspace"));
    if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) fail_ds(p, "has no data (null dataspace)");
    return dims_of_space(space.get());
  }

  // Rank and, where given (not -1), sizes; `pattern` and `where` describe it.
  void expect_shape(const std::string& p, const std::vector<hsize_t>& found,
                    const std::vector<long long>& expected, const std::string& pattern,
                    const std::string& where) const {
    bool ok = found.size() == expected.size();
    for (size_t i = 0; ok && i < found.size(); ++i)
      if (expected[i] >= 0 && found[i] != hsize_t(expected[i])) ok = false;
    if (!ok)
      fail_ds(p, "expected shape " + pattern + (where.empty() ? "" : " with " + where) +
                     ", found " + dims_text(found));
  }

  void expect_numeric(hid_t ds, const std::string& p, Kind kind) const {
    Handle type(H5Dget_type(ds), H5Tclose);
    if (!type.valid()) fail_ds(p, with_reason("cannot read its type"));
    H5T_class_t c = H5Tget_class(type.get());
    if (kind == Kind::integer) {
      if (c != H5T_INTEGER)
        fail_ds(p, std::string("expected an integer type, found ") + class_name(c));
    } else if (c != H5T_FLOAT && c != H5T_INTEGER) {
      fail_ds(p, std::string("expected a numeric type, found ") + class_name(c));
    }
  }

  void read_into(hid_t ds, const std::string& p, hid_t mem_type, void* buf, hsize_t n) const {
    if (n == 0) return;
    if (H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)
      fail_ds(p, with_reason("cannot read"));
  }

  // A numeric dataset of shape `expected` (see expect_shape), converted to T.
  template <class T>
  std::vector<T> numbers(const std::string& p, const std::vector<long long>& expected,
                         const std::string& pattern, const std::string& where, Kind kind,
                         hid_t mem_type, std::vector<hsize_t>* found_dims) const {
    Handle ds = open_dataset(p);
    expect_numeric(ds.get(), p, kind);
    auto d = dims(ds.get(), p);
    expect_shape(p, d, expected, pattern, where);
    if (found_dims) *found_dims = d;
    const size_t n = count(d, p);
    // Refuse before allocating what cannot fit (a hostile header can claim anything).
    if (double(n) * sizeof(T) > double(available_memory_bytes()))
      fail_ds(p, "too large to read into memory: " + dims_text(d) + " needs " +
                     format_bytes(uint64_t(n) * sizeof(T)) + ", " +
                     format_bytes(available_memory_bytes()) + " available");
    std::vector<T> out(n);
    read_into(ds.get(), p, mem_type, out.data(), out.size());
    return out;
  }

  // Float datasets must hold finite numbers: NaN or inf names the entry.
  std::vector<double> doubles(const std::string& p, const std::vector<long long>& expected,
                              const std::string& pattern, const std::string& where,
                              std::vector<hsize_t>* found_dims = nullptr) const {
    std::vector<hsize_t> d;
    auto v = numbers<double>(p, expected, pattern, where, Kind::floating, H5T_NATIVE_DOUBLE, &d);
    if (found_dims) *found_dims = d;
    for (size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k])) {
        std::string at = d.size() == 2 && d[1] > 0
                             ? std::to_string(k / d[1]) + ", " + std::to_string(k % d[1])
                             : std::to_string(k);
        fail_ds(p, "entry [" + at + "] is " + (std::isnan(v[k]) ? "NaN" : "infinite") +
                       ": a result holds finite numbers only");
      }
    return v;
  }

  std::vector<int64_t> integers(const std::string& p, const std::vector<long long>& expected,
                                const std::string& pattern, const std::string& where,
                                std::vector<hsize_t>* found_dims = nullptr) const {
    return numbers<int64_t>(p, expected, pattern, where, Kind::integer, H5T_NATIVE_INT64, found_dims);
  }

  size_t count(const std::vector<hsize_t>& d, const std::string& p) const {
    size_t n = 1;
    for (hsize_t x : d) {
      if (x != 0 && n > (size_t(1) << 40) / x) fail_ds(p, "too large: " + dims_text(d));
      n *= size_t(x);
    }
    return n;
  }

  RowMatrix matrix(const std::string& p, long long rows, long long cols,
                   const std::string& pattern, const std::string& where) const {
    auto v = doubles(p, {rows, cols}, pattern, where);
    RowMatrix m(rows, cols);
    if (!v.empty()) std::copy(v.begin(), v.end(), m.data());
    return m;
  }

  // Strings (fixed or variable length) from a dataset or attribute whose
  // type is `ftype`, `n` elements, read by `read(mem_type, buf)`.
  std::vector<std::string> strings_from(hid_t ftype, size_t n,
                                        const std::function<herr_t(hid_t, void*)>& read,
                                        const std::string& where) const {
    const double per_string = double(sizeof(std::string) + sizeof(char*) + H5Tget_size(ftype));
    if (double(n) * per_string > double(available_memory_bytes()))
      fail(where + "too large to read into memory: " + std::to_string(n) + " strings");
    std::vector<std::string> out(n);
    if (n == 0) return out;
    if (H5Tis_variable_str(ftype) > 0) {
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      if (!mem.valid() || H5Tset_size(mem.get(), H5T_VARIABLE) < 0 ||
          H5Tset_cset(mem.get(), H5Tget_cset(ftype)) < 0)
        fail(where + with_reason("cannot read strings"));
      std::vector<char*> buf(n, nullptr);
      if (read(mem.get(), buf.data()) < 0) fail(where + with_reason("cannot read strings"));
      for (size_t i = 0; i < n; ++i)
        if (buf[i]) out[i] = buf[i];
      hsize_t hn = n;
      Handle space(H5Screate_simple(1, &hn, nullptr), H5Sclose);
      if (space.valid()) reclaim_vlen(mem.get(), space.get(), buf.data());
    } else {
      size_t size = H5Tget_size(ftype);
      if (size == 0) fail(where + "cannot read strings: zero size");
      Handle mem(H5Tcopy(ftype), H5Tclose);
      if (!mem.valid()) fail(where + with_reason("cannot read strings"));
      std::vector<char> buf(n * size + 1, '\0');
      if (read(mem.get(), buf.data()) < 0) fail(where + with_reason("cannot read strings"));
      const bool spacepad = H5Tget_strpad(ftype) == H5T_STR_SPACEPAD;
      for (size_t i = 0; i < n; ++i) {
        const char* s = buf.data() + i * size;
        size_t len = 0;
        while (len < size && s[len] != '\0') ++len;
        if (spacepad)
          while (len > 0 && s[len - 1] == ' ') --len;
        out[i].assign(s, len);
      }
    }
    return out;
  }

  std::vector<std::string> string_dataset(const std::string& p, std::vector<hsize_t>* d) const {
    Handle ds = open_dataset(p);
    Handle type(H5Dget_type(ds.get()), H5Tclose);
    if (!type.valid()) fail_ds(p, with_reason("cannot read its type"));
    H5T_class_t c = H5Tget_class(type.get());
    if (c != H5T_STRING) fail_ds(p, std::string("expected strings, found ") + class_name(c));
    *d = dims(ds.get(), p);
    expect_shape(p, *d, {-1}, "[S]", "");
    const hid_t id = ds.get();
    return strings_from(
        type.get(), size_t((*d)[0]),
        [id](hid_t mem, void* buf) { return H5Dread(id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
        "dataset '" + p + "': ");
  }

  // --- Attributes: missing ones give `std::nullopt`-like "false".

  struct Attr {
    Handle attr, type;
    size_t n = 0;
    std::vector<hsize_t> dims;
  };

  // Opens attribute `name` of object `obj` (described by `owner` for
  // messages, e.g. "dataset '/view_factors': "); false when absent.
  bool open_attr(hid_t obj, const char* name, const std::string& owner, Attr* a) const {
    htri_t e = H5Aexists(obj, name);
    if (e < 0) fail(owner + "attribute '" + name + "': " + with_reason("cannot read"));
    if (e == 0) return false;
    a->attr = Handle(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    if (!a->attr.valid()) fail(owner + "attribute '" + name + "': " + with_reason("cannot open"));
    a->type = Handle(H5Aget_type(a->attr.get()), H5Tclose);
    Handle space(H5Aget_space(a->attr.get()), H5Sclose);
    if (!a->type.valid() || !space.valid())
      fail(owner + "attribute '" + name + "': " + with_reason("cannot read"));
    if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) {
      a->n = 0;
    } else {
      a->dims = dims_of_space(space.get());
      a->n = 1;  // saturating: hostile dimensions must not wrap around
      for (hsize_t x : a->dims)
        a->n = x != 0 && a->n > SIZE_MAX / x ? SIZE_MAX : a->n * size_t(x);
    }
    return true;
  }

  void expect_single(const Attr& a, const char* name, const std::string& owner) const {
    if (a.n != 1)
      fail(owner + "attribute '" + name + "': expected a single value, found shape " +
           (a.n == 0 ? std::string("empty") : dims_text(a.dims)));
  }

  // Reads `n` numbers of `a` into `buf` of native type `mem` (int64/double).
  void attr_numbers(const Attr& a, const char* name, const std::string& owner, hid_t mem,
                    void* buf, bool integer) const {
    H5T_class_t c = H5Tget_class(a.type.get());
    const std::string where = owner + "attribute '" + name + "': ";
    if (c == H5T_ENUM) {
      // h5py writes numpy bools as an enum over int8: read its base integers.
      Handle native(H5Tget_native_type(a.type.get(), H5T_DIR_ASCEND), H5Tclose);
      Handle base(native.valid() ? H5Tget_super(native.get()) : -1, H5Tclose);
      if (!base.valid()) fail(where + with_reason("cannot read"));
      size_t sz = H5Tget_size(native.get());
      size_t out_sz = H5Tget_size(mem);
      std::vector<unsigned char> raw(a.n * std::max(sz, out_sz) + 16);
      if (H5Aread(a.attr.get(), native.get(), raw.data()) < 0 ||
          H5Tconvert(base.get(), mem, a.n, raw.data(), nullptr, H5P_DEFAULT) < 0)
        fail(where + with_reason("cannot read"));
      std::memcpy(buf, raw.data(), a.n * out_sz);
      return;
    }
    if (integer ? c != H5T_INTEGER : (c != H5T_FLOAT && c != H5T_INTEGER))
      fail(where + (integer ? "expected an integer, found " : "expected a number, found ") +
           class_name(c));
    if (H5Aread(a.attr.get(), mem, buf) < 0) fail(where + with_reason("cannot read"));
  }

  double attr_f64(hid_t obj, const char* name, const std::string& owner, double dflt) const {
    Attr a;
    if (!open_attr(obj, name, owner, &a)) return dflt;
    expect_single(a, name, owner);
    double v = 0;
    attr_numbers(a, name, owner, H5T_NATIVE_DOUBLE, &v, false);
    if (!std::isfinite(v))
      fail(owner + "attribute '" + name + "': " + (std::isnan(v) ? "NaN" : "infinite") +
           ": expected a finite number");
    return v;
  }

  int64_t attr_i64(hid_t obj, const char* name, const std::string& owner, int64_t dflt) const {
    Attr a;
    if (!open_attr(obj, name, owner, &a)) return dflt;
    expect_single(a, name, owner);
    int64_t v = 0;
    attr_numbers(a, name, owner, H5T_NATIVE_INT64, &v, true);
    return v;
  }

  std::vector<int64_t> attr_i64_array(hid_t obj, const char* name, const std::string& owner,
                                      bool* present) const {
    Attr a;
    *present = open_attr(obj, name, owner, &a);
    if (!*present) return {};
    if (a.n > 64)  // a shape or a short list, never more
      fail(owner + "attribute '" + name + "': expected a short list, found shape " + dims_text(a.dims));
    std::vector<int64_t> v(a.n);
    if (a.n) attr_numbers(a, name, owner, H5T_NATIVE_INT64, v.data(), true);
    return v;
  }

  std::string attr_string(hid_t obj, const char* name, const std::string& owner,
                          const std::string& dflt) const {
    Attr a;
    if (!open_attr(obj, name, owner, &a)) return dflt;
    expect_single(a, name, owner);
    H5T_class_t c = H5Tget_class(a.type.get());
    if (c != H5T_STRING)
      fail(owner + "attribute '" + name + "': expected a string, found " + class_name(c));
    const hid_t id = a.attr.get();
    return strings_from(
        a.type.get(), 1, [id](hid_t mem, void* buf) { return H5Aread(id, mem, buf); },
        owner + "attribute '" + name + "': ")[0];
  }

 private:
  std::string path_;
  Handle file_;
};

std::string n_is(const char* sym, size_t n) { return std::string(sym) + " = " + std::to_string(n); }

void read_view_factor_attributes(const Reader& rd, hid_t obj, const std::string& owner,
                                 ViewFactorResult& r) {
  const ViewFactorResult d;  // defaults
  r.tolerance = rd.attr_f64(obj, "tolerance", owner, d.tolerance);
  r.order = rd.attr_i64(obj, "order", owner, d.order);
  r.enforce = rd.attr_string(obj, "enforce", owner, d.enforce);
  r.enclosure = rd.attr_i64(obj, "enclosure", owner, d.enclosure);
  if (r.enclosure != 0 && r.enclosure != 1)
    rd.fail(owner + "attribute 'enclosure': expected 0 or 1, found " + std::to_string(r.enclosure));
  r.max_reciprocity_error =
      rd.attr_f64(obj, "max_reciprocity_error", owner, d.max_reciprocity_error);
  r.max_closure_error = rd.attr_f64(obj, "max_closure_error", owner, d.max_closure_error);
  r.seconds = rd.attr_f64(obj, "seconds", owner, d.seconds);
  r.pairs = rd.attr_i64(obj, "pairs", owner, d.pairs);
  r.pairs_hard = rd.attr_i64(obj, "pairs_hard", owner, d.pairs_hard);
  r.kernel_evaluations = rd.attr_i64(obj, "kernel_evaluations", owner, d.kernel_evaluations);
  r.max_error_estimate = rd.attr_f64(obj, "max_error_estimate", owner, d.max_error_estimate);
  r.obstruction = rd.attr_string(obj, "obstruction", owner, d.obstruction);
  r.obstruction_computed = rd.attr_i64(obj, "obstruction_computed", owner, d.obstruction_computed);
  r.pairs_unobstructed = rd.attr_i64(obj, "pairs_unobstructed", owner, d.pairs_unobstructed);
  r.pairs_hidden = rd.attr_i64(obj, "pairs_hidden", owner, d.pairs_hidden);
  r.pairs_partly_obstructed =
      rd.attr_i64(obj, "pairs_partly_obstructed", owner, d.pairs_partly_obstructed);
  r.shadow_rays = rd.attr_i64(obj, "shadow_rays", owner, d.shadow_rays);
  r.raw_max_closure_error =
      rd.attr_f64(obj, "raw_max_closure_error", owner, d.raw_max_closure_error);
  r.closure_iterations = rd.attr_i64(obj, "closure_iterations", owner, d.closure_iterations);
  r.closure_max_relative_change =
      rd.attr_f64(obj, "closure_max_relative_change", owner, d.closure_max_relative_change);
  r.exchange_precision_bits =
      rd.attr_i64(obj, "exchange_precision_bits", owner, d.exchange_precision_bits);
}

// A CSR group (SPEC §3) into a dense [N, N] matrix; returns the open group.
Handle read_csr(const Reader& rd, size_t N, const std::string& g, RowMatrix& out) {
  Handle group(H5Gopen2(rd.file(), g.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) rd.fail("'" + g + "': " + with_reason("not a group"));
  const std::string owner = "group '" + g + "': ";

  bool has_shape = false;
  auto shape = rd.attr_i64_array(group.get(), "shape", owner, &has_shape);
  if (has_shape && (shape.size() != 2 || shape[0] != int64_t(N) || shape[1] != int64_t(N))) {
    std::string found = "[";
    for (size_t i = 0; i < shape.size(); ++i) found += (i ? ", " : "") + std::to_string(shape[i]);
    rd.fail(owner + "attribute 'shape': expected [N, N] with " + n_is("N", N) + ", found " +
            found + "]");
  }

  const std::string ip = g + "/indptr", ix = g + "/indices", dt = g + "/data";
  auto indptr = rd.integers(ip, {(long long)N + 1}, "[N + 1]", n_is("N", N));
  std::vector<hsize_t> idims;
  auto indices = rd.integers(ix, {-1}, "[nnz]", "", &idims);
  const size_t nnz = indices.size();
  auto data = rd.doubles(dt, {(long long)nnz}, "[nnz]", n_is("nnz", nnz) + " (from '" + ix + "')");

  if (indptr[0] != 0) rd.fail_ds(ip, "must start at 0, found " + std::to_string(indptr[0]));
  for (size_t i = 0; i < N; ++i)
    if (indptr[i + 1] < indptr[i])
      rd.fail_ds(ip, "must be non-decreasing, found " + std::to_string(indptr[i]) + " then " +
                         std::to_string(indptr[i + 1]) + " at row " + std::to_string(i));
  if (indptr[N] != int64_t(nnz))
    rd.fail_ds(ip, "last entry must equal the number of stored values nnz = " +
                       std::to_string(nnz) + ", found " + std::to_string(indptr[N]));

  out = RowMatrix::Zero(N, N);
  for (size_t i = 0; i < N; ++i)
    for (int64_t k = indptr[i]; k < indptr[i + 1]; ++k) {
      const int64_t j = indices[size_t(k)];
      if (j < 0 || j >= int64_t(N))
        rd.fail_ds(ix, "column index " + std::to_string(j) + " at position " + std::to_string(k) +
                           " is outside [0, N = " + std::to_string(N) + ")");
      out(i, j) += data[size_t(k)];  // duplicates add up, as in scipy
    }
  return group;
}

ViewFactorResult read_file(const std::string& path) {
  Reader rd(path);
  rd.open();
  ViewFactorResult r;

  // Root attributes.
  const std::string root = "";
  std::string format = rd.attr_string(rd.file(), "format", root, "vfsolve");
  if (format != "vfsolve")
    rd.fail("attribute 'format': expected \"vfsolve\", found \"" + format + "\"");
  int64_t version = rd.attr_i64(rd.file(), "format_version", root, kFormatVersion);
  if (version != kFormatVersion)
    rd.fail("attribute 'format_version': unsupported version " + std::to_string(version) +
            " (this vfsolve reads version " + std::to_string(kFormatVersion) + ")");
  r.scene_text = rd.attr_string(rd.file(), "scene", root, "");

  // Surfaces: S from the names.
  std::vector<hsize_t> sd;
  r.surface_names = rd.string_dataset("/surfaces/name", &sd);
  const size_t S = r.surface_names.size();
  const long long s = (long long)S;
  const std::string s_is = n_is("S", S);
  r.surface_area = rd.doubles("/surfaces/area", {s}, "[S]", s_is);
  r.first_patch = rd.integers("/surfaces/first_patch", {s}, "[S]", s_is);
  r.patch_count = rd.integers("/surfaces/patch_count", {s}, "[S]", s_is);

  // Patches: N from the areas.
  r.patch_area = rd.doubles("/patches/area", {-1}, "[N]", "");
  const size_t N = r.patch_area.size();
  const long long n = (long long)N;
  const std::string nn = n_is("N", N);
  const std::string n_from = nn + " (from '/patches/area')";
  r.patch_surface = rd.integers("/patches/surface", {n}, "[N]", n_from);
  r.patch_centroid = rd.matrix("/patches/centroid", n, 3, "[N, 3]", n_from);
  r.patch_normal = rd.matrix("/patches/normal", n, 3, "[N, 3]", n_from);

  // Patch ranges must partition the patches.
  int64_t total = 0;
  for (size_t i = 0; i < S; ++i) {
    const int64_t a = r.first_patch[i], c = r.patch_count[i];
    const std::string surf = "surface '" + r.surface_names[i] + "': ";
    if (a < 0 || a > n) rd.fail_ds("/surfaces/first_patch", surf + "first patch " +
                                       std::to_string(a) + " is outside [0, " + nn + "]");
    if (c < 0 || c > n - a)
      rd.fail_ds("/surfaces/patch_count", surf + "patch count " + std::to_string(c) +
                                              " from first patch " + std::to_string(a) +
                                              " exceeds " + nn);
    for (int64_t k = a; k < a + c; ++k)
      if (r.patch_surface[size_t(k)] != int64_t(i))
        rd.fail_ds("/patches/surface", "patch " + std::to_string(k) + " belongs to " + surf +
                                           "expected " + std::to_string(i) + ", found " +
                                           std::to_string(r.patch_surface[size_t(k)]));
    total += c;
  }
  if (total != n)
    rd.fail_ds("/surfaces/patch_count", "the counts add up to " + std::to_string(total) +
                                            ", expected " + nn);

  // View factors: dense, else CSR.
  if (rd.exists("/view_factors")) {
    Handle ds = rd.open_dataset("/view_factors");
    r.view_factors = rd.matrix("/view_factors", n, n, "[N, N]", nn);
    read_view_factor_attributes(rd, ds.get(), "dataset '/view_factors': ", r);
  } else if (rd.exists("/view_factors_csr")) {
    Handle group = read_csr(rd, N, "/view_factors_csr", r.view_factors);
    read_view_factor_attributes(rd, group.get(), "group '/view_factors_csr': ", r);
  } else {
    rd.fail_ds("/view_factors", "missing (and no sparse '/view_factors_csr' either)");
  }

  r.surface_view_factors = rd.matrix("/surface_view_factors", s, s, "[S, S]", s_is);
  if (rd.exists("/error_estimates"))
    r.error_estimates = rd.matrix("/error_estimates", n, n, "[N, N]", nn);
  else if (rd.exists("/error_estimates_csr"))
    read_csr(rd, N, "/error_estimates_csr", r.error_estimates);
  if (rd.exists("/ambient_view_factors"))
    r.ambient_view_factors = rd.doubles("/ambient_view_factors", {n}, "[N]", nn);
  if (rd.exists("/surface_ambient_view_factors"))
    r.surface_ambient_view_factors =
        rd.doubles("/surface_ambient_view_factors", {s}, "[S]", s_is);
  return r;
}

}  // namespace

void write_result(const std::string& path, const ViewFactorResult& r) {
  validate_for_write(path, r);  // before anything touches the disk

  hdf5::Quiet quiet;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::error_code ec;
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
      throw std::runtime_error(path + ": cannot write result: folder '" + parent.string() +
                               "' does not exist");
  }
  arm_temp_file(tmp);  // a SIGINT/SIGTERM from here on removes it (app/interrupt.cpp)
  try {
    Writer(tmp).write(r);
    fsync_path(tmp, false);
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    disarm_temp_file();
    throw std::runtime_error(path + ": cannot write result: " + e.what());
  } catch (...) {
    std::remove(tmp.c_str());
    disarm_temp_file();
    throw;
  }
  if (rename_armed_temp_file(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write result: cannot rename '" + tmp +
                             "' to it: " + why);
  }
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  fsync_path(parent.empty() ? "." : parent.string(), true);
}

ViewFactorResult read_result(const std::string& path) {
  Hdf5CrashGuard guard(path);  // libhdf5 bugs on hostile files: exit 2, not a crash
  hdf5::Quiet quiet;
  try {
    return read_file(path);
  } catch (const std::bad_alloc&) {
    throw InputError(path + ": result file too large to read into memory");
  }
}

}  // namespace vfs
