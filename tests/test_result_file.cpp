// HDF5 result files (io/result_file.h, SPEC §3).
#include "tests/scratch_dir.h"
#include "io/result_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <hdf5.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <algorithm>
#include <string>
#include <vector>

#include "io/scene.h"

namespace fs = std::filesystem;
using vfs::InputError;
using vfs::read_result;
using vfs::RowMatrix;
using vfs::ViewFactorResult;
using vfs::write_result;

namespace {

std::string source_dir() {
#ifdef VFSOLVE_SOURCE_DIR
  return VFSOLVE_SOURCE_DIR;
#else
  return fs::absolute(fs::path(__FILE__)).parent_path().parent_path().string();
#endif
}

const char* kPython = "/usr/bin/python3";

bool have_h5py() {
  static const bool ok =
      std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") == 0;
  return ok;
}

// Runs a shell command; returns its exit status (-1 when it did not exit).
int run(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  if (rc == -1 || !WIFEXITED(rc)) return -1;
  return WEXITSTATUS(rc);
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A hand-built result: surfaces with `counts` patches each, distinct values
// everywhere so that any mix-up shows.
ViewFactorResult make_result(const std::vector<int64_t>& counts = {2, 3},
                             bool with_errors = true) {
  ViewFactorResult r;
  r.scene_text =
      "solver:\n  tolerance: 1.0e-6\nsurfaces:\n  - name: floor  # sol, Fußboden, 床\n"
      "    type: rectangle\n";
  const size_t S = counts.size();
  int64_t first = 0;
  for (size_t s = 0; s < S; ++s) {
    r.surface_names.push_back(s == 0 ? "floor" : s == 1 ? "wall_ä" : "s" + std::to_string(s));
    r.surface_area.push_back(1.5 + double(s) * 0.25);
    r.first_patch.push_back(first);
    r.patch_count.push_back(counts[s]);
    for (int64_t k = 0; k < counts[s]; ++k) r.patch_surface.push_back(int64_t(s));
    first += counts[s];
  }
  const int64_t N = first;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int64_t i = 0; i < N; ++i) r.patch_area.push_back(0.1 + 0.01 * double(i) + 1e-17 * u(rng));
  r.patch_centroid = RowMatrix(N, 3);
  r.patch_normal = RowMatrix(N, 3);
  for (int64_t i = 0; i < N; ++i)
    for (int c = 0; c < 3; ++c) {
      r.patch_centroid(i, c) = u(rng) * 10;
      r.patch_normal(i, c) = u(rng);
    }
  r.view_factors = RowMatrix(N, N);
  for (int64_t i = 0; i < N; ++i)
    for (int64_t j = 0; j < N; ++j) r.view_factors(i, j) = (i == j) ? 0.0 : std::abs(u(rng)) / 7;
  r.surface_view_factors = RowMatrix(S, S);
  for (size_t i = 0; i < S; ++i)
    for (size_t j = 0; j < S; ++j) r.surface_view_factors(i, j) = std::abs(u(rng)) / 3;
  if (with_errors) {
    r.error_estimates = RowMatrix(N, N);
    for (int64_t i = 0; i < N; ++i)
      for (int64_t j = 0; j < N; ++j) r.error_estimates(i, j) = std::abs(u(rng)) * 1e-9;
  }
  r.tolerance = 1.25e-7;
  r.order = 12;
  r.enforce = "closure";
  r.enclosure = 1;
  r.max_reciprocity_error = 3.5e-12;
  r.max_closure_error = 7.25e-11;
  r.seconds = 0.125;
  r.pairs = 15;
  r.pairs_hard = 4;
  r.kernel_evaluations = 123456789012LL;
  r.max_error_estimate = 9.5e-10;
  r.raw_max_closure_error = 3.25e-7;
  r.closure_iterations = 17;
  r.closure_max_relative_change = 1.5e-7;
  for (int64_t i = 0; i < N; ++i) r.ambient_view_factors.push_back(u(rng) * 1e-3);
  for (size_t k = 0; k < S; ++k) r.surface_ambient_view_factors.push_back(u(rng) * 1e-3);
  return r;
}

void expect_same(const RowMatrix& a, const RowMatrix& b, const char* what) {
  if (a.size() == 0 && b.size() == 0) return;  // 0 x 0 and 0 x 3 are both empty
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      ASSERT_EQ(a(i, j), b(i, j)) << what << "(" << i << ", " << j << ")";
}

void expect_same(const ViewFactorResult& a, const ViewFactorResult& b) {
  EXPECT_EQ(a.scene_text, b.scene_text);
  EXPECT_EQ(a.surface_names, b.surface_names);
  EXPECT_EQ(a.surface_area, b.surface_area);
  EXPECT_EQ(a.first_patch, b.first_patch);
  EXPECT_EQ(a.patch_count, b.patch_count);
  EXPECT_EQ(a.patch_surface, b.patch_surface);
  EXPECT_EQ(a.patch_area, b.patch_area);
  expect_same(a.patch_centroid, b.patch_centroid, "patch_centroid");
  expect_same(a.patch_normal, b.patch_normal, "patch_normal");
  expect_same(a.view_factors, b.view_factors, "view_factors");
  expect_same(a.surface_view_factors, b.surface_view_factors, "surface_view_factors");
  EXPECT_EQ(a.error_estimates.size() == 0, b.error_estimates.size() == 0);
  if (a.error_estimates.size() != 0 || b.error_estimates.size() != 0)
    expect_same(a.error_estimates, b.error_estimates, "error_estimates");
  EXPECT_EQ(a.tolerance, b.tolerance);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.enforce, b.enforce);
  EXPECT_EQ(a.enclosure, b.enclosure);
  EXPECT_EQ(a.max_reciprocity_error, b.max_reciprocity_error);
  EXPECT_EQ(a.max_closure_error, b.max_closure_error);
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.pairs_hard, b.pairs_hard);
  EXPECT_EQ(a.kernel_evaluations, b.kernel_evaluations);
  EXPECT_EQ(a.max_error_estimate, b.max_error_estimate);
  EXPECT_EQ(a.raw_max_closure_error, b.raw_max_closure_error);
  EXPECT_EQ(a.closure_iterations, b.closure_iterations);
  EXPECT_EQ(a.closure_max_relative_change, b.closure_max_relative_change);
  EXPECT_EQ(a.ambient_view_factors, b.ambient_view_factors);
  EXPECT_EQ(a.surface_ambient_view_factors, b.surface_ambient_view_factors);
}

