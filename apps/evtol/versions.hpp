#pragma once
#include <string>

namespace evtol::app {

/// One line per dependency with the version this binary was built against.
std::string dependency_versions();

}  // namespace evtol::app
