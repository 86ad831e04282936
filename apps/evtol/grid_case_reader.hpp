#pragma once
// Reads the case's optional [grid] table (examples/takeoff_yaw/alt12.toml) into GridParams; every
// key has a default, every key read is checked for its type and range.
#include "case_file.hpp"
#include "grid/grid_params.hpp"

namespace evtol::app {

[[nodiscard]] grid::GridParams read_grid_params(CaseFile& c);

}  // namespace evtol::app
