#include "rigid/surface.hpp"

#include <stdexcept>

namespace evtol::rigid {

Surface transformed(const Surface& surface, const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation) {
  const double det = linear.determinant();
  if (!(det != 0.0) || !linear.allFinite() || !translation.allFinite()) {
    throw std::invalid_argument("evtol::rigid::transformed: the linear map must be finite and invertible (det != 0)");
  }
  Surface out;
  // Rows are points: x^T -> x^T A^T + t^T.
  out.vertices = (surface.vertices * linear.transpose()).rowwise() + translation.transpose();
  out.triangles = surface.triangles;
  if (det < 0.0) out = flipped(out);  // a reflection turns the outward normals inward
  return out;
}

Surface translated(const Surface& surface, const Eigen::Vector3d& offset) {
  return transformed(surface, Eigen::Matrix3d::Identity(), offset);
}

Surface rotated(const Surface& surface, const Eigen::Matrix3d& rotation) {
  return transformed(surface, rotation, Eigen::Vector3d::Zero());
}

Surface rotated(const Surface& surface, const Eigen::Quaterniond& rotation) {
  return rotated(surface, rotation.normalized().toRotationMatrix());
}

Surface scaled(const Surface& surface, const Eigen::Vector3d& factors) {
  return transformed(surface, factors.asDiagonal().toDenseMatrix(), Eigen::Vector3d::Zero());
}

Surface flipped(const Surface& surface) {
  Surface out = surface;
  out.triangles.col(1).swap(out.triangles.col(2));
  return out;
}

void append(Surface& into, const Surface& part) {
  const Eigen::Index n0 = into.vertices.rows();
  const Eigen::Index m0 = into.triangles.rows();
  into.vertices.conservativeResize(n0 + part.vertices.rows(), Eigen::NoChange);
  into.vertices.bottomRows(part.vertices.rows()) = part.vertices;
  into.triangles.conservativeResize(m0 + part.triangles.rows(), Eigen::NoChange);
  into.triangles.bottomRows(part.triangles.rows()) = part.triangles.array() + static_cast<int>(n0);
}

Surface merged(const std::vector<Surface>& parts) {
  Surface out;
  for (const Surface& part : parts) append(out, part);
  return out;
}

}  // namespace evtol::rigid
