#pragma once
// The grid layout of a case (`evtol mesh` and the CFD flights share it): the domains placed
// about the aircraft of the case's mass model, with the climb limits of its speed range.
#include <string>

#include "flight_case_reader.hpp"
#include "grid/grid_layout.hpp"

namespace evtol::app {

/// Throws CaseError naming the case when the grid does not fit.
[[nodiscard]] grid::GridLayout case_layout(const MeshCase& m, const std::string& source);

}  // namespace evtol::app
