#pragma once
// The space-time residual of the MGFV method (the operator; dual_time.hpp is the integrator).
// For one physical step t^n -> t^{n+1} of a moving grid, with q^n given, the residual of a
// trial q = q^{n+1} is, per cell,
//   R(q) = [ V^{n+1} q - V^n q^n + Δt Σ_f |S̄_f| F̂(q_L, q_R; n̂_f, v_gn,f) ] / V^{n+1} - Δt s
// with the fluxes evaluated at the half level q^{n+1/2} = (q^n + q)/2 (Crank–Nicolson-like,
// the paper's; OperatorSettings::flux_level moves it towards q^{n+1}, see there),
// n̂ = S̄/|S̄|, v_gn = V_swept / (Δt |S̄|), F̂ Roe's flux in the moving frame, and s a volume
// source per unit volume and time (actuator disks). A uniform flow gives R = 0 to round-off on
// any grid motion, because the swept volumes of each cell add up to V^{n+1} - V^n.
// Threads (OpenMP): every loop either runs over faces writing per-face values or over cells
// gathering their faces in a fixed order, so there are no races and the results are the same
// bit for bit on any number of threads.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mgfv/ideal_gas.hpp"
#include "mgfv/limiters.hpp"
#include "mgfv/roe_flux.hpp"
#include "mgfv/step_geometry.hpp"
#include "mgfv/topology.hpp"

namespace evtol::mgfv {

/// Conserved states, one column per cell.
using States = Eigen::Matrix<double, 5, Eigen::Dynamic>;

enum class BoundaryKind {
  slip_wall,  // moving or not: no flow through the face relative to it; pressure does work
  symmetry,   // a mirror plane (treated as a slip wall moving with the grid)
  ground,     // the ground under the moving computational domain: a slip wall that stays in the
              // world while the grid slides along it (its faces sweep no volume, so v_gn = 0)
  far_field,  // Riemann invariants against the far state, on a moving boundary
  interface,  // one side of a sliding interface between domains: its faces carry no flux of
              // their own; the coupling faces of set_coupling_faces() carry it instead
};

struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::slip_wall;
  Primitive far{};  // the far-field state (far_field only)
};

/// How MUSCL gets its cell gradients.
enum class Gradient {
  green_gauss,    // the paper's: face values (w_i + w_j)/2 with the mean area vectors; exact for
                  // linear fields on hexahedra, not on skewed cells (tetrahedra: first order)
  least_squares,  // inverse-distance-squared weighted least squares: exact for linear fields on
                  // any mesh
};

struct OperatorSettings {
  IdealGas gas{};
  RoeSettings roe{};
  bool second_order = true;                      // MUSCL on primitive variables
  Gradient gradient = Gradient::green_gauss;
  Limiter limiter = Limiter::van_leer_recast;    // for second_order
  double venkatakrishnan_k = 5.0;                // eps^2 = (K dx)^3
  // θ in [0.5, 1]: the fluxes are evaluated at q^n + θ (q - q^n). 0.5 is the paper's half level,
  // second order in time but undamped where the acoustic Courant number is large (a mode that
  // the step cannot resolve flips its sign from step to step and keeps its size); 1 is backward
  // Euler, first order and damping every such mode. Values a little above 0.5 damp them at a
  // first-order error of (θ - 1/2) Δt. The grid's geometry stays at the half level, so the
  // geometric conservation law (uniform flow stays uniform) holds for every θ.
  double flux_level = 0.5;
};

/// The sub-faces of sliding interfaces for one step (libsliding computes them). Each joins a
/// cell on one side (a) to a cell on the other (b), both cells of the operator's topology, and
/// carries the flux between them. Its 4-D normal is given rather than derived from nodes: the
/// mean area vector out of cell a and the volume swept along it over the step; its centre at
/// t^{n+1/2} places the MUSCL reconstruction. A face with cell_b = -1 is one-sided: a slip wall
/// of cell a moving as its 4-D normal says (the strip that one side of an interface covers and
/// the other does not, e.g. where a hub crosses a turning cylinder's end cap).
struct CouplingFaces {
  std::vector<std::int32_t> cell_a, cell_b;
  Eigen::Matrix3Xd mean_area;
  std::vector<double> swept;
  Eigen::Matrix3Xd centre;

  [[nodiscard]] std::int32_t size() const { return static_cast<std::int32_t>(cell_a.size()); }
};

class EulerOperator {
 public:
  /// One condition per boundary tag index used by the topology.
  EulerOperator(SolverTopology topology, std::vector<BoundaryCondition> conditions, OperatorSettings settings);

  /// Prepares the step: geometry from the node positions at both levels, the time step and q^n.
  void begin_step(const NodePositions& old_nodes, const NodePositions& new_nodes, double dt, const States& q_old);

