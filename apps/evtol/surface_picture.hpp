#pragma once
// A PNG of the aircraft's surface mesh (the walls of the grid: fuselage, arms, hubs, blades),
// rendered off-screen through VTK: the whole aircraft on the left, one rotor close up on the
// right, each wall tag in its own colour (named in a legend) with the triangle edges drawn, each
// view with an x-y-z triad and a length scale. VTK needs an X server (the README's commands run
// under xvfb-run when none is set).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace evtol::grid {

struct TaggedTriangles {
  std::string tag;
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
};

struct PictureView {
  Eigen::Vector3d aircraft_centre = Eigen::Vector3d::Zero();
  double aircraft_size_m = 4.0;
  Eigen::Vector3d rotor_centre = Eigen::Vector3d::Zero();  // the close-up
  double rotor_radius_m = 0.7;
};

// Throws std::runtime_error when the window cannot be made or the file cannot be written.
void write_surface_png(const std::vector<TaggedTriangles>& walls, const PictureView& view,
                       const std::filesystem::path& path, int width_px = 1800, int height_px = 900);

}  // namespace evtol::grid
