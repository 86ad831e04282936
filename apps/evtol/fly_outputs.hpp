#pragma once
// The outputs that every `evtol fly` run shares, whatever its aerodynamic model: history.csv,
// the flight's part of summary.json and the paper's Figs. 7-9 (fly_command.cpp); the CFD
// flights (fly_cfd.cpp) add their own columns and keys.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "flight/flight_case.hpp"
#include "flight/flight_summary.hpp"
#include "json_file.hpp"
#include "output_dir.hpp"

namespace evtol::app {

/// Columns after the common ones: the header's tail (each name with its leading comma) and a
/// writer of row i's values (each with its leading comma).
struct HistoryColumns {
  std::string header;
  std::function<void(fmt::memory_buffer&, std::size_t)> row;
};

void write_history(const std::vector<flight::FlightSample>& history, double start_clearance_m,
                   const std::filesystem::path& path, const HistoryColumns& extra = {});

/// The flight's keys of summary.json, first in the file; a CFD flight adds its own after them.
[[nodiscard]] ordered_json flight_summary_json(const std::string& name, const std::string& aero,
                                               const flight::FlightSummary& s, const flight::PreparedFlight& prepared,
                                               double wall_time_s);

struct NamedHistory {
  std::string name;
  const std::vector<flight::FlightSample>* rows;
};
/// figures/altitude_yaw.png, handling.png, force_torque.png, the cases overlaid.
void write_figures(const std::vector<NamedHistory>& cases, const OutputDir& out);

struct FlyOptions;
/// `evtol fly --aero disk|blades` (fly_cfd.cpp).
int run_fly_cfd(const FlyOptions& options);

}  // namespace evtol::app
