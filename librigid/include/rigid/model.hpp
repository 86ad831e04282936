#pragma once
// The fixed part of a rigid body: mass and inertia tensor (the changing part is evtol::rigid::State).

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace evtol::rigid {

// Mass [kg] and inertia tensor [kg m^2] about the centre of mass, in body axes.
// The constructor validates, so that every Model that exists is physical: mass finite and
// positive; tensor finite, symmetric (to 1e-10 of its largest entry; it is then symmetrised),
// positive-definite and satisfying the triangle inequalities of its principal moments
// (I_a + I_b >= I_c, equality allowed for a flat body, to 1e-10 of the trace).
// Violations throw std::invalid_argument saying what is wrong.
class Model {
 public:
  Model(double mass, const Eigen::Matrix3d& inertia);

  double mass() const noexcept { return mass_; }
  const Eigen::Matrix3d& inertia() const noexcept { return inertia_; }

  // x = I^{-1} b by the Cholesky factor of the full tensor (factorised once, here).
  Eigen::Vector3d solve_inertia(const Eigen::Vector3d& b) const { return inertia_llt_.solve(b); }

 private:
  double mass_;
  Eigen::Matrix3d inertia_;
  Eigen::LLT<Eigen::Matrix3d> inertia_llt_;
};

}  // namespace evtol::rigid
