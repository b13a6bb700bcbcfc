// Untrusted result files (io/result_file.cpp, read by `check` and by every
// command that reads results): NaN or inf inside, headers claiming huge
// datasets, truncated and byte-corrupted files. Each is read or refused with
// InputError naming the dataset (exit 2 from `check`), never a crash.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scratch_dir.h"
#include "io/result_file.h"
#include "io/scene.h"

namespace fs = std::filesystem;

namespace {

// Two surfaces of 1 and 2 patches, every value distinct and plausible.
vfs::ViewFactorResult small_result() {
  vfs::ViewFactorResult r;
  r.scene_text = "surfaces: []\n";
  r.surface_names = {"floor", "wall"};
  r.surface_area = {1.0, 2.0};
  r.first_patch = {0, 1};
  r.patch_count = {1, 2};
  r.patch_surface = {0, 1, 1};
  r.patch_area = {1.0, 1.0, 1.0};
  r.patch_centroid = vfs::RowMatrix::Constant(3, 3, 0.5);
  r.patch_normal = vfs::RowMatrix::Constant(3, 3, 0.25);
  r.view_factors = vfs::RowMatrix::Constant(3, 3, 0.125);
  r.surface_view_factors = vfs::RowMatrix::Constant(2, 2, 0.25);
  r.error_estimates = vfs::RowMatrix::Constant(3, 3, 1e-9);
  r.ambient_view_factors = {0.625, 0.625, 0.625};
  r.surface_ambient_view_factors = {0.5, 0.5};
  r.tolerance = 1e-6;
  return r;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The InputError message of reading `p`; "" (and a failure) otherwise.
std::string refusal(const std::string& p) {
  try {
    vfs::read_result(p);
  } catch (const vfs::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << p << ": read without complaint";
  return "";
}

class HostileResults : public vfs::testing::ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    good_ = path("good.h5");
    vfs::write_result(good_, small_result());
  }

  // Replaces dataset `name` of a copy of the good file with `make(file)`.
  template <class Make>
  std::string edited(const std::string& out, const char* name, Make make) {
    fs::copy_file(good_, path(out), fs::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(path(out).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(f, 0);
    if (name) EXPECT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0) << name;
    make(f);
    H5Fclose(f);
    return path(out);
  }

  static void f64(hid_t f, const char* name, std::vector<hsize_t> dims, const std::vector<double>& v) {
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
    const hid_t ds = H5Dcreate2(f, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    H5Dclose(ds);
    H5Sclose(space);
  }

  // A chunked dataset claiming `n` elements, nothing written: a tiny file.
  static void claimed(hid_t f, const char* name, hid_t type, hsize_t n) {
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    const hsize_t chunk = 1024;
    H5Pset_chunk(dcpl, 1, &chunk);
    const hid_t ds = H5Dcreate2(f, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    EXPECT_GE(ds, 0) << name;
    H5Dclose(ds);
    H5Pclose(dcpl);
    H5Sclose(space);
  }

  std::string good_;
};

TEST_F(HostileResults, NaNOrInfInsideIsRefusedNamingTheDatasetAndEntry) {
  std::vector<double> vf(9, 0.125);
  vf[5] = NAN;
  std::string m = refusal(edited("nan.h5", "/view_factors", [&](hid_t f) { f64(f, "/view_factors", {3, 3}, vf); }));
  EXPECT_NE(m.find("dataset '/view_factors': entry [1, 2] is NaN"), std::string::npos) << m;
  m = refusal(edited("inf.h5", "/patches/area", [&](hid_t f) { f64(f, "/patches/area", {3}, {1, -INFINITY, 1}); }));
  EXPECT_NE(m.find("dataset '/patches/area': entry [1] is infinite"), std::string::npos) << m;
  m = refusal(edited("nan_err.h5", "/error_estimates", [&](hid_t f) {
    std::vector<double> e(9, 1e-9);
    e[0] = NAN;
    f64(f, "/error_estimates", {3, 3}, e);
  }));
  EXPECT_NE(m.find("'/error_estimates': entry [0, 0] is NaN"), std::string::npos) << m;
  m = refusal(edited("nan_attr.h5", nullptr, [&](hid_t f) {
    const hid_t ds = H5Dopen2(f, "/view_factors", H5P_DEFAULT);
    H5Adelete(ds, "tolerance");
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(ds, "tolerance", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    const double nan = NAN;
    H5Awrite(a, H5T_NATIVE_DOUBLE, &nan);
    H5Aclose(a), H5Sclose(space), H5Dclose(ds);
  }));
  EXPECT_NE(m.find("attribute 'tolerance': NaN"), std::string::npos) << m;
}

TEST_F(HostileResults, CheckExits2NamingTheDataset) {
  std::vector<double> vf(9, 0.125);
  vf[1] = INFINITY;
  const std::string p = edited("inf.h5", "/view_factors", [&](hid_t f) { f64(f, "/view_factors", {3, 3}, vf); });
  const vfs::testing::CommandResult r = vfsolve("check " + p);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("dataset '/view_factors': entry [0, 1] is infinite"), std::string::npos)
      << r.output;
}

TEST_F(HostileResults, HeadersClaimingHugeDatasetsAreRefusedBeforeAllocating) {
  // 2^37 doubles (1 TiB) of patch areas, and 2^36 surface names.
  std::string m = refusal(edited("huge_area.h5", "/patches/area", [&](hid_t f) {
    claimed(f, "/patches/area", H5T_IEEE_F64LE, hsize_t(1) << 37);
  }));
  EXPECT_NE(m.find("dataset '/patches/area': too large to read into memory"), std::string::npos) << m;
  m = refusal(edited("huge_names.h5", "/surfaces/name", [&](hid_t f) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    claimed(f, "/surfaces/name", t, hsize_t(1) << 36);
    H5Tclose(t);
  }));
  EXPECT_NE(m.find("dataset '/surfaces/name': too large to read into memory"), std::string::npos) << m;
  // A CSR shape attribute of 4000 entries (as large as an object header allows).
  m = refusal(edited("csr_shape.h5", "/view_factors", [&](hid_t f) {
    const hid_t g = H5Gcreate2(f, "/view_factors_csr", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 4000;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t a = H5Acreate2(g, "shape", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(a, 0);
    H5Aclose(a), H5Sclose(space), H5Gclose(g);
  }));
  EXPECT_NE(m.find("attribute 'shape': expected a short list"), std::string::npos) << m;
}

TEST_F(HostileResults, TruncatedFilesAreRefused) {
  const std::string bytes = slurp(good_);
  for (int k = 0; k < 16; ++k) {
    const std::string p = path("cut.h5");
    std::ofstream(p, std::ios::binary) << bytes.substr(0, bytes.size() * k / 16);
    const std::string m = refusal(p);
    EXPECT_NE(m.find(p), std::string::npos) << m;
  }
}

// A small in-suite fuzz: single- and multi-byte corruption of a good file at
// seeded positions, each read in a child process. Read or refused (exit 2
// from the reader's crash guard when libhdf5 itself faults); never a crash,
// never another exception. A corrupted variable-length string length makes
// libhdf5 allocate and clear up to 4 GiB before it fails (seconds to a
// minute): such a child is stopped after 3 s and counted as slow.
TEST_F(HostileResults, CorruptedBytesAreReadOrRefusedNeverACrash) {
  const std::string bytes = slurp(good_);
  std::mt19937 rng(8);
  std::uniform_int_distribution<size_t> pos(0, bytes.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255), span(1, 8);
  const int inputs = 120;
  int read = 0, refused = 0, guarded = 0, slow = 0;
  const std::string p = path("corrupt.h5");
  for (int k = 0; k < inputs; ++k) {
    std::string b = bytes;
    const int n = k < inputs / 2 ? 1 : span(rng);
    const size_t at = pos(rng);
    for (int i = 0; i < n && at + size_t(i) < b.size(); ++i) b[at + size_t(i)] = char(byte(rng));
    std::ofstream(p, std::ios::binary) << b;
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::freopen("/dev/null", "w", stderr);
      alarm(3);
      try {
        vfs::read_result(p);
        _exit(0);
      } catch (const vfs::InputError&) {
        _exit(1);
      } catch (...) {
        _exit(3);
      }
    }
    int st = 0;
    ASSERT_EQ(waitpid(child, &st, 0), child);
    if (WIFSIGNALED(st) && WTERMSIG(st) == SIGALRM) {
      ++slow;
      continue;
    }
    ASSERT_TRUE(WIFEXITED(st)) << "input " << k << " (" << n << " bytes at " << at
                               << "): killed by signal " << WTERMSIG(st);
    const int code = WEXITSTATUS(st);
    ASSERT_NE(code, 3) << "input " << k << ": an exception other than InputError";
    (code == 0 ? read : code == 1 ? refused : guarded) += 1;
  }
  std::printf("corrupted files: %d read, %d refused, %d stopped by the HDF5 crash guard, %d slow\n",
              read, refused, guarded, slow);
  EXPECT_EQ(read + refused + guarded + slow, inputs);
}

TEST_F(HostileResults, H5pyWrittenNaNIsRefused) {
  if (std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-h5py not installed";
  const std::string p = path("py.h5");
  fs::copy_file(good_, p);
  const std::string py =
      "import h5py, numpy as np\n"
      "f = h5py.File('" + p + "', 'r+')\n"
      "del f['surface_view_factors']\n"
      "f['surface_view_factors'] = np.array([[0.25, np.nan], [0.25, 0.25]], dtype=np.float32)\n";
  std::ofstream(path("edit.py")) << py;
  ASSERT_EQ(std::system(("/usr/bin/python3 " + path("edit.py")).c_str()), 0);
  const std::string m = refusal(p);
  EXPECT_NE(m.find("dataset '/surface_view_factors': entry [0, 1] is NaN"), std::string::npos) << m;
}

}  // namespace
