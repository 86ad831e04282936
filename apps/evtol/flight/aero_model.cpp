#include "flight/aero_model.hpp"

namespace evtol::flight {

rigid::Wrench PropellerLawModel::loads(double /*t_s*/, const rigid::State& state,
                                       const control::PropellerSpeeds& omega_radps) const {
  const control::Wrench props = control::propeller_wrench(layout_, law_, omega_radps);
  rigid::Wrench body = rigid::Wrench::in_body(props.force_N, props.torque_Nm);
  if (drag_.cd_area_m2 > 0.0) {
    const Eigen::Vector3d v = state.velocity;
    const rigid::Wrench drag = rigid::Wrench::in_world(-0.5 * drag_.air_density_kgpm3 * drag_.cd_area_m2 * v.norm() * v);
    body = rigid::add(body, drag, state.orientation);
  }
  return body;
}

}  // namespace evtol::flight
