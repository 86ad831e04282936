#include "flight/aero_model.hpp"

namespace evtol::flight {

evtol::rigid::Wrench PropellerLawModel::loads(double /*t_s*/, const evtol::rigid::State& state,
                                       const evtol::control::PropellerSpeeds& omega_radps) const {
  const evtol::control::Wrench props = evtol::control::propeller_wrench(layout_, law_, omega_radps);
  evtol::rigid::Wrench body = evtol::rigid::Wrench::in_body(props.force_N, props.torque_Nm);
  if (drag_.cd_area_m2 > 0.0) {
    const Eigen::Vector3d v = state.velocity;
    const evtol::rigid::Wrench drag = evtol::rigid::Wrench::in_world(-0.5 * drag_.air_density_kgpm3 * drag_.cd_area_m2 * v.norm() * v);
    body = evtol::rigid::add(body, drag, state.orientation);
  }
  return body;
}

}  // namespace evtol::flight
