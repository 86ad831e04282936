// Actuator disks in hover against momentum theory (docs/method-notes.md §7): an isolated disk in still
// air, out of ground effect, with uniform loading and thrust T, has the mean induced velocity
// v_h = sqrt(T / (2 rho A)) through it once its wake has developed.
//
// Setup (R = 1, the solver's units; the answer depends only on the Mach number v_h / c): the
// disk's axis is +y, so the wake goes to -y. The flow is mirror-symmetric about the planes x = 0
// and z = 0 through the axis (no swirl: momentum theory has none, and swirl would break the
// mirror symmetry), so one quarter is computed, with symmetry planes there and far fields with
// still air on the other faces. The box is stretched: cells of h = R/8 around the disk and down
// the wake, growing by a constant ratio out to the far field. The disk is two cell layers
// thick. Dual time stepping with dt set by the convective Courant number of the far wake
// (2 v_h dt / h ~ 1; the acoustic one is ~ 1 / v_h larger).
//
// The measured induced velocity is the volume-weighted mean axial velocity over the disk's
// cells, averaged over a late window of the march; it is compared with v_h both for the
// nominal area pi R^2 and for the staircase area the cells actually cover (their volume over
// the thickness, 3.5 % more at h = R/8). A coaxial pair 0.71 R apart, T/2 each (the aircraft's 0.5 m spacing of 0.7 m
// rotors), is compared with the single disk carrying T: the ratio of the mean induced
// velocities and of the thrust per unit induced power is reported, with only a loose sanity
// bound.
//
// Label `slow`: each march is 128 steps on 27.5k cells, 2-4 minutes on one core (ctest runs
// each case in its own process, so the coaxial case marches the isolated disk too). Run with
//   OMP_NUM_THREADS=1 ctest --test-dir build/release -L slow -R mgfv_disk_validation
// Results (h = R/8): isolated v / v_h = 1.025 (1.042 with the cells' area), the pair's upper
// and lower disks 0.738 and 1.154 v_h, the pair's mean over the single disk's 0.923. Coarser
// and finer cells (h = R/6, R/10) give 1.083 and 1.032 (1.077 and 1.035 with the cells' area).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "mgfv/actuator_disk.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using Eigen::Vector3d;

// Node coordinates along one direction: uniform cells of size h over [core_lo, core_hi] (both
// multiples of h), then cells growing by `growth` outward until lo and hi are passed; the last
// cell on each side is cut back to end exactly there.
std::vector<double> stretched(double h, double core_lo, double core_hi, double lo, double hi, double growth) {
  std::vector<double> below, xs;
  for (double x = core_lo, dx = h; x > lo + 1e-12;) {
    dx *= growth;
    x = std::max(lo, x - dx);
    if (x - lo < 0.3 * dx) x = lo;  // no sliver at the end
    below.push_back(x);
  }
  xs.assign(below.rbegin(), below.rend());
  const int core = static_cast<int>(std::lround((core_hi - core_lo) / h));
  for (int i = 0; i <= core; ++i) xs.push_back(core_lo + i * h);
  for (double x = core_hi, dx = h; x < hi - 1e-12;) {
    dx *= growth;
    x = std::min(hi, x + dx);
    if (hi - x < 0.3 * dx) x = hi;
    xs.push_back(x);
  }
  return xs;
}

struct Box {
  evtol::mgfv::Mesh mesh;
  double h = 0.0;
};

// The quarter domain x, z in [0, extent], y in [-below, above], R = 1.
Box quarter_box(double h, double growth, double extent, double below, double above, double wake) {
  const std::vector<double> xs = stretched(h, 0.0, std::ceil(1.25 / h) * h, 0.0, extent, growth);
  const std::vector<double> ys = stretched(h, -std::ceil(wake / h) * h, std::ceil(0.75 / h) * h, -below, above, growth);
  const auto nx = static_cast<evtol::mgfv::Index>(xs.size() - 1), ny = static_cast<evtol::mgfv::Index>(ys.size() - 1);
  Box box{evtol::mgfv::box_hexahedra(nx, ny, nx), h};
  evtol::mgfv::NodeCoords& nodes = box.mesh.nodes();
  for (evtol::mgfv::Index n = 0; n < nodes.size(); ++n) {
    const evtol::mgfv::Index i = n % (nx + 1), j = (n / (nx + 1)) % (ny + 1), k = n / ((nx + 1) * (ny + 1));
    nodes.set(n, Vector3d(xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)], xs[static_cast<std::size_t>(k)]));
  }
  return box;
}

