// `vfsolve check RESULT.h5`: reciprocity and closure residuals of a result.
#include <algorithm>
#include <cmath>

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
  const RowMatrix& F = r.view_factors;
  const Residuals res = residuals(F, r.patch_area);
  const int n = int(F.rows());
  fmt::print("vfsolve check: {}\n", a.file);
  fmt::print("  patches {}, surfaces {}, enclosure {}\n", n, r.surface_names.size(),
             r.enclosure ? "yes" : "no");

  // Each rule collects its offenders; the worst few are printed by name.
  struct Offender {
    double badness, value;
    std::string where;
  };
  bool ok = true;
  auto report = [&](const std::string& rule, std::vector<Offender> v) {
    if (v.empty()) return;
    ok = false;
    std::sort(v.begin(), v.end(), [](const Offender& x, const Offender& y) {
      return x.badness > y.badness;
    });
    fmt::print("  VIOLATION {}: {} offender{}\n", rule, v.size(), v.size() == 1 ? "" : "s");
    for (size_t k = 0; k < v.size() && k < 10; ++k)
      fmt::print("    {} = {:.6g}\n", v[k].where, v[k].value);
    if (v.size() > 10) fmt::print("    ... and {} more\n", v.size() - 10);
  };

  std::vector<Offender> range, recip, closure, ambient;
  for (int i = 0; i < n; ++i) {
    const double sum = F.row(i).sum();
    for (int j = 0; j < n; ++j) {
      const double f = F(i, j);
      if (!(f >= 0 && f <= 1 + limit))
        range.push_back({std::isnan(f) ? INFINITY : std::max(-f, f - 1), f,
                         fmt::format("F[{} -> {}]", patch_name(r, i), patch_name(r, j))});
      if (j > i) {
        const double e = std::abs(r.patch_area[i] * f - r.patch_area[j] * F(j, i)) /
                         std::min(r.patch_area[i], r.patch_area[j]);
        if (!(e <= limit))
          recip.push_back({e, e, fmt::format("|A F - A F| / min A at {} / {}", patch_name(r, i),
                                             patch_name(r, j))});
      }
    }
    if (r.enclosure && !(std::abs(1 - sum) <= limit))
      closure.push_back({std::abs(1 - sum), sum, fmt::format("sum F[{} -> *]", patch_name(r, i))});
    if (!r.enclosure && !(1 - sum >= -limit))
      ambient.push_back({sum - 1, 1 - sum, fmt::format("1 - sum F[{} -> *]", patch_name(r, i))});
  }
  // A stored ambient dataset (files of other tools may lack it) must be ≥ 0 too.
  for (size_t i = 0; i < r.ambient_view_factors.size(); ++i)
    if (!(r.ambient_view_factors[i] >= -limit) && !r.enclosure && 1 - F.row(i).sum() >= -limit)
      ambient.push_back({-r.ambient_view_factors[i], r.ambient_view_factors[i],
                         fmt::format("/ambient_view_factors[{}]", patch_name(r, int(i)))});

  if (res.worst_reciprocity_row >= 0)
    fmt::print("  max reciprocity error {:.3g} at {} / {}\n", res.max_reciprocity,
               patch_name(r, res.worst_reciprocity_row), patch_name(r, res.worst_reciprocity_col));
  else
    fmt::print("  max reciprocity error 0\n");
  if (res.worst_closure_row >= 0)
    fmt::print("  max closure error {:.3g} at {}{}\n", res.max_closure,
               patch_name(r, res.worst_closure_row),
               r.enclosure ? "" : " (open scene: the remainder goes to the surroundings)");
  // Per surface: the row sums of the surface factors, and the ambient share.
  for (size_t k = 0; k < r.surface_names.size(); ++k) {
    const double sum = r.surface_view_factors.row(k).sum();
    fmt::print("  surface {:<20} sum F = {:.12f}, ambient = {:.12f}\n", r.surface_names[k], sum,
               k < r.surface_ambient_view_factors.size() ? r.surface_ambient_view_factors[k]
                                                          : 1 - sum);
  }
  report("0 <= F <= 1", std::move(range));
  report(fmt::format("reciprocity (limit {:.3g})", limit), std::move(recip));
  report(fmt::format("closure of an enclosure (limit {:.3g})", limit), std::move(closure));
  report(fmt::format("ambient >= 0 (limit {:.3g})", limit), std::move(ambient));
  fmt::print("  {} (limit {:.3g})\n", ok ? "ok" : "FAILED", limit);
  return ok ? 0 : 1;
}

}  // namespace vfs::app
