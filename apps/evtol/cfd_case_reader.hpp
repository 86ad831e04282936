#pragma once
// Reads the case's optional [cfd] table (examples/takeoff_yaw/alt12.toml documents each key)
// into the coupled flight's settings and the run's own (output and checkpoints); every key has
// a default and is checked for its type and range.
#include "case_file.hpp"
#include "fsi/cfd_settings.hpp"

namespace evtol::app {

struct CfdRun {
  fsi::CfdSettings settings;
  int output_every = 0;      // flow steps between the saved flow fields (flow/); 0: the last only
  int checkpoint_every = 0;  // flow steps between checkpoints; 0: none
  // The console warns when more of the flow steps than this end at the inner iteration cap.
  double inner_max_capped_fraction = 0.05;
};

/// The length unit is the grid's (grid.length_scale_m), the density the case's air density.
[[nodiscard]] CfdRun read_cfd_settings(CaseFile& c, double length_scale_m, double air_density_kgpm3);

}  // namespace evtol::app
