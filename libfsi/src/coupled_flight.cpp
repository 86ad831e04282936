#include "fsi/coupled_flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "fsi/spinup_ramp.hpp"
#include "control/conventions.hpp"
#include "mgfv/step_geometry.hpp"
#include "common/clock.hpp"

namespace evtol::fsi {
namespace {


// The boundary conditions of the aircraft grid: the ground and the far field (still air) of the
// outer domain, every other tag that is not an interface a slip wall of the aircraft.
evtol::sliding::TreeConditions aircraft_conditions(const evtol::sliding::DomainTree& tree, const evtol::mgfv::Primitive& still) {
  evtol::sliding::TreeConditions c(static_cast<std::size_t>(tree.size()));
  std::vector<std::vector<std::string>> interface_tags(static_cast<std::size_t>(tree.size()));
  for (int k = 1; k < tree.size(); ++k) {
    const evtol::sliding::Domain& d = tree.domain(k);
    interface_tags[static_cast<std::size_t>(k)].push_back(d.interface_tag_in_self);
    interface_tags[static_cast<std::size_t>(d.parent)].push_back(d.interface_tag_in_parent);
  }
  for (int k = 0; k < tree.size(); ++k) {
    const auto& skip = interface_tags[static_cast<std::size_t>(k)];
    for (const std::string& tag : tree.domain(k).mesh.tag_names()) {
      if (std::find(skip.begin(), skip.end(), tag) != skip.end()) continue;
      evtol::mgfv::BoundaryKind kind = evtol::mgfv::BoundaryKind::slip_wall;
      if (k == grid::kOuter && tag == "ground") kind = evtol::mgfv::BoundaryKind::ground;
      if (k == grid::kOuter && tag == "far_field") kind = evtol::mgfv::BoundaryKind::far_field;
      c[static_cast<std::size_t>(k)][tag] = evtol::mgfv::BoundaryCondition{kind, still};
    }
  }
  return c;
}

evtol::sliding::TreeFlow make_flow(evtol::sliding::DomainTree tree, const evtol::mgfv::OperatorSettings& settings,
                            const evtol::sliding::InterfaceSettings& interfaces) {
  const evtol::sliding::TreeConditions conditions = aircraft_conditions(tree, evtol::mgfv::still_air(settings.gas));
  return evtol::sliding::TreeFlow(std::move(tree), conditions, settings, interfaces);
}

// The aircraft's walls: the composite tags whose condition is a slip wall.
std::vector<std::int32_t> aircraft_wall_tags(const evtol::sliding::TreeFlow& flow) {
  const evtol::sliding::TreeConditions c = aircraft_conditions(flow.tree(), {});
  std::vector<std::int32_t> tags;
  for (int k = 0; k < flow.tree().size(); ++k) {
    for (const auto& [tag, bc] : c[static_cast<std::size_t>(k)]) {
      if (bc.kind == evtol::mgfv::BoundaryKind::slip_wall) tags.push_back(flow.grid().global_tag(k, tag));
    }
  }
  return tags;
}

// The right-handed sense about the body's +y in which each rotor turns: against its reaction.
std::array<double, 8> rotor_senses(const evtol::control::Layout& layout) {
  std::array<double, 8> s{};
  for (std::size_t k = 0; k < 8; ++k) s[k] = -evtol::control::yaw_reaction_sign(layout.propellers[k].spin);
  return s;
}

// Two-point Gauss rule of w(tau)^2 over [0, length] (exact for the lag's smooth speeds to
// fourth order, exact for constant speeds).
template <class Speeds>
evtol::control::PropellerSpeeds mean_square(const Speeds& at, double length) {
  const double g = 0.5 / std::sqrt(3.0);
  const evtol::control::PropellerSpeeds a = at((0.5 - g) * length), b = at((0.5 + g) * length);
  evtol::control::PropellerSpeeds m(a.size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = 0.5 * (a[k] * a[k] + b[k] * b[k]);
  return m;
}

// The disks at a pose (solver units), for the rotors' mean w^2 over the step.
std::vector<evtol::mgfv::ActuatorDisk> disks_at(const grid::GridLayout& layout, const AircraftPose& pose,
                                        const evtol::control::PropellerSpeeds& omega_squared, const evtol::control::PropellerLaw& law,
                                        const evtol::control::Layout& rotors, const CfdSettings& s) {
  const double length = s.units.length_m;
  const Eigen::Matrix3d r = pose.attitude.toRotationMatrix();
  std::vector<evtol::mgfv::ActuatorDisk> disks(8);
  for (std::size_t k = 0; k < 8; ++k) {
    const grid::CylinderShape& c = layout.props[k];
    evtol::mgfv::ActuatorDisk& d = disks[k];
    d.name = fmt::format("disk of propeller {}", k + 1);
    d.centre = (pose.centre_of_mass_m + r * (c.centre - layout.centre_of_mass)) / length;
    d.axis = r * c.axis;
    d.radius = layout.geometry.rotor.radius_m / length;
    d.thickness = s.disk_thickness_m / length;
    d.thrust = law.thrust_coeff * omega_squared[k] / s.units.force_N();
    // The air turns with the rotor: the torque on it about the thrust axis is minus the reaction.
    d.torque = s.swirl ? -evtol::control::yaw_reaction_sign(rotors.propellers[k].spin) * law.torque_coeff * omega_squared[k] /
                             s.units.moment_Nm()
                       : 0.0;
    d.loading = s.loading;
  }
  return disks;
}

double flow_dt(const flight::FlightCase& c, const flight::PreparedFlight& p, const grid::GridLayout& layout,
               grid::AeroMode mode, const evtol::sliding::TreeFlow& flow, const CfdSettings& s, int& intervals, int& steps) {
  const double interval = p.settings.interval_s;
  if (mode == grid::AeroMode::blades) {
    if (!(s.rotor_turn_deg > 0.0)) throw std::invalid_argument("cfd.rotor_turn_deg must be positive");
    const double rule = s.rotor_turn_deg * std::numbers::pi / 180.0 / p.limits.max_radps;
    intervals = 1;
    steps = std::max(1, static_cast<int>(std::ceil(interval / rule - 1e-9)));
    return interval / steps;
  }
  if (!(s.courant > 0.0)) throw std::invalid_argument("cfd.courant must be positive");
  // The hover wake of one rotor carrying an eighth of the weight: 2 v_h far downstream.
  const double radius = layout.geometry.rotor.radius_m;
  const double thrust = c.mass_kg * c.g / 8.0;
  const double vh = std::sqrt(thrust / (2.0 * s.units.density_kgpm3 * std::numbers::pi * radius * radius));
  // The disks' cells at the start pose: h = cube root of their mean volume.
  const Eigen::Matrix3Xd x = flow.nodes(domain_motions(layout, start_pose(layout)));
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(flow.grid().topology, x, x);
  const evtol::control::PropellerSpeeds unit(grid::kPropellers, 1.0);
  const evtol::mgfv::DiskSources d(disks_at(layout, start_pose(layout), unit, c.law, p.mass.layout, s), g.cell_centre,
                            g.volume_half);
  double volume = 0.0;
  std::size_t cells = 0;
  for (std::size_t k = 0; k < d.disks(); ++k) {
    for (const auto cell : d.disk_cells(k)) volume += g.volume_half[static_cast<std::size_t>(cell)];
    cells += d.disk_cells(k).size();
  }
  const double h = std::cbrt(volume / static_cast<double>(cells)) * s.units.length_m;
  const double rule = s.courant * h / (2.0 * vh);
  if (rule < interval) {
    intervals = 1;
    steps = static_cast<int>(std::ceil(interval / rule - 1e-9));
    return interval / steps;
  }
  steps = 1;
  intervals = static_cast<int>(std::floor(rule / interval + 1e-9));
  return intervals * interval;
}

double norm_or_one(const Eigen::Vector3d& v) { return v.norm() > 0.0 ? v.norm() : 1.0; }

}  // namespace

CoupledFlight::FlightPart::FlightPart(flight::TakeoffYawSchedule s, const flight::Airframe& a,
                                      const flight::FlightSettings& f)
    : schedule(std::move(s)), stepper(a, f, schedule) {}

CoupledFlight::CoupledFlight(const flight::FlightCase& flight_case, const flight::PreparedFlight& prepared,
                             const grid::GridLayout& layout, evtol::sliding::DomainTree tree, grid::AeroMode mode,
                             const CfdSettings& settings)
    : case_(flight_case),
      prepared_(prepared),
      layout_(layout),
      mode_(mode),
      settings_(settings),
      flow_(make_flow(std::move(tree), settings.flow, settings.interfaces)),
      wall_tags_(aircraft_wall_tags(flow_)),
      footprint_(flow_.grid().topology, flow_.grid().global_tag(grid::kOuter, "ground")),
      aero_(mode == grid::AeroMode::disk
                ? std::optional<flight::PropellerLawModel>(
                      flight::PropellerLawModel(prepared.mass.layout, flight_case.law, flight::BodyDrag{}))
                : std::nullopt),
      part_(flight::scenario_schedule(flight_case), prepared.airframe, prepared.settings) {
  if (settings.sub_iterations < 1) throw std::invalid_argument("cfd.sub_iterations must be at least 1");
  if (prepared.mass.layout.count() != static_cast<int>(grid::kPropellers)) {
    throw std::invalid_argument(fmt::format("the coupled flight's grid has {} rotors; the layout has {}",
                                            grid::kPropellers, prepared.mass.layout.count()));
  }
  if (!(settings.relaxation > 0.0 && settings.relaxation <= 1.0)) {
    throw std::invalid_argument("cfd.relaxation must lie in (0, 1]");
  }
  if (!(settings.spinup_s >= 0.0)) throw std::invalid_argument("cfd.spinup_s must be >= 0");
  flow_dt_s_ = flow_dt(flight_case, prepared, layout, mode, flow_, settings, intervals_per_block_, steps_per_block_);
  if (settings.sub_iterations > 1 && steps_per_block_ > 1) {
    throw std::invalid_argument(fmt::format(
        "cfd.sub_iterations = {} needs flow steps of whole control intervals, but the rotor-turn rule splits each "
        "{:g} s interval into {} flow steps (raise cfd.rotor_turn_deg or use sub_iterations = 1)",
        settings.sub_iterations, prepared.settings.interval_s, steps_per_block_));
  }
  spinup_steps_ = settings.spinup_s > 0.0 ? std::max(1L, std::lround(settings.spinup_s / flow_dt_s_)) : 0L;
  const long intervals = std::lround(flight_case.end_time_s / prepared.settings.interval_s);
  const long blocks = (intervals + intervals_per_block_ - 1) / intervals_per_block_;
  total_steps_ = spinup_steps_ + blocks * steps_per_block_;
  q_.resize(5, cells());
  q_.colwise() = settings.flow.gas.conserved(evtol::mgfv::still_air(settings.flow.gas));
}

double CoupledFlight::time_s() const {
  return static_cast<double>(steps_done() - spinup_steps_) * flow_dt_s_;
}

void CoupledFlight::set_flow_state(const evtol::mgfv::States& q) {
  if (q.cols() != q_.cols()) {
    throw std::invalid_argument(fmt::format("a flow state of {} cells for a grid of {}", q.cols(), q_.cols()));
  }
  q_ = q;
}

AircraftPose CoupledFlight::pose() const {
  AircraftPose p = start_pose(layout_);
  const evtol::rigid::State& s = part_.stepper.state();
  p.centre_of_mass_m = layout_.centre_of_mass + s.position;
  p.attitude = s.orientation;
  p.rotor_angle_rad = part_.rotor_angle;
  return p;
}

double CoupledFlight::ramp_omega(double tau_s) const {
  return spinup_speed(prepared_.hover_omega_radps, tau_s / (static_cast<double>(spinup_steps_) * flow_dt_s_));
}

double CoupledFlight::ramp_turn(double tau_s) const {
  const double total = static_cast<double>(spinup_steps_) * flow_dt_s_;
  return spinup_turn(prepared_.hover_omega_radps, total, tau_s / total);
}

CoupledFlight::Block CoupledFlight::spinup_block(long step) const {
  Block b;
  const double tau0 = static_cast<double>(step) * flow_dt_s_, total = static_cast<double>(spinup_steps_) * flow_dt_s_;
  CoupledRow row;
  row.sample.t_s = tau0 - total;
  row.sample.omega_radps.assign(grid::kPropellers, ramp_omega(tau0));
  row.sample.target_altitude_m = case_.target_altitude_m;
  const evtol::rigid::Wrench w = evtol::rigid::to_body(aero_.loads(row.sample.t_s, row.sample.state, row.sample.omega_radps),
                                         row.sample.state.orientation);
  row.sample.aero_force_world_N = row.sample.state.orientation * w.force;
  row.sample.aero_torque_body_Nm = w.torque;
  b.rows.push_back(row);
  const std::array<double, 8> sense = rotor_senses(prepared_.mass.layout);
  for (std::size_t k = 0; k < 8 && mode_ == grid::AeroMode::blades; ++k) {
    b.angle_start[k] = sense[k] * ramp_turn(tau0);
    b.angle_end[k] = sense[k] * ramp_turn(tau0 + flow_dt_s_);
  }
  b.mean_omega_squared =
      mean_square([&](double tau) {
        return evtol::control::PropellerSpeeds(grid::kPropellers, ramp_omega(tau0 + tau));
      }, flow_dt_s_);
  return b;
}

CoupledFlight::Block CoupledFlight::fly_block(FlightPart& part) const {
  Block b;
  b.steps = steps_per_block_;
  const double interval = prepared_.settings.interval_s;
  const std::array<double, 8> sense = rotor_senses(prepared_.mass.layout);
  b.angle_start = part.rotor_angle;
  for (int i = 0; i < intervals_per_block_; ++i) {
    CoupledRow row;
    row.sample = part.stepper.sample(aero_);
    row.released = true;
    if (i == 0) b.start = row.sample.state;
    b.rows.push_back(row);
    const flight::RotorSpeeds& rotors = part.stepper.rotors();
    const evtol::control::PropellerSpeeds m = mean_square([&](double tau) { return rotors.at(tau); }, interval);
    for (std::size_t k = 0; k < 8; ++k) b.mean_omega_squared[k] += m[k] / intervals_per_block_;
    if (intervals_per_block_ == 1) b.rotors = rotors;
    if (mode_ == grid::AeroMode::blades) {
      const evtol::control::PropellerSpeeds turn = rotors.turn(interval);
      for (std::size_t k = 0; k < 8; ++k) part.rotor_angle[k] += sense[k] * turn[k];
    }
    part.stepper.advance(aero_);
  }
  b.end = part.stepper.state();
  b.angle_end = part.rotor_angle;
  return b;
}

AircraftPose CoupledFlight::pose_in(const Block& b, double fraction) const {
  AircraftPose p = start_pose(layout_);
  p.centre_of_mass_m = layout_.centre_of_mass + (1.0 - fraction) * b.start.position + fraction * b.end.position;
  p.attitude = b.start.orientation.slerp(fraction, b.end.orientation);
  if (mode_ == grid::AeroMode::blades) {
    if (fraction >= 1.0) {
      p.rotor_angle_rad = b.angle_end;
    } else if (b.rotors) {
      const std::array<double, 8> sense = rotor_senses(prepared_.mass.layout);
      const evtol::control::PropellerSpeeds turn = b.rotors->turn(fraction * prepared_.settings.interval_s);
      for (std::size_t k = 0; k < 8; ++k) p.rotor_angle_rad[k] = b.angle_start[k] + sense[k] * turn[k];
    } else {
      // One flow step over the block: its ends are exact, the mid-step pose (disks, moment
      // centre) does not depend on the rotor angles.
      for (std::size_t k = 0; k < 8; ++k) p.rotor_angle_rad[k] = b.angle_start[k] + fraction * (b.angle_end[k] - b.angle_start[k]);
    }
  }
  return p;
}

FlowStepRecord CoupledFlight::flow_step(const Block& b, int sub) {
  auto start = Clock::now();
  const double f0 = static_cast<double>(sub) / b.steps, f1 = static_cast<double>(sub + 1) / b.steps;
  const AircraftPose p0 = pose_in(b, f0), p1 = pose_in(b, f1), pm = pose_in(b, 0.5 * (f0 + f1));
  const double length = settings_.units.length_m;
  flow_.begin_step(domain_motions(layout_, p0), domain_motions(layout_, p1), flow_dt_s_ / settings_.units.time_s(), q_);
  const evtol::sliding::TreeFlow::StepTimes& t = flow_.last_times();
  times_.grid_motion = t.grid_motion;
  times_.geometry = t.geometry;
  times_.interfaces = t.interfaces;

  start = Clock::now();
  evtol::mgfv::EulerOperator& op = flow_.op();
  if (mode_ == grid::AeroMode::disk) {
    const evtol::mgfv::DiskSources disks(disks_at(layout_, pm, b.mean_omega_squared, case_.law, prepared_.mass.layout, settings_),
                                  op.geometry().cell_centre, op.geometry().volume_half);
    op.set_source(disks.sources(q_));  // the work f . u with u^n: the source is held over the step
  }
  times_.sources = seconds_since(start);

  start = Clock::now();
  const evtol::mgfv::InnerReport inner = evtol::mgfv::solve_step(op, q_, settings_.inner);
  times_.inner = seconds_since(start);

  start = Clock::now();
  FlowStepRecord r;
  const Eigen::Vector3d centre = pm.centre_of_mass_m / length;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const std::int32_t tag : wall_tags_) {
    const evtol::mgfv::EulerOperator::Loads l = op.wall_loads(tag, centre);
    force += l.force;
    moment += l.moment;
  }
  r.loads.force_world_N = force * settings_.units.force_N();
  r.loads.torque_body_Nm = pm.attitude.conjugate() * (moment * settings_.units.moment_Nm());
  const GroundFootprint::Result fp = footprint_.measure(op.geometry(), q_, p1.centre_of_mass_m / length,
                                                        settings_.footprint_speed_mps / settings_.units.speed_mps);
  r.footprint_m = fp.distance * length;
  r.max_ground_wind_mps = fp.max_speed * settings_.units.speed_mps;
  r.inner_iterations = inner.iterations;
  r.residual_evaluations = inner.residual_evaluations;
  r.first_residual = inner.first_residual;
  r.final_residual = inner.final_residual;
  r.inner_stop = static_cast<int>(inner.stop);
  r.hlle_faces = op.hlle_faces();
  times_.loads = seconds_since(start);
  return r;
}

void CoupledFlight::mark_rows(std::vector<CoupledRow>& rows) const {
  for (CoupledRow& row : rows) {
    row.footprint_m = records_.empty() ? 0.0 : records_.back().footprint_m;
    row.max_ground_wind_mps = records_.empty() ? 0.0 : records_.back().max_ground_wind_mps;
  }
}

void CoupledFlight::commit(const Block& b, const FlowStepRecord& r) {
  if (sub_ == 0) {
    std::vector<CoupledRow> rows = b.rows;
    mark_rows(rows);
    rows_.insert(rows_.end(), rows.begin(), rows.end());
  }
  records_.push_back(r);
  block_records_.push_back(r);
  if (++sub_ < b.steps) return;
  // The block is done: the next one holds the mean of its flow steps' loads.
  HeldWrench mean;
  for (const FlowStepRecord& x : block_records_) {
    mean.force_world_N += x.loads.force_world_N / static_cast<double>(block_records_.size());
    mean.torque_body_Nm += x.loads.torque_body_Nm / static_cast<double>(block_records_.size());
  }
  aero_.hold(mean);
  block_records_.clear();
  block_.reset();
  sub_ = 0;
}

const FlowStepRecord& CoupledFlight::step() {
  if (steps_done() >= total_steps_) throw std::logic_error("CoupledFlight::step: the flight is over");
  const auto start = Clock::now();
  const HeldWrench applied = aero_.held();
  if (!released()) {
    const Block b = spinup_block(steps_done());
    times_.flight = seconds_since(start);
    FlowStepRecord r = flow_step(b, 0);
    r.applied = applied;
    commit(b, r);
    return records_.back();
  }
  // (The constructor refuses sub-iterations where a control interval holds several flow steps.)
  if (settings_.sub_iterations == 1) {
    if (sub_ == 0) block_ = fly_block(part_);
    times_.flight = seconds_since(start);
    FlowStepRecord r = flow_step(*block_, sub_);
    r.applied = applied;
    const Block b = *block_;
    commit(b, r);
    return records_.back();
  }
  // Sub-iterations: the block repeated from the committed state with relaxed loads.
  const FlightPart committed = part_;
  const evtol::mgfv::States q0 = q_;
  HeldWrench held = applied;
  FlowStepRecord r;
  Block b;
  Eigen::Vector3d previous = held.force_world_N;
  for (int s = 1; s <= settings_.sub_iterations; ++s) {
    part_ = committed;
    q_ = q0;
    aero_.hold(held);
    const auto pass = Clock::now();
    b = fly_block(part_);
    times_.flight = seconds_since(pass);
    r = flow_step(b, 0);
    r.applied = held;
    r.sub_iterations = s;
    r.load_change = (r.loads.force_world_N - previous).norm() / norm_or_one(r.loads.force_world_N);
    previous = r.loads.force_world_N;
    held.force_world_N += settings_.relaxation * (r.loads.force_world_N - held.force_world_N);
    held.torque_body_Nm += settings_.relaxation * (r.loads.torque_body_Nm - held.torque_body_Nm);
  }
  commit(b, r);
  return records_.back();
}

void CoupledFlight::replay(const FlowStepRecord& record) {
  if (steps_done() >= total_steps_) throw std::logic_error("CoupledFlight::replay: the flight is over");
  aero_.hold(record.applied);
  if (!released()) {
    commit(spinup_block(steps_done()), record);
    return;
  }
  if (sub_ == 0) block_ = fly_block(part_);
  const Block b = *block_;
  commit(b, record);
}

evtol::mgfv::States to_si(const evtol::mgfv::States& q, const FlowUnits& u) {
  evtol::mgfv::States s = q;
  const double rho = u.density_kgpm3, c = u.speed_mps;
  s.row(0) *= rho;
  s.middleRows(1, 3) *= rho * c;
  s.row(4) *= rho * c * c;
  return s;
}

}  // namespace evtol::fsi
