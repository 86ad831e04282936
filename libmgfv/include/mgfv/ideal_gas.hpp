#pragma once
// The perfect gas of the paper (Eqs. 1–3) in the solver's nondimensional units: conserved and
// primitive states, and the inviscid flux through a face that moves with the grid.
#include <cmath>

#include <Eigen/Core>

namespace evtol::mgfv {

/// Conserved variables q = (rho, rho u, rho v, rho w, e), e the total energy per unit volume.
using Conserved = Eigen::Matrix<double, 5, 1>;

/// Primitive variables: density, velocity, pressure.
struct Primitive {
  double rho = 1.0;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double p = 1.0 / 1.4;
};

struct IdealGas {
  double gamma = 1.4;

  /// Eq. 3: p = (gamma - 1) [e - rho |u|^2 / 2].
  [[nodiscard]] double pressure(const Conserved& q) const {
    const double kinetic = 0.5 * q.segment<3>(1).squaredNorm() / q[0];
    return (gamma - 1.0) * (q[4] - kinetic);
  }

  [[nodiscard]] Conserved conserved(const Primitive& w) const {
    Conserved q;
    q[0] = w.rho;
    q.segment<3>(1) = w.rho * w.u;
    q[4] = w.p / (gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
    return q;
  }

  [[nodiscard]] Primitive primitive(const Conserved& q) const {
    return Primitive{q[0], q.segment<3>(1) / q[0], pressure(q)};
  }

  [[nodiscard]] double sound_speed(const Primitive& w) const { return std::sqrt(gamma * w.p / w.rho); }

  /// Total enthalpy per unit mass, H = (e + p) / rho.
  [[nodiscard]] double total_enthalpy(const Primitive& w) const {
    return gamma / (gamma - 1.0) * w.p / w.rho + 0.5 * w.u.squaredNorm();
  }

  /// Flux through a face of unit normal n that moves with normal speed v_gn:
  /// E n_x + F n_y + G n_z - v_gn q (Eq. 2 in the moving frame, the side term of the MGFV
  /// space-time face once divided by its area and the time step).
  [[nodiscard]] Conserved moving_normal_flux(const Primitive& w, const Eigen::Vector3d& n,
                                             double grid_normal_speed) const {
    const Conserved q = conserved(w);
    const double un = w.u.dot(n);
    const double relative = un - grid_normal_speed;
    Conserved f = relative * q;
    f.segment<3>(1) += w.p * n;
    f[4] += w.p * un;
    return f;
  }
};

/// The paper's initial state (Table 3): air at rest, rho = 1, p = 1/gamma, so c = 1.
[[nodiscard]] inline Primitive still_air(const IdealGas& gas) {
  return Primitive{1.0, Eigen::Vector3d::Zero(), 1.0 / gas.gamma};
}

}  // namespace evtol::mgfv
