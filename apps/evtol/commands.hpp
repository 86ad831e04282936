#pragma once
// The subcommands of `evtol`. Each one reads a case (or the embedded default), checks all of it
// before writing anything, and writes its results through an OutputDir.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace evtol::app {

struct CommandOptions {
  std::optional<std::filesystem::path> case_path;  // none: the embedded default case
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;              // `--set key=value`
  bool figures = true;                             // false: --no-figures
};

/// Exit codes shared by all subcommands.
enum ExitCode : int { ok = 0, failure = 1, bad_input = 2, unavailable = 3 };

/// `evtol fly`: one or more cases flown in turn, outputs overlaid.
struct FlyOptions {
  std::vector<std::filesystem::path> case_paths;  // none: the embedded default case
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;
  std::string aero = "model";
  // The CFD flights (--aero disk|blades):
  std::string preset = "tiny";                              // the grid made for the run ...
  std::optional<std::filesystem::path> grid_dir;            // ... or one of `evtol mesh`
  std::optional<std::filesystem::path> restart;             // a checkpoint file or folder
  std::optional<std::filesystem::path> checkpoint_dir;      // default: OUT.checkpoints
  bool figures = true;                                      // false: --no-figures
};

/// `evtol mesh`: the eleven-domain grid of a case at a resolution preset.
struct MeshOptions {
  std::optional<std::filesystem::path> case_path;  // none: the embedded default case
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;
  std::string preset = "tiny";   // tiny, coarse, paper
  std::string aero = "blades";   // blades, disk
  bool gmsh_messages = false;    // gmsh's own output (with --verbose)
  bool figures = true;           // false: --no-figures
};

/// `evtol propcal`: the propeller-law constants of the grid's blades.
struct PropcalOptions : CommandOptions {
  std::string preset = "tiny";  // tiny, coarse, paper
};

/// `evtol keys`: the case-key reference (docs/case-keys.md), to stdout or a file.
struct KeysOptions {
  std::optional<std::filesystem::path> out;
  bool flow = false;  // the keys of `evtol flow`'s case instead of the flight case's
};

int run_tune(const CommandOptions& options);
int run_keys(const KeysOptions& options);
int run_propcal(const PropcalOptions& options);
int run_fly(const FlyOptions& options);
int run_flow(const CommandOptions& options);
int run_mesh(const MeshOptions& options);

/// A subcommand whose work has not landed in this build: says so and returns `unavailable`.
int report_unavailable(const std::string& command, const std::string& what_it_will_do);

}  // namespace evtol::app
