#pragma once
// The downwash on the ground (docs/design.md, the paper's Sec. 4): the largest horizontal distance
// from the aircraft's ground point (the foot of the vertical through its centre of mass) at
// which the ground-level wind reaches a speed (10 m/s in the paper). The ground-level wind of a
// ground face is the speed of the cell on it (the slip wall leaves it tangential).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mgfv/euler_operator.hpp"

namespace evtol::fsi {

class GroundFootprint {
 public:
  /// The faces of the topology with the given boundary tag (the ground's); throws
  /// std::invalid_argument when there are none.
  GroundFootprint(const evtol::mgfv::SolverTopology& topology, std::int32_t ground_tag);

  struct Result {
    double distance = 0.0;   // solver units; 0 when no ground face reaches the speed
    double max_speed = 0.0;  // the fastest ground-level wind, solver units
  };
  /// From the face centres of the step's geometry, the state q, the ground point (its height
  /// is ignored) and the speed, all in solver units.
  [[nodiscard]] Result measure(const evtol::mgfv::StepGeometry& geometry, const evtol::mgfv::States& q,
                               const Eigen::Vector3d& ground_point, double speed) const;

  [[nodiscard]] std::size_t faces() const { return faces_.size(); }

 private:
  std::vector<std::int32_t> faces_, cells_;
};

}  // namespace evtol::fsi
