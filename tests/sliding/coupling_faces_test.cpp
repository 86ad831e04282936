// Coupling faces of the flow operator by an identity: a box cut in two along a plane of faces,
// the two halves joined again by coupling faces that copy the cut faces' geometry, gives the
// residual of the uncut box (gradients, limiters and fluxes all see across), on a moving grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/topology.hpp"

namespace {

constexpr int nx = 4;

// The box with the nodes of the plane x = 1/2 doubled for the cells beyond it.
evtol::mgfv::Mesh cut_box(const evtol::mgfv::Mesh& box) {
  evtol::mgfv::Mesh cut;
  for (evtol::mgfv::Index n = 0; n < box.num_nodes(); ++n) cut.add_node(box.nodes()[n]);
  std::map<evtol::mgfv::Index, evtol::mgfv::Index> twin;
  for (evtol::mgfv::Index n = 0; n < box.num_nodes(); ++n) {
    if (std::abs(box.nodes()[n].x() - 0.5) < 1e-12) twin[n] = cut.add_node(box.nodes()[n]);
  }
  for (evtol::mgfv::Index c = 0; c < box.num_cells(); ++c) {
    std::vector<evtol::mgfv::Index> nodes(box.cell_nodes(c).begin(), box.cell_nodes(c).end());
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const evtol::mgfv::Index n : nodes) centre += box.nodes()[n] / static_cast<double>(nodes.size());
    if (centre.x() > 0.5) {
      for (evtol::mgfv::Index& n : nodes) {
        if (twin.contains(n)) n = twin[n];
      }
    }
    cut.add_cell(box.cell_type(c), nodes);
  }
  evtol::mgfv::tag_boundary_faces(cut, [](const Eigen::Vector3d& p, const Eigen::Vector3d& s) -> std::string {
    const Eigen::Vector3d n = s.normalized();
    if (std::abs(p.x() - 0.5) < 1e-9) return n.x() > 0.0 ? "cut_left" : "cut_right";
    if (n.x() < -0.9) return "xmin";
    if (n.x() > 0.9) return "xmax";
    if (n.y() < -0.9) return "ymin";
    if (n.y() > 0.9) return "ymax";
    return n.z() < 0.0 ? "zmin" : "zmax";
  });
  return cut;
}

// Every node moves, by a rotation, stretch and shift (affine): every face stays planar, so the
// faces that the cut renumbers (and so triangulates along the other diagonal) keep their
// area vectors and swept volumes. (The two sides of a real interface do not match like this:
// libsliding's closure takes care of that.)
Eigen::Matrix3Xd moved(const evtol::mgfv::Mesh& m, double t) {
  Eigen::Matrix3d a;
  a << 1.0, 0.1, 0.0, -0.1, 1.05, 0.02, 0.0, 0.03, 0.97;
  const Eigen::Matrix3d affine = Eigen::Matrix3d::Identity() + t * (a - Eigen::Matrix3d::Identity());
  Eigen::Matrix3Xd x = evtol::mgfv::node_positions(m.nodes());
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    const Eigen::Vector3d p = x.col(n);
    x.col(n) = affine * p + t * Eigen::Vector3d(0.02, -0.01, 0.03);
  }
  return x;
}

evtol::mgfv::States smooth_state(const evtol::mgfv::IdealGas& gas, const evtol::mgfv::StepGeometry& g) {
  evtol::mgfv::States q(5, g.cell_centre.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d x = g.cell_centre.col(c);
    q.col(c) = gas.conserved({1.0 + 0.2 * std::sin(4.0 * x.x() + x.y()),
                              Eigen::Vector3d(0.3 + 0.1 * x.z(), -0.2 * x.x(), 0.1 * std::cos(3.0 * x.y())),
                              1.0 / 1.4 + 0.1 * x.x() * x.z()});
  }
  return q;
}

std::vector<evtol::mgfv::BoundaryCondition> walls(const evtol::mgfv::Mesh& m) {
  std::vector<evtol::mgfv::BoundaryCondition> bc(m.tag_names().size());
  for (std::size_t t = 0; t < bc.size(); ++t) {
    if (m.tag_names()[t].starts_with("cut")) bc[t].kind = evtol::mgfv::BoundaryKind::interface;
  }
  return bc;
}

}  // namespace

