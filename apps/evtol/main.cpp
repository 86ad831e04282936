// evtol: the command line. Thin on purpose: it parses flags, hands the case to a subcommand and
// turns errors into one clear message and an exit code (2 for bad input).
#include <csignal>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "commands.hpp"
#include "mgfv/log.hpp"
#include "versions.hpp"

namespace {

using evtol::app::CommandOptions;

CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& description,
                      CommandOptions& options, const std::string& default_out) {
  CLI::App* sub = app.add_subcommand(name, description);
  sub->add_option("CASE", options.case_path, "TOML case file (default: the embedded default case)")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", options.out_dir, "output folder (replaced as a whole when the run succeeds)")
      ->default_val(default_out);
  sub->add_option("--set", options.overrides, "override a case value, e.g. --set control.interval_s=0.001")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("KEY=VALUE");
  return sub;
}

// Figures need an X server (one of the command's own when none is set, display_check.hpp); a
// run on a cluster node may want none at all.
void add_no_figures(CLI::App* command, bool& figures) {
  command->add_flag_callback("--no-figures", [&figures] { figures = false; },
                             "write no figures (the numbers are the same)");
}

void install_logger(bool verbose, bool quiet) {
  auto logger = spdlog::stderr_color_mt("evtol");
  logger->set_pattern("%^[%l]%$ %v");
  logger->set_level(quiet ? spdlog::level::warn : verbose ? spdlog::level::debug : spdlog::level::info);
  spdlog::set_default_logger(logger);
  evtol::mgfv::set_logger(logger);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"evtol: virtual flight tests of multirotor eVTOL aircraft (flow, sliding meshes, rigid body, control)"};
  app.set_version_flag("--version", "evtol " EVTOL_VERSION "\n" + evtol::app::dependency_versions());
  app.require_subcommand(1);
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "more log output");
  app.add_flag("-q,--quiet", quiet, "warnings and errors only");

  CommandOptions tune, flow;
  evtol::app::FlyOptions fly;
  evtol::app::MeshOptions mesh;
  CLI::App* fly_cmd = app.add_subcommand("fly", "fly the takeoff -> climb -> yaw scenario");
  fly_cmd->add_option("CASE", fly.case_paths, "TOML case files, flown in turn and overlaid (default: the embedded alt12 case)")
      ->check(CLI::ExistingFile);
  fly_cmd->add_option("--out", fly.out_dir, "output folder (replaced as a whole when the run succeeds)")
      ->default_val("out/fly");
  fly_cmd->add_option("--set", fly.overrides, "override a case value (in every case), e.g. --set flight.end_time_s=40")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("KEY=VALUE");
  fly_cmd->add_option("--aero", fly.aero, "aerodynamic model: model (propeller law), disk, blades")
      ->check(CLI::IsMember({"model", "disk", "blades"}))
      ->default_val("model");
  fly_cmd->add_option("--preset", fly.preset, "CFD: the grid made for the run (tiny, coarse, paper)")
      ->check(CLI::IsMember({"tiny", "coarse", "paper"}))
      ->default_val("tiny");
  fly_cmd->add_option("--grid", fly.grid_dir, "CFD: fly on this grid of `evtol mesh` (its output folder) instead")
      ->check(CLI::ExistingDirectory);
  fly_cmd->add_option("--restart", fly.restart, "CFD: continue from a checkpoint (a file, or a folder: its latest)")
      ->check(CLI::ExistingPath);
  fly_cmd->add_option("--checkpoints", fly.checkpoint_dir, "CFD: where checkpoints go (default: OUT.checkpoints)");
  add_no_figures(fly_cmd, fly.figures);
  CLI::App* tune_cmd = add_command(app, "tune", "tune the PD gains on the linear SISO models (Eqs. 9-14)", tune,
                                   "out/tune");
  add_no_figures(tune_cmd, tune.figures);
  CLI::App* mesh_cmd = app.add_subcommand("mesh", "generate the eleven-domain grid of the aircraft");
  mesh_cmd->add_option("CASE", mesh.case_path, "TOML case file (default: the embedded alt12 case)")
      ->check(CLI::ExistingFile);
  mesh_cmd->add_option("--out", mesh.out_dir, "output folder (replaced as a whole when the run succeeds)")
      ->default_val("out/mesh");
  mesh_cmd->add_option("--set", mesh.overrides, "override a case value, e.g. --set grid.start_angle_deg=12")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("KEY=VALUE");
  mesh_cmd->add_option("--preset", mesh.preset, "grid resolution: tiny (tests), coarse (a laptop run), paper (Table 2)")
      ->check(CLI::IsMember({"tiny", "coarse", "paper"}))
      ->default_val("tiny");
  mesh_cmd->add_option("--aero", mesh.aero, "propeller domains: blades (resolved rotors) or disk (empty, for actuator disks)")
      ->check(CLI::IsMember({"blades", "disk"}))
      ->default_val("blades");
  add_no_figures(mesh_cmd, mesh.figures);
  evtol::app::PropcalOptions propcal;
  CLI::App* propcal_cmd = add_command(
      app, "propcal", "fit the propeller law (Eqs. 15-16) to the grid's own blades in still air", propcal, "out/propcal");
  propcal_cmd->add_option("--preset", propcal.preset, "grid resolution of the propeller domain: tiny, coarse, paper")
      ->check(CLI::IsMember({"tiny", "coarse", "paper"}))
      ->default_val("tiny");
  add_no_figures(propcal_cmd, propcal.figures);
  CLI::App* flow_cmd = add_command(app, "flow", "run a nondimensional flow case on a moving grid", flow, "out/flow");
  evtol::app::KeysOptions keys;
  CLI::App* keys_cmd = app.add_subcommand("keys", "print the flight case's keys: kind, unit, default, bounds, restart rule");
  keys_cmd->add_option("--out", keys.out, "write the reference (Markdown) to this file instead");
  keys_cmd->add_flag("--flow", keys.flow, "the keys of `evtol flow`'s case instead of the flight case's");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : evtol::app::bad_input;
  }

  install_logger(verbose, quiet);
  // A file-size limit (ulimit -f) then fails a write with EFBIG, which the writers report with
  // the file's name, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    if (*tune_cmd) return evtol::app::run_tune(tune);
    if (*fly_cmd) return evtol::app::run_fly(fly);
    if (*mesh_cmd) {
      mesh.gmsh_messages = verbose;
      return evtol::app::run_mesh(mesh);
    }
    if (*flow_cmd) return evtol::app::run_flow(flow);
    if (*propcal_cmd) return evtol::app::run_propcal(propcal);
    if (*keys_cmd) return evtol::app::run_keys(keys);
  } catch (const evtol::app::CaseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return evtol::app::bad_input;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return evtol::app::failure;
  }
  return evtol::app::failure;
}
