// A pipe tilted a little over a plate, swept: radius 0.5, x ∈ [−1, 1], its
// axis at y = 0.3 rising by t from the height zc at x = −1, over the plate
// [−2, 2]², one patch each, enforce none. For every tilt t, every gap of the
// rim's lowest point over the plate (zc = R cos(atan t) + gap) and every
// tolerance it prints F(pipe → plate), its error against the long-double
// reference of the tilted pipe (tests/sphere_patch_polygon_reference.h,
// independent of the solver), the estimate, kernel evaluations and CPU
// time; "BAD" where the estimate is below the error, "UNCERTIFIED" where
// it is above the tolerance (docs/accuracy.md, "A pipe tilted a little").
//   tilted_pipe_sweep            exits 1 if any line is BAD or UNCERTIFIED
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/sphere_patch_polygon_reference.h"

namespace {

using namespace vfs;
using LD = long double;

LD reference_f(LD tilt, LD zc) {
  using reference::LDv;
  const LD m = std::sqrt(1 + tilt * tilt);
  const LDv axis = {1 / m, 0, tilt / m}, down = {tilt / m, 0, -1 / m};
  const std::vector<LDv> plate = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  return reference::cone_patch_to_polygon({-1, 0.3L, zc}, 0.5L, 0, down, reference::cross(axis, down), axis, 0, 2, 0,
                                          2 * std::numbers::pi_v<LD>, plate, 1e-13L);
}

}  // namespace

int main() {
  const double tilts[] = {0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3, 3e-3, 1e-2, 2e-2, 3e-2, 5e-2, 0.1, 0.3, 1, 3};
  const double gaps[] = {0, 1e-7, 1e-4};
  const double tols[] = {1e-6, 1e-8};
  int failed = 0;
  for (double tol : tols)
    for (double t : tilts)
      for (double gap : gaps) {
        const LD zc = 0.5L / std::sqrt(1 + LD(t) * t) + gap;
        const std::string yaml = fmt::format(
            "surfaces:\n  - {{name: plate, type: rectangle, origin: [-2, -2, 0], u: [4, 0, 0], v: [0, 4, 0]}}\n"
            "  - {{name: pipe, type: cylinder, center: [-1, 0.3, {:.17g}], axis: [1, 0, {:.17g}], radius: 0.5, "
            "height: 2}}\n",
            double(zc), t);
        ComputeOptions opt;
        opt.solver.tolerance = tol;
        opt.solver.enforce = Enforce::none;
        opt.threads = 1;
        ComputeReport report;
        const auto start = std::clock();
        const ViewFactorResult r = compute_view_factors(parse_scene(yaml, "tilted_pipe.yaml"), opt, &report);
        const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
        const double f = r.view_factors(1, 0), est = r.error_estimates(1, 0);
        const double err = std::abs(f - double(reference_f(t, zc)));
        const char* verdict = err > est ? "BAD" : est > tol ? "UNCERTIFIED" : "";
        failed += *verdict != 0;
        std::printf("tol %g tilt %-6g gap %-6g F %.12f error %.2e estimate %.2e evaluations %.3g cpu %.3f s %s\n", tol,
                    t, gap, f, err, est, double(r.kernel_evaluations), cpu, verdict);
      }
  std::printf("%d of %zu lines BAD or UNCERTIFIED\n", failed, std::size(tols) * std::size(tilts) * std::size(gaps));
  return failed ? 1 : 0;
}
