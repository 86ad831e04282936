#include "rigid/principal_axes.hpp"

#include <Eigen/Eigenvalues>

namespace evtol::rigid {

PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia) {
  const Eigen::Matrix3d symmetric = 0.5 * (inertia + inertia.transpose());
  // The self-adjoint solver returns ascending eigenvalues with orthonormal eigenvectors.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric);
  PrincipalAxes result{solver.eigenvalues(), solver.eigenvectors()};
  // Eigenvectors come with arbitrary signs; flip the last so that the axes form a rotation.
  if (result.axes.determinant() < 0.0) result.axes.col(2) = -result.axes.col(2);
  return result;
}

}  // namespace evtol::rigid
