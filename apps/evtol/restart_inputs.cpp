#include "restart_inputs.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "case_keys.hpp"

namespace evtol::app {

using fsi::CoupledFlight;
using fsi::InputTexts;
using fsi::RunInputs;
using fsi::InputDifference;
using fsi::grid_content_hash;
using fsi::restart_differences;

// The grid's content covers its cell order (reverse Cuthill-McKee since the flight renumbers its
// domains); the gains are what the tuning made of the case, which a change of the tuning's code
// would change.
RunInputs run_inputs(const InputTexts& case_keys, const CoupledFlight& f, const flight::PreparedFlight& p) {
  RunInputs in;
  in.case_keys = case_keys;
  auto& d = in.derived;
  d["aero"] = grid::to_string(f.mode());
  d["cells"] = fmt::format("{}", f.cells());
  d["grid_content_hash"] = fmt::format("{:016x}", grid_content_hash(f.flow().tree()));
  d["flow_dt_s"] = fmt::format("{}", f.flow_dt_s());
  d["spinup_steps"] = fmt::format("{}", f.spinup_steps());
  const auto& g = p.settings.controller.gains;
  const std::pair<const char*, const evtol::control::PdGains*> channels[] = {
      {"throttle", &g.throttle}, {"aileron", &g.aileron}, {"rudder", &g.rudder}, {"elevator", &g.elevator}};
  for (const auto& [name, gains] : channels) {
    d[fmt::format("gains.{}.kp", name)] = fmt::format("{}", gains->kp);
    d[fmt::format("gains.{}.kd", name)] = fmt::format("{}", gains->kd);
  }
  return in;
}

void check_restart_inputs(const std::filesystem::path& file, const RunInputs& checkpoint, const RunInputs& run) {
  const auto may_change = [](const std::string& key) {
    const app::KeySpec* k = app::find_flight_case_key(key);
    return k != nullptr && k->restart != app::OnRestart::refuse;
  };
  const std::vector<InputDifference> diffs = restart_differences(checkpoint, run, may_change);
  if (diffs.empty()) return;
  std::vector<std::string> said;
  for (const InputDifference& d : diffs) {
    said.push_back(fmt::format("{} (checkpoint {}, this run {})", d.name, d.checkpoint.value_or("not set"),
                               d.run.value_or("not set")));
  }
  // The keys a restart may change by name, and the tables that the flight does not read, whole.
  std::vector<std::string> allowed, tables;
  for (const app::KeySpec& k : app::flight_case_keys()) {
    if (k.restart == app::OnRestart::may_change) allowed.push_back(k.name);
    const std::string table = fmt::format("[{}]", k.name.substr(0, k.name.find('.')));
    if (k.restart == app::OnRestart::not_flown && std::find(tables.begin(), tables.end(), table) == tables.end()) {
      tables.push_back(table);
    }
  }
  throw app::CaseError(fmt::format("--restart {}: the checkpoint was written with other inputs: {}; a restart may change "
                                   "only {} and the {} keys",
                                   file.string(), fmt::join(said, "; "), fmt::join(allowed, ", "), fmt::join(tables, ", ")));
}

}  // namespace evtol::app
