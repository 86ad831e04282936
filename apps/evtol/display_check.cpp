#include "display_check.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

// Xlib last: its macros (None, Status, Bool) would clash with what comes after.
#include <X11/Xlib.h>

namespace evtol::app {
namespace {

void stop(pid_t server) {
  if (server <= 0) return;
  ::kill(server, SIGTERM);
  int status = 0;
  ::waitpid(server, &status, 0);
}

// Starts Xvfb on a display it picks free itself (-displayfd: it writes the number to a pipe once
// it takes connections), so that no other server is mistaken for it; none if there is no Xvfb or
// it does not come up within 10 s.
FigureDisplay start_xvfb() {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return {};
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // the server goes when the command does, however it ends
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    const std::string fd = std::to_string(fds[1]);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  char c = 0;
  while (number.find('\n') == std::string::npos && ::poll(&p, 1, 10000) > 0 && ::read(fds[0], &c, 1) == 1) number += c;
  ::close(fds[0]);
  if (number.empty() || number.back() != '\n') {
    stop(pid);
    return {};
  }
  std::string name(1, ':');  // appended, not ":" + ..., which GCC 12 warns about (-Wrestrict)
  name.append(number, 0, number.size() - 1);
  Display* d = XOpenDisplay(name.c_str());
  if (d == nullptr) {
    stop(pid);
    return {};
  }
  ::setenv("DISPLAY", name.c_str(), 1);
  return FigureDisplay(d, pid);
}

}  // namespace

FigureDisplay::~FigureDisplay() {
  if (display_ != nullptr) XCloseDisplay(static_cast<Display*>(display_));
  stop(server_);
}

FigureDisplay open_figure_display(std::string_view command, bool figures) {
  if (!figures) return {};
  const char* name = std::getenv("DISPLAY");
  const bool set = name != nullptr && *name != '\0';
  if (set) {
    if (Display* d = XOpenDisplay(nullptr)) return FigureDisplay(d, 0);
  }
  if (FigureDisplay d = start_xvfb(); d.drawing()) {
    spdlog::debug("evtol {}: figures drawn on a virtual X server of its own (Xvfb)", command);
    return d;
  }
  spdlog::warn("evtol {}: no X server to draw the figures with ({}) and no Xvfb could be started (package xvfb): "
               "the figures are skipped",
               command, set ? fmt::format("DISPLAY={} cannot be opened", name) : std::string("DISPLAY is not set"));
  return {};
}

}  // namespace evtol::app
