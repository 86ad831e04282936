#pragma once
// A VTK time series that ParaView reads: per saved step flow/step_NNNNNN.vtu for one mesh, or
// flow/step_NNNNNN.vtm, a multiblock file with one block per domain, for a tree of domains, and
// the index flow.pvd.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mgfv/euler_operator.hpp"
#include "mgfv/ideal_gas.hpp"
#include "mgfv/mesh.hpp"

class vtkUnstructuredGrid;

namespace evtol::io {

/// The cells of a mesh as a VTK unstructured grid per saved step: the node positions at that
/// time and the cell data rho, velocity (3 components), p, Mach and cell_type (0 tetra,
/// 1 pyramid, 2 prism, 3 hexa, as evtol::mgfv::CellType). Prisms are written as VTK_WEDGE through
/// evtol::mgfv::vtk_wedge_to_prism.
///
/// One mesh is written as flow/step_NNNNNN.vtu. The domains of a tree (several meshes with
/// their names) are written as a multiblock file, flow/step_NNNNNN.vtm, with one named block
/// per domain in flow/step_NNNNNN/ (ParaView shows and hides them by name), each with a cell
/// array `domain` (the mesh's index). The nodes and states passed in are those of all meshes
/// side by side, in the order given.
class VtkSeries {
 public:
  explicit VtkSeries(const evtol::mgfv::Mesh& mesh);
  VtkSeries(const std::vector<const evtol::mgfv::Mesh*>& meshes, std::vector<std::string> names);
  ~VtkSeries();
  VtkSeries(const VtkSeries&) = delete;
  VtkSeries& operator=(const VtkSeries&) = delete;

  /// Writes flow/step_NNNNNN.vtu or .vtm (the step in six digits) into `folder` (creating flow/).
  void write(const std::filesystem::path& folder, int step, double t, const Eigen::Matrix3Xd& nodes, const evtol::mgfv::States& q,
             const evtol::mgfv::IdealGas& gas);
  /// Sets the grids' nodes and cell data without writing (for pictures of them).
  void update(double t, const Eigen::Matrix3Xd& nodes, const evtol::mgfv::States& q, const evtol::mgfv::IdealGas& gas);
  /// All cells as last updated or written, in one grid (the domains appended in order, with
  /// their `domain` array): nodes and the cell arrays rho, velocity, p, Mach.
  [[nodiscard]] vtkUnstructuredGrid* grid();
  /// Writes the index of the files written so far, `folder`/flow.pvd.
  void write_index(const std::filesystem::path& folder) const;

  [[nodiscard]] bool multiblock() const { return !names_.empty(); }
  [[nodiscard]] int files() const { return static_cast<int>(written_.size()); }
  /// The step of the last file written, -1 before the first.
  [[nodiscard]] int last_step() const { return written_.empty() ? -1 : written_.back().first; }
  /// The file of a step, relative to the output folder.
  [[nodiscard]] std::string step_file(int step) const;

 private:
  struct Block;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<std::string> names_;  // empty: one mesh, .vtu
  struct Appended;
  std::unique_ptr<Appended> all_;  // the blocks in one grid, made on the first call of grid()
  std::vector<std::pair<int, double>> written_;  // (step, t)
};

/// Writes `text` to `path` whole, or throws std::runtime_error naming the file (a full disk
/// included: the stream is flushed before it is checked).
void write_text(const std::filesystem::path& path, std::string_view text);

}  // namespace evtol::io
