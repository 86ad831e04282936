#include "grid_case_reader.hpp"

namespace evtol::app {

grid::GridParams read_grid_params(CaseFile& c) {
  grid::GridParams p;
  p.length_scale_m = c.number_or("grid.length_scale_m", p.length_scale_m);
  p.outer_radius_L = c.number_or("grid.outer_radius_L", p.outer_radius_L);
  p.middle_radius_L = c.number_or("grid.middle_radius_L", p.middle_radius_L);
  p.middle_length_L = c.number_or("grid.middle_length_L", p.middle_length_L);
  p.body_radius_L = c.number_or("grid.body_radius_L", p.body_radius_L);
  p.middle_axis_height_m = c.number_or("grid.middle_axis_height_m", p.middle_axis_height_m);
  p.middle_offset_m = c.number_or("grid.middle_offset_m", p.middle_offset_m);
  p.start_angle_deg = c.number_or("grid.start_angle_deg", p.start_angle_deg);
  p.required_climb_m = c.number_or("grid.required_climb_m", p.required_climb_m);
  p.min_gap_m = c.number_or("grid.min_gap_m", p.min_gap_m);
  p.min_ground_gap_m = c.number_or("grid.min_ground_gap_m", p.min_ground_gap_m);
  return p;
}

}  // namespace evtol::app
