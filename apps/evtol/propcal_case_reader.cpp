#include "propcal_case_reader.hpp"

#include <fmt/format.h>

namespace evtol::app {

PropcalRun read_propcal_settings(CaseFile& c) {
  PropcalRun r;
  r.speed_ratios = c.numbers_or("propcal.speed_ratios", r.speed_ratios);
  r.rotor_turn_deg = c.number_or("propcal.rotor_turn_deg", r.rotor_turn_deg);
  r.spinup_revolutions = c.number_or("propcal.spinup_revolutions", r.spinup_revolutions);
  r.revolutions = c.number_or("propcal.revolutions", r.revolutions);
  r.average_revolutions = c.number_or("propcal.average_revolutions", r.average_revolutions);
  if (r.revolutions < r.spinup_revolutions + r.average_revolutions) {
    throw c.error_at("propcal.revolutions",
                     fmt::format("{:g} revolutions cannot hold the spin-up ({:g}) and the revolutions averaged ({:g})",
                                 r.revolutions, r.spinup_revolutions, r.average_revolutions));
  }
  r.far_field.radius_R = c.number_or("propcal.far_field_radius_R", r.far_field.radius_R);
  r.far_field.above_R = c.number_or("propcal.far_field_above_R", r.far_field.above_R);
  r.far_field.below_R = c.number_or("propcal.far_field_below_R", r.far_field.below_R);
  return r;
}

fsi::PropellerTestSettings propeller_test_settings(const fsi::CfdSettings& cfd, const PropcalRun& propcal) {
  fsi::PropellerTestSettings ts;
  ts.units = cfd.units;
  ts.flow = cfd.flow;
  ts.inner = cfd.inner;
  ts.rotor_turn_deg = propcal.rotor_turn_deg;
  ts.spinup_revolutions = propcal.spinup_revolutions;
  ts.revolutions = propcal.revolutions;
  ts.average_revolutions = propcal.average_revolutions;
  return ts;
}

}  // namespace evtol::app
