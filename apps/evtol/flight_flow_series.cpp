#include "flight_flow_series.hpp"

#include <string>
#include <vector>

#include "fsi/domain_motion.hpp"

namespace evtol::app {

using fsi::CoupledFlight;
namespace {

std::vector<const evtol::mgfv::Mesh*> meshes(const CoupledFlight& f) {
  std::vector<const evtol::mgfv::Mesh*> m;
  for (int k = 0; k < f.flow().tree().size(); ++k) m.push_back(&f.flow().tree().domain(k).mesh);
  return m;
}

std::vector<std::string> names(const CoupledFlight& f) {
  std::vector<std::string> n;
  for (int k = 0; k < f.flow().tree().size(); ++k) n.push_back(f.flow().tree().domain(k).name);
  return n;
}

// The composite nodes of every domain at the flight's current pose, in metres.
Eigen::Matrix3Xd nodes_m(const CoupledFlight& f) {
  return f.flow().nodes(domain_motions(f.layout(), f.pose())) * f.settings().units.length_m;
}

}  // namespace

FlightFlowSeries::FlightFlowSeries(const CoupledFlight& f) : series_(meshes(f), names(f)) {}

void FlightFlowSeries::write(const OutputDir& out, const CoupledFlight& f) {
  series_.write(out.folder(), static_cast<int>(f.steps_done()), f.time_s(), nodes_m(f), to_si(f.flow_state(), f.settings().units),
                f.settings().flow.gas);
}

Eigen::Matrix3Xd FlightFlowSeries::update(const CoupledFlight& f) {
  Eigen::Matrix3Xd x = nodes_m(f);
  series_.update(f.time_s(), x, to_si(f.flow_state(), f.settings().units), f.settings().flow.gas);
  return x;
}

}  // namespace evtol::app
