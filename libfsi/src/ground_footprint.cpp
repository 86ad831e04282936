#include "fsi/ground_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evtol::fsi {

GroundFootprint::GroundFootprint(const evtol::mgfv::SolverTopology& topology, std::int32_t ground_tag) {
  for (std::int32_t f = 0; f < topology.faces(); ++f) {
    if (topology.boundary_tag[static_cast<std::size_t>(f)] != ground_tag) continue;
    faces_.push_back(f);
    cells_.push_back(topology.owner[static_cast<std::size_t>(f)]);
  }
  if (faces_.empty()) throw std::invalid_argument("the ground footprint needs ground faces; the grid has none");
}

GroundFootprint::Result GroundFootprint::measure(const evtol::mgfv::StepGeometry& geometry, const evtol::mgfv::States& q,
                                                 const Eigen::Vector3d& ground_point, double speed) const {
  Result r;
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(cells_[i]);
    const double u = q.col(c).segment<3>(1).norm() / q(0, c);
    r.max_speed = std::max(r.max_speed, u);
    if (!(u >= speed)) continue;
    const Eigen::Vector3d d = geometry.face_centre.col(faces_[i]) - ground_point;
    r.distance = std::max(r.distance, std::hypot(d.x(), d.z()));  // world y is up
  }
  return r;
}

}  // namespace evtol::fsi