TEST_CASE("coupling faces that copy a cut give the residual of the uncut grid", "[sliding][coupling]") {
  const evtol::mgfv::Mesh box = evtol::mgfv::box_hexahedra(nx, 3, 2);
  const evtol::mgfv::Mesh cut = cut_box(box);
  auto gradient = GENERATE(evtol::mgfv::Gradient::green_gauss, evtol::mgfv::Gradient::least_squares);
  auto order2 = GENERATE(false, true);
  evtol::mgfv::OperatorSettings settings;
  settings.gradient = gradient;
  settings.second_order = order2;
  INFO("second order " << order2);
  evtol::mgfv::EulerOperator whole(evtol::mgfv::solver_topology(box), walls(box), settings);
  evtol::mgfv::EulerOperator split(evtol::mgfv::solver_topology(cut), walls(cut), settings);
  const double dt = 0.1;
  whole.begin_step(moved(box, 0.0), moved(box, 1.0), dt, evtol::mgfv::States::Zero(5, box.num_cells()));
  const evtol::mgfv::States q = smooth_state(settings.gas, whole.geometry());
  whole.begin_step(moved(box, 0.0), moved(box, 1.0), dt, 0.9 * q);
  split.begin_step(moved(cut, 0.0), moved(cut, 1.0), dt, 0.9 * q);

  evtol::mgfv::States r_whole, r_split;
  CHECK_THROWS_WITH(split.residual(q, r_split), Catch::Contains("no coupling faces"));

  // Pair each left cut face with the right one at the same place.
  const auto& g = split.geometry();
  const evtol::mgfv::Index left = cut.find_tag("cut_left"), right = cut.find_tag("cut_right");
  evtol::mgfv::CouplingFaces cf;
  std::vector<Eigen::Vector3d> centres;
  for (evtol::mgfv::Index f = cut.tag_faces_begin(left); f < cut.tag_faces_end(left); ++f) {
    for (evtol::mgfv::Index h = cut.tag_faces_begin(right); h < cut.tag_faces_end(right); ++h) {
      if ((g.face_centre.col(f) - g.face_centre.col(h)).norm() > 1e-12) continue;
      cf.cell_a.push_back(cut.owner(f));
      cf.cell_b.push_back(cut.owner(h));
      cf.swept.push_back(g.swept[f]);
      centres.push_back(g.face_centre.col(f));
    }
  }
  REQUIRE(cf.size() == 3 * 2);
  cf.mean_area.resize(3, cf.size());
  cf.centre.resize(3, cf.size());
  for (evtol::mgfv::Index k = 0, f = cut.tag_faces_begin(left); f < cut.tag_faces_end(left); ++f, ++k) {
    cf.mean_area.col(k) = g.mean_area.col(f);
    cf.centre.col(k) = centres[static_cast<std::size_t>(k)];
  }
  split.set_coupling_faces(cf);
  CHECK(split.topology().faces() == split.own_faces() + 6);
  whole.residual(q, r_whole);
  split.residual(q, r_split);
  CHECK((r_whole - r_split).cwiseAbs().maxCoeff() < 1e-13 * r_whole.cwiseAbs().maxCoeff());

  // A new step drops the coupling faces of the last one.
  split.begin_step(moved(cut, 1.0), moved(cut, 2.0), dt, q);
  CHECK(split.topology().faces() == split.own_faces());
  CHECK_THROWS(split.residual(q, r_split));
}

TEST_CASE("coupling faces that name a cell out of range are refused", "[sliding][coupling]") {
  const evtol::mgfv::Mesh box = evtol::mgfv::box_hexahedra(2, 2, 2);
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(box), walls(box), {});
  op.begin_step(moved(box, 0.0), moved(box, 0.0), 0.1, evtol::mgfv::States::Ones(5, 8));
  evtol::mgfv::CouplingFaces cf;
  cf.cell_a = {0};
  cf.cell_b = {8};
  cf.swept = {0.0};
  cf.mean_area = Eigen::Matrix3Xd::Zero(3, 1);
  cf.centre = Eigen::Matrix3Xd::Zero(3, 1);
  CHECK_THROWS_WITH(op.set_coupling_faces(cf), Catch::Contains("cell 8 of 8"));
}
