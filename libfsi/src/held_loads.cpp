#include "fsi/held_loads.hpp"

namespace evtol::fsi {

evtol::rigid::Wrench HeldLoadsModel::loads(double t_s, const evtol::rigid::State& state,
                                    const evtol::control::PropellerSpeeds& omega_radps) const {
  evtol::rigid::Wrench w = rotors_ ? rotors_->loads(t_s, state, omega_radps) : evtol::rigid::Wrench::zero(evtol::rigid::Frame::body);
  w = evtol::rigid::add(w, evtol::rigid::Wrench::in_world(held_.force_world_N), state.orientation);
  return evtol::rigid::add(w, evtol::rigid::Wrench::in_body(Eigen::Vector3d::Zero(), held_.torque_body_Nm), state.orientation);
}

}  // namespace evtol::fsi
