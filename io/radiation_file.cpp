// /radiation in a result file. Writing rebuilds the file rather than
// editing it in place: HDF5 does not give back the space of a deleted group,
// so a file radiated many times would grow, and an interrupted in-place edit
// could leave it corrupt. Every root object except /radiation is copied with
// H5Ocopy (chunking and compression kept), root attributes byte for byte.
#include "io/radiation_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/fsync_path.h"
#include "io/hdf5_handle.h"
#include "io/interrupt_safe_file.h"
#include "io/scene.h"

namespace vfs {
namespace {

using hdf5::Handle;

class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void check(herr_t rc, const std::string& what) {
  if (rc < 0) {
    const std::string why = hdf5::error_text();
    throw Failure(why.empty() ? what : what + ": " + why);
  }
}
Handle make(hid_t id, Handle::Closer closer, const std::string& what) {
  check(id < 0 ? -1 : 0, what);
  return Handle(id, closer);
}

Handle open_file(const std::string& path, unsigned flags) {
  Handle fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file properties");
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "cannot set file properties");
  if (flags == H5F_ACC_TRUNC)
    return make(H5Fcreate(path.c_str(), flags, H5P_DEFAULT, fapl.get()), H5Fclose,
                "cannot create '" + path + "'");
  return make(H5Fopen(path.c_str(), flags, fapl.get()), H5Fclose, "cannot open '" + path + "'");
}

// Length of the 1-D dataset `name`, which exists.
hsize_t length(hid_t file, const std::string& file_name, const char* name) {
  Handle ds(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) throw InputError(file_name + ": dataset '" + name + "': not a dataset");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
      H5Sget_simple_extent_dims(space.get(), &n, nullptr) < 0)
    throw InputError(file_name + ": dataset '" + name + "': expected a 1-D dataset");
  return n;
}

bool path_exists(hid_t file, const std::string& p) {
  size_t pos = 0;
  while (true) {
    pos = p.find('/', pos + 1);
    if (H5Lexists(file, p.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    if (pos == std::string::npos) return true;
  }
}

hsize_t surface_count(hid_t f, const std::string& path) {
  if (!path_exists(f, "/surfaces/name"))
    throw InputError(path + ": dataset '/surfaces/name': missing (not a vfsolve result file)");
  return length(f, path, "/surfaces/name");
}
hsize_t patch_count(hid_t f, const std::string& path) {
  if (!path_exists(f, "/patches/area"))
    throw InputError(path + ": dataset '/patches/area': missing (not a vfsolve result file)");
  return length(f, path, "/patches/area");
}

// ---------------------------------------------------------------------------
// Writing.

void copy_root_attributes(hid_t src, hid_t dst) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  };
  check(H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
        "cannot list the root attributes");
  for (const std::string& attr_name : names) {
    Handle a = make(H5Aopen(src, attr_name.c_str(), H5P_DEFAULT), H5Aclose,
                    "cannot open root attribute '" + attr_name + "'");
    const std::string what = "cannot copy root attribute '" + attr_name + "'";
    Handle type = make(H5Aget_type(a.get()), H5Tclose, what);
    Handle space = make(H5Aget_space(a.get()), H5Sclose, what);
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    std::vector<char> buf(size_t(points) * H5Tget_size(type.get()) + 1);
    check(H5Aread(a.get(), type.get(), buf.data()), what);
    Handle b = make(H5Acreate2(dst, attr_name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                               H5P_DEFAULT),
                    H5Aclose, what);
    const herr_t rc = H5Awrite(b.get(), type.get(), buf.data());
    if (H5Tdetect_class(type.get(), H5T_VLEN) > 0 || H5Tis_variable_str(type.get()) > 0)
#if H5_VERSION_GE(1, 12, 0)
      H5Treclaim(type.get(), space.get(), H5P_DEFAULT, buf.data());
#else
      H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buf.data());
#endif
    check(rc, what);
  }
}

void copy_root_objects_except_radiation(hid_t src, hid_t dst) {
  H5G_info_t info;
  check(H5Gget_info(src, &info), "cannot list the root objects");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(src, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0,
                                         H5P_DEFAULT);
    check(n < 0 ? -1 : 0, "cannot list the root objects");
    std::vector<char> name(size_t(n) + 1);
    H5Lget_name_by_idx(src, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                       H5P_DEFAULT);
    names.emplace_back(name.data());
  }
  for (const std::string& name : names)
    if (name != "radiation")
      check(H5Ocopy(src, name.c_str(), dst, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            "cannot copy '/" + name + "'");
}

