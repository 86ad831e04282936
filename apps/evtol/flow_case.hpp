#pragma once
// The case of `evtol flow` as plain data, its reader (every key through CaseFile), the mesh it
// asks for, its initial state and the prescribed node motion. Nondimensional throughout, as in
// the paper: rho_inf = 1, p_inf = 1/gamma, so that c_inf = 1.
//
// The TOML layout (keys in [] are optional, with the default after '='):
//   [mesh]     generator = "box_hexahedra" | "box_tetrahedra" | "box_mixed"; cells = [nx, ny, nz];
//              lengths = [..]; [origin = [0, 0, 0]]; [jitter = 0] (fraction of the shortest edge);
//              [seed = 1]; [renumber = true]. (`file = ...` is refused: not available yet.)
//   [initial]  [rho = 1], [u = [0, 0, 0]], [p = 1/gamma]: the default state;
//              [initial.region.1], [initial.region.2], ...: box = {min = [..], max = [..]} and any
//              of rho, u, p, overriding the state for the cells whose centroid lies in the box
//              (later regions win; numbered tables because the case reader reads tables only);
//              [initial.vortex]: centre = [x, y, z], strength (beta), [radius = 1], an isentropic
//              vortex about the z axis through centre, superposed on the default state;
//              [initial.gresho]: centre = [x, y, z], mach: Gresho's vortex about the z axis
//              through centre (Gresho below), superposed on the default state; not with
//              [initial.vortex];
//              [initial.pulse]: centre = [x, y, z], width, [rho = 0], [p = 0]: a Gaussian pulse
//              rho_inf (1 + rho g), p_inf (1 + p g), g = exp(-|x - centre|^2 / width^2), on the
//              default state (after the vortex, before the regions).
//   [boundary.<tag>]  kind = "slip_wall" | "far_field" | "symmetry"; far_field: [rho], [u], [p]
//              (default: the default initial state). Every mesh tag needs one, and each one a tag.
//   [motion]   [kind = "none"] | "rigid" | "deformation" | "piston": see NodeMotion.
//   [time]     dt, end_time (the last step is shortened to end exactly at end_time).
//   [solver]   [order = 2], [limiter = "van_leer_recast"], [entropy_fix = 0.1], [cfl = 2],
//              [max_inner = 50], [relative_drop = 1e-3], [absolute_floor = 1e-13],
//              [venkatakrishnan_k = 5], [gradient = "green_gauss"], [low_mach = "none"] | "lmroe",
//              [low_mach_cutoff = 0.01], [positivity_fallback = true] (flux_choices.hpp; the
//              defaults are libmgfv's), [max_capped_fraction = 0]: the console warns when more
//              of the steps than this fraction end at max_inner.
//   [output]   [every = 10] (steps between .vtu files; the first and last step are always written),
//              [cells_csv = false].
//   [exact]    [kind = "none"] | "sod" ([position] of the discontinuity, default the middle of
//              the box in x; left and right states taken from the initial state at the ends) |
//              "free_stream" | "vortex" (the initial vortex carried by the default velocity).
//
// A case with [domain.<name>] tables instead of [mesh] and [motion] is a tree of sliding
// domains (flow_tree_case.hpp); its "box" is the bounding box of all its nodes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "case_file.hpp"
#include "mgfv/mesh.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/ideal_gas.hpp"
#include "mgfv/mesh.hpp"

