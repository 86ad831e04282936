#pragma once
// A flow state that is no longer physical (NaN, non-positive density or pressure): names the
// cell, its position and the state, so that a user can find where a run went wrong.
#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>
#include <fmt/format.h>

#include "mgfv/ideal_gas.hpp"

namespace evtol::mgfv {

class FlowError : public std::runtime_error {
 public:
  FlowError(std::int32_t cell, const Eigen::Vector3d& position, const Conserved& state)
      : std::runtime_error(fmt::format("unphysical flow state in cell {} at ({:.6g}, {:.6g}, {:.6g}): rho {:.6g}, "
                                       "momentum ({:.6g}, {:.6g}, {:.6g}), energy {:.6g}",
                                       cell, position.x(), position.y(), position.z(), state[0], state[1], state[2],
                                       state[3], state[4])),
        cell_(cell) {}
  [[nodiscard]] std::int32_t cell() const { return cell_; }

 private:
  std::int32_t cell_;
};

}  // namespace evtol::mgfv