// The case: R = 1, v_h = 0.07 (far wake Mach 0.14, pressure jump 2 v_h^2 / p_inf = 1.4 %), h = R/8,
// growth 1.12, far fields 5 R out radially, 5 R above and 6 R below the disk (the wake leaves
// through the bottom), the fine region 1.25 R out and from 2.5 R below to 0.75 R above. The
// flow is steady to 0.1 % after t v_h ~ 5 R (the starting vortex has left); the march runs to
// t v_h = 8 R and measures over the last quarter.
constexpr double h = 1.0 / 8.0;
constexpr double vh = 0.07;
constexpr double area = std::numbers::pi;
constexpr double thrust = 2.0 * area * vh * vh;  // rho_inf = 1: T = 2 rho A v_h^2
constexpr double dt = h / (2.0 * vh);             // far-wake convective Courant number 1
constexpr double t_end = 8.0 / vh;

const Box& box() {
  static const Box b = quarter_box(h, 1.12, 5.0, 6.0, 5.0, 2.5);
  return b;
}

struct HoverResult {
  std::vector<double> time;
  std::vector<std::vector<double>> induced;  // per disk, per step: its mean induced velocity
  std::vector<double> late;                  // per disk, the mean over the last quarter
  std::vector<double> drift;                 // per disk: (last eighth - the eighth before) / late
  double power = 0.0;                        // total induced power of the full disks, late mean
  double disk_area = 0.0;                    // first disk: its cells' volume / thickness, x 4
  int cells = 0, steps = 0, max_inner = 0;
  double seconds = 0.0;
};

double mean(const std::vector<double>& a, std::size_t b, std::size_t e) {
  double s = 0.0;
  for (std::size_t i = b; i < e; ++i) s += a[i];
  return s / static_cast<double>(e - b);
}

HoverResult hover(const std::vector<evtol::mgfv::ActuatorDisk>& quarter_disks) {
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive still = evtol::mgfv::still_air(gas);
  using K = evtol::mgfv::BoundaryKind;
  const std::vector<evtol::mgfv::BoundaryCondition> conditions = {
      {K::symmetry, {}},  {K::far_field, still}, {K::far_field, still},
      {K::far_field, still}, {K::symmetry, {}},  {K::far_field, still}};  // xmin xmax ymin ymax zmin zmax
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(box().mesh), conditions, evtol::mgfv::OperatorSettings{});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(box().mesh.nodes());
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(op.topology(), x, x);
  const evtol::mgfv::DiskSources disks(quarter_disks, g.cell_centre, g.volume_half);

  HoverResult out;
  out.cells = op.topology().cells;
  double volume = 0.0;
  for (const auto c : disks.disk_cells(0)) volume += g.volume_half[static_cast<std::size_t>(c)];
  out.disk_area = 4.0 * volume / quarter_disks[0].thickness;
  out.induced.resize(disks.disks());

  evtol::mgfv::States q(5, out.cells);
  q.colwise() = gas.conserved(still);
  // The inner loop drops the residual about tenfold in 30 iterations at this acoustic Courant
  // number (~7); 15 were too few: the march blew up in the wake.
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 3.0;
  inner.max_iterations = 30;
  inner.relative_drop = 1e-2;
  const auto start = std::chrono::steady_clock::now();
  out.steps = static_cast<int>(std::lround(t_end / dt));
  std::vector<double> power;
  for (int n = 0; n < out.steps; ++n) {
    op.begin_step(x, x, dt, q);
    op.set_source(disks.sources(q));  // the work f . u with u^n: the source is held over the step
    const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
    out.max_inner = std::max(out.max_inner, rep.iterations);
    double p = 0.0;
    for (std::size_t k = 0; k < disks.disks(); ++k) {
      out.induced[k].push_back(disks.mean_induced_velocity(k, q));
      p += 4.0 * disks.power(k, q);
    }
    out.time.push_back((n + 1) * dt);
    power.push_back(p);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t n = out.time.size();
  for (const auto& v : out.induced) {
    out.late.push_back(mean(v, n - n / 4, n));
    out.drift.push_back((mean(v, n - n / 8, n) - mean(v, n - n / 4, n - n / 8)) / out.late.back());
  }
  out.power = mean(power, n - n / 4, n);
  return out;
}

evtol::mgfv::ActuatorDisk quarter_disk(const char* name, double y, double full_thrust) {
  evtol::mgfv::ActuatorDisk d;
  d.name = name;
  d.centre = Vector3d(0.0, y, 0.0);
  d.axis = Vector3d::UnitY();
  d.radius = 1.0;
  d.thickness = 2.0 * h;  // its centre on a node plane: two cell layers
  d.thrust = full_thrust / 4.0;
  return d;
}