  /// The coupling faces of this step, after begin_step (which drops those of the last step).
  /// They are appended to the topology as interior faces (faces() grows by faces.size(); the
  /// cells list them after their own faces), so gradients, limiters, fluxes and pseudo time
  /// steps see across the interface at every residual evaluation. Faces whose tag has the
  /// condition BoundaryKind::interface carry no flux; residual() refuses to run on a topology
  /// that has such faces until coupling faces are set for the step. Throws
  /// std::invalid_argument for a cell out of range or arrays of different lengths.
  void set_coupling_faces(const CouplingFaces& faces);

  /// Volume sources per unit volume and time (5 x cells, conserved components); zero by default.
  void set_source(const States& source) { source_ = source; }

  /// R(q) as in the file comment, one column per cell.
  void residual(const States& q, States& r);

  /// While frozen, residual() keeps the limiter values of the last residual() before the
  /// freeze (or their minimum, track_limiter_minimum) instead of computing them from q;
  /// begin_step and set_coupling_faces unfreeze. The limiters are not differentiable (a
  /// minimum over faces, ratios of small differences), and where they switch from one
  /// iteration to the next an implicit inner loop can cycle instead of converging; with them
  /// held, R is smooth in q and the iterations converge to a step whose reconstruction is still
  /// limited (by the values of the state it froze at). Throws std::logic_error when freezing
  /// before any residual() of the step.
  void freeze_limiter(bool frozen);
  [[nodiscard]] bool limiter_frozen() const { return limiter_frozen_; }
  /// From the next residual() on, keeps the cell-wise smallest limiter values of this step's
  /// residuals; freeze_limiter(true) then holds that minimum instead of the last residual's
  /// values. Where a limiter switches from one iteration to the next, the last values are
  /// whichever of its states the iteration happened to stop at, and steps that hold different
  /// ones converge to states that differ from step to step by as much; the minimum over a few
  /// iterations is the same most-limited value whichever iteration the hold follows.
  /// begin_step and set_coupling_faces end it.
  void track_limiter_minimum();
  /// The limiter values of the last residual() (or the held ones while frozen), 5 x cells, each
  /// in [0, 1] (1: unlimited; all 1 for first order or Limiter::none).
  [[nodiscard]] const Eigen::Matrix<double, 5, Eigen::Dynamic>& limiter_values() const { return psi_; }

  /// Faces whose flux the last residual() took from HLLE instead of Roe (the positivity
  /// fallback, RoeSettings::positivity_fallback). The choice is made with the limiters and held
  /// with them while they are frozen, so that R stays smooth in q while an inner loop converges.
  [[nodiscard]] std::int32_t hlle_faces() const { return hlle_faces_; }

  /// Local pseudo time steps cfl V / Σ_f (|θ| + c)|S̄| at the half level of q.
  void pseudo_time_steps(const States& q, double cfl, std::vector<double>& dtau) const;

  /// Per face, the largest wave speed relative to the moving face times the face's area,
  /// (|θ - v_gn| + c)|S̄|, at the half level of q (first-order cell states); 0 on faces that
  /// take no part (interface faces). The spectral radius of the face's flux Jacobian, which
  /// pseudo_time_steps and the implicit inner iterations (lu_sgs.hpp) build on.
  void face_wave_speeds(const States& q, std::vector<double>& speed) const;

  /// Per face, |S̄| (0 where the face takes no part), the unit normal out of the owner and the
  /// normal grid speed, fixed over the step (after begin_step / set_coupling_faces).
  [[nodiscard]] const std::vector<double>& face_areas() const { return area_; }
  [[nodiscard]] const Eigen::Matrix3Xd& face_normals() const { return unit_; }
  [[nodiscard]] const std::vector<double>& face_grid_speeds() const { return vgn_; }

  /// What the fluid exerts on the faces of a boundary tag over the step, from the fluxes of the
  /// last residual() (the fluxes the update uses, so the balance closes): the force and its
  /// moment about `centre` (the momentum flux through the faces per unit time, along the
  /// fluid's outward normal), and the work the moving faces did on the fluid during the step
  /// (minus the energy flux through them). Throws std::logic_error before the first residual().
  struct Loads {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double work = 0.0;
  };
  [[nodiscard]] Loads wall_loads(int tag, const Eigen::Vector3d& centre) const;