// The message of the InputError `f` throws ("" and a failure if none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing thrown";
  return "";
}

template <class F>
std::string runtime_error(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::runtime_error, nothing thrown";
  return "";
}

// Minimal RAII for editing files in the tests.
struct H {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H() {
    if (id >= 0) close(id);
  }
  operator hid_t() const { return id; }
};

class File {
 public:
  explicit File(const std::string& path) : f_{H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose} {
    EXPECT_GE(f_.id, 0) << path;
  }
  hid_t id() const { return f_; }
  void remove(const char* p) { EXPECT_GE(H5Ldelete(f_, p, H5P_DEFAULT), 0) << p; }
  void f64(const char* p, const std::vector<hsize_t>& dims, const std::vector<double>& v) {
    write(p, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data());
  }
  void i64(const char* p, const std::vector<hsize_t>& dims, const std::vector<int64_t>& v) {
    write(p, dims, H5T_STD_I64LE, H5T_NATIVE_INT64, v.data());
  }
  void write(const char* p, const std::vector<hsize_t>& dims, hid_t ftype, hid_t mtype,
             const void* data) {
    H space{H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose};
    H ds{H5Dcreate2(f_, p, ftype, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    ASSERT_GE(ds.id, 0) << p;
    ASSERT_GE(H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0) << p;
  }

 private:
  H f_;
};

class ResultFile : public vfs::testing::ScratchDir {};

// ---------------------------------------------------------------------------

TEST_F(ResultFile, RoundTripEveryField) {
  const auto r = make_result();
  write_result(path("r.h5"), r);
  expect_same(r, read_result(path("r.h5")));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"r.h5"});  // no temporary left
}

