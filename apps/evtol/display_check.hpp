#pragma once
// VTK draws the figures off-screen, but Debian's VTK does it through an X connection all the
// same, and without an X server it crashes inside the render window. The commands that draw
// check first, so that a run without one stops at once with what to do.
//
// The check's connection is then held until the command ends: an X server resets when its last
// client leaves (Xvfb, as xvfb-run starts it, does), and a render window that connects while the
// server resets gets a broken connection (VTK aborts with "bad X server connection", or crashes
// in XSync). Each picture opens and closes its own window, so without a connection held across
// them the server reset between two pictures now and then.
#include <string_view>

namespace evtol::app {

/// An open connection to the X display, closed when it goes.
class HeldDisplay {
 public:
  explicit HeldDisplay(void* display) : display_(display) {}
  ~HeldDisplay();
  HeldDisplay(const HeldDisplay&) = delete;
  HeldDisplay& operator=(const HeldDisplay&) = delete;
  HeldDisplay(HeldDisplay&& other) noexcept : display_(other.display_) { other.display_ = nullptr; }
  HeldDisplay& operator=(HeldDisplay&&) = delete;

 private:
  void* display_;  // Display*, kept opaque so that Xlib's macros stay out of the callers
};

/// Throws std::runtime_error naming the command and the fix (xvfb-run, scripts/run) unless an
/// X display can be opened; otherwise the open connection, to be kept while the command draws.
[[nodiscard]] HeldDisplay require_display(std::string_view command);

}  // namespace evtol::app
