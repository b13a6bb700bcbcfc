// `vfsolve export RESULT.h5 --format elmer|view3d|csv -o FILE`.
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/output_path.h"
#include "io/atomic_text_file.h"
#include "io/export_csv.h"
#include "io/export_elmer.h"
#include "io/export_view3d.h"
#include "io/result_file.h"
#include "io/scene.h"

namespace vfs::app {
namespace {

// Per patch emissivity from the file's scene where it gives one, else 0.9
// (View3D's own default); a scene that does not parse is not needed here.
std::vector<double> patch_emissivity(const ViewFactorResult& r, const std::string& file) {
  std::vector<double> eps(r.patch_area.size(), 0.9);
  if (r.scene_text.empty()) return eps;
  try {
    const Scene scene = parse_stored_scene(r.scene_text, file + " (its 'scene' attribute)");
    std::map<std::string, double> by_name;
    for (const Surface& s : scene.surfaces)
      if (s.emissivity) by_name[s.name] = *s.emissivity;
    for (size_t i = 0; i < eps.size(); ++i) {
      auto it = by_name.find(r.surface_names[size_t(r.patch_surface[i])]);
      if (it != by_name.end()) eps[i] = it->second;
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "warning: {}; emissivities written as 0.9\n", e.what());
  }
  return eps;
}

// "out.csv" -> "out.patches.csv"
std::string patch_table_path(const std::string& output) {
  std::filesystem::path p(output);
  const std::string ext = p.has_extension() ? p.extension().string() : ".csv";
  p.replace_extension();
  return p.string() + ".patches" + ext;
}

}  // namespace

int export_result(const ExportArgs& a) {
  refuse_bad_output(a.output, {a.file});
  if (a.format == "csv") refuse_bad_output(patch_table_path(a.output), {a.file, a.output}, "the patch table");
  const ViewFactorResult r = read_result(a.file);
  if (a.format == "elmer") {
    write_text_atomically(a.output, [&](std::ostream& o) { write_elmer_view_factors(r, o); });
  } else if (a.format == "view3d") {
    const std::vector<double> eps = patch_emissivity(r, a.file);
    write_text_atomically(a.output, [&](std::ostream& o) { write_view3d_view_factors(r, eps, o); });
  } else {
    const std::string table = patch_table_path(a.output);
    write_text_atomically(table, [&](std::ostream& o) { write_patch_table(r, o); });
    write_text_atomically(a.output, [&](std::ostream& o) { write_view_factor_triplets(r, o); });
    fmt::print("vfsolve export: {} -> {} (i, j, F) and {} (patch table)\n", a.file, a.output, table);
    return 0;
  }
  fmt::print("vfsolve export: {} -> {} ({}, {} patches)\n", a.file, a.output, a.format,
             r.patch_area.size());
  return 0;
}

}  // namespace vfs::app