namespace evtol::app::flow {

struct TreeCase;  // flow_tree_case.hpp

enum class Generator { box_hexahedra, box_tetrahedra, box_mixed };

struct MeshSpec {
  std::optional<std::filesystem::path> file;     // a Gmsh mesh instead of a generator
  std::shared_ptr<const evtol::mgfv::Mesh> loaded;      // the file's mesh, read with the case
  Generator generator = Generator::box_hexahedra;
  std::string generator_name = "box_hexahedra";
  std::array<int, 3> cells{1, 1, 1};
  Eigen::Vector3d lengths = Eigen::Vector3d::Ones();  // of a file's mesh: its bounding box
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double jitter = 0.0;  // fraction of the shortest edge at a node
  std::uint64_t seed = 1;
  bool renumber = true;
};

struct Region {
  Eigen::Vector3d min, max;
  evtol::mgfv::Primitive state;
};

/// The isentropic vortex of Yee et al. about the z axis, in the units of the default state:
/// r = |x - centre| / radius in the xy plane, T/T_inf = 1 - (gamma-1) beta^2 / (8 gamma pi^2)
/// exp(1 - r^2), rho = rho_inf (T/T_inf)^(1/(gamma-1)), p = p_inf (T/T_inf)^(gamma/(gamma-1)),
/// velocity u_inf + beta / (2 pi) sqrt(p_inf / rho_inf) exp((1 - r^2) / 2) (-y', x') / radius.
struct Vortex {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double strength = 0.0;
  double radius = 1.0;
};

/// Gresho's vortex (Gresho and Chan, Int. J. Numer. Meth. Fluids 11, 1990; the low-Mach test of
/// Miczek et al., A&A 576, 2015) about the z axis through centre, in the xy plane at
/// r = |x - centre|, on the default state (rho_inf, u_inf, p_inf). The swirl is
///   u_theta = U phi(r),  phi = 5 r (r < 0.2), 2 - 5 r (0.2 <= r < 0.4), 0 (r >= 0.4),
/// with U = mach * c_inf the peak speed at r = 0.2 (U = mach in the default state, where
/// c_inf = 1). The density is uniform, rho_inf. The pressure balances the centrifugal force,
/// dp/dr = rho_inf u_theta^2 / r = rho_inf U^2 phi^2 / r, so p = p_inf + rho_inf U^2 (P(r) - P(0.4))
/// with P' = phi^2 / r:
///   r < 0.2:         P' = 25 r,                      P = 12.5 r^2 (P(0) = 0);
///   0.2 <= r < 0.4:  P' = (2 - 5 r)^2 / r = 4 / r - 20 + 25 r,
///                    P = 4 ln r - 20 r + 12.5 r^2 + C; continuity at 0.2, where the inner part
///                    is 0.5 = 4 ln 0.2 - 4 + 0.5 + C, gives C = 4 - 4 ln 0.2, so
///                    P = 4 - 20 r + 12.5 r^2 + 4 ln(5 r);
///   r >= 0.4:        P' = 0, P = P(0.4) = 4 ln 2 - 2 (continuous: 4 - 8 + 2 + 4 ln 2).
/// Beyond r = 0.4 the state is the default one; at the centre p = p_inf - rho_inf U^2 (4 ln 2 - 2)
/// = p_inf - 0.7726 rho_inf U^2. The vortex is a steady solution of the Euler equations (of the
/// incompressible ones too), so a scheme that keeps its kinetic energy keeps it at any Mach number.
struct Gresho {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double mach = 0.1;
};

/// A smooth pulse of density and pressure on the default state (see [initial.pulse] above).
struct Pulse {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double width = 1.0;
  double rho = 0.0, p = 0.0;  // relative amplitudes
};

struct Boundary {
  std::string tag;
  std::string kind_name;
  evtol::mgfv::BoundaryCondition condition;
};

enum class MotionKind { none, rigid, deformation, piston };

struct Motion {
  MotionKind kind = MotionKind::none;
  std::string kind_name = "none";
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double amplitude = 0.0;  // deformation, as a fraction of the box lengths
  double frequency = 0.0;  // deformation
  double speed = 0.0;      // piston
};

enum class ExactKind { none, sod, free_stream, vortex };

struct Exact {
  ExactKind kind = ExactKind::none;
  std::string kind_name = "none";
  double position = 0.5;  // sod: the initial discontinuity (x)
};

struct FlowCase {
  std::string name;    // the file's stem
  std::string source;  // the file
  MeshSpec mesh;
  evtol::mgfv::Primitive initial;
  std::vector<Region> regions;
  std::optional<Vortex> vortex;
  std::optional<Gresho> gresho;
  std::optional<Pulse> pulse;
  std::vector<Boundary> boundaries;
  Motion motion;
  double dt = 0.0;
  double end_time = 0.0;
  evtol::mgfv::OperatorSettings op;
  evtol::mgfv::DualTimeSettings dual;
  std::string limiter_name = "van_leer_recast";
  double max_capped_fraction = 0.0;  // of the steps at the iteration cap, past which the console warns
  int every = 10;
  bool cells_csv = false;
  Exact exact;
  std::shared_ptr<TreeCase> tree;  // a tree case: its domains and conditions; mesh, motion unused
};

// Readers of parts of a case, shared with the tree layout (flow_tree_case.cpp).

/// An integer in [lo, hi], or the fallback when absent.
[[nodiscard]] int integer_or(CaseFile& c, const std::string& key, int fallback);
/// A required choice; a missing key is reported at its section when that exists.
[[nodiscard]] std::string required_choice(CaseFile& c, const std::string& file, const std::string& key);
/// rho, u, p under `prefix`, each defaulting to the fallback's.
[[nodiscard]] evtol::mgfv::Primitive read_state(CaseFile& c, const std::string& prefix, const evtol::mgfv::Primitive& fallback);
/// The condition of table `prefix` (kind and, for a far field, its state) for tag `tag`.
[[nodiscard]] Boundary read_boundary(CaseFile& c, const std::string& file, const std::string& prefix,
                                     const std::string& tag, const evtol::mgfv::Primitive& far);
/// A mesh file (VTK .vtu, else Gmsh), its errors located at `key`.
[[nodiscard]] evtol::mgfv::Mesh read_mesh_file(CaseFile& c, const std::string& key, const std::filesystem::path& path);

/// Reads the whole case (and rejects unknown keys). `file`: the case file (its stem names the
/// case); `boundary_names`: the tables under [boundary], from CaseFile::table_names("boundary").
[[nodiscard]] FlowCase read_flow_case(CaseFile& c, const std::filesystem::path& file,
                                      const std::vector<std::string>& boundary_names);

/// The mesh the case asks for: generated, jittered, faces built (not renumbered).
[[nodiscard]] evtol::mgfv::Mesh generate_mesh(const MeshSpec& spec);

/// Gresho's vortex of the case (c.gresho) at a point, on the default state.
[[nodiscard]] evtol::mgfv::Primitive gresho_state(const FlowCase& c, const Eigen::Vector3d& x);

/// The initial state at a point: the default, the vortex (isentropic or Gresho's), the pulse,
/// then the regions in order.
[[nodiscard]] evtol::mgfv::Primitive initial_state(const FlowCase& c, const Eigen::Vector3d& x);

/// The vortex carried by the default velocity for a time t, at a point (exact for the Euler
/// equations in an unbounded domain).
[[nodiscard]] evtol::mgfv::Primitive vortex_state(const FlowCase& c, const Eigen::Vector3d& x, double t);

/// The prescribed node positions x(t) from the positions x0 at t = 0, with b_min, b_max the
/// bounding box of x0 (s = (x0 - b_min) / (b_max - b_min) the scaled coordinates):
///   none:        x = x0;
///   rigid:       x = c + R(w t) (x0 - c) + v t, R(w t) the rotation by |w| t about w;
///   deformation: x = c + R(w t) (x0 + d - c) + v t, d = a sin(2 pi f t) L * (sin(pi s_y)
///                sin(pi s_z), sin(pi s_z) sin(pi s_x), sin(pi s_x) sin(pi s_y)), L = b_max - b_min;
///   piston:      x = x_p + (x0 - x_min)(L_x - x_p) / L_x + x_min with x_p = speed t: the xmin face
///                moves at `speed` in +x, the gas between it and xmax is compressed uniformly.
class NodeMotion {
 public:
  NodeMotion(const Motion& motion, Eigen::Matrix3Xd x0);
  [[nodiscard]] Eigen::Matrix3Xd at(double t) const;
  [[nodiscard]] const Eigen::Vector3d& box_min() const { return min_; }
  [[nodiscard]] const Eigen::Vector3d& box_max() const { return max_; }

 private:
  Motion motion_;
  Eigen::Matrix3Xd x0_;
  Eigen::Vector3d min_, max_;
};

}  // namespace evtol::app::flow
