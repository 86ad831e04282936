#pragma once
// What a reader needs around a 3-D picture (apps/evtol/flow_picture, surface_picture): a colour
// bar for a colour-mapped quantity, a length scale, an x-y-z triad turned with the camera, a
// legend of flat colours. Each goes into one renderer (a picture may have several side by side)
// in its own corner: the triad top left, the legend top right, the colour bar at the right, the
// length scale bottom right; the pictures' titles stay bottom left.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

class vtkRenderer;
class vtkRenderWindow;
class vtkScalarsToColors;

namespace evtol::app {

/// The longest length of 1, 2 or 5 times a power of ten metres that is at most `at_most_m` (> 0).
[[nodiscard]] double round_length_m(double at_most_m);

/// A vertical colour bar at the right of `r` for `colours` over its range, titled with the
/// quantity and its unit ("speed (m/s)").
void add_colour_bar(vtkRenderer* r, vtkScalarsToColors* colours, const std::string& title);

/// A bar of a round length (about a fifth of the view's width) at the bottom right of `r`,
/// labelled "<length> m <where>". In a perspective view only what lies at the depth of `at`
/// (world, metres) is to that scale, so `where` names it ("at the aircraft", "in the slice
/// plane"). Call once `r` is in its sized window and its camera is set.
void add_length_scale(vtkRenderer* r, const Eigen::Vector3d& at, const std::string& where);

/// The world axes (x forward, y up, z to starboard) in the top left corner of `r`, seen from
/// the direction of `r`'s camera: a second renderer on a layer above, so the triad is neither
/// hidden by the scene nor drawn in its perspective. Call once `r` is in `window` and its
/// camera is set.
void add_orientation_triad(vtkRenderWindow* window, vtkRenderer* r);

struct LegendEntry {
  std::string name;
  std::array<double, 3> colour;  // RGB in [0, 1]
};

/// A box naming what each flat colour of the picture stands for, top right of `r`.
void add_legend(vtkRenderer* r, const std::vector<LegendEntry>& entries);

}  // namespace evtol::app
