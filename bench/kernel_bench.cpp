// Google Benchmark of the 2AI kernel (solver/kernel): point-pair evaluations
// per second on one core, for point sets of the sizes the solver uses.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "solver/far_kernel.h"
#include "solver/kernel.h"

namespace {

vfs::PointSet grid(int m, double z, double nz) {
  vfs::PointSet p;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      p.push(vfs::Vec3((a + 0.5) / m, (b + 0.5) / m, z), vfs::Vec3(0, 0, nz / (m * m)));
  return p;
}

void KernelSum(benchmark::State& state) {
  const int m = int(state.range(0));
  const vfs::PointSet a = grid(m, 0.0, 1.0), b = grid(m, 1.0, -1.0);
  for (auto _ : state) benchmark::DoNotOptimize(vfs::kernel_sum(a, b));
  state.counters["pairs/s"] = benchmark::Counter(double(a.size()) * b.size(), benchmark::Counter::kIsIterationInvariantRate);
}
// Orders 1, 2, 4, 8 and 16 per direction: n² points per side.
BENCHMARK(KernelSum)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16);

// The far-field run kernel as the cube 40 × 40 uses it: one patch's order-n
// points against a run of 1 600 patches (one face) at orders 2, 3 and 4.
void FarRunSum(benchmark::State& state) {
  const int order = int(state.range(0)), side = 40, count = side * side;
  const double h = 1.0 / side;
  const auto patch = [&](int p, double z, double nz) {
    vfs::PointSet s;
    const int u = p % side, v = p / side;
    for (int a = 0; a < order; ++a)
      for (int b = 0; b < order; ++b)
        s.push(vfs::Vec3((u + (a + 0.5) / order) * h, (v + (b + 0.5) / order) * h, z),
               vfs::Vec3(0, 0, nz * h * h / (order * order)));
    return s;
  };
  const vfs::PointSet a = patch(side * side / 2 + side / 2, 0.0, 1.0);
  vfs::PatchPoints run(order * order, count);
  for (int p = 0; p < count; ++p) run.set(p, patch(p, 1.0, -1.0));
  std::vector<double> out(count);
  for (auto _ : state) {
    vfs::far_run_sum(a, run, 0, count, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs/s"] = benchmark::Counter(double(a.size()) * run.q() * count,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(FarRunSum)->Arg(1)->Arg(2)->Arg(3)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
