#include <fmt/format.h>

#include "commands.hpp"

namespace evtol::app {

int report_unavailable(const std::string& command, const std::string& what_it_will_do) {
  fmt::print(stderr,
             "evtol {}: not available in this build. It will {}; until that work lands, this command does "
             "nothing and writes nothing.\n",
             command, what_it_will_do);
  return unavailable;
}

}  // namespace evtol::app
