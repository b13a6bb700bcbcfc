// Obstruction benchmark: a closed unit cube with n × n patches a face and a
// horizontal 0.5 × 0.5 plate at its centre (two back-to-back rectangles,
// both radiating, n/2 × n/2 patches each). Prints, per n: wall and CPU time
// with the load, pairs per obstruction class, shadow rays, evaluations, peak
// memory, the raw row-sum error and the error against closed forms.
//   build/vfsolve_bench_obstruction [--tol X] [--threads N] n...
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/scene.h"
#include "solver/compute.h"
#include "bench/closed_forms.h"

namespace {

std::string cube_with_plate(int n) {
  const int m = std::max(1, n / 2);
  return fmt::format(R"(
surfaces:
  - {{name: z0, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], patches: [{0}, {0}]}}
  - {{name: z1, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0], patches: [{0}, {0}]}}
  - {{name: x0, type: rectangle, origin: [0, 0, 0], u: [0, 1, 0], v: [0, 0, 1], patches: [{0}, {0}]}}
  - {{name: x1, type: rectangle, origin: [1, 0, 0], u: [0, 0, 1], v: [0, 1, 0], patches: [{0}, {0}]}}
  - {{name: y0, type: rectangle, origin: [0, 0, 0], u: [0, 0, 1], v: [1, 0, 0], patches: [{0}, {0}]}}
  - {{name: y1, type: rectangle, origin: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1], patches: [{0}, {0}]}}
  - {{name: plate_up, type: rectangle, origin: [0.25, 0.25, 0.5], u: [0.5, 0, 0], v: [0, 0.5, 0], patches: [{1}, {1}]}}
  - {{name: plate_down, type: rectangle, origin: [0.25, 0.25, 0.5], u: [0, 0.5, 0], v: [0.5, 0, 0], patches: [{1}, {1}]}}
)",
                     n, m);
}

// Largest |F − exact| over the patch pairs of the scene that nothing can
// obstruct and the rectangle closed forms give (bench/closed_forms.h, view-
// factor algebra, independent of the solver): plate_up → ceiling (parallel,
// gap 0.5), plate_down → floor, and plate_up → the upper halves of the walls
// x = 1 and y = 0 (perpendicular, apart). Square patches: extents from
// centroid and area.
struct Reference {
  double max_error = 0;
  int pairs = 0;
};

Reference check_exact(const vfs::ViewFactorResult& r) {
  auto surface = [&](const char* name) {
    for (size_t k = 0; k < r.surface_names.size(); ++k)
      if (r.surface_names[k] == name) return int(k);
    return -1;
  };
  auto patches = [&](int s) {
    std::vector<int> v;
    for (int64_t k = 0; k < r.patch_count[s]; ++k) v.push_back(int(r.first_patch[s] + k));
    return v;
  };
  auto c = [&](int i, int axis) { return (long double)r.patch_centroid(i, axis); };
  auto h = [&](int i) { return 0.5L * std::sqrt((long double)r.patch_area[i]); };
  Reference ref;
  auto compare = [&](int i, int j, long double exchange) {
    const double exact = double(exchange / (long double)r.patch_area[i]);
    ref.max_error = std::max(ref.max_error, std::abs(r.view_factors(i, j) - exact));
    ++ref.pairs;
  };
  const int up = surface("plate_up"), down = surface("plate_down"), z0 = surface("z0"), z1 = surface("z1");
  const int x1 = surface("x1"), y0 = surface("y0");
  for (int i : patches(up)) {
    for (int j : patches(z1))
      compare(i, j, bench::parallel_exchange(c(i, 0) - h(i), c(i, 0) + h(i), c(i, 1) - h(i), c(i, 1) + h(i),
                                             c(j, 0) - h(j), c(j, 0) + h(j), c(j, 1) - h(j), c(j, 1) + h(j),
                                             0.5L));
    // Wall x = 1: distance from it X = 1 − x, height above the plate Z = z − 0.5.
    for (int j : patches(x1))
      if (c(j, 2) > 0.5L)
        compare(i, j, bench::perpendicular_exchange(1 - c(i, 0) - h(i), 1 - c(i, 0) + h(i), c(i, 1) - h(i),
                                                    c(i, 1) + h(i), c(j, 1) - h(j), c(j, 1) + h(j),
                                                    c(j, 2) - h(j) - 0.5L, c(j, 2) + h(j) - 0.5L));
    // Wall y = 0: distance Y = y, shared direction x.
    for (int j : patches(y0))
      if (c(j, 2) > 0.5L)
        compare(i, j, bench::perpendicular_exchange(c(i, 1) - h(i), c(i, 1) + h(i), c(i, 0) - h(i),
                                                    c(i, 0) + h(i), c(j, 0) - h(j), c(j, 0) + h(j),
                                                    c(j, 2) - h(j) - 0.5L, c(j, 2) + h(j) - 0.5L));
  }
  for (int i : patches(down))
    for (int j : patches(z0))
      compare(i, j, bench::parallel_exchange(c(i, 0) - h(i), c(i, 0) + h(i), c(i, 1) - h(i), c(i, 1) + h(i),
                                             c(j, 0) - h(j), c(j, 0) + h(j), c(j, 1) - h(j), c(j, 1) + h(j),
                                             0.5L));
  return ref;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  double l = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = -1;
    std::fclose(f);
  }
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  double tol = 1e-6;
  int threads = 0;
  std::vector<int> ns;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--tol") && k + 1 < argc) tol = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--threads") && k + 1 < argc) threads = std::atoi(argv[++k]);
    else ns.push_back(std::atoi(argv[k]));
  }
  if (ns.empty()) ns = {10, 20, 40};
  std::printf("tol %g; wall and CPU (user + sys) seconds of the computation; load = 1-min load average before/after\n", tol);
  std::printf("%4s %7s %9s %9s %11s %10s %9s %9s %8s %12s %9s %10s %10s %10s %8s\n", "n", "patches", "wall s",
              "CPU s", "load", "unobstr.", "hidden", "partly", "rays", "evaluations", "peak MiB", "max|1-row|",
              "est. max", "exact err", "(pairs)");
  for (int n : ns) {
    vfs::ComputeOptions opt;
    opt.solver.tolerance = tol;
    opt.solver.enforce = vfs::Enforce::none;  // the raw rows are what is measured
    opt.threads = threads;
    const vfs::Scene scene = vfs::parse_scene(cube_with_plate(n), "cube_with_plate.yaml");
    const double load0 = load_average(), cpu0 = cpu_seconds();
    const vfs::ViewFactorResult r = vfs::compute_view_factors(scene, opt);
    const double cpu = cpu_seconds() - cpu0, load1 = load_average();
    double row = 0;
    for (int i = 0; i < r.view_factors.rows(); ++i)
      row = std::max(row, std::abs(1.0 - r.view_factors.row(i).sum()));
    const Reference ref = check_exact(r);
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("%4d %7d %9.2f %9.2f %5.1f/%-5.1f %10lld %9lld %9lld %8.3g %12.4g %9.1f %10.3g %10.3g %10.3g %8d\n", n,
                int(r.view_factors.rows()), r.seconds, cpu, load0, load1, (long long)r.pairs_unobstructed,
                (long long)r.pairs_hidden, (long long)r.pairs_partly_obstructed, double(r.shadow_rays),
                double(r.kernel_evaluations), u.ru_maxrss / 1024.0, row, r.max_error_estimate, ref.max_error,
                ref.pairs);
    std::fflush(stdout);
  }
}
