#pragma once
// Pictures of a coupled flight's flow (the paper's Figs. 10-12), rendered off-screen through
// VTK from the flow series' grid (SI: nodes in metres, the cell array `velocity` in m/s):
// the isosurface where the speed is 10 m/s with the aircraft's walls and the ground, and the
// speed on the vertical plane through a coaxial pair's axis. Each carries the annotations of
// picture_annotations.hpp (triad, length scale; a legend or the speed's colour bar). VTK needs an
// X server (the README's commands run under xvfb-run when none is set).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "surface_picture.hpp"

class vtkUnstructuredGrid;

namespace evtol::app {

struct FlowPictureView {
  Eigen::Vector3d aircraft_centre = Eigen::Vector3d::Zero();  // world, metres
  double aircraft_size_m = 4.0;
  Eigen::Vector3d pair_axis_point = Eigen::Vector3d::Zero();  // a point of the sliced pair's axis
  double speed_mps = 10.0;                                     // the isosurface's
  double slice_max_speed_mps = 25.0;                           // the top of the slice's colour scale
  std::string title;
};

/// Throws std::runtime_error when the window cannot be made or a file cannot be written.
void write_isosurface_png(vtkUnstructuredGrid* flow, const std::vector<grid::TaggedTriangles>& walls,
                          const FlowPictureView& view, const std::filesystem::path& path);
void write_pair_slice_png(vtkUnstructuredGrid* flow, const std::vector<grid::TaggedTriangles>& walls,
                          const FlowPictureView& view, const std::filesystem::path& path);

}  // namespace evtol::app