class GroupWriter {
 public:
  GroupWriter(hid_t group, std::string prefix) : g_(group), prefix_(std::move(prefix)) {}

  void f64(const char* name, const double* data, std::vector<hsize_t> dims) const {
    const std::string what = "cannot write dataset '" + prefix_ + name + "'";
    Handle space = make(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, what);
    Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    if (dims.size() == 2 && dims[0] > 256) {  // big matrices: chunked and compressed
      std::vector<hsize_t> chunk{std::min<hsize_t>(dims[0], 256), std::min<hsize_t>(dims[1], 256)};
      check(H5Pset_chunk(dcpl.get(), 2, chunk.data()), what);
      if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) check(H5Pset_deflate(dcpl.get(), 4), what);
    }
    Handle ds = make(H5Dcreate2(g_, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                                H5P_DEFAULT),
                     H5Dclose, what);
    if (n > 0) check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
  }
  void f64(const char* name, const std::vector<double>& v) const { f64(name, v.data(), {v.size()}); }
  void f64(const char* name, const RowMatrix& m) const {
    f64(name, m.data(), {hsize_t(m.rows()), hsize_t(m.cols())});
  }

  Handle string_type() const {
    Handle t = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
    check(H5Tset_size(t.get(), H5T_VARIABLE), "cannot create a string type");
    check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "cannot create a string type");
    return t;
  }
  void strings(const char* name, const std::vector<std::string>& values) const {
    const std::string what = "cannot write dataset '" + prefix_ + name + "'";
    Handle type = string_type();
    std::vector<const char*> p;
    for (const auto& v : values) p.push_back(v.c_str());
    const hsize_t n = values.size();
    Handle space = make(H5Screate_simple(1, &n, nullptr), H5Sclose, what);
    Handle ds = make(H5Dcreate2(g_, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Dclose, what);
    if (n > 0) check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), what);
  }

  void attr(const char* name, hid_t file_type, hid_t mem_type, const void* value) const {
    const std::string what = "cannot write attribute '" + std::string(name) + "' of '" + prefix_ + "'";
    Handle space = make(H5Screate(H5S_SCALAR), H5Sclose, what);
    Handle a = make(H5Acreate2(g_, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, what);
    check(H5Awrite(a.get(), mem_type, value), what);
  }
  void attr(const char* name, double v) const { attr(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v); }
  void attr(const char* name, int64_t v) const { attr(name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v); }
  void attr(const char* name, const std::string& v) const {
    Handle type = string_type();
    const char* p = v.c_str();
    attr(name, type.get(), type.get(), &p);
  }

 private:
  hid_t g_;
  std::string prefix_;
};

