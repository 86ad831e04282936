#include "cfd_case_reader.hpp"

#include <cmath>

#include "inner_scheme_choice.hpp"

namespace evtol::app {
namespace {

int whole(CaseFile& c, const std::string& key, int fallback, int lo) {
  const double v = c.number_or(key, fallback, Bounds{static_cast<double>(lo), 1e9, false,
                                                     "a whole number >= " + std::to_string(lo)});
  if (v != std::floor(v)) throw c.error_at(key, "expected a whole number");
  return static_cast<int>(v);
}

}  // namespace

CfdRun read_cfd_settings(CaseFile& c, double length_scale_m, double air_density_kgpm3) {
  CfdRun r;
  cfd::CfdSettings& s = r.settings;
  const Bounds pos = Bounds::positive();
  s.units.length_m = length_scale_m;
  s.units.density_kgpm3 = air_density_kgpm3;
  s.units.speed_mps = c.number_or("cfd.speed_of_sound_mps", s.units.speed_mps, pos);
  s.courant = c.number_or("cfd.courant", s.courant, pos);
  s.rotor_turn_deg = c.number_or("cfd.rotor_turn_deg", s.rotor_turn_deg, Bounds{0.0, 90.0, true, "an angle in (0, 90] deg"});
  s.spinup_s = c.number_or("cfd.spinup_s", s.spinup_s, Bounds::non_negative());
  s.sub_iterations = whole(c, "cfd.sub_iterations", s.sub_iterations, 1);
  s.relaxation = c.number_or("cfd.relaxation", s.relaxation, Bounds{0.0, 1.0, true, "a number in (0, 1]"});
  s.inner.cfl = c.number_or("cfd.inner_cfl", s.inner.cfl, pos);
  s.inner.max_iterations = whole(c, "cfd.inner_max_iterations", s.inner.max_iterations, 1);
  s.inner.relative_drop = c.number_or("cfd.inner_relative_drop", s.inner.relative_drop, Bounds::non_negative());
  s.inner.absolute_floor = c.number_or("cfd.inner_absolute_floor", s.inner.absolute_floor, Bounds::non_negative());
  s.inner.min_iterations = whole(c, "cfd.inner_min_iterations", s.inner.min_iterations, 0);
  s.inner.freeze_limiter_after = whole(c, "cfd.inner_freeze_limiter_after", s.inner.freeze_limiter_after, 0);
  s.inner.freeze_limiter_span = whole(c, "cfd.inner_freeze_limiter_span", s.inner.freeze_limiter_span, 1);
  s.inner.scheme = inner_scheme(c, "cfd.inner_scheme", s.inner.scheme);
  s.flow.flux_level = c.number_or("cfd.flux_level", s.flow.flux_level, Bounds::between(0.5, 1.0));
  s.inner.sweep_blocks = whole(c, "cfd.inner_sweep_blocks", s.inner.sweep_blocks, 1);
  s.inner.krylov_dimension = whole(c, "cfd.inner_krylov_dimension", s.inner.krylov_dimension, 1);
  s.inner.krylov_tolerance =
      c.number_or("cfd.inner_krylov_tolerance", s.inner.krylov_tolerance, Bounds{0.0, 1.0, true, "a number in (0, 1)"});
  const std::string loading = c.choice_or("cfd.disk_loading", "linear", {"uniform", "linear"});
  s.loading = loading == "uniform" ? mgfv::DiskLoading::uniform : mgfv::DiskLoading::linear;
  s.disk_thickness_m = c.number_or("cfd.disk_thickness_m", s.disk_thickness_m, pos);
  s.swirl = c.boolean_or("cfd.swirl", s.swirl);
  s.interfaces.sliver_fraction =
      c.number_or("cfd.interface_sliver_fraction", s.interfaces.sliver_fraction, Bounds{0.0, 0.5, false, "a fraction in [0, 0.5]"});
  s.footprint_speed_mps = c.number_or("cfd.footprint_speed_mps", s.footprint_speed_mps, pos);
  r.output_every = whole(c, "cfd.output_every", r.output_every, 0);
  r.checkpoint_every = whole(c, "cfd.checkpoint_every", r.checkpoint_every, 0);
  return r;
}

}  // namespace evtol::app
