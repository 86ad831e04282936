#include "cfd/held_loads.hpp"

namespace evtol::cfd {

rigid::Wrench HeldLoadsModel::loads(double t_s, const rigid::State& state,
                                    const control::PropellerSpeeds& omega_radps) const {
  rigid::Wrench w = rotors_ ? rotors_->loads(t_s, state, omega_radps) : rigid::Wrench::zero(rigid::Frame::body);
  w = rigid::add(w, rigid::Wrench::in_world(held_.force_world_N), state.orientation);
  return rigid::add(w, rigid::Wrench::in_body(Eigen::Vector3d::Zero(), held_.torque_body_Nm), state.orientation);
}

}  // namespace evtol::cfd