void write_group(hid_t file, const RadiationData& d) {
  Handle g = make(H5Gcreate2(file, "radiation", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  "cannot create group '/radiation'");
  const GroupWriter w(g.get(), "/radiation/");
  w.f64("radiosity", d.radiosity);
  w.f64("net_flux", d.net_flux);
  w.f64("temperature", d.temperature);
  w.f64("irradiation", d.irradiation);
  w.f64("net_heat", d.net_heat);
  w.f64("emissivity", d.emissivity);
  w.strings("boundary", d.boundary);
  w.attr("ambient_temperature", d.ambient_temperature);
  w.attr("ambient_net_heat", d.ambient_net_heat);
  w.attr("energy_balance", d.energy_balance);
  w.attr("stefan_boltzmann", d.stefan_boltzmann);
  w.attr("solver", d.solver);
  w.attr("iterations", d.iterations);
  w.attr("relative_residual", d.relative_residual);
  if (!d.has_exchange) return;
  Handle x = make(H5Gcreate2(g.get(), "exchange", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Gclose, "cannot create group '/radiation/exchange'");
  const GroupWriter e(x.get(), "/radiation/exchange/");
  e.f64("gebhart", d.gebhart);
  e.f64("gebhart_ambient", d.gebhart_ambient);
  e.f64("conductance", d.conductance);
  e.f64("conductance_ambient", d.conductance_ambient);
  e.f64("surface_gebhart", d.surface_gebhart);
  e.f64("surface_gebhart_ambient", d.surface_gebhart_ambient);
  e.f64("surface_conductance", d.surface_conductance);
  e.f64("surface_conductance_ambient", d.surface_conductance_ambient);
}

void check_sizes(const std::string& path, const RadiationData& d, size_t N, size_t S) {
  auto need = [&](const char* name, size_t have, size_t want, const char* which) {
    if (have != want)
      throw std::runtime_error(path + ": cannot write /radiation: " + name + " has " +
                               std::to_string(have) + " entries, the file has " + which + " = " +
                               std::to_string(want));
  };
  need("radiosity", d.radiosity.size(), N, "N");
  need("net_flux", d.net_flux.size(), N, "N");
  need("temperature", d.temperature.size(), N, "N");
  need("irradiation", d.irradiation.size(), N, "N");
  need("net_heat", d.net_heat.size(), S, "S");
  need("emissivity", d.emissivity.size(), S, "S");
  need("boundary", d.boundary.size(), S, "S");
  if (!d.has_exchange) return;
  need("gebhart", size_t(d.gebhart.rows()), N, "N");
  need("gebhart columns", size_t(d.gebhart.cols()), N, "N");
  need("conductance", size_t(d.conductance.rows()), N, "N");
  need("conductance columns", size_t(d.conductance.cols()), N, "N");
  need("gebhart_ambient", d.gebhart_ambient.size(), N, "N");
  need("conductance_ambient", d.conductance_ambient.size(), N, "N");
  need("surface_gebhart", size_t(d.surface_gebhart.rows()), S, "S");
  need("surface_gebhart columns", size_t(d.surface_gebhart.cols()), S, "S");
  need("surface_conductance", size_t(d.surface_conductance.rows()), S, "S");
  need("surface_conductance columns", size_t(d.surface_conductance.cols()), S, "S");
  need("surface_gebhart_ambient", d.surface_gebhart_ambient.size(), S, "S");
  need("surface_conductance_ambient", d.surface_conductance_ambient.size(), S, "S");
}

// ---------------------------------------------------------------------------
// Reading.

// A variable-length string type in the character set `ds` is stored in.
Handle memory_string_type(hid_t ds) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  Handle stored(H5Dget_type(ds), H5Tclose);
  if (stored.valid() && H5Tget_class(stored.get()) == H5T_STRING)
    H5Tset_cset(type.get(), H5Tget_cset(stored.get()));
  return type;
}

class GroupReader {
 public:
  GroupReader(hid_t file, std::string path) : f_(file), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& ds, const std::string& what) const {
    throw InputError(path_ + ": dataset '" + ds + "': " + what);
  }
  bool has(const std::string& ds) const { return path_exists(f_, ds); }

  std::vector<double> f64(const std::string& ds, std::vector<hsize_t> expect) const {
    if (!has(ds)) fail(ds, "missing");
    Handle d(H5Dopen2(f_, ds.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(ds, "not a dataset");
    Handle space(H5Dget_space(d.get()), H5Sclose);
    std::vector<hsize_t> dims(size_t(std::max(0, H5Sget_simple_extent_ndims(space.get()))));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    if (dims != expect) {
      std::string want, got;
      for (hsize_t x : expect) want += (want.empty() ? "" : ", ") + std::to_string(x);
      for (hsize_t x : dims) got += (got.empty() ? "" : ", ") + std::to_string(x);
      fail(ds, "expected shape [" + want + "], found [" + got + "]");
    }
    hsize_t n = 1;
    for (hsize_t x : dims) n *= x;
    std::vector<double> v(n);
    if (n > 0 && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail(ds, "cannot read as float64: " + hdf5::error_text());
    return v;
  }
  RowMatrix matrix(const std::string& ds, hsize_t rows, hsize_t cols) const {
    const std::vector<double> v = f64(ds, {rows, cols});
    return Eigen::Map<const RowMatrix>(v.data(), Eigen::Index(rows), Eigen::Index(cols));
  }
  std::vector<std::string> strings(const std::string& ds, hsize_t n) const {
    Handle d(H5Dopen2(f_, ds.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(ds, "not a dataset");
    Handle type = memory_string_type(d.get());
    std::vector<char*> p(n, nullptr);
    Handle space(H5Dget_space(d.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != hssize_t(n)) fail(ds, "expected [S] entries");
    if (n > 0 && H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0)
      fail(ds, "cannot read as variable-length strings");
    std::vector<std::string> out;
    for (char* s : p) out.emplace_back(s ? s : "");
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(type.get(), space.get(), H5P_DEFAULT, p.data());
#else
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, p.data());
#endif
    return out;
  }
  template <class T>
  T attr(hid_t obj, const char* name, hid_t mem_type, T fallback) const {
    if (H5Aexists(obj, name) <= 0) return fallback;
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    T v = fallback;
    if (H5Aread(a.get(), mem_type, &v) < 0) return fallback;
    return v;
  }
  std::string attr_string(hid_t obj, const char* name) const {
    if (H5Aexists(obj, name) <= 0) return "";
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    {  // same character set as stored: HDF5 does not convert between them
      Handle stored(H5Aget_type(a.get()), H5Tclose);
      H5Tset_cset(type.get(), H5Tget_cset(stored.get()));
    }
    char* p = nullptr;
    if (H5Aread(a.get(), type.get(), &p) < 0) return "";
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }

 private:
  hid_t f_;
  std::string path_;
};

}  // namespace

void write_radiation(const std::string& path, const RadiationData& d) {
  hdf5::Quiet quiet;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw InputError(path + ": cannot open result file: no such file");
  }
  arm_temp_file(tmp);  // a SIGINT/SIGTERM from here on removes it (app/interrupt.cpp)
  try {
    Handle src = open_file(path, H5F_ACC_RDONLY);
    check_sizes(path, d, patch_count(src.get(), path), surface_count(src.get(), path));
    Handle dst = open_file(tmp, H5F_ACC_TRUNC);
    copy_root_attributes(src.get(), dst.get());
    copy_root_objects_except_radiation(src.get(), dst.get());
    write_group(dst.get(), d);
    check(H5Fflush(dst.get(), H5F_SCOPE_GLOBAL), "cannot flush '" + tmp + "'");
    check(dst.close(), "cannot close '" + tmp + "'");
    fsync_path(tmp, false);
  } catch (const InputError&) {
    std::remove(tmp.c_str());
    disarm_temp_file();
    throw;
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    disarm_temp_file();
    throw std::runtime_error(path + ": cannot write /radiation: " + e.what());
  }
  if (rename_armed_temp_file(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write /radiation: cannot rename '" + tmp +
                             "' to it: " + why);
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  fsync_path(parent.empty() ? "." : parent.string(), true);
}

RadiationData read_radiation(const std::string& path) {
  hdf5::Quiet quiet;
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw InputError(path + ": cannot open result file: no such file");
  }
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(path + ": not an HDF5 file");
  const hsize_t N = patch_count(file.get(), path), S = surface_count(file.get(), path);
  const GroupReader rd(file.get(), path);
  if (!rd.has("/radiation"))
    throw InputError(path + ": group '/radiation': missing (run `vfsolve radiate` first)");

  RadiationData d;
  d.radiosity = rd.f64("/radiation/radiosity", {N});
  d.net_flux = rd.f64("/radiation/net_flux", {N});
  d.temperature = rd.f64("/radiation/temperature", {N});
  d.net_heat = rd.f64("/radiation/net_heat", {S});
  if (rd.has("/radiation/irradiation")) d.irradiation = rd.f64("/radiation/irradiation", {N});
  if (rd.has("/radiation/emissivity")) d.emissivity = rd.f64("/radiation/emissivity", {S});
  if (rd.has("/radiation/boundary")) d.boundary = rd.strings("/radiation/boundary", S);

  Handle g(H5Gopen2(file.get(), "/radiation", H5P_DEFAULT), H5Gclose);
  d.ambient_temperature = rd.attr(g.get(), "ambient_temperature", H5T_NATIVE_DOUBLE, 0.0);
  d.ambient_net_heat = rd.attr(g.get(), "ambient_net_heat", H5T_NATIVE_DOUBLE, 0.0);
  d.energy_balance = rd.attr(g.get(), "energy_balance", H5T_NATIVE_DOUBLE, 0.0);
  d.stefan_boltzmann = rd.attr(g.get(), "stefan_boltzmann", H5T_NATIVE_DOUBLE, 0.0);
  d.relative_residual = rd.attr(g.get(), "relative_residual", H5T_NATIVE_DOUBLE, 0.0);
  d.iterations = rd.attr(g.get(), "iterations", H5T_NATIVE_INT64, int64_t(0));
  d.solver = rd.attr_string(g.get(), "solver");

  if (rd.has("/radiation/exchange")) {
    const std::string x = "/radiation/exchange/";
    d.has_exchange = true;
    d.gebhart = rd.matrix(x + "gebhart", N, N);
    d.conductance = rd.matrix(x + "conductance", N, N);
    d.gebhart_ambient = rd.f64(x + "gebhart_ambient", {N});
    d.conductance_ambient = rd.f64(x + "conductance_ambient", {N});
    d.surface_gebhart = rd.matrix(x + "surface_gebhart", S, S);
    d.surface_conductance = rd.matrix(x + "surface_conductance", S, S);
    d.surface_gebhart_ambient = rd.f64(x + "surface_gebhart_ambient", {S});
    d.surface_conductance_ambient = rd.f64(x + "surface_conductance_ambient", {S});
  }
  return d;
}

}  // namespace vfs
