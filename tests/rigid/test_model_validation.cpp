// evtol::rigid::Model accepts only physical mass properties and says what is wrong otherwise.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "rigid/model.hpp"
#include "rigid_test_support.hpp"

using Catch::Matchers::Contains;

TEST_CASE("Model keeps a valid full tensor and solves with it", "[rigid][model]") {
  const Eigen::Matrix3d r = rigid_test::generic_rotation();
  const Eigen::Matrix3d inertia = r * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * r.transpose();
  const evtol::rigid::Model model(7.5, inertia);
  CHECK(model.mass() == 7.5);
  CHECK(rigid_test::relative_max_error(model.inertia(), inertia) < 1e-15);
  CHECK(model.inertia() == model.inertia().transpose());
  const Eigen::Vector3d b(0.3, -1.2, 2.0);
  CHECK((model.inertia() * model.solve_inertia(b) - b).norm() < 1e-14 * b.norm());
}

TEST_CASE("Model accepts the flat-body limit I1 + I2 = I3", "[rigid][model]") {
  // A thin plate: I_zz = I_xx + I_yy exactly.
  CHECK_NOTHROW(evtol::rigid::Model(1.0, Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal().toDenseMatrix()));
}

TEST_CASE("Model rejects a non-positive or non-finite mass", "[rigid][model]") {
  const Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  CHECK_THROWS_AS(evtol::rigid::Model(0.0, inertia), std::invalid_argument);
  CHECK_THROWS_WITH(evtol::rigid::Model(-1.0, inertia), Contains("mass"));
  CHECK_THROWS_WITH(evtol::rigid::Model(std::nan(""), inertia), Contains("mass"));
}

TEST_CASE("Model rejects an unphysical inertia tensor", "[rigid][model]") {
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.1;
  CHECK_THROWS_WITH(evtol::rigid::Model(1.0, asymmetric), Contains("not symmetric"));

  const Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, 2.0, -0.5).asDiagonal();
  CHECK_THROWS_WITH(evtol::rigid::Model(1.0, indefinite), Contains("positive-definite"));

  // Positive-definite but I1 + I2 < I3: no mass distribution has these moments.
  const Eigen::Matrix3d r = rigid_test::generic_rotation();
  const Eigen::Matrix3d impossible = r * Eigen::Vector3d(1.0, 1.0, 2.5).asDiagonal() * r.transpose();
  CHECK_THROWS_WITH(evtol::rigid::Model(1.0, impossible), Contains("triangle inequality"));

  Eigen::Matrix3d not_finite = Eigen::Matrix3d::Identity();
  not_finite(2, 2) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(evtol::rigid::Model(1.0, not_finite), Contains("non-finite"));
  CHECK_THROWS_AS(evtol::rigid::Model(1.0, Eigen::Matrix3d::Zero()), std::invalid_argument);
}