TEST_F(ResultFile, RoundTripWithoutErrorEstimatesOmitsTheDataset) {
  const auto r = make_result({3, 1}, /*with_errors=*/false);
  write_result(path("r.h5"), r);
  const auto back = read_result(path("r.h5"));
  expect_same(r, back);
  EXPECT_EQ(back.error_estimates.size(), 0);
  H f{H5Fopen(path("r.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(H5Lexists(f, "/error_estimates", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "/view_factors", H5P_DEFAULT), 0);
}

TEST_F(ResultFile, RoundTripSurfaceWithoutPatchesAndEmptyResult) {
  const auto r = make_result({2, 0, 1});  // a blocker-like surface in the middle
  write_result(path("r.h5"), r);
  expect_same(r, read_result(path("r.h5")));

  ViewFactorResult empty;
  write_result(path("empty.h5"), empty);
  expect_same(empty, read_result(path("empty.h5")));
}

TEST_F(ResultFile, RoundTripLargeIsChunkedAndCompressed) {
  const auto r = make_result({150, 170});  // N = 320 > 256
  write_result(path("big.h5"), r);
  expect_same(r, read_result(path("big.h5")));

  H f{H5Fopen(path("big.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  H ds{H5Dopen2(f, "/view_factors", H5P_DEFAULT), H5Dclose};
  H dcpl{H5Dget_create_plist(ds), H5Pclose};
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  bool deflate = false;
  for (int k = 0; k < H5Pget_nfilters(dcpl); ++k) {
    unsigned flags = 0;
    size_t nelem = 0;
    unsigned filter_config = 0;
    if (H5Pget_filter2(dcpl, unsigned(k), &flags, &nelem, nullptr, 0, nullptr, &filter_config) ==
        H5Z_FILTER_DEFLATE)
      deflate = true;
  }
  EXPECT_TRUE(deflate);
}

// Contiguous /view_factors of ≥ 64 KiB (here N = 150) are written raw after
// HDF5 closes the file (io/raw_dataset_write.h): same values, a valid file,
// the data aligned for O_DIRECT.
TEST_F(ResultFile, RoundTripRawWrittenMatricesAreAlignedAndExact) {
  const auto r = make_result({90, 60});
  write_result(path("raw.h5"), r);
  expect_same(r, read_result(path("raw.h5")));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"raw.h5"});
  H f{H5Fopen(path("raw.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  for (const char* name : {"/view_factors", "/error_estimates"}) {
    H ds{H5Dopen2(f, name, H5P_DEFAULT), H5Dclose};
    H dcpl{H5Dget_create_plist(ds), H5Pclose};
    EXPECT_EQ(H5Pget_layout(dcpl), H5D_CONTIGUOUS) << name;
    EXPECT_EQ(H5Dget_offset(ds) % 4096, 0u) << name;
  }
}

TEST_F(ResultFile, RoundTripLargeSceneText) {
  auto r = make_result();
  r.scene_text.clear();
  for (int i = 0; i < 20000; ++i) r.scene_text += "  - name: s" + std::to_string(i) + "\n";
  ASSERT_GT(r.scene_text.size(), 200000u);  // beyond the 64 KiB compact attribute limit
  write_result(path("r.h5"), r);
  EXPECT_EQ(read_result(path("r.h5")).scene_text, r.scene_text);
}

TEST_F(ResultFile, WriteReplacesAnExistingFile) {
  write_result(path("r.h5"), make_result({1, 1}));
  const auto second = make_result({2, 2});
  write_result(path("r.h5"), second);
  expect_same(second, read_result(path("r.h5")));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"r.h5"});
}

TEST_F(ResultFile, WriteIntoMissingDirectoryThrowsAndLeavesNothing) {
  const std::string p = path("no/such/dir/r.h5");
  const std::string msg = runtime_error([&] { write_result(p, make_result()); });
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  EXPECT_TRUE(listing(dir_).empty());
}

TEST_F(ResultFile, InvalidResultIsRejectedAndExistingFileUntouched) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  const std::string before = slurp(p);
  const auto mtime = fs::last_write_time(p);

  std::vector<std::pair<const char*, ViewFactorResult>> bad;
  {
    auto r = make_result();
    r.surface_area.pop_back();
    bad.emplace_back("surface_area", r);
  }
  {
    auto r = make_result();
    r.view_factors = RowMatrix::Zero(5, 4);
    bad.emplace_back("view_factors", r);
  }
  {
    auto r = make_result();
    r.patch_centroid = RowMatrix::Zero(4, 3);
    bad.emplace_back("patch_centroid", r);
  }
  {
    auto r = make_result();
    r.error_estimates = RowMatrix::Zero(2, 2);
    bad.emplace_back("error_estimates", r);
  }
  {
    auto r = make_result();
    r.patch_count[1] = 4;  // range past N
    bad.emplace_back("wall_ä", r);
  }
  {
    auto r = make_result();
    r.patch_surface[0] = 1;  // disagrees with the ranges
    bad.emplace_back("patch_surface", r);
  }
  for (const auto& item : bad) {
    const std::string field = item.first;
    const ViewFactorResult& r = item.second;
    const std::string msg = runtime_error([&] { write_result(p, r); });
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  }
  EXPECT_EQ(slurp(p), before);
  EXPECT_EQ(fs::last_write_time(p), mtime);
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"r.h5"});
  expect_same(make_result(), read_result(p));
}

TEST_F(ResultFile, FailedRenameRemovesTheTemporary) {
  // The target is a non-empty directory: the HDF5 part succeeds, the rename fails.
  fs::create_directories(dir_ / "r.h5" / "keep");
  const std::string msg = runtime_error([&] { write_result(path("r.h5"), make_result()); });
  EXPECT_NE(msg.find(path("r.h5")), std::string::npos) << msg;
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"r.h5"});
  EXPECT_TRUE(fs::is_directory(dir_ / "r.h5" / "keep"));
}

