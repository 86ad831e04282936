#pragma once
// The coupled flight's flow field in SI as a ParaView series (io/vtk_series.hpp): one
// multiblock file per saved step at the aircraft's current pose, a named block per domain.
// `evtol fly --aero disk|blades` writes it; bench_cfd_flight times it.
#include <Eigen/Core>

#include "fsi/coupled_flight.hpp"
#include "flow_output.hpp"
#include "output_dir.hpp"

class vtkUnstructuredGrid;

namespace evtol::app {

class FlightFlowSeries {
 public:
  explicit FlightFlowSeries(const fsi::CoupledFlight& f);

  /// flow/step_NNNNNN.vtm (the flight's flow steps so far) of the current pose and flow.
  void write(const OutputDir& out, const fsi::CoupledFlight& f);
  /// flow.pvd, the index of the files written.
  void finish(const OutputDir& out) const { series_.write_index(out.folder()); }
  /// Sets the grids to the current pose and flow without writing (for pictures of grid());
  /// returns the composite nodes in metres.
  Eigen::Matrix3Xd update(const fsi::CoupledFlight& f);
  /// All domains in one grid, as last written or updated.
  [[nodiscard]] vtkUnstructuredGrid* grid() { return series_.grid(); }
  [[nodiscard]] int files() const { return series_.files(); }
  [[nodiscard]] int last_step() const { return series_.last_step(); }

 private:
  io::VtkSeries series_;
};

}  // namespace evtol::app
