// evtol flow: a generic nondimensional flow case on a moving unstructured grid, or on a tree of
// sliding domains, run by libmgfv (and libsliding for the tree). The case (flow_case.hpp,
// flow_tree_case.hpp) is read and checked as a whole, the meshes generated and checked and
// their tags matched with the boundary conditions, all before anything is written. Then the
// physical steps run, each solved by dual time stepping on the grid's operator
// (flow_tree_grid.hpp), with the VTK series, cells.csv and summary.json written through an
// OutputDir (flow_output.hpp).
//
// A flow state that turns unphysical (NaN, non-positive density or pressure) stops the run: the
// last good state is written as the last flow file (and cells.csv when asked), summary.json says
// status "diverged" with the message, the folder is committed so that the state can be looked
// at, and the command exits with 1 naming the cell, its position, the step and the state.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "commands.hpp"
#include "flow_case.hpp"
#include "mgfv/exact_riemann.hpp"
#include "flow_output.hpp"
#include "flow_tree_grid.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/flow_error.hpp"
#include "mgfv/mesh.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"
#include "mgfv/renumbering.hpp"
#include "mgfv/topology.hpp"
#include "output_dir.hpp"
#include "common/clock.hpp"

namespace evtol::app {
namespace {

using flow::FlowCase;

evtol::mgfv::NodeCoords coords_of(const Eigen::Matrix3Xd& x) {
  evtol::mgfv::NodeCoords n;
  n.resize(static_cast<evtol::mgfv::Index>(x.cols()));
  for (Eigen::Index i = 0; i < x.cols(); ++i) n.set(static_cast<evtol::mgfv::Index>(i), x.col(i));
  return n;
}

using flow::CellsAt;

CellsAt cells_of(const evtol::mgfv::Mesh& mesh, const Eigen::Matrix3Xd& x) {
  const evtol::mgfv::CellGeometry g = evtol::mgfv::cell_geometry(mesh, coords_of(x));
  CellsAt c{g.volume, Eigen::Matrix3Xd(3, g.size())};
  for (evtol::mgfv::Index i = 0; i < g.size(); ++i) c.centre.col(i) = g.centroid(i);
  return c;
}

std::string join_names(const std::vector<std::string>& names) { return fmt::format("{}", fmt::join(names, ", ")); }

// Every condition names a tag of the mesh and every tag of the mesh has a condition; returns the
// conditions by tag index.
std::vector<evtol::mgfv::BoundaryCondition> match_tags(const CaseFile& c, const FlowCase& f, const evtol::mgfv::Mesh& mesh) {
  for (const flow::Boundary& b : f.boundaries) {
    if (mesh.find_tag(b.tag) == evtol::mgfv::no_tag) {
      throw c.error_at("boundary." + b.tag, fmt::format("a boundary condition for tag '{}', which the mesh lacks "
                                                        "(the mesh's tags: {})",
                                                        b.tag, join_names(mesh.tag_names())));
    }
  }
  std::vector<evtol::mgfv::BoundaryCondition> conditions(static_cast<std::size_t>(mesh.num_tags()));
  std::vector<std::string> missing;
  for (evtol::mgfv::Index t = 0; t < mesh.num_tags(); ++t) {
    const std::string& name = mesh.tag_names()[static_cast<std::size_t>(t)];
    bool found = false;
    for (const flow::Boundary& b : f.boundaries) {
      if (b.tag == name) {
        conditions[static_cast<std::size_t>(t)] = b.condition;
        found = true;
      }
    }
    if (!found) missing.push_back(name);
  }
  if (!missing.empty()) {
    throw CaseError(
        fmt::format("{}: the mesh's boundary tag{} {} ha{} no boundary condition: add [boundary.{}] with "
                    "kind = \"slip_wall\", \"far_field\" or \"symmetry\"",
                    f.source, missing.size() > 1 ? "s" : "", join_names(missing), missing.size() > 1 ? "ve" : "s",
                    missing.front()));
  }
  return conditions;
}

// The motion must keep every cell's volume positive; checked at a few times before the run (and
// at every step during it).
void check_motion(const CaseFile& c, const FlowCase& f, const evtol::mgfv::Mesh& mesh, const flow::NodeMotion& motion,
                  int steps) {
  if (f.motion.kind == flow::MotionKind::none) return;
  const int samples = std::min(steps, 32);
  for (int k = 1; k <= samples; ++k) {
    const double t = f.end_time * k / samples;
    const CellsAt cells = cells_of(mesh, motion.at(t));
    const auto worst = std::min_element(cells.volume.begin(), cells.volume.end());
    if (worst != cells.volume.end() && !(*worst > 0.0)) {
      const auto cell = std::distance(cells.volume.begin(), worst);
      throw c.error_at("motion.kind", fmt::format("the {} motion turns cell {} inside out by t = {:.6g} (volume {:.3e} "
                                                  "at ({:.4g}, {:.4g}, {:.4g})); make it gentler",
                                                  f.motion.kind_name, cell, t, *worst, cells.centre(0, cell),
                                                  cells.centre(1, cell), cells.centre(2, cell)));
    }
  }
}

// A state that the inner iterations left unphysical at the end of a step.
class Unphysical : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first cell whose state is not physical, if any.
std::optional<evtol::mgfv::Index> unphysical_cell(const evtol::mgfv::States& q, const evtol::mgfv::IdealGas& gas) {
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const evtol::mgfv::Conserved s = q.col(c);
    const evtol::mgfv::Primitive w = gas.primitive(s);
    if (!s.allFinite() || !(w.rho > 0.0) || !(w.p > 0.0)) return static_cast<evtol::mgfv::Index>(c);
  }
  return std::nullopt;
}

std::optional<flow::ErrorNorms> error_norms(const FlowCase& f, const CellsAt& cells, const evtol::mgfv::States& q, double t) {
  const evtol::mgfv::IdealGas& gas = f.op.gas;
  flow::ErrorNorms e;
  e.kind = f.exact.kind_name;
  e.time = t;
  double volume = 0.0, l1 = 0.0, linf = 0.0;
  const auto add = [&](Eigen::Index c, double err) {
    const double v = cells.volume[static_cast<std::size_t>(c)];
    volume += v;
    l1 += v * std::abs(err);
    linf = std::max(linf, std::abs(err));
  };
  switch (f.exact.kind) {
    case flow::ExactKind::none:
      return std::nullopt;
    case flow::ExactKind::sod: {
      const Eigen::Vector3d mid = f.mesh.origin + 0.5 * f.mesh.lengths;
      const double x0 = f.mesh.origin.x(), x1 = x0 + f.mesh.lengths.x(), xd = f.exact.position;
      const evtol::mgfv::Primitive l = flow::initial_state(f, {0.5 * (x0 + xd), mid.y(), mid.z()});
      const evtol::mgfv::Primitive r = flow::initial_state(f, {0.5 * (xd + x1), mid.y(), mid.z()});
      const evtol::mgfv::ExactRiemann exact({l.rho, l.u.x(), l.p}, {r.rho, r.u.x(), r.p}, gas.gamma);
      for (Eigen::Index c = 0; c < q.cols(); ++c) {
        const double s = t > 0.0 ? (cells.centre(0, c) - xd) / t : (cells.centre(0, c) < xd ? -1e300 : 1e300);
        add(c, q(0, c) - exact.sample(s).rho);
      }
      e.values = {{"l1_rho", l1 / volume}, {"linf_rho", linf}, {"star_pressure", exact.star_pressure()}};
      return e;
    }
    case flow::ExactKind::vortex: {
      for (Eigen::Index c = 0; c < q.cols(); ++c) add(c, q(0, c) - flow::vortex_state(f, cells.centre.col(c), t).rho);
      e.values = {{"l1_rho", l1 / volume}, {"linf_rho", linf}};
      return e;
    }
    case flow::ExactKind::free_stream: {
      const evtol::mgfv::Conserved inf = gas.conserved(f.initial);
      double worst = 0.0;
      for (Eigen::Index c = 0; c < q.cols(); ++c) worst = std::max(worst, (q.col(c) - inf).cwiseAbs().maxCoeff());
      e.values = {{"max_abs_q_minus_q_inf", worst}};
      return e;
    }
  }
  return std::nullopt;
}

// One moving mesh: generated or read, renumbered, checked, its nodes moved by the case's
// prescribed motion.
class MeshGrid final : public flow::FlowGrid {
 public:
  MeshGrid(const CaseFile& c, const FlowCase& f, int steps) : motion_name_(f.motion.kind_name) {
    evtol::mgfv::CellRenumbering renumbering;
    evtol::mgfv::MeshReport report;
    try {
      mesh_ = flow::generate_mesh(f.mesh);
      if (f.mesh.renumber) renumbering = evtol::mgfv::renumber_cells(mesh_);
      report = evtol::mgfv::check_mesh(mesh_);
    } catch (const evtol::mgfv::MeshError& e) {
      throw CaseError(fmt::format("{}: [mesh]: {}", f.source, e.what()));
    }
    const std::vector<evtol::mgfv::BoundaryCondition> conditions = match_tags(c, f, mesh_);
    for (evtol::mgfv::Index t = 0; t < mesh_.num_tags(); ++t) {
      const evtol::mgfv::BoundaryKind kind = conditions[static_cast<std::size_t>(t)].kind;
      if (kind == evtol::mgfv::BoundaryKind::far_field) continue;
      const char* name = kind == evtol::mgfv::BoundaryKind::slip_wall ? "slip_wall"
                         : kind == evtol::mgfv::BoundaryKind::ground  ? "ground"
                                                               : "symmetry";
      walls_.push_back(flow::WallTag{mesh_.tag_names()[static_cast<std::size_t>(t)], name, t});
    }
    motion_ = std::make_unique<flow::NodeMotion>(f.motion, evtol::mgfv::node_positions(mesh_.nodes()));
    check_motion(c, f, mesh_, *motion_, steps);

    info_.generator = f.mesh.generator_name;
    info_.cells = report.cells;
    info_.nodes = report.nodes;
    info_.faces = report.faces;
    info_.boundary_faces = report.boundary_faces;
    for (int k = 0; k < evtol::mgfv::num_cell_types; ++k)
      info_.cells_by_type[static_cast<std::size_t>(k)] = report.cells_by_type[static_cast<std::size_t>(k)];
    info_.volume_start = report.total_volume;
    info_.renumbered = renumbering.applied;
    info_.bandwidth_before = f.mesh.renumber ? renumbering.bandwidth_before : evtol::mgfv::cell_bandwidth(mesh_);
    info_.bandwidth_after = f.mesh.renumber ? renumbering.bandwidth_after : info_.bandwidth_before;
    op_ = std::make_unique<evtol::mgfv::EulerOperator>(evtol::mgfv::solver_topology(mesh_), conditions, f.op);
  }