// ---------------------------------------------------------------------------
// Reading bad files.

TEST_F(ResultFile, MissingViewFactorsNamesTheDataset) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  File(p).remove("/view_factors");
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("dataset '/view_factors'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST_F(ResultFile, MissingGroupNamesTheDataset) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  File(p).remove("/patches");
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/patches/area': missing"), std::string::npos) << msg;
}

TEST_F(ResultFile, WrongShapeOfViewFactors) {
  const std::string p = path("r.h5");
  write_result(p, make_result());  // N = 5
  {
    File f(p);
    f.remove("/view_factors");
    f.f64("/view_factors", {5, 4}, std::vector<double>(20, 0.1));
  }
  EXPECT_EQ(input_error([&] { read_result(p); }),
            p + ": dataset '/view_factors': expected shape [N, N] with N = 5, found [5, 4]");
}

TEST_F(ResultFile, WrongRankOfCentroids) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  {
    File f(p);
    f.remove("/patches/centroid");
    f.f64("/patches/centroid", {15}, std::vector<double>(15, 0.0));
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/patches/centroid': expected shape [N, 3] with N = 5"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("found [15]"), std::string::npos) << msg;
}

TEST_F(ResultFile, InconsistentSurfaceArrays) {
  const std::string p = path("r.h5");
  write_result(p, make_result());  // S = 2
  {
    File f(p);
    f.remove("/surfaces/area");
    f.f64("/surfaces/area", {3}, {1, 2, 3});
  }
  EXPECT_EQ(input_error([&] { read_result(p); }),
            p + ": dataset '/surfaces/area': expected shape [S] with S = 2, found [3]");
}

TEST_F(ResultFile, InconsistentPatchRanges) {
  const std::string p = path("r.h5");
  write_result(p, make_result());  // counts {2, 3}
  {
    File f(p);
    f.remove("/surfaces/patch_count");
    f.i64("/surfaces/patch_count", {2}, {2, 4});
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/surfaces/patch_count'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("surface 'wall_ä'"), std::string::npos) << msg;
}

TEST_F(ResultFile, NonNumericDataset) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  {
    File f(p);
    f.remove("/patches/area");
    H type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type, 4);
    f.write("/patches/area", {5}, type, type, "abcdefghijklmnopqrst");
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/patches/area': expected a numeric type, found string"),
            std::string::npos)
      << msg;
}

TEST_F(ResultFile, FloatWhereIntegersBelong) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  {
    File f(p);
    f.remove("/patches/surface");
    f.f64("/patches/surface", {5}, {0, 0, 1, 1, 1});
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/patches/surface': expected an integer type, found float"),
            std::string::npos)
      << msg;
}

