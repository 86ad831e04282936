#include "flow_tree_grid.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "flow_tree_case.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"
#include "mgfv/renumbering.hpp"
#include "sliding/tree_flow.hpp"

namespace evtol::app::flow {
namespace {

std::string point(const Eigen::Vector3d& x) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", x.x(), x.y(), x.z()); }

class TreeGrid final : public FlowGrid {
 public:
  explicit TreeGrid(const FlowCase& f) : case_(f.tree) {
    const TreeCase& t = *case_;
    const evtol::sliding::DomainTree& tree = t.tree;
    // Each domain's mesh as the single-domain command checks its one.
    info_.generator = "tree";
    for (int k = 0; k < tree.size(); ++k) {
      const evtol::sliding::Domain& d = tree.domain(k);
      evtol::mgfv::MeshReport r;
      try {
        r = evtol::mgfv::check_mesh(d.mesh);
      } catch (const evtol::mgfv::MeshError& e) {
        throw CaseError(fmt::format("{}: [domain.{}.mesh]: {}", f.source, d.name, e.what()));
      }
      info_.cells += r.cells;
      info_.nodes += r.nodes;
      info_.faces += r.faces;
      info_.boundary_faces += r.boundary_faces;
      for (std::size_t c = 0; c < info_.cells_by_type.size(); ++c) info_.cells_by_type[c] += r.cells_by_type[c];
      info_.volume_start += r.total_volume;
      const int bandwidth = evtol::mgfv::cell_bandwidth(d.mesh);
      info_.bandwidth_before = std::max(info_.bandwidth_before, bandwidth);
    }
    info_.bandwidth_after = info_.bandwidth_before;

    evtol::sliding::TreeConditions conditions(static_cast<std::size_t>(tree.size()));
    for (std::size_t k = 0; k < conditions.size(); ++k) {
      for (const Boundary& b : t.boundaries[k]) conditions[k][b.tag] = b.condition;
    }
    try {
      flow_ = std::make_unique<evtol::sliding::TreeFlow>(tree, conditions, f.op);
    } catch (const evtol::sliding::TreeError& e) {
      throw CaseError(fmt::format("{}: {}", f.source, e.what()));
    }
    const evtol::sliding::CompositeGrid& grid = flow_->grid();
    for (int k = 0; k < tree.size(); ++k) {
      for (const Boundary& b : t.boundaries[static_cast<std::size_t>(k)]) {
        if (b.condition.kind == evtol::mgfv::BoundaryKind::far_field) continue;
        walls_.push_back(WallTag{tree.domain(k).name + "/" + b.tag, b.kind_name, grid.global_tag(k, b.tag)});
      }
    }

    // The cells at the reference pose; every motion is rigid, so a cell's volume never changes
    // and its centroid moves with its domain's pose.
    volume_.reserve(static_cast<std::size_t>(info_.cells));
    centre_.resize(3, info_.cells);
    for (int k = 0; k < tree.size(); ++k) {
      const evtol::mgfv::Mesh& mesh = flow_->tree().domain(k).mesh;
      const evtol::mgfv::CellGeometry g = evtol::mgfv::cell_geometry(mesh, mesh.nodes());
      const evtol::mgfv::Index begin = grid.cell_begin[static_cast<std::size_t>(k)];
      for (evtol::mgfv::Index c = 0; c < g.size(); ++c) {
        volume_.push_back(g.volume[static_cast<std::size_t>(c)]);
        centre_.col(begin + c) = g.centroid(c);
      }
    }

    for (const evtol::sliding::SlidingInterface& i : flow_->interfaces()) {
      InterfaceRecord r;
      r.child = tree.domain(i.child()).name;
      r.parent = tree.domain(tree.domain(i.child()).parent).name;
      r.sub_faces_min = std::numeric_limits<int>::max();
      records_.push_back(r);
    }

    // The first step's coupling, once, so that sides that do not meet are refused now.
    const double dt = std::min(f.dt, f.end_time);
    evtol::mgfv::States q(5, info_.cells);
    q.colwise() = f.op.gas.conserved(f.initial);
    try {
      flow_->begin_step(tree_motions(t, 0.0), tree_motions(t, dt), dt, q);
    } catch (const std::exception& e) {
      throw CaseError(fmt::format("{}: the tree's first step (t = 0 -> {:g}) cannot be coupled: {}", f.source, dt,
                                  e.what()));
    }
  }

  [[nodiscard]] evtol::mgfv::Index cells() const override { return info_.cells; }

  [[nodiscard]] Eigen::Matrix3Xd nodes(double t) const override { return flow_->nodes(tree_motions(*case_, t)); }