  [[nodiscard]] evtol::mgfv::Index cells() const override { return mesh_.num_cells(); }
  [[nodiscard]] Eigen::Matrix3Xd nodes(double t) const override { return motion_->at(t); }
  [[nodiscard]] CellsAt cells_at(double t) const override { return cells_of(mesh_, motion_->at(t)); }

  void begin_step(double t_old, double t_new, const evtol::mgfv::States& q) override {
    // The new positions of one step are the old ones of the next.
    Eigen::Matrix3Xd x_old = t_old == t_last_ && x_last_.cols() > 0 ? std::move(x_last_) : motion_->at(t_old);
    x_last_ = motion_->at(t_new);
    t_last_ = t_new;
    op_->begin_step(x_old, x_last_, t_new - t_old, q);
    const auto& vol = op_->geometry().volume_new;
    if (const auto worst = std::min_element(vol.begin(), vol.end()); worst != vol.end() && !(*worst > 0.0)) {
      throw std::runtime_error(fmt::format("the {} motion turns cell {} inside out (volume {:.3e})", motion_name_,
                                           std::distance(vol.begin(), worst), *worst));
    }
  }

  [[nodiscard]] evtol::mgfv::EulerOperator& op() override { return *op_; }
  [[nodiscard]] std::string where_is(evtol::mgfv::Index) const override { return {}; }
  [[nodiscard]] std::unique_ptr<flow::VtkSeries> vtk_series() const override {
    return std::make_unique<flow::VtkSeries>(mesh_);
  }
  [[nodiscard]] std::string describe() const override { return fmt::format("motion {}", motion_name_); }

