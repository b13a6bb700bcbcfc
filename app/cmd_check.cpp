// `vfsolve check RESULT.h5`: reciprocity and closure residuals of a result.
#include <fmt/format.h>

#include "app/commands.h"
#include "io/result_file.h"
#include "solver/enclosure.h"

namespace vfs::app {

namespace {

std::string patch_name(const ViewFactorResult& r, int i) {
  const int64_t s = r.patch_surface[i];
  return fmt::format("{}[{}]", r.surface_names[s], i - r.first_patch[s]);
}

}  // namespace

int check(const CheckArgs& a) {
  const ViewFactorResult r = read_result(a.file);
  const double limit = a.max_error.value_or(r.tolerance > 0 ? r.tolerance : 1e-6);
  const Residuals res = residuals(r.view_factors, r.patch_area);
  const int n = int(r.view_factors.rows());
  double fmin = 0, fmax = 0;
  int imin = -1, jmin = -1;
  if (n > 0) {
    fmin = r.view_factors.minCoeff(&imin, &jmin);
    fmax = r.view_factors.maxCoeff();
  }
  fmt::print("vfsolve check: {}\n", a.file);
  fmt::print("  patches {}, surfaces {}, enclosure {}\n", n, r.surface_names.size(),
             r.enclosure ? "yes" : "no");
  bool ok = true;
  if (res.worst_reciprocity_row >= 0) {
    fmt::print("  max reciprocity error {:.3g} at {} / {}\n", res.max_reciprocity,
               patch_name(r, res.worst_reciprocity_row), patch_name(r, res.worst_reciprocity_col));
    ok = ok && res.max_reciprocity <= limit;
  } else {
    fmt::print("  max reciprocity error 0\n");
  }
  if (res.worst_closure_row >= 0) {
    fmt::print("  max closure error {:.3g} at {}{}\n", res.max_closure,
               patch_name(r, res.worst_closure_row),
               r.enclosure ? "" : " (open scene: the remainder goes to the surroundings)");
    if (r.enclosure) ok = ok && res.max_closure <= limit;
  }
  // Per surface: the row sums of the surface factors.
  for (size_t s = 0; s < r.surface_names.size(); ++s)
    fmt::print("  surface {:<20} sum F = {:.12f}\n", r.surface_names[s], r.surface_view_factors.row(s).sum());
  if (n > 0 && (fmin < 0 || fmax > 1 + limit)) {
    fmt::print("  view factors out of [0, 1]: min {:.3g} at {} / {}, max {:.3g}\n", fmin,
               patch_name(r, imin), patch_name(r, jmin), fmax);
    ok = false;
  }
  fmt::print("  {} (limit {:.3g})\n", ok ? "ok" : "FAILED", limit);
  return ok ? 0 : 1;
}

}  // namespace vfs::app
