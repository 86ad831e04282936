#pragma once
// Default cases compiled into the binary from examples/, so `evtol fly` and `evtol tune` run
// with no file.
#include <string_view>

namespace evtol::app {

/// examples/takeoff_yaw/alt12.toml
extern const std::string_view default_flight_case;

}  // namespace evtol::app
