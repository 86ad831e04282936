#include "case_layout.hpp"

#include <fmt/format.h>

namespace evtol::app {

grid::GridLayout case_layout(const MeshCase& m, const std::string& source) {
  try {
    const flight::AircraftMassModel mass = flight::mass_model(m.flight.geometry, m.flight.mass_kg);
    const double a_max = m.flight.g * (m.flight.max_speed_ratio * m.flight.max_speed_ratio - 1.0);
    return grid::make_grid_layout(m.flight.geometry, mass.centre_of_mass_m.y(), m.flight.start_clearance_m, m.grid,
                                  grid::ClimbLimits{m.flight.targets.max_climb_speed_mps, a_max});
  } catch (const flight::GeometryError& e) {
    throw CaseError(fmt::format("{}: the grid does not fit: {}", source, e.what()));
  }
}

}  // namespace evtol::app
