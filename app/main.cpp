// vfsolve: thermal-radiation view factors (SPEC §1 command line).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>

#include "app/commands.h"
#include "app/option_checks.h"
#include "io/scene.h"

int main(int argc, char** argv) {
  using namespace vfs::app;
  CLI::App cli{"vfsolve — view factors between parametric surfaces"};
  cli.require_subcommand(1);

  RunArgs run_args;
  auto* run_cmd = cli.add_subcommand("run", "compute view factors of a scene");
  run_cmd->add_option("scene", run_args.scene, "scene file (YAML or JSON)")->required();
  run_cmd->add_option("-o,--output", run_args.output, "result file (HDF5)")->required();
  const auto tolerance = number_check(vfs::tolerance_problem, "TOLERANCE");
  const auto non_negative = number_check(
      [](double x) { return x >= 0 && std::isfinite(x) ? "" : fmt::format("must be a finite number >= 0, got {}", x); },
      "NON-NEGATIVE");
  run_cmd->add_option("--tol", run_args.tol, "target absolute error of each view factor (1e-15 to below 1)")
      ->check(tolerance);
  run_cmd->add_option("--order", run_args.order, "fixed Gauss order (no adaptivity)")
      ->check(CLI::Range(1, 256));
  run_cmd->add_option("--threads", run_args.threads, "OpenMP threads")->check(CLI::Range(1, 4096));
  run_cmd->add_option("--enforce", run_args.enforce, "none|reciprocity|closure")
      ->check(CLI::IsMember({"none", "reciprocity", "closure"}));
  run_cmd->add_option("--obstruction", run_args.obstruction, "auto|on|off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  run_cmd->add_option("--enclosure", run_args.enclosure, "auto|true|false")
      ->check(CLI::IsMember({"auto", "true", "false"}));
  run_cmd->add_option("--storage", run_args.storage, "dense|sparse (result view factors)")
      ->check(CLI::IsMember({"dense", "sparse"}));
  run_cmd->add_option("--drop", run_args.drop, "drop view factors below X (reciprocity kept)")
      ->check(number_check(vfs::drop_problem, "DROP"));
  run_cmd->add_flag("-q,--quiet", run_args.quiet, "no progress output");
  run_cmd->add_flag("--force-closure", run_args.force_closure,
                    "accept a scene declared closed whose raw row sums are far from 1");

  CheckArgs check_args;
  auto* check_cmd = cli.add_subcommand("check", "reciprocity / closure report of a result file");
  check_cmd->add_option("file", check_args.file, "result file (HDF5)")->required();
  check_cmd->add_option("--max-error", check_args.max_error,
                        "exit 1 if a residual exceeds this (default: the file's tolerance)")
      ->check(non_negative);

  RadiateArgs radiate_args;
  auto* radiate_cmd = cli.add_subcommand("radiate", "grey diffuse heat exchange (radiosity solve)");
  radiate_cmd->add_option("file", radiate_args.file, "result file (HDF5); /radiation is added")
      ->required();
  radiate_cmd->add_option("-s,--scene", radiate_args.scene,
                          "scene with emissivities and temperatures or fluxes (default: the "
                          "file's scene attribute)");
  radiate_cmd->add_option("--solver", radiate_args.solver, "auto|direct|iterative")
      ->check(CLI::IsMember({"auto", "direct", "iterative"}));
  radiate_cmd->add_flag("--exchange", radiate_args.exchange,
                        "also write Gebhart factors and radiative conductances");
  radiate_cmd->add_flag("-q,--quiet", radiate_args.quiet, "no summary");

  ExportArgs export_args;
  auto* export_cmd = cli.add_subcommand("export", "write the view factors for another code");
  export_cmd->add_option("file", export_args.file, "result file (HDF5)")->required();
  export_cmd->add_option("--format", export_args.format, "elmer|view3d|csv")
      ->required()
      ->check(CLI::IsMember({"elmer", "view3d", "csv"}));
  export_cmd->add_option("-o,--output", export_args.output, "file to write")->required();

  ValidateArgs validate_args;
  auto* validate_cmd = cli.add_subcommand("validate", "run the analytic validation suite");
  validate_cmd->add_flag("--quick", validate_args.quick, "one tolerance (1e-6), patches as given");
  validate_cmd->add_flag("--details", validate_args.details, "print every check");
  validate_cmd->add_option("--data", validate_args.data, "validation folder");
  validate_cmd->add_option("--csv", validate_args.csv, "write every check as CSV");
  validate_cmd->add_option("--plot", validate_args.plot, "write error against time as SVG");
  validate_cmd->add_option("--tol", validate_args.tolerances, "tolerances (default 1e-4 1e-6 1e-8 1e-10)")
      ->check(tolerance);
  validate_cmd->add_option("--refine", validate_args.refines, "patch-grid multipliers (default 1 3)")
      ->check(CLI::Range(1, 64));
  validate_cmd->add_option("--order", validate_args.orders, "also run the plain seed method at these orders")
      ->check(CLI::Range(1, 256));
  validate_cmd->add_option("--case", validate_args.cases, "only cases whose name contains this");
  validate_cmd->add_option("--threads", validate_args.threads, "OpenMP threads")->check(CLI::Range(1, 4096));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's message names the option; the prefix matches every other error.
    fmt::print(stderr, "error: {}\nRun with --help for more information.\n", e.what());
    return 2;
  }
  try {
    if (*run_cmd) return run(run_args);
    if (*check_cmd) return check(check_args);
    if (*validate_cmd) return validate(validate_args);
    if (*radiate_cmd) return radiate(radiate_args);
    if (*export_cmd) return export_result(export_args);
  } catch (const vfs::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  return 0;
}
