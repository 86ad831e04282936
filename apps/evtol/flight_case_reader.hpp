#pragma once
// Reads a flight case (examples/takeoff_yaw/*.toml) into flight::FlightCase, checking every key.
#include "case_file.hpp"
#include "flight/flight_case.hpp"
#include "cfd_case_reader.hpp"
#include "propcal_case_reader.hpp"
#include "grid/grid_params.hpp"

namespace evtol::app {

/// Reads and checks the whole case (unknown keys included); geometry that does not fit is
/// reported as a CaseError too.
/// The optional [grid] table is read and checked too (it is `evtol mesh`'s).
flight::FlightCase read_flight_case(CaseFile& c);

/// A case for `evtol mesh` and the CFD flights: the aircraft and flight (for the geometry, the
/// mass model and the start clearance), the [grid], [cfd] and [propcal] tables.
struct MeshCase {
  flight::FlightCase flight;
  grid::GridParams grid;
  CfdRun cfd;          // the [cfd] table (the CFD flights')
  PropcalRun propcal;  // the [propcal] table (`evtol propcal`'s)
};
[[nodiscard]] MeshCase read_mesh_case(CaseFile& c);

}  // namespace evtol::app
