#pragma once
// Where the figures are drawn. VTK draws them off-screen, but Debian's VTK does it through an X
// connection all the same, and without an X server it crashes inside the render window. So a
// command that draws opens its display first: the user's (DISPLAY), else a virtual X server of
// its own (Xvfb, package xvfb), else none, and then it skips its figures with one warning line.
// No number a command writes depends on whether it drew.
//
// The connection is held until the command ends: an X server resets when its last client leaves
// (Xvfb does), and a render window that connects while the server resets gets a broken
// connection (VTK aborts with "bad X server connection", or crashes in XSync). Each picture opens
// and closes its own window, so without a connection held across them the server reset between
// two pictures now and then.
#include <sys/types.h>

#include <string_view>
#include <utility>

namespace evtol::app {

/// An open connection to the X display the figures go to (and the virtual server behind it, if
/// this command started one), or none; closed, and the server stopped, when it goes.
class FigureDisplay {
 public:
  FigureDisplay() = default;
  FigureDisplay(void* display, pid_t server) : display_(display), server_(server) {}
  ~FigureDisplay();
  FigureDisplay(const FigureDisplay&) = delete;
  FigureDisplay& operator=(const FigureDisplay&) = delete;
  FigureDisplay(FigureDisplay&& other) noexcept : display_(other.display_), server_(other.server_) {
    other.display_ = nullptr;
    other.server_ = 0;
  }
  FigureDisplay& operator=(FigureDisplay&& other) noexcept {
    std::swap(display_, other.display_);
    std::swap(server_, other.server_);
    return *this;
  }

  /// Whether figures are drawn.
  [[nodiscard]] bool drawing() const { return display_ != nullptr; }

 private:
  void* display_ = nullptr;  // Display*, kept opaque so that Xlib's macros stay out of the callers
  pid_t server_ = 0;         // the Xvfb this command started, if any
};

/// `figures` false (--no-figures): none, silently. Otherwise DISPLAY when it opens; else an Xvfb
/// of the command's own, on a free display (DISPLAY set to it for VTK); else none, with one
/// warning naming the command and what to install.
[[nodiscard]] FigureDisplay open_figure_display(std::string_view command, bool figures);

}  // namespace evtol::app
