// vfsolve_bench: wall time, CPU time, peak memory and worst error against
// exact values for the scaling scenes of docs/performance.md.
//
//   vfsolve_bench cube N TOL [THREADS]   closed unit cube, N × N patches per face;
//                                        worst |F_ij − exact| over sampled rows
//   vfsolve_bench cylinder TOL           inside of a closed cylinder (r 1, h 2),
//                                        lateral [64,128], end disks [16,128]; row sums
//   vfsolve_bench box N TOL              outside of a box (N × N per face) and a
//                                        facing panel, sparse storage
//   vfsolve_bench convex_mesh M [box]    start-up of a mesh scene: the inside of a
//                                        UV sphere of 4 M (M − 1) facets, or of a
//                                        cube of 12 M² facets; times parsing and
//                                        nothing_can_block
//   vfsolve_bench write N [REPEATS] [PATH]  only the HDF5 write of a synthetic
//                                        dense result of the cube's shape
//                                        (6 N² patches), REPEATS times
//
// Times are of compute_view_factors (matrix, enforcement, residuals) and,
// separately, of writing the HDF5 result to /tmp.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <omp.h>

#include "bench/closed_forms.h"
#include "bench/convex_mesh.h"
#include "bench/synthetic_result.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/visibility.h"

namespace {

using vfs::ViewFactorResult;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

// Peak resident memory when compute_view_factors returned (before the write).
double compute_peak_mib = 0;
double write_cpu = 0;  // CPU seconds of the last timed write
vfs::ComputeReport last_report;  // of the last timed() run: its phase times

std::string cube_scene(int n, double tol) {
  struct Face { const char *name, *origin, *u, *v; };
  const Face faces[] = {{"floor", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"ceiling", "[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"wall_x0", "[0, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"wall_x1", "[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"wall_y0", "[0, 0, 0]", "[0, 0, 1]", "[1, 0, 0]"},
                        {"wall_y1", "[0, 1, 0]", "[1, 0, 0]", "[0, 0, 1]"}};
  std::string s = fmt::format("solver:\n  tolerance: {}\n  enclosure: true\nsurfaces:\n", tol);
  for (const Face& f : faces)
    s += fmt::format("  - name: {}\n    type: rectangle\n    origin: {}\n    u: {}\n    v: {}\n"
                     "    patches: [{}, {}]\n", f.name, f.origin, f.u, f.v, n, n);
  return s;
}

// The exact F_ij of two square patches of the unit cube (bench/closed_forms.h).
double exact_cube_factor(const ViewFactorResult& r, int i, int j, double h) {
  return bench::cube_patch_factor(&r.patch_centroid(i, 0), &r.patch_normal(i, 0), &r.patch_centroid(j, 0),
                                  &r.patch_normal(j, 0), h);
}

void print_common(const std::string& scene, const ViewFactorResult& r, double wall, double cpu,
                  double write_s, int threads) {
  const size_t n = r.patch_area.size();
  fmt::print("scene {}\n", scene);
  fmt::print("  patches {}, pairs {}, kernel evaluations {:.3g}, threads {}\n", n, r.pairs,
             double(r.kernel_evaluations), threads);
  fmt::print("  settings: tol {:g}, enforce {}, storage {}\n", r.tolerance, r.enforce,
             r.sparse ? "sparse" : "dense");
  fmt::print("  compute wall {:.3f} s, cpu {:.3f} s; HDF5 write {:.3f} s (cpu {:.3f} s)\n", wall, cpu, write_s,
             write_cpu);
  fmt::print("  of the compute: assembly {:.3f} s, estimates + enclosure rules + residuals {:.3f} s\n",
             last_report.assembly_seconds, last_report.finish_seconds);
  const double dense_mib = 8.0 * double(n) * double(n) / (1024.0 * 1024.0);
  fmt::print("  peak memory {:.1f} MiB (dense matrix would be {:.1f} MiB: {:.2f} x)\n", peak_mib(),
             dense_mib, peak_mib() / dense_mib);
  fmt::print("  peak memory at the end of compute {:.1f} MiB ({:.3f} x)\n", compute_peak_mib,
             compute_peak_mib / dense_mib);
  fmt::print("  estimated max error {:.3g}, max closure residual {:.3g}, max reciprocity {:.3g}\n",
             r.max_error_estimate, r.max_closure_error, r.max_reciprocity_error);
  fmt::print("  raw max closure residual {:.3g}, closure scaling iterations {}\n",
             r.raw_max_closure_error, r.closure_iterations);
}

template <class F>
ViewFactorResult timed(const vfs::Scene& scene, int threads, const vfs::SolverSettings& s, double& wall,
                       double& cpu, double& write_s, F&& configure) {
  vfs::ComputeOptions opt;
  opt.solver = s;
  opt.threads = threads;
  opt.matrix_up_to_bytes = 0;  // as `vfsolve run`: F only goes to the file
  configure(opt);
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  ViewFactorResult r = vfs::compute_view_factors(scene, opt, &last_report);
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cpu = cpu_seconds() - c0;
  compute_peak_mib = peak_mib();
  const double wc0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  vfs::write_result("/tmp/vfsolve_bench.h5", r);
  write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  write_cpu = cpu_seconds() - wc0;
  std::remove("/tmp/vfsolve_bench.h5");
  return r;
}

int cube(int n, double tol, int threads) {
  const vfs::Scene scene = vfs::parse_scene(cube_scene(n, tol), "cube.yaml");
  double wall, cpu, write_s;
  const ViewFactorResult r = timed(scene, threads, scene.solver, wall, cpu, write_s, [](auto&) {});
  print_common(fmt::format("closed unit cube, {0} x {0} patches per face", n), r, wall, cpu, write_s,
               threads);
  // Worst entry error over sampled rows (every row's 6N² columns would take
  // minutes of closed forms at N = 40), all columns of each.
  const int N = int(r.patch_area.size());
  const int rows = std::min(N, 240);
  const double h = 1.0 / n;
  double worst = 0;
  int wi = -1, wj = -1;
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < rows; ++k) {
    const int i = int((int64_t(k) * N) / rows);
    for (int j = 0; j < N; ++j) {
      if (r.patch_surface[i] == r.patch_surface[j]) continue;
      const double e = std::abs(r.F(i, j) - exact_cube_factor(r, i, j, h));
#pragma omp critical
      if (e > worst) worst = e, wi = i, wj = j;
    }
  }
  fmt::print("  worst |F_ij - exact| {:.3g} over {} sampled rows x {} columns (at {} -> {}); {}\n",
             worst, rows, N, wi, wj, worst <= tol ? "within tol" : "ABOVE tol");
  return worst <= tol ? 0 : 1;
}

int cylinder(double tol, int threads) {
  const std::string text = fmt::format(R"(solver:
  tolerance: {}
  enclosure: auto
surfaces:
  - name: lateral
    type: cylinder
    center: [0, 0, 0]
    axis: [0, 0, 1]
    radius: 1
    height: 2
    patches: [64, 128]
    flip: true
  - name: bottom
    type: disk
    center: [0, 0, 0]
    normal: [0, 0, 1]
    radius: 1
    patches: [16, 128]
  - name: top
    type: disk
    center: [0, 0, 2]
    normal: [0, 0, -1]
    radius: 1
    patches: [16, 128]
)", tol);
  const vfs::Scene scene = vfs::parse_scene(text, "cylinder.yaml");
  double wall, cpu, write_s;
  vfs::SolverSettings s = scene.solver;
  s.enforce = vfs::Enforce::none;
  const ViewFactorResult r = timed(scene, threads, s, wall, cpu, write_s, [](auto&) {});
  print_common("inside of a closed cylinder r 1, h 2 (lateral 64 x 128, disks 16 x 128 each)", r,
               wall, cpu, write_s, threads);
  double worst = 0;
  const int64_t N = int64_t(r.patch_area.size());
  std::vector<double> row(static_cast<size_t>(N));
  for (int64_t i = 0; i < N; ++i) {
    r.rows(i, i + 1, row.data());
    double sum = 0.0;
    for (double f : row) sum += f;
    worst = std::max(worst, std::abs(1.0 - sum));
  }
  fmt::print("  raw (unenforced) max |1 - row sum| {:.3g}; pairs flagged hard {}\n", worst, r.pairs_hard);
  // Coaxial parallel disks (Howell C-41): R = r/h for both, X = 1 + (1 + R²)/R²,
  // F = (X − √(X² − 4))/2.
  const double R = 1.0 / 2.0, Xc = 1.0 + (1.0 + R * R) / (R * R);
  const double exact = 0.5 * (Xc - std::sqrt(Xc * Xc - 4.0));
  fmt::print("  bottom -> top {:.12f}, exact {:.12f}, error {:.3g}\n", r.surface_view_factors(1, 2),
             exact, std::abs(r.surface_view_factors(1, 2) - exact));
  return 0;
}

// A closed box seen from outside (6 faces of n × n patches, fronts outward:
// every pair of its patches faces away, culled before any evaluation) and a
// 1 × 1 panel of 10 × 10 patches facing one face at distance 0.5: the
// matrix is sparse, nnz ≈ 2 × 100 × n². Stored sparse.
int box_and_panel(int n, double tol, int threads) {
  struct Face { const char *name, *origin, *u, *v; };
  // The unit cube [0,1]^3 with u × v pointing outwards.
  const Face faces[] = {{"bottom", "[0, 0, 0]", "[0, 1, 0]", "[1, 0, 0]"},
                        {"top", "[0, 0, 1]", "[1, 0, 0]", "[0, 1, 0]"},
                        {"x0", "[0, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"},
                        {"x1", "[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"},
                        {"y0", "[0, 0, 0]", "[1, 0, 0]", "[0, 0, 1]"},
                        {"y1", "[0, 1, 0]", "[0, 0, 1]", "[1, 0, 0]"}};
  std::string s = fmt::format("solver:\n  tolerance: {}\n  storage: sparse\n  enforce: none\nsurfaces:\n", tol);
  for (const Face& f : faces)
    s += fmt::format("  - name: {}\n    type: rectangle\n    origin: {}\n    u: {}\n    v: {}\n"
                     "    patches: [{}, {}]\n", f.name, f.origin, f.u, f.v, n, n);
  // Panel at z = 1.5 above the top face, facing down.
  s += "  - name: panel\n    type: rectangle\n    origin: [0, 0, 1.5]\n    u: [0, 1, 0]\n"
       "    v: [1, 0, 0]\n    patches: [10, 10]\n";
  const vfs::Scene scene = vfs::parse_scene(s, "box_and_panel.yaml");
  double wall, cpu, write_s;
  const ViewFactorResult r = timed(scene, threads, scene.solver, wall, cpu, write_s, [](auto&) {});
  print_common(fmt::format("outside of a closed box ({0} x {0} patches per face) and a facing "
                           "10 x 10 panel, sparse", n), r, wall, cpu, write_s, threads);
  fmt::print("  stored entries {} ({:.4f} % of N^2), pairs culled before evaluation: see pairs - stored\n",
             r.view_factors_sparse.nonZeros(),
             100.0 * double(r.view_factors_sparse.nonZeros()) /
                 (double(r.patch_area.size()) * double(r.patch_area.size())));
  // Panel to top face, exact: aligned unit squares at gap 0.5.
  const double exact = double(bench::parallel_exchange(0, 1, 0, 1, 0, 1, 0, 1, 0.5));
  fmt::print("  panel -> top {:.12f}, exact {:.12f}, error {:.3g}\n", r.surface_view_factors(6, 1),
             exact, std::abs(r.surface_view_factors(6, 1) - exact));
  return 0;
}

// Parsing and the "can anything block?" check of a large closed convex mesh.
int convex_mesh(int m, bool box) {
  const std::string stl = "/tmp/vfsolve_bench_sphere.stl";
  const long facets = box ? bench::write_inward_box_stl(stl, m) : bench::write_inward_sphere_stl(stl, m);
  const auto t0 = std::chrono::steady_clock::now();
  const vfs::Scene scene = vfs::parse_scene(
      "surfaces:\n  - {name: sphere, type: mesh, file: vfsolve_bench_sphere.stl}\n", "/tmp/sphere.yaml");
  const auto t1 = std::chrono::steady_clock::now();
  const bool nothing = vfs::nothing_can_block(scene);
  const auto t2 = std::chrono::steady_clock::now();
  std::remove(stl.c_str());
  using seconds = std::chrono::duration<double>;
  fmt::print("inside of a {}, {} facets: parse {:.3f} s, nothing_can_block {:.3f} s ({})\n", box ? "box" : "UV sphere", facets,
             seconds(t1 - t0).count(), seconds(t2 - t1).count(), nothing ? "true" : "false");
  return 0;
}

// Times write_result alone, back to back, on one synthetic result.
int write_only(int n, int repeats, const std::string& path) {
  const ViewFactorResult r = bench::synthetic_cube_result(n);
  const double n_patches = double(r.patch_area.size());
  fmt::print("synthetic dense result, {} patches: /view_factors {:.0f} MB + /error_estimates (float32) {:.0f} MB -> {}\n",
             r.patch_area.size(), 8e-6 * n_patches * n_patches, 4e-6 * n_patches * n_patches, path);
  for (int k = 0; k < repeats; ++k) {
    const double c0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    vfs::write_result(path, r);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    fmt::print("  HDF5 write {:.3f} s wall, {:.3f} s cpu\n", wall, cpu_seconds() - c0);
    std::fflush(stdout);
  }
  std::remove(path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  try {
    if (what == "cube" && argc >= 4)
      return cube(std::atoi(argv[2]), std::atof(argv[3]), argc > 4 ? std::atoi(argv[4]) : omp_get_max_threads());
    if (what == "cylinder" && argc >= 3)
      return cylinder(std::atof(argv[2]), argc > 3 ? std::atoi(argv[3]) : omp_get_max_threads());
    if (what == "box" && argc >= 4)
      return box_and_panel(std::atoi(argv[2]), std::atof(argv[3]),
                           argc > 4 ? std::atoi(argv[4]) : omp_get_max_threads());
    if (what == "convex_mesh" && argc >= 3)
      return convex_mesh(std::atoi(argv[2]), argc > 3 && std::string(argv[3]) == "box");
    if (what == "write" && argc >= 3)
      return write_only(std::atoi(argv[2]), argc > 3 ? std::atoi(argv[3]) : 3,
                        argc > 4 ? argv[4] : "/tmp/vfsolve_bench_write.h5");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfsolve_bench: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr,
               "usage: vfsolve_bench cube N TOL [THREADS] | cylinder TOL [THREADS] | "
               "box N TOL [THREADS] | convex_mesh M [box] | write N [REPEATS] [PATH]\n");
  return 2;
}
