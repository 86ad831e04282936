#pragma once
// Reads the case's optional [propcal] table, the standalone propeller test of `evtol propcal`
// (examples/takeoff_yaw/alt12.toml documents each key); every key has a default and is checked.
#include <vector>

#include "case_file.hpp"
#include "fsi/cfd_settings.hpp"
#include "fsi/propeller_test.hpp"
#include "grid/propeller_grid.hpp"

namespace evtol::app {

struct PropcalRun {
  std::vector<double> speed_ratios{0.8, 1.0, 1.2};  // of the case's hover speed
  // Flow steps of 5 deg: at 10 deg (the flight's cfd.rotor_turn_deg) the coarse grid's flow
  // diverges near the hub in the second revolution.
  double rotor_turn_deg = 5.0;
  double spinup_revolutions = 1.0;
  double revolutions = 8.0;
  double average_revolutions = 2.0;
  grid::FarFieldShape far_field;
};

[[nodiscard]] PropcalRun read_propcal_settings(CaseFile& c);

/// The propeller test's settings: the flow operator, the inner loop and the units of the [cfd]
/// table (the flight's), the turn and the revolutions of [propcal].
[[nodiscard]] fsi::PropellerTestSettings propeller_test_settings(const fsi::CfdSettings& cfd, const PropcalRun& propcal);

}  // namespace evtol::app