 private:
  evtol::mgfv::Mesh mesh_;
  std::string motion_name_;
  std::unique_ptr<flow::NodeMotion> motion_;
  std::unique_ptr<evtol::mgfv::EulerOperator> op_;
  double t_last_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3Xd x_last_;
};

// A FlowError's message with the cell's place in the grid after its number.
std::string placed(const evtol::mgfv::FlowError& e, const flow::FlowGrid& grid) {
  std::string message = e.what();
  const std::string cell = fmt::format("cell {}", e.cell());
  if (const std::size_t at = message.find(cell); at != std::string::npos) {
    message.insert(at + cell.size(), grid.where_is(e.cell()));
  }
  return message;
}

// A one-line progress display on a terminal, for runs longer than a couple of seconds.
class Progress {
 public:
  Progress() : tty_(::isatty(::fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double elapsed() const { return seconds_since(start_); }
  void show(int step, int steps, double t, double end) {
    const double wall = elapsed();
    if (!tty_ || wall < 2.0) return;
    fmt::print(stderr, "\r\033[K  step {}/{}, t = {:.4g} of {:.4g} ({:3.0f} %), {:.0f} s elapsed", step, steps, t, end,
               100.0 * t / end, wall);
    std::fflush(stderr);
    shown_ = true;
  }
  // Clears the line before a log line is written.
  void clear() {
    if (shown_) fmt::print(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  bool shown_ = false;
};

const char* stop_name(evtol::mgfv::InnerStop s) { return evtol::mgfv::to_string(s); }

void print_summary(const flow::FlowSummary& s, const std::filesystem::path& dir) {
  const auto& m = s.mesh;
  fmt::print(
      "\n{}: {} cells{} ({} tetra, {} pyramid, {} prism, {} hexa), {} of {} steps (dt {:g}) to t = {:.6g} in "
      "{:.2f} s\n",
      s.case_name, m.cells, s.domains.empty() ? std::string() : fmt::format(" in {} domains", s.domains.size()), m.cells_by_type[0], m.cells_by_type[1], m.cells_by_type[2], m.cells_by_type[3], s.steps,
      s.steps_planned, s.dt, s.final_time, s.wall_time_s);
  const auto rel = [](double a, double b) { return a != 0.0 ? (b - a) / std::abs(a) : 0.0; };
  fmt::print("  mass      {:.12g} -> {:.12g} (relative change {:.2e})\n", s.start.mass, s.end.mass,
             rel(s.start.mass, s.end.mass));
  fmt::print("  energy    {:.12g} -> {:.12g} (relative change {:.2e})\n", s.start.energy, s.end.energy,
             rel(s.start.energy, s.end.energy));
  fmt::print("  momentum  ({:.6g}, {:.6g}, {:.6g}) -> ({:.6g}, {:.6g}, {:.6g})\n", s.start.momentum.x(),
             s.start.momentum.y(), s.start.momentum.z(), s.end.momentum.x(), s.end.momentum.y(), s.end.momentum.z());
  if (const std::optional<double> ratio = s.kinetic_energy_ratio()) {
    fmt::print("  kinetic energy relative to the default velocity {:.12g} -> {:.12g} (ratio {:.6f})\n",
               s.start.kinetic_energy, s.end.kinetic_energy, *ratio);
  }
  const auto& in = s.inner;
  fmt::print(
      "  inner iterations: mean {:.1f}, max {}; worst final residual {:.2e} (drop {:.2e}); stops: {} {}, "
      "{} {}, {} {}\n",
      in.mean_iterations(), in.max_iterations, in.worst_final_residual, in.worst_residual_drop, in.stops[0],
      stop_name(evtol::mgfv::InnerStop::relative_drop), in.stops[1], stop_name(evtol::mgfv::InnerStop::absolute_floor), in.stops[2],
      stop_name(evtol::mgfv::InnerStop::iteration_cap));
  if (in.hlle_faces > 0) {
    fmt::print("  HLLE fluxes (positivity fallback): {} face-steps, at most {} face{} in a step\n", in.hlle_faces,
               in.max_hlle_faces, in.max_hlle_faces == 1 ? "" : "s");
  }
  if (s.error) {
    fmt::print("  error against the exact {} solution at t = {:.6g}:", s.error->kind, s.error->time);
    for (const auto& [name, v] : s.error->values) fmt::print(" {} {:.4e}", name, v);
    fmt::print("\n");
  }
  if (s.max_freestream_deviation) {
    fmt::print("  max free-stream deviation {:.4e} (max |q - q_inf| over all steps and cells)\n",
               *s.max_freestream_deviation);
  }
  for (const flow::InterfaceRecord& i : s.interfaces) {
    if (i.steps == 0) {
      fmt::print("  interface {} | {}: no step completed\n", i.child, i.parent);
      continue;
    }
    fmt::print(
        "  interface {} | {}: {}..{} sub-faces; closure error after correction child {:.2e} (swept {:.2e}), parent "
        "{:.2e} (swept {:.2e}); before child {:.2e}, parent {:.2e}; areas {:.6g} | {:.6g}\n",
        i.child, i.parent, i.sub_faces_min, i.sub_faces_max, i.after_child.area, i.after_child.swept,
        i.after_parent.area, i.after_parent.swept, i.before_child.area, i.before_parent.area, i.area_child,
        i.area_parent);
  }
  fmt::print("wrote {} (flow.pvd, {} .{} file{}, summary.json{})\n", dir.string(), s.flow_files,
             s.domains.empty() ? "vtu" : "vtm", s.flow_files == 1 ? "" : "s", s.cells_csv ? ", cells.csv" : "");
}

// A run whose steps did not converge says so (its status and outputs stay as they are).
void warn_if_capped(const FlowCase& f, const flow::InnerStatistics& in) {
  if (!(in.capped_fraction() > f.max_capped_fraction)) return;
  spdlog::warn("{}: {} of {} steps ({:.1f} %) ended at the iteration cap (solver.max_inner = {}) before their residual "
               "dropped as asked: more than solver.max_capped_fraction = {:g}; the run did not converge",
               f.name, in.capped(), in.steps, 100.0 * in.capped_fraction(), f.dual.max_iterations,
               f.max_capped_fraction);
}

}  // namespace

namespace {

// What the summary knows before the first step: the case, the grid, the totals at the start.
flow::FlowSummary summary_at_start(const FlowCase& f, flow::FlowGrid& g, int steps, const CellsAt& cells0,
                                   const evtol::mgfv::States& q) {
  flow::FlowSummary s;
  for (const flow::WallTag& w : g.walls()) s.walls.push_back(flow::WallRecord{w.name, w.kind, 0.0, Eigen::Vector3d::Zero()});
  s.case_name = f.name;
  s.source = f.source;
  s.mesh = g.mesh_info();
  s.motion = f.tree ? "tree" : f.motion.kind_name;
  s.limiter = f.op.second_order ? f.limiter_name : "none (first order)";
  s.order = f.op.second_order ? 2 : 1;
  s.steps_planned = steps;
  s.dt = f.dt;
  s.end_time = f.end_time;
  s.start = flow::totals(cells0.volume, q, f.initial.u);
  return s;
}

// The march from t = 0 to the end time, one dual-time step after another, with the summary's
// running figures, the saved fields and the log. A step that fails or turns unphysical ends the
// march with the summary's status and message set; q keeps the last good state.
class March {
 public:
  March(const FlowCase& f, flow::FlowGrid& g, int steps, flow::FlowSummary& s, flow::VtkSeries& series,
        const OutputDir& out)
      : f_(f), g_(g), steps_(steps), s_(s), series_(series), out_(out), q_inf_(f.op.gas.conserved(f.initial)),
        free_stream_(f.exact.kind == flow::ExactKind::free_stream), log_every_(steps <= 50 ? 1 : (steps + 19) / 20) {}

  void run(evtol::mgfv::States& q) {
    // A uniform flow must stay uniform: its worst deviation over every step, not only the last.
    if (free_stream_) s_.max_freestream_deviation = deviation(q);
    for (int n = 1; n <= steps_; ++n) {
      const double t_new = n == steps_ ? f_.end_time : n * f_.dt;
      try {
        step(n, t_new, q);
      } catch (const evtol::mgfv::FlowError& e) {
        stop(n, t_new, "diverged", fmt::format("inner iteration at the half level: {}", placed(e, g_)), ", ");
        break;
      } catch (const Unphysical& e) {
        stop(n, t_new, "diverged", e.what(), ": ");
        break;
      } catch (const std::exception& e) {
        stop(n, t_new, "failed", e.what(), ": ");
        break;
      }
    }
    progress_.clear();
    s_.wall_time_s = progress_.elapsed();
  }
  [[nodiscard]] int done() const { return done_; }
  [[nodiscard]] double time() const { return t_old_; }

 private:
  double deviation(const evtol::mgfv::States& state) const {
    return state.cols() > 0 ? (state.colwise() - q_inf_).cwiseAbs().maxCoeff() : 0.0;
  }

  void step(int n, double t_new, evtol::mgfv::States& q) {
    const evtol::mgfv::IdealGas& gas = f_.op.gas;
    g_.begin_step(t_old_, t_new, q);
    trial_ = q;
    const evtol::mgfv::InnerReport r = evtol::mgfv::solve_step(g_.op(), trial_, f_.dual);
    if (const auto bad = unphysical_cell(trial_, gas)) {
      const evtol::mgfv::Conserved state = trial_.col(*bad);
      const evtol::mgfv::Primitive w = gas.primitive(state);
      throw Unphysical(fmt::format("{} at the end of the step; velocity ({:.6g}, {:.6g}, {:.6g}), pressure {:.6g}",
                                   placed(evtol::mgfv::FlowError(*bad, g_.cells_at(t_new).centre.col(*bad), state), g_),
                                   w.u.x(), w.u.y(), w.u.z(), w.p));
    }
    q = trial_;
    t_old_ = t_new;
    done_ = n;
    s_.inner.add(r, g_.op().hlle_faces());
    g_.step_accepted();
    if (free_stream_) s_.max_freestream_deviation = std::max(*s_.max_freestream_deviation, deviation(q));
    for (std::size_t k = 0; k < s_.walls.size(); ++k) {
      const auto loads = g_.op().wall_loads(g_.walls()[k].tag, Eigen::Vector3d::Zero());
      s_.walls[k].work += loads.work;
      s_.walls[k].force_end = loads.force;
    }
    const bool loud = n % log_every_ == 0 || n == steps_;
    if (loud) progress_.clear();
    spdlog::log(loud ? spdlog::level::info : spdlog::level::debug,
                "step {}/{}: t = {:.6g}, {} inner iterations, residual {:.3e} -> {:.3e} (drop {:.2e}), {}", n, steps_,
                t_new, r.iterations, r.first_residual, r.final_residual,
                r.first_residual > 0.0 ? r.final_residual / r.first_residual : 0.0, evtol::mgfv::to_string(r.stop));
    progress_.show(n, steps_, t_new, f_.end_time);
    if (n % f_.every == 0 || n == steps_) series_.write(out_.folder(), n, t_new, g_.nodes(t_new), q, gas);
  }

  void stop(int n, double t_new, const char* status, const std::string& what, const char* separator) {
    s_.status = status;
    s_.message = fmt::format("step {} of {} (t = {:.6g} -> {:.6g}){}{}", n, steps_, t_old_, t_new, separator, what);
    s_.failed_step = n;
  }

  const FlowCase& f_;
  flow::FlowGrid& g_;
  int steps_;
  flow::FlowSummary& s_;
  flow::VtkSeries& series_;
  const OutputDir& out_;
  evtol::mgfv::Conserved q_inf_;
  bool free_stream_;
  int log_every_;
  Progress progress_;
  evtol::mgfv::States trial_;
  double t_old_ = 0.0;
  int done_ = 0;
};

// The summary's figures of where the march ended, and every file of the run but summary.json.
void write_end(const FlowCase& f, flow::FlowGrid& g, const March& march, const evtol::mgfv::States& q,
               flow::VtkSeries& series, flow::FlowSummary& s, const OutputDir& out) {
  const evtol::mgfv::IdealGas& gas = f.op.gas;
  const int done = march.done();
  const double t = march.time();
  s.steps = done;
  s.final_time = t;
  const CellsAt cells = g.cells_at(t);
  s.end = flow::totals(cells.volume, q, f.initial.u);
  s.mesh.volume_end = 0.0;
  for (double v : cells.volume) s.mesh.volume_end += v;
  s.error = error_norms(f, cells, q, t);
  g.add_to(s);
  if (series.last_step() != done) series.write(out.folder(), done, t, g.nodes(t), q, gas);
  series.write_index(out.folder());
  s.flow_files = series.files();
  s.last_saved_step = series.last_step();
  if (f.cells_csv) flow::write_cells_csv(out.file("cells.csv"), cells.centre, q, gas);
  s.cells_csv = f.cells_csv;
}

}  // namespace

int run_flow(const CommandOptions& options) {
  if (!options.case_path) {
    fmt::print(stderr,
               "evtol flow: an embedded default case is not available in this build; give a case file, "
               "e.g. examples/flow/sod.toml\n");
    return unavailable;
  }
  CaseFile c = CaseFile::from_file(*options.case_path);
  c.apply_overrides(options.overrides);
  FlowCase f = flow::read_flow_case(c, *options.case_path, c.table_names("boundary"));
  const evtol::mgfv::IdealGas& gas = f.op.gas;
  const int steps = std::max(1, static_cast<int>(std::ceil(f.end_time / f.dt - 1e-9)));

  // The grid: one mesh (generated, renumbered, checked: the library logs the bandwidth and the
  // report) or the tree of sliding domains; either refuses a bad case before anything is written.
  const std::unique_ptr<flow::FlowGrid> grid =
      f.tree ? flow::make_tree_grid(f) : std::unique_ptr<flow::FlowGrid>(std::make_unique<MeshGrid>(c, f, steps));
  flow::FlowGrid& g = *grid;
  spdlog::info(
      "{}: {} steps of dt {:g} to t = {:g}; order {}{}, {}, {} inner iterations at cfl {:g}, at most {}, "
      "relative drop {:g}, floor {:g}",
      f.name, steps, f.dt, f.end_time, f.op.second_order ? 2 : 1,
      f.op.second_order ? fmt::format(", limiter {}", f.limiter_name) : std::string(), g.describe(),
      evtol::mgfv::to_string(f.dual.scheme), f.dual.cfl, f.dual.max_iterations, f.dual.relative_drop,
      f.dual.absolute_floor);

  // The initial state at the cell centroids.
  const CellsAt cells0 = g.cells_at(0.0);
  evtol::mgfv::States q(5, g.cells());
  for (evtol::mgfv::Index i = 0; i < g.cells(); ++i) q.col(i) = gas.conserved(flow::initial_state(f, cells0.centre.col(i)));
  flow::FlowSummary s = summary_at_start(f, g, steps, cells0, q);

  OutputDir out(options.out_dir);
  const std::unique_ptr<flow::VtkSeries> series = g.vtk_series();
  series->write(out.folder(), 0, 0.0, g.nodes(0.0), q, gas);
  March march(f, g, steps, s, *series, out);
  march.run(q);
  // What was reached: the last good state, written whatever happened.
  write_end(f, g, march, q, *series, s, out);
  flow::write_summary(s, out.file("summary.json"));
  out.commit();
  print_summary(s, out.final_path());
  warn_if_capped(f, s.inner);
  if (s.status != "completed") {
    fmt::print(stderr,
               "error: {}\n  the run stopped; the last good state (step {}, t = {:.6g}) is in {} and its "
               "summary.json says status \"{}\"\n",
               s.message, march.done(), march.time(), out.final_path().string(), s.status);
    return failure;
  }
  return ok;
}

}  // namespace evtol::app
