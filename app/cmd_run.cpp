// `vfsolve run SCENE -o RESULT.h5`: compute, enforce, write, summarise.
#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>
#include <omp.h>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/output_path.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/compute.h"
#include "solver/enclosure.h"
#include "solver/numeric_range.h"
#include "solver/resource_estimate.h"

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
  std::vector<std::string> inputs{a.scene};
  for (const Surface& surf : scene.surfaces) inputs.push_back(surf.source_file);
  refuse_bad_output(a.output, inputs);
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

  if (a.storage) s.storage = *a.storage == "sparse" ? Storage::sparse : Storage::dense;
  if (a.drop) s.drop = *a.drop;
  refuse_unresolvable_geometry(scene, s.tolerance);
  // Refuse what cannot fit before a single patch is made.
  const ResourceEstimate need =
      estimate_resources(scene, a.threads.value_or(omp_get_max_threads()), store_kind(scene, s));
  refuse_if_too_large(scene, need);
  if (!a.quiet && need.seconds > 60)
    fmt::print(stderr, "note: {}: {} patches: {}\n", a.scene, need.patches,
               describe(need, a.threads.value_or(omp_get_max_threads())));

  ComputeOptions opt;
  opt.solver = s;
  opt.threads = a.threads.value_or(0);
  opt.matrix_up_to_bytes = 0;  // F only goes to the file: keep it packed
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  install_interrupt_handlers();
  opt.cancel = &interrupt_flag();
  ComputeReport rep;
  ViewFactorResult r;
  std::string closure_impossible;  // why enforcing closure failed, reported below
  try {
    r = compute_view_factors(scene, opt, &rep);
  } catch (const ClosureImpossible& e) {
    closure_impossible = e.what();
  } catch (const Cancelled& c) {
    const int signo = interrupt_flag().load();
    fmt::print(stderr,
               "vfsolve run: interrupted ({}) after {} of {} patch rows ({} patch pairs "
               "integrated); nothing written, {} untouched\n",
               signal_name(signo), c.rows_done, c.rows, c.pairs_done, a.output);
    return 128 + signo;
  }
  if (const int signo = interrupt_flag().load()) {
    fmt::print(stderr, "vfsolve run: interrupted ({}) after the computation; nothing written, {} untouched\n",
               signal_name(signo), a.output);
    return 128 + signo;
  }

  for (const std::string& name : rep.sees_nothing)
    fmt::print(stderr, "warning: {}: surface '{}' front side sees nothing: is `flip` needed?\n",
               a.scene, name);
  for (const ComputeReport::Flip& f : rep.flip_suspects)
    if (std::find(rep.sees_nothing.begin(), rep.sees_nothing.end(), f.name) == rep.sees_nothing.end())
      fmt::print(stderr,
                 "warning: {}: surface '{}' front side sees {:.3g} of the scene, its back side "
                 "about {:.3g}: is `flip` needed?\n",
                 a.scene, f.name, f.front, f.back);
  // A scene declared closed that is far from closed: refuse rather than hide it.
  if (s.enclosure == Enclosure::yes && !rep.far_from_closed.empty()) {
    std::string names;
    for (size_t k = 0; k < rep.far_from_closed.size() && k < 5; ++k)
      names += fmt::format("{}'{}' (|1 - sum F| up to {:.3g})", k ? ", " : "",
                           rep.far_from_closed[k].first, rep.far_from_closed[k].second);
    if (rep.far_from_closed.size() > 5) names += fmt::format(" and {} more", rep.far_from_closed.size() - 5);
    const double limit = closure_refusal_threshold(s.tolerance);
    if (!a.force_closure) {
      fmt::print(stderr,
                 "error: {}: declared an enclosure, but raw row sums miss 1 by more than {:.3g} "
                 "at {}: an open scene, a flipped surface or a gap; nothing written (use "
                 "--force-closure to scale it anyway, or `enclosure: auto`)\n",
                 a.scene, limit, names);
      return 1;
    }
    fmt::print(stderr,
               "warning: {}: --force-closure: raw row sums miss 1 by more than {:.3g} at {}; "
               "closure enforced anyway\n",
               a.scene, limit, names);
  }
  if (!closure_impossible.empty()) {
    fmt::print(stderr, "error: {}: {}; nothing written, {} untouched (--enforce none keeps the raw rows)\n",
               a.scene, closure_impossible, a.output);
    return 1;
  }
  write_result(a.output, r);

  // Obstruction switched off where a third surface could matter: say so.
  if (rep.obstruction_possible && !rep.obstruction_computed)
    fmt::print(stderr,
               "warning: {}: obstruction: off, but third surfaces may block lines of sight here; "
               "every pair is integrated unobstructed\n",
               a.scene);

  if (!a.quiet) {
    const int threads = a.threads.value_or(omp_get_max_threads());
    fmt::print("vfsolve run: {} -> {}\n", a.scene, a.output);
    fmt::print("  surfaces {}, patches {}, pairs {} ({} culled, {} hard)\n", r.surface_names.size(),
               r.patch_area.size(), r.pairs, rep.pairs_culled, r.pairs_hard);
    fmt::print("  time {:.3f} s on {} thread{}, {:.3g} kernel evaluations\n", r.seconds, threads,
               threads == 1 ? "" : "s", double(r.kernel_evaluations));
    if (s.order > 0)
      fmt::print("  method: fixed {}-point Gauss (seed 2AI), no error estimate\n", s.order);
    else
      fmt::print("  estimated error: max {:.3g} per view factor (tolerance {:.3g}){}\n",
                 r.max_error_estimate, s.tolerance,
                 r.max_error_estimate > s.tolerance ? ": above the tolerance, not certified" : "");
    if (s.storage == Storage::sparse)
      fmt::print("  storage: sparse, {} stored view factors ({:.3g} % of N^2)\n",
                 r.view_factors_sparse.nonZeros(),
                 r.patch_area.empty() ? 0.0 : 100.0 * double(r.view_factors_sparse.nonZeros()) /
                     (double(r.patch_area.size()) * double(r.patch_area.size())));
    if (r.drop_threshold > 0)
      fmt::print("  dropped {} view factors below {:.3g} (largest {:.3g}), symmetrically in A_i F_ij "
                 "(reciprocity kept){}\n",
                 r.dropped_entries, r.drop_threshold, r.dropped_max,
                 rep.scaled ? "; closure restored by the enforcement below" : "");
    for (const std::string& p : rep.hard_surface_pairs)
      fmt::print("  hard pair, tolerance not certified: {}\n", p);
    fmt::print("  enclosure: {} ({}); raw max |1 - sum F| {:.3g}{}\n",
               rep.enclosure ? "closed" : "open",
               s.enclosure == Enclosure::automatic ? "decided from the raw row sums" : "declared",
               rep.raw_max_closure,
               rep.scaled ? fmt::format(" -> {:.3g} after closure enforcement ({} iterations, "
                                        "max relative change of an entry {:.3g})",
                                        r.max_closure_error, rep.scaling_iterations,
                                        rep.scaling_max_relative_change)
                          : "");
    if (!rep.enclosure && !rep.open_surfaces.empty()) {
      std::string names;
      for (size_t k = 0; k < rep.open_surfaces.size(); ++k)
        names += (k ? ", " : "") + rep.open_surfaces[k];
      fmt::print("  open: rows do not sum to 1 at surfaces {}; the remainder goes to the "
                 "surroundings (/ambient_view_factors)\n",
                 names);
    }
    if (rep.obstruction_computed)
      fmt::print("  obstruction: pairs {} unobstructed, {} hidden, {} partly obstructed; {:.3g} shadow rays\n",
                 r.pairs_unobstructed, r.pairs_hidden, r.pairs_partly_obstructed, double(r.shadow_rays));
    else
      fmt::print("  obstruction: not computed ({})\n", rep.obstruction_possible
                     ? "obstruction: off" : "nothing can stand between two surfaces here, no ray needed");
    fmt::print("  max reciprocity error {:.3g} ({}), max closure error {:.3g} ({})\n",
               r.max_reciprocity_error, rep.worst_reciprocity_pair.empty() ? "-" : rep.worst_reciprocity_pair,
               r.max_closure_error, rep.worst_closure_patch.empty() ? "-" : rep.worst_closure_patch);
  }
  if (const int signo = interrupt_flag().load()) {
    fmt::print(stderr, "vfsolve run: {} arrived after {} was complete; it is kept\n",
               signal_name(signo), a.output);
    return 128 + signo;
  }
  return 0;
}

}  // namespace vfs::app
