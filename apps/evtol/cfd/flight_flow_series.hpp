#pragma once
// The coupled flight's flow field in SI as a ParaView series (flow_output.hpp's VtkSeries): one
// multiblock file per saved step at the aircraft's current pose, a named block per domain.
// `evtol fly --aero disk|blades` writes it; bench_cfd_flight times it.
#include <Eigen/Core>

#include "cfd/coupled_flight.hpp"
#include "flow_output.hpp"
#include "output_dir.hpp"

class vtkUnstructuredGrid;

namespace evtol::cfd {

class FlightFlowSeries {
 public:
  explicit FlightFlowSeries(const CoupledFlight& f);

  /// flow/step_NNNNNN.vtm (the flight's flow steps so far) of the current pose and flow.
  void write(const app::OutputDir& out, const CoupledFlight& f);
  /// flow.pvd, the index of the files written.
  void finish(const app::OutputDir& out) const { series_.write_index(out); }
  /// Sets the grids to the current pose and flow without writing (for pictures of grid());
  /// returns the composite nodes in metres.
  Eigen::Matrix3Xd update(const CoupledFlight& f);
  /// All domains in one grid, as last written or updated.
  [[nodiscard]] vtkUnstructuredGrid* grid() { return series_.grid(); }
  [[nodiscard]] int files() const { return series_.files(); }
  [[nodiscard]] int last_step() const { return series_.last_step(); }

 private:
  app::flow::VtkSeries series_;
};

}  // namespace evtol::cfd
