#pragma once
// Line plots written as PNG files through VTK's charts, rendered off-screen. VTK needs an X
// server for that; the README's commands run the app under `xvfb-run -a` when none is set.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

class vtkRenderWindow;

namespace evtol::app {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  bool dashed = false;
};

struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
};

struct Figure {
  std::vector<Panel> panels;
  int columns = 2;
  int width_px = 1400;
  int height_px = 1000;
};

/// Renders the figure off-screen and writes it as a PNG. Throws std::runtime_error when the
/// render window cannot be created (no X server) or the file cannot be written.
void write_png(const Figure& figure, const std::filesystem::path& path);

/// Grabs a rendered off-screen window into a PNG and finalises the window (its GL context goes
/// before the VTK objects do). Throws std::runtime_error naming `what` and the path if the file
/// was not written.
void save_window_png(vtkRenderWindow* window, const std::filesystem::path& path, std::string_view what);

}  // namespace evtol::app
