#pragma once
// Principal moments and axes of a symmetric 3x3 inertia tensor.

#include <Eigen/Core>

namespace evtol::rigid {

// I = axes * diag(moments) * axes^T, moments ascending, axes orthonormal and right-handed
// (det(axes) = +1; the sign of each column is otherwise arbitrary).
struct PrincipalAxes {
  Eigen::Vector3d moments;  // [kg m^2] (or m^5 per unit density), ascending
  Eigen::Matrix3d axes;     // columns: the principal axis of each moment
};

// The tensor is symmetrised before the decomposition; no other check is made here.
PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia);

}  // namespace evtol::rigid
