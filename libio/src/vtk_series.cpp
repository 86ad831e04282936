#include "io/vtk_series.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <stdexcept>

#include <fmt/format.h>
#include <vtkAppendFilter.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace evtol::io {
namespace {

int vtk_type(evtol::mgfv::CellType t) {
  switch (t) {
    case evtol::mgfv::CellType::tetra:
      return VTK_TETRA;
    case evtol::mgfv::CellType::pyramid:
      return VTK_PYRAMID;
    case evtol::mgfv::CellType::prism:
      return VTK_WEDGE;
    case evtol::mgfv::CellType::hexa:
      return VTK_HEXAHEDRON;
  }
  return VTK_EMPTY_CELL;
}

}  // namespace

void write_text(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();  // a write that fails may only show when the buffer goes to disk
  if (!out) throw std::runtime_error("could not write " + path.string());
}

// One mesh's grid and its arrays, which update() fills in place.
struct VtkSeries::Block {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> rho, velocity, pressure, mach, time;
  vtkNew<vtkUnsignedCharArray> cell_type;
  vtkNew<vtkIntArray> domain;
  Eigen::Index first_node = 0, first_cell = 0;  // in the nodes and states passed in

  // `domain` < 0: no domain array.
  Block(const evtol::mgfv::Mesh& mesh, int domain_index, Eigen::Index node_offset, Eigen::Index cell_offset)
      : first_node(node_offset), first_cell(cell_offset) {
    const vtkIdType n = mesh.num_cells();
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(n, static_cast<vtkIdType>(mesh.cell_node_indices().size()));
    std::vector<int> types;
    types.reserve(static_cast<std::size_t>(n));
    cell_type->SetName("cell_type");
    cell_type->SetNumberOfTuples(n);
    std::array<vtkIdType, 8> ids{};
    for (evtol::mgfv::Index c = 0; c < mesh.num_cells(); ++c) {
      const evtol::mgfv::CellType t = mesh.cell_type(c);
      const std::span<const evtol::mgfv::Index> nodes = mesh.cell_nodes(c);
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        // VTK's wedge lists each triangle the other way round (mesh.hpp); the map is its own inverse.
        ids[i] = t == evtol::mgfv::CellType::prism ? nodes[static_cast<std::size_t>(evtol::mgfv::vtk_wedge_to_prism[i])] : nodes[i];
      }
      cells->InsertNextCell(static_cast<vtkIdType>(nodes.size()), ids.data());
      types.push_back(vtk_type(t));
      cell_type->SetValue(c, static_cast<unsigned char>(t));
    }
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mesh.num_nodes());
    grid->SetPoints(points);
    grid->SetCells(types.data(), cells);
    const auto scalar = [&](vtkDoubleArray* a, const char* name, int components) {
      a->SetName(name);
      a->SetNumberOfComponents(components);
      a->SetNumberOfTuples(n);
      grid->GetCellData()->AddArray(a);
    };
    scalar(rho, "rho", 1);
    scalar(velocity, "velocity", 3);
    scalar(pressure, "p", 1);
    scalar(mach, "Mach", 1);
    grid->GetCellData()->AddArray(cell_type);
    if (domain_index >= 0) {
      domain->SetName("domain");
      domain->SetNumberOfTuples(n);
      domain->FillValue(domain_index);
      grid->GetCellData()->AddArray(domain);
    }
    time->SetName("TimeValue");
    time->SetNumberOfTuples(1);
    grid->GetFieldData()->AddArray(time);
  }

  void update(double t, const Eigen::Matrix3Xd& nodes, const evtol::mgfv::States& q, const evtol::mgfv::IdealGas& gas) {
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
      const Eigen::Index k = first_node + i;
      points->SetPoint(i, nodes(0, k), nodes(1, k), nodes(2, k));
    }
    points->Modified();
    for (vtkIdType c = 0; c < rho->GetNumberOfTuples(); ++c) {
      const evtol::mgfv::Primitive w = gas.primitive(q.col(first_cell + c));
      rho->SetValue(c, w.rho);
      velocity->SetTuple3(c, w.u.x(), w.u.y(), w.u.z());
      pressure->SetValue(c, w.p);
      mach->SetValue(c, w.u.norm() / std::sqrt(gas.gamma * w.p / w.rho));
    }
    time->SetValue(0, t);
    for (vtkDataArray* a : {static_cast<vtkDataArray*>(rho), static_cast<vtkDataArray*>(velocity),
                            static_cast<vtkDataArray*>(pressure), static_cast<vtkDataArray*>(mach),
                            static_cast<vtkDataArray*>(time)}) {
      a->Modified();
    }
  }
};

