#include "display_check.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

// Xlib last: its macros (None, Status, Bool) would clash with what comes after.
#include <X11/Xlib.h>

namespace evtol::app {

HeldDisplay::~HeldDisplay() {
  if (display_ != nullptr) XCloseDisplay(static_cast<Display*>(display_));
}

HeldDisplay require_display(std::string_view command) {
  const char* name = std::getenv("DISPLAY");
  const bool set = name != nullptr && *name != '\0';
  if (set) {
    if (Display* d = XOpenDisplay(nullptr)) return HeldDisplay(d);
  }
  throw std::runtime_error(fmt::format(
      "evtol {}: no X server to draw the figures with ({}); run it as `xvfb-run -a evtol {} ...` (package xvfb) or "
      "through scripts/run, which does",
      command, set ? fmt::format("DISPLAY={} cannot be opened", name) : std::string("DISPLAY is not set"), command));
}

}  // namespace evtol::app
