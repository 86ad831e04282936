#pragma once
// Default cases compiled into the binary from examples/, so `evtol tune` runs with no file.
#include <string_view>

namespace evtol::app {

/// examples/tune/default.toml
extern const std::string_view default_tune_case;

}  // namespace evtol::app
