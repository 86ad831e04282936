#include "cfd_case_reader.hpp"

#include "flux_choices.hpp"
#include "inner_scheme_choice.hpp"

namespace evtol::app {
namespace {

// The [cfd] table's whole numbers are ints in the settings; their bounds (case_keys.cpp) keep
// them below 1e9.
int whole(CaseFile& c, const std::string& key, int fallback) { return static_cast<int>(c.integer_or(key, fallback)); }

}  // namespace

CfdRun read_cfd_settings(CaseFile& c, double length_scale_m, double air_density_kgpm3) {
  CfdRun r;
  fsi::CfdSettings& s = r.settings;
  s.units.length_m = length_scale_m;
  s.units.density_kgpm3 = air_density_kgpm3;
  s.units.speed_mps = c.number_or("cfd.speed_of_sound_mps", s.units.speed_mps);
  s.courant = c.number_or("cfd.courant", s.courant);
  s.rotor_turn_deg = c.number_or("cfd.rotor_turn_deg", s.rotor_turn_deg);
  s.spinup_s = c.number_or("cfd.spinup_s", s.spinup_s);
  s.sub_iterations = whole(c, "cfd.sub_iterations", s.sub_iterations);
  s.relaxation = c.number_or("cfd.relaxation", s.relaxation);
  s.inner.cfl = c.number_or("cfd.inner_cfl", s.inner.cfl);
  s.inner.max_iterations = whole(c, "cfd.inner_max_iterations", s.inner.max_iterations);
  s.inner.relative_drop = c.number_or("cfd.inner_relative_drop", s.inner.relative_drop);
  s.inner.absolute_floor = c.number_or("cfd.inner_absolute_floor", s.inner.absolute_floor);
  s.inner.min_iterations = whole(c, "cfd.inner_min_iterations", s.inner.min_iterations);
  s.inner.freeze_limiter_after = whole(c, "cfd.inner_freeze_limiter_after", s.inner.freeze_limiter_after);
  s.inner.freeze_limiter_span = whole(c, "cfd.inner_freeze_limiter_span", s.inner.freeze_limiter_span);
  s.inner.scheme = parse_inner_scheme(c.choice_or("cfd.inner_scheme", evtol::mgfv::to_string(s.inner.scheme)));
  s.flow.flux_level = c.number_or("cfd.flux_level", s.flow.flux_level);
  read_flux_options(c, "cfd", s.flow);
  r.inner_max_capped_fraction = c.number_or("cfd.inner_max_capped_fraction", r.inner_max_capped_fraction);
  s.inner.sweep_blocks = whole(c, "cfd.inner_sweep_blocks", s.inner.sweep_blocks);
  s.inner.krylov_dimension = whole(c, "cfd.inner_krylov_dimension", s.inner.krylov_dimension);
  s.inner.krylov_tolerance =
      c.number_or("cfd.inner_krylov_tolerance", s.inner.krylov_tolerance);
  const std::string loading = c.choice_or("cfd.disk_loading", "linear");
  s.loading = loading == "uniform" ? evtol::mgfv::DiskLoading::uniform : evtol::mgfv::DiskLoading::linear;
  s.disk_thickness_m = c.number_or("cfd.disk_thickness_m", s.disk_thickness_m);
  s.swirl = c.boolean_or("cfd.swirl", s.swirl);
  s.interfaces.sliver_fraction =
      c.number_or("cfd.interface_sliver_fraction", s.interfaces.sliver_fraction);
  s.footprint_speed_mps = c.number_or("cfd.footprint_speed_mps", s.footprint_speed_mps);
  r.output_every = whole(c, "cfd.output_every", r.output_every);
  r.checkpoint_every = whole(c, "cfd.checkpoint_every", r.checkpoint_every);
  return r;
}

}  // namespace evtol::app
