#include "rigid/model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rigid/principal_axes.hpp"

namespace evtol::rigid {
namespace {

// Relative tolerances: loose enough for a tensor typed in or computed in double precision,
// tight enough that a real asymmetry or violated inequality is not accepted.
constexpr double symmetry_tolerance = 1e-10;
constexpr double triangle_tolerance = 1e-10;

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("evtol::rigid::Model: " + what); }

std::string format_moments(const Eigen::Vector3d& m) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << m[0] << ", " << m[1] << ", " << m[2] << ")";
  return out.str();
}

Eigen::Matrix3d validated_inertia(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) fail("inertia tensor has a non-finite entry");
  const double scale = inertia.cwiseAbs().maxCoeff();
  if (scale == 0.0) fail("inertia tensor is zero");
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > symmetry_tolerance * scale) {
    std::ostringstream out;
    out << "inertia tensor is not symmetric (largest |I_ij - I_ji| = " << asymmetry << " against largest entry "
        << scale << ")";
    fail(out.str());
  }
  const Eigen::Matrix3d symmetric = 0.5 * (inertia + inertia.transpose());
  const Eigen::Vector3d moments = principal_axes(symmetric).moments;  // ascending
  if (!(moments[0] > 0.0)) {
    fail("inertia tensor is not positive-definite (principal moments " + format_moments(moments) + ")");
  }
  // Only the largest moment can violate I_a + I_b >= I_c once the moments are sorted.
  if (moments[0] + moments[1] < moments[2] - triangle_tolerance * moments.sum()) {
    fail("principal moments " + format_moments(moments) +
         " violate the triangle inequality I1 + I2 >= I3 (no mass distribution has them)");
  }
  return symmetric;
}

double validated_mass(double mass) {
  if (!std::isfinite(mass) || !(mass > 0.0)) {
    std::ostringstream out;
    out << "mass must be finite and positive, got " << mass;
    fail(out.str());
  }
  return mass;
}

}  // namespace

Model::Model(double mass, const Eigen::Matrix3d& inertia)
    : mass_(validated_mass(mass)), inertia_(validated_inertia(inertia)), inertia_llt_(inertia_) {}

}  // namespace evtol::rigid