  /// The step geometry; after set_coupling_faces its face arrays include the coupling faces.
  [[nodiscard]] const StepGeometry& geometry() const { return geometry_; }
  /// (1 - θ) q^n + θ q of a cell: the state the fluxes are evaluated at (θ = settings().flux_level;
  /// at 1/2 this is (q^n + q)/2 to the bit, since halving is exact).
  [[nodiscard]] Conserved flux_level_state(const States& q, std::int32_t cell) const {
    const double theta = settings_.flux_level;
    return (1.0 - theta) * q_old_.col(cell) + theta * q.col(cell);
  }
  /// Faces of the topology itself, without coupling faces (these come after them).
  [[nodiscard]] std::int32_t own_faces() const { return own_faces_; }
  [[nodiscard]] const SolverTopology& topology() const { return topology_; }
  [[nodiscard]] const OperatorSettings& settings() const { return settings_; }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] const States& old_state() const { return q_old_; }
  /// Bytes held by the operator for its mesh data, geometry and work arrays (not the caller's states).
  [[nodiscard]] std::size_t bytes() const;

  /// Wall-clock seconds spent in residual() since construction or reset_residual_times(), by
  /// part, for benchmarks: the flux-level primitives, the gradients, the limiters, the fluxes of
  /// the mesh's own faces, those of the coupling faces (the sliding interfaces' exchange) and
  /// the cells' gathering of the fluxes. A handful of clock reads per residual.
  struct ResidualTimes {
    double primitives = 0.0, gradients = 0.0, limiters = 0.0, own_fluxes = 0.0, coupling_fluxes = 0.0, gather = 0.0;
    long residuals = 0;
    [[nodiscard]] double total() const {
      return primitives + gradients + limiters + own_fluxes + coupling_fluxes + gather;
    }
    /// The time spent between two readings, part by part.
    [[nodiscard]] ResidualTimes operator-(const ResidualTimes& o) const {
      return {primitives - o.primitives, gradients - o.gradients, limiters - o.limiters, own_fluxes - o.own_fluxes,
              coupling_fluxes - o.coupling_fluxes, gather - o.gather, residuals - o.residuals};
    }
  };
  [[nodiscard]] const ResidualTimes& residual_times() const { return times_; }
  void reset_residual_times() { times_ = {}; }

 private:
  void drop_coupling_faces();
  void flux_level_primitives(const States& q);
  void gradients();
  void limiters();
  void face_fluxes(std::int32_t begin, std::int32_t end, bool decide);
  void green_gauss_gradients();
  void least_squares_gradients();
  [[nodiscard]] Primitive reconstruct(std::int32_t cell, std::int32_t face) const;
  [[nodiscard]] Primitive boundary_state(const Primitive& inside, const BoundaryCondition& bc, const Eigen::Vector3d& n,
                                         double vgn, bool& use_physical_flux) const;

  SolverTopology topology_;
  std::int32_t own_faces_ = 0;        // faces of the mesh; coupling faces follow them
  std::int32_t gap_tag_ = 0;          // the (slip-wall) condition of one-sided coupling faces
  bool has_interface_faces_ = false;  // some face's condition is BoundaryKind::interface
  bool coupled_ = false;              // coupling faces are set for this step
  bool limiter_ready_ = false;        // psi_ holds the limiters of a residual() of this step
  bool limiter_frozen_ = false;       // residual() keeps psi_ (freeze_limiter)
  bool tracking_minimum_ = false;     // residual() folds psi_ into psi_minimum_ (track_limiter_minimum)
  bool minimum_ready_ = false;        // psi_minimum_ holds the minimum of at least one residual()
  std::vector<BoundaryCondition> conditions_;
  OperatorSettings settings_;
  StepGeometry geometry_;
  double dt_ = 0.0;
  States q_old_;
  States source_;
  // Per face, fixed over the step: |S̄|, its unit normal and the normal grid speed; with the
  // low-Mach fix on a moving grid, the grid velocity (else empty: v_gn n is used).
  std::vector<double> area_, vgn_;
  Eigen::Matrix3Xd unit_;
  Eigen::Matrix3Xd face_velocity_;
  // Per face, the flux chosen when the limiters were last computed (FaceFlux), and the count of
  // HLLE faces among them.
  std::vector<FaceFlux> flux_choice_;
  std::int32_t hlle_faces_ = 0;
  // Work arrays at the flux level: primitives (rho, u, v, w, p), their gradients and limiters;
  // per face, the values gathered by the cells (face state for Green–Gauss, then fluxes).
  Eigen::Matrix<double, 5, Eigen::Dynamic> w_;
  Eigen::Matrix<double, 5, Eigen::Dynamic> face_work_;
  bool fluxes_ready_ = false;  // face_work_ holds the fluxes of the last residual()
  Eigen::Matrix<double, 15, Eigen::Dynamic> grad_;  // d/dx, d/dy, d/dz of each of the 5
  Eigen::Matrix<double, 5, Eigen::Dynamic> psi_;
  Eigen::Matrix<double, 5, Eigen::Dynamic> psi_minimum_;  // track_limiter_minimum
  // face_wave_speeds' per-cell parts (scratch, reused from call to call).
  mutable std::vector<WaveState> wave_states_;
  ResidualTimes times_;
};

}  // namespace evtol::mgfv
