#pragma once
// VTK draws the figures off-screen, but Debian's VTK does it through an X connection all the
// same, and without an X server it crashes inside the render window. The commands that draw
// check first, so that a run without one stops at once with what to do.
#include <string_view>

namespace evtol::app {

/// Throws std::runtime_error naming the command and the fix (xvfb-run, scripts/run) unless an
/// X display can be opened.
void require_display(std::string_view command);

}  // namespace evtol::app