  [[nodiscard]] CellsAt cells_at(double t) const override {
    const std::vector<evtol::sliding::RigidMotion> poses = evtol::sliding::world_poses(case_->tree, tree_motions(*case_, t));
    CellsAt out{volume_, Eigen::Matrix3Xd(3, centre_.cols())};
    const auto& begin = flow_->grid().cell_begin;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      for (evtol::mgfv::Index c = begin[k]; c < begin[k + 1]; ++c) out.centre.col(c) = poses[k].apply(centre_.col(c));
    }
    return out;
  }

  void begin_step(double t_old, double t_new, const evtol::mgfv::States& q) override {
    flow_->begin_step(tree_motions(*case_, t_old), tree_motions(*case_, t_new), t_new - t_old, q);
  }

  [[nodiscard]] evtol::mgfv::EulerOperator& op() override { return flow_->op(); }

  [[nodiscard]] std::string where_is(evtol::mgfv::Index cell) const override {
    const evtol::sliding::CompositeGrid& grid = flow_->grid();
    const int k = grid.domain_of_cell(cell);
    return fmt::format(" (cell {} of domain '{}')", cell - grid.cell_begin[static_cast<std::size_t>(k)],
                       flow_->tree().domain(k).name);
  }

  void step_accepted() override {
    const std::vector<evtol::sliding::InterfaceReport>& reports = flow_->reports();
    for (std::size_t i = 0; i < reports.size() && i < records_.size(); ++i) {
      const evtol::sliding::InterfaceReport& r = reports[i];
      InterfaceRecord& rec = records_[i];
      ++rec.steps;
      rec.after_child.add(r.after_a.area, r.after_a.swept);
      rec.after_parent.add(r.after_b.area, r.after_b.swept);
      rec.before_child.add(r.before_a.area, r.before_a.swept);
      rec.before_parent.add(r.before_b.area, r.before_b.swept);
      rec.sub_faces_min = std::min(rec.sub_faces_min, static_cast<int>(r.sub_faces));
      rec.sub_faces_max = std::max(rec.sub_faces_max, static_cast<int>(r.sub_faces));
      rec.area_child = r.area_a;
      rec.area_parent = r.area_b;
    }
  }

  [[nodiscard]] std::unique_ptr<VtkSeries> vtk_series() const override {
    std::vector<const evtol::mgfv::Mesh*> meshes;
    std::vector<std::string> names;
    for (const evtol::sliding::Domain& d : flow_->tree().domains()) {
      meshes.push_back(&d.mesh);
      names.push_back(d.name);
    }
    return std::make_unique<VtkSeries>(meshes, std::move(names));
  }

  void add_to(FlowSummary& s) const override {
    const evtol::sliding::DomainTree& tree = flow_->tree();
    const auto& begin = flow_->grid().cell_begin;
    for (int k = 0; k < tree.size(); ++k) {
      const evtol::sliding::Domain& d = tree.domain(k);
      s.domains.push_back(DomainRecord{d.name, d.parent < 0 ? std::string() : tree.domain(d.parent).name,
                                       evtol::sliding::to_string(d.shape), case_->domains[static_cast<std::size_t>(k)].mesh_source,
                                       begin[static_cast<std::size_t>(k) + 1] - begin[static_cast<std::size_t>(k)]});
    }
    s.interfaces = records_;
    for (InterfaceRecord& r : s.interfaces) {
      if (r.steps == 0) r.sub_faces_min = 0;
    }
  }

  [[nodiscard]] std::string describe() const override {
    std::vector<std::string> parts;
    const evtol::sliding::DomainTree& tree = flow_->tree();
    const auto& begin = flow_->grid().cell_begin;
    for (int k = 0; k < tree.size(); ++k) {
      const evtol::sliding::Domain& d = tree.domain(k);
      const TreeDomainInfo& info = case_->domains[static_cast<std::size_t>(k)];
      const auto cells = begin[static_cast<std::size_t>(k) + 1] - begin[static_cast<std::size_t>(k)];
      parts.push_back(d.parent < 0 ? fmt::format("{} ({} cells, moving at {})", d.name, cells, point(info.velocity))
                                   : fmt::format("{} in {} ({}, {} cells, {:g} rad per unit time about {})", d.name,
                                                 tree.domain(d.parent).name, evtol::sliding::to_string(d.shape), cells,
                                                 info.rate, point(d.axis)));
    }
    return fmt::format("a tree of {} domains: {}", tree.size(), fmt::join(parts, "; "));
  }

 private:
  std::shared_ptr<const TreeCase> case_;
  std::unique_ptr<evtol::sliding::TreeFlow> flow_;
  std::vector<double> volume_;  // per composite cell
  Eigen::Matrix3Xd centre_;     // per composite cell, at the reference pose
  std::vector<InterfaceRecord> records_;
};

}  // namespace

std::unique_ptr<FlowGrid> make_tree_grid(const FlowCase& f) { return std::make_unique<TreeGrid>(f); }

}  // namespace evtol::app::flow