TEST_F(ResultFile, WrongFormatAttribute) {
  const std::string p = path("r.h5");
  write_result(p, make_result());
  {
    File f(p);
    EXPECT_GE(H5Adelete(f.id(), "format_version"), 0);
    H space{H5Screate(H5S_SCALAR), H5Sclose};
    H a{H5Acreate2(f.id(), "format_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose};
    int64_t v = 7;
    H5Awrite(a, H5T_NATIVE_INT64, &v);
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("format_version"), std::string::npos) << msg;
}

TEST_F(ResultFile, NotAnHdf5File) {
  const std::string p = path("scene.yaml");
  std::ofstream(p) << "surfaces: []\n";
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_EQ(msg, p + ": not an HDF5 file");
}

TEST_F(ResultFile, MissingFile) {
  const std::string p = path("absent.h5");
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------
// Sparse (CSR) view factors.

void attr(hid_t obj, const char* name, double v) {
  H space{H5Screate(H5S_SCALAR), H5Sclose};
  H a{H5Acreate2(obj, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  ASSERT_GE(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), 0) << name;
}
void attr(hid_t obj, const char* name, int64_t v) {
  H space{H5Screate(H5S_SCALAR), H5Sclose};
  H a{H5Acreate2(obj, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &v), 0) << name;
}
void attr(hid_t obj, const char* name, const char* v) {  // fixed-length string
  H type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type, std::strlen(v) + 1);
  H space{H5Screate(H5S_SCALAR), H5Sclose};
  H a{H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  ASSERT_GE(H5Awrite(a, type, v), 0) << name;
}

// Replaces the dense /view_factors of a vfsolve file by /view_factors_csr;
// with `r`, the group gets all of r's attributes (else only `tolerance`).
void make_csr(const std::string& p, const RowMatrix& F, int64_t shape_n,
              const ViewFactorResult* r = nullptr) {
  std::vector<int64_t> indptr{0}, indices;
  std::vector<double> data;
  for (Eigen::Index i = 0; i < F.rows(); ++i) {
    for (Eigen::Index j = 0; j < F.cols(); ++j)
      if (F(i, j) != 0) {
        indices.push_back(j);
        data.push_back(F(i, j));
      }
    indptr.push_back(int64_t(indices.size()));
  }
  File f(p);
  f.remove("/view_factors");
  H g{H5Gcreate2(f.id(), "/view_factors_csr", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  f.i64("/view_factors_csr/indptr", {indptr.size()}, indptr);
  f.i64("/view_factors_csr/indices", {indices.size()}, indices);
  f.f64("/view_factors_csr/data", {data.size()}, data);
  hsize_t two = 2;
  H space{H5Screate_simple(1, &two, nullptr), H5Sclose};
  H a{H5Acreate2(g, "shape", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  const int64_t shape[2] = {shape_n, shape_n};
  H5Awrite(a, H5T_NATIVE_INT64, shape);
  if (!r) {
    attr(g, "tolerance", 2.5e-5);
    return;
  }
  attr(g, "tolerance", r->tolerance);
  attr(g, "order", r->order);
  attr(g, "enforce", r->enforce.c_str());
  attr(g, "enclosure", r->enclosure);
  attr(g, "max_reciprocity_error", r->max_reciprocity_error);
  attr(g, "max_closure_error", r->max_closure_error);
  attr(g, "seconds", r->seconds);
  attr(g, "pairs", r->pairs);
  attr(g, "pairs_hard", r->pairs_hard);
  attr(g, "kernel_evaluations", r->kernel_evaluations);
  attr(g, "max_error_estimate", r->max_error_estimate);
  attr(g, "raw_max_closure_error", r->raw_max_closure_error);
  attr(g, "closure_iterations", r->closure_iterations);
  attr(g, "closure_max_relative_change", r->closure_max_relative_change);
}

TEST_F(ResultFile, CsrReadsBackDense) {
  const std::string p = path("csr.h5");
  auto r = make_result({3, 4});
  r.view_factors(0, 1) = 0;  // some structural zeros
  r.view_factors(2, 6) = 0;
  r.view_factors.row(4).setZero();  // an empty row
  write_result(p, r);
  make_csr(p, r.view_factors, 7);
  const auto back = read_result(p);
  expect_same(r.view_factors, back.view_factors, "view_factors");
  expect_same(r.surface_view_factors, back.surface_view_factors, "surface_view_factors");
  EXPECT_EQ(back.tolerance, 2.5e-5);  // attributes live on the group
  EXPECT_EQ(back.order, 0);           // missing ones get defaults
  EXPECT_EQ(back.enforce, "none");
  EXPECT_EQ(back.patch_area, r.patch_area);
}

TEST_F(ResultFile, CsrWithAllAttributesRoundTripsEveryField) {
  const std::string p = path("csr.h5");
  const auto r = make_result({2, 2, 1});
  write_result(p, r);
  make_csr(p, r.view_factors, 5, &r);
  expect_same(r, read_result(p));
}

TEST_F(ResultFile, CsrWithWrongShapeAttribute) {
  const std::string p = path("csr.h5");
  const auto r = make_result();
  write_result(p, r);
  make_csr(p, r.view_factors, 6);
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("'/view_factors_csr'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("attribute 'shape'"), std::string::npos) << msg;
}

TEST_F(ResultFile, CsrWithBadColumnIndex) {
  const std::string p = path("csr.h5");
  auto r = make_result();
  write_result(p, r);
  r.view_factors.setZero();
  r.view_factors(1, 2) = 0.5;
  make_csr(p, r.view_factors, 5);
  {
    File f(p);
    f.remove("/view_factors_csr/indices");
    f.i64("/view_factors_csr/indices", {1}, {9});
  }
  const std::string msg = input_error([&] { read_result(p); });
  EXPECT_NE(msg.find("dataset '/view_factors_csr/indices'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("9"), std::string::npos) << msg;
}

// A file written by h5py the way a user might: fixed-length byte strings,
// int32 integers, float32 areas, scipy-style int32 CSR, a bool attribute,
// most attributes missing.
TEST_F(ResultFile, ReadsFileWrittenByH5py) {
  if (!have_h5py()) GTEST_SKIP() << "h5py not available";
  const std::string p = path("user.h5");
  const std::string script = dir_ / "w.py";
  std::ofstream(script) << R"(import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "w") as f:
    f.attrs["format"] = np.bytes_(b"vfsolve")
    f.attrs["format_version"] = np.int32(1)
    f.attrs["scene"] = "surfaces: []\n"
    s = f.create_group("surfaces")
    s["name"] = np.array([b"a", b"bb  "], dtype="S6")
    s["area"] = np.array([1.0, 2.0])
    s["first_patch"] = np.array([0, 1], dtype=np.int32)
    s["patch_count"] = np.array([1, 2], dtype=np.int32)
    p = f.create_group("patches")
    p["surface"] = np.array([0, 1, 1], dtype=np.int32)
    p["area"] = np.array([1.0, 0.5, 1.5], dtype=np.float32)
    p["centroid"] = np.arange(9.0).reshape(3, 3)
    p["normal"] = np.eye(3)
    g = f.create_group("view_factors_csr")
    g["indptr"] = np.array([0, 2, 2, 3], dtype=np.int32)
    g["indices"] = np.array([1, 2, 0], dtype=np.int32)
    g["data"] = np.array([0.25, 0.5, 0.125])
    g.attrs["shape"] = np.array([3, 3], dtype=np.int32)
    g.attrs["enclosure"] = True
    g.attrs["enforce"] = "reciprocity"
    g.attrs["order"] = np.int16(8)
    f["surface_view_factors"] = np.array([[0.0, 0.75], [0.5, 0.0]])
)";
  ASSERT_EQ(run(std::string(kPython) + " " + quoted(script) + " " + quoted(p)), 0);
  const auto r = read_result(p);
  EXPECT_EQ(r.surface_names, (std::vector<std::string>{"a", "bb  "}));
  EXPECT_EQ(r.scene_text, "surfaces: []\n");
  EXPECT_EQ(r.first_patch, (std::vector<int64_t>{0, 1}));
  EXPECT_EQ(r.patch_count, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(r.patch_surface, (std::vector<int64_t>{0, 1, 1}));
  EXPECT_EQ(r.patch_area, (std::vector<double>{1.0, 0.5, 1.5}));
  EXPECT_EQ(r.patch_centroid(2, 1), 7.0);
  EXPECT_EQ(r.patch_normal(1, 1), 1.0);
  RowMatrix F = RowMatrix::Zero(3, 3);
  F(0, 1) = 0.25;
  F(0, 2) = 0.5;
  F(2, 0) = 0.125;
  expect_same(F, r.view_factors, "view_factors");
  EXPECT_EQ(r.surface_view_factors(0, 1), 0.75);
  EXPECT_EQ(r.enclosure, 1);
  EXPECT_EQ(r.enforce, "reciprocity");
  EXPECT_EQ(r.order, 8);
  EXPECT_EQ(r.tolerance, 0.0);  // default
  EXPECT_EQ(r.error_estimates.size(), 0);
}

// ---------------------------------------------------------------------------
// The layout checker script agrees with what write_result writes.

// Large runs hand the writer their estimates row by row (error_rows),
// stored in float32, each rounded up: read back, every one is the smallest
// float at or above the estimate, in each layout (contiguous N = 20, raw
// N = 150, chunked and compressed N = 320).
TEST_F(ResultFile, EstimateRowsAreFloat32RoundedUpInEveryLayout) {
  for (const std::vector<int64_t> counts : {std::vector<int64_t>{12, 8}, {90, 60}, {150, 170}}) {
    auto r = make_result(counts);
    const RowMatrix estimates = r.error_estimates;
    r.error_estimates = RowMatrix();
    r.error_rows.rows = r.error_rows.cols = estimates.rows();
    r.error_rows.fill = [&estimates](int64_t i0, int64_t i1, double* out) {
      std::copy(estimates.data() + i0 * estimates.cols(), estimates.data() + i1 * estimates.cols(), out);
    };
    const int64_t n = estimates.rows();
    const std::string p = path("rows" + std::to_string(n) + ".h5");
    write_result(p, r);
    const ViewFactorResult back = read_result(p);
    ASSERT_EQ(back.error_estimates.rows(), n);
    int rounded = 0;  // entries that float32 cannot hold: nearest would go down for about half
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < n; ++j) {
        const double e = estimates(i, j);
        const float got = float(back.error_estimates(i, j));
        ASSERT_EQ(double(got), back.error_estimates(i, j));
        ASSERT_GE(double(got), e) << n << ": " << i << ", " << j;
        ASSERT_LT(double(std::nextafter(got, -HUGE_VALF)), e) << n << ": " << i << ", " << j;
        rounded += double(got) != e;
      }
    EXPECT_GT(rounded, n * n / 2) << n;
    EXPECT_TRUE(back.view_factors == r.view_factors) << n;
  }
}

std::string checker() { return source_dir() + "/scripts/check_h5_layout.py"; }

TEST_F(ResultFile, PythonLayoutCheckAcceptsWrittenFile) {
  if (!have_h5py()) GTEST_SKIP() << "h5py not available";
  ASSERT_TRUE(fs::exists(checker())) << checker();
  const std::string p = path("r.h5");
  write_result(p, make_result());
  const std::string out = path("out.txt");
  EXPECT_EQ(run(std::string(kPython) + " " + quoted(checker()) + " " + quoted(p) + " >" +
                quoted(out) + " 2>&1"),
            0)
      << slurp(out);
  EXPECT_EQ(slurp(out), "layout ok: 5 patches, 2 surfaces\n");

  write_result(p, make_result({2, 3}, false));  // no /error_estimates: still fine
  EXPECT_EQ(run(std::string(kPython) + " " + quoted(checker()) + " " + quoted(p) + " >/dev/null"),
            0);
  const auto r = make_result({4, 1});
  write_result(p, r);
  make_csr(p, r.view_factors, 5, &r);  // sparse variant
  EXPECT_EQ(run(std::string(kPython) + " " + quoted(checker()) + " " + quoted(p) + " >" +
                quoted(out) + " 2>&1"),
            0)
      << slurp(out);
}

TEST_F(ResultFile, PythonLayoutCheckRejectsBrokenFile) {
  if (!have_h5py()) GTEST_SKIP() << "h5py not available";
  const std::string p = path("r.h5");
  write_result(p, make_result());
  {
    File f(p);
    f.remove("/view_factors");
    f.f64("/view_factors", {5, 4}, std::vector<double>(20, 0.1));
    f.remove("/surfaces/first_patch");
  }
  const std::string out = path("out.txt");
  EXPECT_EQ(run(std::string(kPython) + " " + quoted(checker()) + " " + quoted(p) + " >" +
                quoted(out) + " 2>&1"),
            1);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("/view_factors"), std::string::npos) << text;
  EXPECT_NE(text.find("/surfaces/first_patch"), std::string::npos) << text;
}

}  // namespace
