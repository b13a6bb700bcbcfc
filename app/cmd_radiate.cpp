// `vfsolve radiate RESULT.h5 [-s SCENE]`: grey diffuse heat exchange on the
// file's view factors, written to /radiation (and /radiation/exchange).
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/interrupt.h"
#include "io/radiation_file.h"
#include "io/result_file.h"
#include "io/scene.h"
#include "solver/gebhart.h"
#include "solver/radiosity.h"

namespace vfs::app {
namespace {

// An open scene needs ambient_temperature once a patch sends more than this
// to the surroundings (below it the share is integration round-off).
constexpr double kOpenShare = 1e-9;

struct SceneSource {
  Scene scene;
  std::string label;  // names the scene in messages
};

SceneSource scene_for(const RadiateArgs& a, const ViewFactorResult& r) {
  if (!a.scene.empty()) return {load_scene(a.scene), a.scene};
  if (r.scene_text.empty())
    throw InputError(a.file + ": attribute 'scene': missing or empty; give the scene with -s");
  const std::string label = a.file + " (its 'scene' attribute)";
  return {parse_stored_scene(r.scene_text, label), label};
}

LinearSolver solver_choice(const std::string& s) {
  if (s == "direct") return LinearSolver::direct;
  if (s == "iterative") return LinearSolver::iterative;
  return LinearSolver::automatic;
}

}  // namespace

int radiate(const RadiateArgs& a) {
  install_interrupt_handlers();  // a signal: nothing written, the result file untouched
  const ViewFactorResult r = read_result(a.file);
  const SceneSource src = scene_for(a, r);
  const std::string& where = src.label;
  const size_t S = r.surface_names.size(), N = r.patch_area.size();

  // Each surface of the file, by name, in the scene; its radiative data complete.
  std::map<std::string, const Surface*> by_name;
  for (const Surface& s : src.scene.surfaces) by_name[s.name] = &s;
  std::vector<const Surface*> surf(S);
  for (size_t k = 0; k < S; ++k) {
    const std::string& name = r.surface_names[k];
    auto it = by_name.find(name);
    if (it == by_name.end() || it->second->blocker)
      throw InputError(where + ": surface '" + name + "' of " + a.file +
                       " is not a radiating surface of this scene");
    const Surface& s = *it->second;
    if (!s.emissivity)
      throw InputError(where + ": surface '" + name +
                       "': field 'emissivity': missing; radiate needs it, in (0, 1]");
    if (!s.temperature && !s.heat_flux)
      throw InputError(where + ": surface '" + name +
                       "': fields 'temperature', 'heat_flux': neither given; radiate needs one "
                       "(K, or W/m² net leaving)");
    if (s.patch_count() != r.patch_count[k])
      fmt::print(stderr,
                 "warning: {}: surface '{}' has {} patches here but {} in {}: the scene may not "
                 "be the one the view factors were computed from\n",
                 where, name, s.patch_count(), r.patch_count[k], a.file);
    surf[k] = &s;
  }
  for (const Surface& s : src.scene.surfaces)
    if (!s.blocker && std::find(r.surface_names.begin(), r.surface_names.end(), s.name) ==
                          r.surface_names.end())
      fmt::print(stderr, "warning: {}: surface '{}' is not in {}; ignored\n", where, s.name, a.file);

  // Open scenes exchange with the surroundings, which then need a temperature.
  std::vector<PatchCondition> cond(N);
  for (size_t k = 0; k < S; ++k)
    for (int64_t i = r.first_patch[k]; i < r.first_patch[k] + r.patch_count[k]; ++i) {
      const Surface& s = *surf[k];
      cond[size_t(i)] = {*s.emissivity, bool(s.temperature),
                         s.temperature ? *s.temperature : *s.heat_flux};
    }
  std::vector<std::pair<double, std::string>> open;  // worst ambient share per surface
  for (size_t k = 0; k < S; ++k) {
    double worst = 0;
    for (int64_t i = r.first_patch[k]; i < r.first_patch[k] + r.patch_count[k]; ++i)
      worst = std::max(worst, 1.0 - r.view_factors.row(i).sum());
    if (worst > kOpenShare) open.emplace_back(worst, r.surface_names[k]);
  }
  if (!open.empty() && !src.scene.ambient_temperature) {
    std::sort(open.rbegin(), open.rend());
    std::string names;
    for (size_t k = 0; k < open.size() && k < 5; ++k)
      names += fmt::format("{}'{}' ({:.3g})", k ? ", " : "", open[k].second, open[k].first);
    throw InputError(where + ": field 'ambient_temperature': missing; the scene is open (share "
                     "going to the surroundings: " + names +
                     "), give the surroundings' temperature in K (0 for none)");
  }
  const double t_amb = src.scene.ambient_temperature.value_or(0.0);

  RadiosityOptions opt;
  opt.solver = solver_choice(a.solver);
  RadiosityResult sol;
  try {
    sol = solve_radiosity(r.view_factors, r.patch_area, cond, t_amb, opt);
  } catch (const InfeasibleFlux& e) {
    const std::string name = r.surface_names[size_t(r.patch_surface[size_t(e.patch)])];
    throw InputError(fmt::format(
        "{}: surface '{}': field 'heat_flux': {} W/m² cannot leave patch {}: it would need an "
        "emissive power of {:.6g} W/m² (below 0 K)",
        where, name, cond[size_t(e.patch)].value, e.patch, e.emissive_power));
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what() + "; give at least one surface a 'temperature'");
  }

