#pragma once
// Reads a flight case (examples/takeoff_yaw/*.toml) into flight::FlightCase, checking every key.
#include "case_file.hpp"
#include "flight/flight_case.hpp"

namespace evtol::app {

/// Reads and checks the whole case (unknown keys included); geometry that does not fit is
/// reported as a CaseError too.
flight::FlightCase read_flight_case(CaseFile& c);

}  // namespace evtol::app