struct VtkSeries::Appended {
  vtkNew<vtkAppendFilter> filter;
};

VtkSeries::VtkSeries(const evtol::mgfv::Mesh& mesh) { blocks_.push_back(std::make_unique<Block>(mesh, -1, 0, 0)); }

VtkSeries::VtkSeries(const std::vector<const evtol::mgfv::Mesh*>& meshes, std::vector<std::string> names)
    : names_(std::move(names)) {
  if (meshes.empty() || names_.size() != meshes.size()) {
    throw std::invalid_argument(fmt::format("VtkSeries: {} meshes but {} names", meshes.size(), names_.size()));
  }
  Eigen::Index nodes = 0, cells = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    blocks_.push_back(std::make_unique<Block>(*meshes[k], static_cast<int>(k), nodes, cells));
    nodes += meshes[k]->num_nodes();
    cells += meshes[k]->num_cells();
  }
}

VtkSeries::~VtkSeries() = default;

std::string VtkSeries::step_file(int step) const {
  return fmt::format("flow/step_{:06d}.{}", step, multiblock() ? "vtm" : "vtu");
}

vtkUnstructuredGrid* VtkSeries::grid() {
  if (blocks_.size() == 1) return blocks_.front()->grid;
  if (!all_) {
    all_ = std::make_unique<Appended>();
    all_->filter->MergePointsOff();
    for (const auto& b : blocks_) all_->filter->AddInputData(b->grid);
  }
  all_->filter->Update();
  return all_->filter->GetOutput();
}

void VtkSeries::update(double t, const Eigen::Matrix3Xd& nodes, const evtol::mgfv::States& q, const evtol::mgfv::IdealGas& gas) {
  const Block& last = *blocks_.back();
  const Eigen::Index n_nodes = last.first_node + last.points->GetNumberOfPoints();
  const Eigen::Index n_cells = last.first_cell + last.rho->GetNumberOfTuples();
  if (nodes.cols() != n_nodes || q.cols() != n_cells) {
    throw std::invalid_argument(fmt::format("VtkSeries: {} nodes and {} states for a grid of {} nodes and {} cells",
                                            nodes.cols(), q.cols(), n_nodes, n_cells));
  }
  for (const auto& b : blocks_) b->update(t, nodes, q, gas);
}

void VtkSeries::write(const std::filesystem::path& folder, int step, double t, const Eigen::Matrix3Xd& nodes, const evtol::mgfv::States& q,
                      const evtol::mgfv::IdealGas& gas) {
  update(t, nodes, q, gas);
  const std::filesystem::path path = folder / step_file(step);
  std::filesystem::create_directories(path.parent_path());
  int ok = 0;
  if (!multiblock()) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(path.string().c_str());
    writer->SetInputData(blocks_.front()->grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    ok = writer->Write();
  } else {
    vtkNew<vtkMultiBlockDataSet> all;
    all->SetNumberOfBlocks(static_cast<unsigned>(blocks_.size()));
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      all->SetBlock(static_cast<unsigned>(k), blocks_[k]->grid);
      all->GetMetaData(static_cast<unsigned>(k))->Set(vtkCompositeDataSet::NAME(), names_[k].c_str());
    }
    // The blocks go to flow/step_NNNNNN/step_NNNNNN_K.vtu beside the .vtm.
    vtkNew<vtkXMLMultiBlockDataWriter> writer;
    writer->SetFileName(path.string().c_str());
    writer->SetInputData(all);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    ok = writer->Write();
  }
  if (ok != 1) throw std::runtime_error("could not write " + path.string());
  written_.emplace_back(step, t);
}

void VtkSeries::write_index(const std::filesystem::path& folder) const {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "  <Collection>\n");
  for (const auto& [step, t] : written_) {
    fmt::format_to(std::back_inserter(b), "    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                   step_file(step));
  }
  fmt::format_to(std::back_inserter(b), "  </Collection>\n</VTKFile>\n");
  write_text(folder / "flow.pvd", std::string_view(b.data(), b.size()));
}

}  // namespace evtol::io