  RadiationData d;
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  d.radiosity = vec(sol.radiosity);
  d.irradiation = vec(sol.irradiation);
  d.net_flux = vec(sol.net_flux);
  d.temperature = vec(sol.temperature);
  d.net_heat.assign(S, 0.0);
  double sum_abs = std::abs(sol.ambient_net_heat), total = 0;
  for (size_t i = 0; i < N; ++i) {
    const double q = r.patch_area[i] * sol.net_flux(Eigen::Index(i));
    d.net_heat[size_t(r.patch_surface[i])] += q;
    sum_abs += std::abs(q);
  }
  for (size_t k = 0; k < S; ++k) {
    total += d.net_heat[k];
    d.emissivity.push_back(*surf[k]->emissivity);
    d.boundary.push_back(surf[k]->temperature ? "temperature" : "heat_flux");
  }
  d.ambient_temperature = t_amb;
  d.ambient_net_heat = sol.ambient_net_heat;
  d.energy_balance = total + sol.ambient_net_heat;
  d.stefan_boltzmann = kStefanBoltzmann;
  d.solver = sol.method;
  d.iterations = sol.iterations;
  d.relative_residual = sol.relative_residual;

  ExchangeFactors x;
  if (a.exchange) {
    std::vector<double> eps(N);
    for (size_t i = 0; i < N; ++i) eps[i] = cond[i].emissivity;
    x = gebhart_factors(symmetric_exchange_areas(r.view_factors, r.patch_area), r.patch_area, eps,
                        r.first_patch, r.patch_count);
    d.has_exchange = true;
    d.gebhart = x.gebhart;
    d.conductance = x.conductance;
    d.gebhart_ambient = vec(x.gebhart_ambient);
    d.conductance_ambient = vec(x.conductance_ambient);
    d.surface_gebhart = x.surface_gebhart;
    d.surface_conductance = x.surface_conductance;
    d.surface_gebhart_ambient = vec(x.surface_gebhart_ambient);
    d.surface_conductance_ambient = vec(x.surface_conductance_ambient);
  }
  if (const int signo = interrupt_flag().load()) {
    fmt::print(stderr, "vfsolve radiate: interrupted ({}) before writing; {} untouched\n",
               signal_name(signo), a.file);
    return 128 + signo;
  }
  write_radiation(a.file, d);

  if (sol.max_reciprocity_error > 1e-9)
    fmt::print(stderr,
               "warning: {}: view factors not reciprocal (max |A_i F_ij - A_j F_ji| / min A = "
               "{:.3g}); solved with the symmetrised exchange areas\n",
               a.file, sol.max_reciprocity_error);
  if (a.quiet) return 0;
  fmt::print("vfsolve radiate: {} (scene: {})\n", a.file, where);
  fmt::print("  patches {}, surfaces {}, unknown radiosities {}, surroundings {} K{}\n", N, S,
             sol.unknowns, t_amb, open.empty() ? " (closed: nothing goes there)" : "");
  fmt::print("  linear solver: {}{}, relative residual {:.3g}\n", sol.method,
             sol.iterations ? fmt::format(" ({} iterations)", sol.iterations) : "",
             sol.relative_residual);
  fmt::print("  {:<20} {:>6} {:>12} {:>16} {:>12}\n", "surface", "eps", "given", "net heat W",
             "mean T K");
  for (size_t k = 0; k < S; ++k) {
    double at = 0, area = 0;
    for (int64_t i = r.first_patch[k]; i < r.first_patch[k] + r.patch_count[k]; ++i) {
      at += r.patch_area[size_t(i)] * sol.temperature(i);
      area += r.patch_area[size_t(i)];
    }
    const Surface& s = *surf[k];
    fmt::print("  {:<20} {:>6.3g} {:>12} {:>16.9g} {:>12.6g}\n", r.surface_names[k], *s.emissivity,
               s.temperature ? fmt::format("T {:.6g}", *s.temperature)
                             : fmt::format("q {:.6g}", *s.heat_flux),
               d.net_heat[k], area > 0 ? at / area : 0.0);
  }
  fmt::print("  surroundings net heat {:.9g} W\n", sol.ambient_net_heat);
  fmt::print("  energy balance: sum of surface net heat + surroundings = {:.3g} W "
             "(relative {:.3g})\n",
             d.energy_balance, sum_abs > 0 ? std::abs(d.energy_balance) / sum_abs : 0.0);
  if (a.exchange)
    fmt::print("  exchange factors: /radiation/exchange; max |1 - sum B| {:.3g}, max "
               "reciprocity |R_ij - R_ji| / (sigma min eps A) {:.3g}\n",
               x.max_row_sum_error, x.max_reciprocity_error);
  return 0;
}

}  // namespace vfs::app
