#include "grid/grid_presets.hpp"

namespace evtol::grid {

std::string to_string(AeroMode mode) { return mode == AeroMode::blades ? "blades" : "disk"; }

std::string to_string(Preset preset) {
  switch (preset) {
    case Preset::tiny: return "tiny";
    case Preset::coarse: return "coarse";
    case Preset::paper: return "paper";
  }
  return "?";
}

std::optional<Preset> parse_preset(std::string_view name) {
  if (name == "tiny") return Preset::tiny;
  if (name == "coarse") return Preset::coarse;
  if (name == "paper") return Preset::paper;
  return std::nullopt;
}

std::optional<AeroMode> parse_aero_mode(std::string_view name) {
  if (name == "blades") return AeroMode::blades;
  if (name == "disk") return AeroMode::disk;
  return std::nullopt;
}

MeshSizes preset_sizes(Preset preset) {
  MeshSizes s;
  if (preset == Preset::tiny) {
    s.outer_max = 15.0, s.ground = 3.0, s.outer_growth = 0.5;
    s.middle_max = 5.0, s.middle_interface = 3.5, s.middle_growth = 0.5;
    s.body_max = 1.2, s.body_interface = 1.2, s.fuselage = 0.35, s.arms = 0.06, s.hubs = 0.07, s.body_growth = 0.55;
    s.prop_max = 0.3, s.prop_interface = 0.25, s.blade = 0.06, s.blade_edge = 0.05, s.prop_growth = 0.6;
    s.cells_across_gap = 2;
  } else if (preset == Preset::coarse) {
    s.outer_max = 8.0, s.ground = 2.0, s.outer_growth = 0.4;
    s.middle_max = 3.0, s.middle_interface = 2.0, s.middle_growth = 0.4;
    s.body_max = 0.7, s.body_interface = 0.7, s.fuselage = 0.2, s.arms = 0.035, s.hubs = 0.04, s.body_growth = 0.4;
    s.prop_max = 0.18, s.prop_interface = 0.15, s.blade = 0.05, s.blade_edge = 0.025, s.prop_growth = 0.5;
  } else {
    // Split like Table 2, tuned on the estimate cells = C * (integral of size^-3 over the domain)
    // with C measured on a first paper run (4.4 to 6.4 by domain); the blade edges at 0.001 L =
    // 4 mm as in the paper.
    s.outer_max = 5.0, s.ground = 0.45, s.outer_growth = 0.135;
    s.middle_max = 0.75, s.middle_interface = 0.65, s.middle_growth = 0.1;
    s.body_max = 0.25, s.body_interface = 0.25, s.fuselage = 0.045, s.arms = 0.015, s.hubs = 0.015, s.body_growth = 0.115;
    s.prop_max = 0.07, s.prop_interface = 0.06, s.blade = 0.013, s.blade_edge = 0.004, s.prop_growth = 0.42;
  }
  return s;
}

}  // namespace evtol::grid
