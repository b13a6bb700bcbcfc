// `vfsolve run SCENE -o RESULT.h5`: compute, enforce, write, summarise.
#include <unistd.h>

#include <fmt/format.h>
#include <omp.h>

#include "app/commands.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"

namespace vfs::app {

namespace {

template <class E>
E parse_enum(const std::string& s, std::initializer_list<std::pair<const char*, E>> values) {
  for (auto& [name, v] : values)
    if (s == name) return v;
  throw InputError("unknown value '" + s + "'");  // CLI11 checked it already
}

}  // namespace

int run(const RunArgs& a) {
  Scene scene = load_scene(a.scene);
  SolverSettings& s = scene.solver;
  if (a.tol) s.tolerance = *a.tol;
  if (a.order) s.order = *a.order;
  if (a.enforce)
    s.enforce = parse_enum<Enforce>(*a.enforce, {{"none", Enforce::none},
                                                 {"reciprocity", Enforce::reciprocity},
                                                 {"closure", Enforce::closure}});
  if (a.obstruction)
    s.obstruction = parse_enum<Obstruction>(
        *a.obstruction, {{"auto", Obstruction::automatic}, {"on", Obstruction::on}, {"off", Obstruction::off}});
  if (a.enclosure)
    s.enclosure = parse_enum<Enclosure>(
        *a.enclosure, {{"auto", Enclosure::automatic}, {"true", Enclosure::yes}, {"false", Enclosure::no}});

  ComputeOptions opt;
  opt.solver = s;
  opt.threads = a.threads.value_or(0);
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  ComputeReport rep;
  const ViewFactorResult r = compute_view_factors(scene, opt, &rep);
  write_result(a.output, r);

  // Third-surface shadowing is not computed yet: say so wherever it could matter.
  bool blockers = false;
  for (const Surface& surf : scene.surfaces) blockers = blockers || surf.blocker;
  const bool may_shadow = rep.obstruction_possible;
  if (may_shadow && s.obstruction != Obstruction::off)
    fmt::print(stderr,
               "warning: {}: obstruction by third surfaces is not computed in this version; every "
               "pair is integrated unobstructed{}\n",
               a.scene, blockers ? ", and role: blocker surfaces have no effect" : "");

  if (!a.quiet) {
    const int threads = a.threads.value_or(omp_get_max_threads());
    fmt::print("vfsolve run: {} -> {}\n", a.scene, a.output);
    fmt::print("  surfaces {}, patches {}, pairs {} ({} culled, {} hard)\n", r.surface_names.size(),
               r.patch_area.size(), r.pairs, rep.pairs_culled, r.pairs_hard);
    fmt::print("  time {:.3f} s on {} threads, {:.3g} kernel evaluations\n", r.seconds, threads,
               double(r.kernel_evaluations));
    if (s.order > 0)
      fmt::print("  method: fixed {}-point Gauss (seed 2AI), no error estimate\n", s.order);
    else
      fmt::print("  estimated error: max {:.3g} per view factor (tolerance {:.3g})\n",
                 r.max_error_estimate, s.tolerance);
    for (const std::string& p : rep.hard_surface_pairs)
      fmt::print("  hard pair, tolerance not certified: {}\n", p);
    fmt::print("  enclosure: {}; raw max |1 - sum F| {:.3g}{}\n", rep.enclosure ? "closed" : "open",
               rep.raw_max_closure,
               rep.scaled ? fmt::format(", closure enforced ({} iterations, max change {:.3g})",
                                        rep.scaling_iterations, rep.scaling_max_relative_change)
                          : "");
    fmt::print("  obstruction: {}\n", may_shadow ? "possible, NOT computed (this version)" : "impossible here (two surfaces, or a convex planar arrangement)");
    fmt::print("  max reciprocity error {:.3g} ({}), max closure error {:.3g} ({})\n",
               r.max_reciprocity_error, rep.worst_reciprocity_pair.empty() ? "-" : rep.worst_reciprocity_pair,
               r.max_closure_error, rep.worst_closure_patch.empty() ? "-" : rep.worst_closure_patch);
  }
  return 0;
}

}  // namespace vfs::app
