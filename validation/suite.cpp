#include "validation/suite.h"

#include <yaml-cpp/yaml.h>

#include "solver/compute.h"

namespace vfs {

std::string default_validation_dir() { return VFSOLVE_VALIDATION_DIR; }

std::vector<ValidationCheck> load_checks(const std::string& dir) {
  const std::string path = dir + "/expected.json";
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);  // JSON is YAML
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read: " + e.what());
  }
  std::vector<ValidationCheck> out;
  for (const auto& n : root) {
    ValidationCheck c;
    c.case_name = n["case"].as<std::string>();
    c.scene = n["scene"].as<std::string>();
    c.kind = n["kind"].as<std::string>();
    c.from = n["from"].as<std::string>();
    c.to = n["to"] ? n["to"].as<std::string>() : "*";
    if (n["from_patch"]) c.from_patch = n["from_patch"].as<int>();
    if (n["to_patch"]) c.to_patch = n["to_patch"].as<int>();
    c.value = n["value"].as<double>();
    c.hard = n["hard"].as<bool>();
    c.needs_obstruction = n["needs_obstruction"].as<bool>();
    out.push_back(c);
  }
  return out;
}

namespace {

int surface_index(const ViewFactorResult& r, const std::string& name, const std::string& scene) {
  for (size_t k = 0; k < r.surface_names.size(); ++k)
    if (r.surface_names[k] == name) return int(k);
  throw InputError(scene + ": validation check names unknown surface '" + name + "'");
}

// The exchange-area-weighted error estimate of a block of the matrix,
// normalised like the surface factor it belongs to.
double block_estimate(const ViewFactorResult& r, int from, int to_first, int to_count) {
  if (r.error_estimates.size() == 0) return -1.0;
  double sum = 0.0, area = 0.0;
  for (int64_t i = r.first_patch[from]; i < r.first_patch[from] + r.patch_count[from]; ++i) {
    area += r.patch_area[i];
    for (int j = to_first; j < to_first + to_count; ++j) sum += r.patch_area[i] * r.error_estimates(i, j);
  }
  return area > 0 ? sum / area : 0.0;
}

}  // namespace

std::vector<ValidationOutcome> run_case(const std::string& dir, const std::string& scene_file,
                                        const std::vector<ValidationCheck>& checks,
                                        const SolverSettings& settings, int threads,
                                        int refine) {
  Scene scene = load_scene(dir + "/" + scene_file);
  for (Surface& s : scene.surfaces) s.nu *= refine, s.nv *= refine;
  ComputeOptions opt;
  opt.solver = settings;
  opt.threads = threads;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  std::vector<ValidationOutcome> out;
  for (const ValidationCheck& c : checks) {
    if (c.scene != scene_file || (refine > 1 && c.kind == "patch_pair")) continue;
    ValidationOutcome o;
    o.check = c;
    o.seconds = r.seconds;
    o.evaluations = r.kernel_evaluations;
    const int from = surface_index(r, c.from, scene_file);
    if (c.kind == "pair") {
      const int to = surface_index(r, c.to, scene_file);
      o.computed = r.surface_view_factors(from, to);
      o.estimate = block_estimate(r, from, int(r.first_patch[to]), int(r.patch_count[to]));
    } else if (c.kind == "row_sum") {
      o.computed = r.surface_view_factors.row(from).sum();
      o.estimate = block_estimate(r, from, 0, int(r.patch_area.size()));
    } else if (c.kind == "patch_pair") {
      const int to = surface_index(r, c.to, scene_file);
      const int64_t i = r.first_patch[from] + c.from_patch, j = r.first_patch[to] + c.to_patch;
      o.computed = r.F(i, j);
      o.estimate = r.error_estimates.size() ? r.error_estimates(i, j) : -1.0;
    } else {
      throw InputError(dir + "/expected.json: unknown check kind '" + c.kind + "'");
    }
    o.error = std::abs(o.computed - c.value);
    out.push_back(o);
  }
  return out;
}

}  // namespace vfs