// The isolated disk, computed once for both test cases.
const HoverResult& single_disk() {
  static const HoverResult r = hover({quarter_disk("single", 0.0, thrust)});
  return r;
}

// Every eighth step of the history of disk k, for the messages.
std::string history(const HoverResult& r, std::size_t k) {
  std::string s;
  for (std::size_t i = 7; i < r.time.size(); i += 8) {
    char buf[40];
    std::snprintf(buf, sizeof buf, " (%.2f, %.4f)", r.time[i] * vh, r.induced[k][i] / vh);
    s += buf;
  }
  return s;
}

}  // namespace

TEST_CASE("actuator disk hovering out of ground effect: mean induced velocity vs momentum theory",
          "[mgfv][validation][disk]") {
  const HoverResult& r = single_disk();
  const double ratio = r.late[0] / vh;
  const double ratio_cells = r.late[0] / std::sqrt(thrust / (2.0 * r.disk_area));
  INFO(r.cells << " cells (a quarter), dt " << dt << ", " << r.steps << " steps, inner iterations <= " << r.max_inner
               << ", " << r.seconds << " s");
  INFO("history (t v_h / R, v / v_h):" << history(r, 0));
  INFO("v_h " << vh << ", measured " << r.late[0] << ": ratio " << ratio << "; with the cells' area " << r.disk_area
              << " (pi R^2 = " << area << "): " << ratio_cells << "; drift over the last eighth " << r.drift[0]);
  CHECK(std::abs(ratio - 1.0) <= 0.15);
  CHECK(std::abs(ratio_cells - 1.0) <= 0.15);
  // Developed: the last two eighths of the march agree (a wake still growing drifts by several %).
  CHECK(std::abs(r.drift[0]) <= 0.01);
  WARN("isolated disk: v / v_h = " << ratio << " (" << ratio_cells << " with the cells' area), drift " << r.drift[0]
                                   << ", " << r.seconds << " s");
}

TEST_CASE("coaxial pair 0.71 R apart, T/2 each, against one disk carrying T", "[mgfv][validation][disk]") {
  const HoverResult& one = single_disk();
  const double spacing = 0.71;  // the aircraft's 0.5 m between 0.7 m rotors
  const HoverResult pair =
      hover({quarter_disk("upper", 0.5 * spacing, 0.5 * thrust), quarter_disk("lower", -0.5 * spacing, 0.5 * thrust)});
  const double v_pair = 0.5 * (pair.late[0] + pair.late[1]);  // thrust-weighted mean: equal thrusts
  const double velocity_ratio = v_pair / one.late[0];
  // Thrust per unit induced power, the pair's over the single disk's (same total thrust). With
  // uniform loading P_k = T_k v_k exactly, so this is the inverse of the velocity ratio; it is
  // computed from the power integrals all the same.
  const double figure_ratio = one.power / pair.power;
  INFO("upper " << pair.late[0] / vh << " v_h, lower " << pair.late[1] / vh << " v_h, single " << one.late[0] / vh
                << " v_h; drifts " << pair.drift[0] << ", " << pair.drift[1] << "; " << pair.seconds << " s");
  INFO("upper history (t v_h / R, v / v_h):" << history(pair, 0));
  INFO("lower history:" << history(pair, 1));
  INFO("mean induced velocity, pair / single: " << velocity_ratio << "; thrust per induced power, pair / single: "
                                                << figure_ratio);
  // A sanity bound, not a tolerance: momentum theory puts the pair between the coplanar limit
  // (one disk, ratio 1) and the lower disk in the fully contracted upper wake (power 0.906 of
  // the single disk's, Leishman's kappa_int = 1.281 against two isolated rotors).
  CHECK(velocity_ratio > 0.7);
  CHECK(velocity_ratio < 1.3);
  CHECK(std::abs(pair.drift[0]) <= 0.02);
  CHECK(std::abs(pair.drift[1]) <= 0.02);
  // The lower disk works in the upper one's wake: more air through it.
  CHECK(pair.late[1] > pair.late[0]);
  WARN("coaxial pair: upper " << pair.late[0] / vh << " v_h, lower " << pair.late[1] / vh
                              << " v_h; mean induced velocity pair / single " << velocity_ratio
                              << ", thrust per induced power pair / single " << figure_ratio << ", " << pair.seconds
                              << " s");
}
