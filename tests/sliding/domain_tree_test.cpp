// The domain tree: poses compose world <- parent <- child, and motions that would open a gap
// at an interface are refused naming the domain.
#include <catch2/catch.hpp>

#include <numbers>

#include "mgfv/mesh_generators.hpp"
#include "sliding/domain_tree.hpp"

namespace {

// A root box whose xmax face stands in for a hole, and children that use the box's tags (the
// tree only needs tagged faces on both sides to be built).
evtol::sliding::DomainTree small_tree() {
  evtol::sliding::DomainTree tree;
  tree.add_root("outer", evtol::mgfv::box_hexahedra(2, 2, 2));
  tree.add_child("sphere", evtol::mgfv::box_hexahedra(2, 2, 2), 0, evtol::sliding::DomainShape::sphere, {0.5, 0.5, 0.5},
                 {0.0, 0.0, 1.0}, "xmin", "xmax");
  tree.add_child("cylinder", evtol::mgfv::box_hexahedra(2, 2, 2), 1, evtol::sliding::DomainShape::cylinder, {0.5, 0.5, 0.5},
                 {1.0, 1.0, 0.0}, "ymin", "ymax");
  return tree;
}

}  // namespace

TEST_CASE("world poses compose the parents' motions", "[sliding][tree]") {
  const auto tree = small_tree();
  evtol::sliding::RelativeMotions m = evtol::sliding::reference_motions(tree);
  m[0] = evtol::sliding::translation({1.0, 2.0, 3.0});
  m[1] = evtol::sliding::rotation_about({0.5, 0.5, 0.5}, {0.2, 1.0, 0.3}, 0.4);
  m[2] = evtol::sliding::rotation_about({0.5, 0.5, 0.5}, {1.0, 1.0, 0.0}, -1.3);
  const auto poses = evtol::sliding::world_poses(tree, m);
  const Eigen::Vector3d x(0.1, 0.7, 0.2);
  CHECK((poses[2].apply(x) - m[0].apply(m[1].apply(m[2].apply(x)))).norm() < 1e-14);
  // The cylinder's centre follows its parents only.
  CHECK((poses[2].apply({0.5, 0.5, 0.5}) - Eigen::Vector3d(1.5, 2.5, 3.5)).norm() < 1e-14);
}

TEST_CASE("motions that open a gap are refused, naming the domain", "[sliding][tree]") {
  const auto tree = small_tree();
  auto m = evtol::sliding::reference_motions(tree);
  SECTION("a turned root") {
    m[0] = evtol::sliding::rotation_about({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.1);
    CHECK_THROWS_WITH(evtol::sliding::check_motions(tree, m), Catch::Contains("'outer'") && Catch::Contains("translate"));
  }
  SECTION("a sphere moved off its centre") {
    m[1] = evtol::sliding::translation({0.0, 1e-3, 0.0});
    CHECK_THROWS_WITH(evtol::sliding::check_motions(tree, m), Catch::Contains("'sphere'") && Catch::Contains("centre"));
  }
  SECTION("a cylinder turned off its axis") {
    m[2] = evtol::sliding::rotation_about({0.5, 0.5, 0.5}, {0.0, 0.0, 1.0}, 0.2);
    CHECK_THROWS_WITH(evtol::sliding::check_motions(tree, m), Catch::Contains("'cylinder'") && Catch::Contains("axis"));
  }
  SECTION("a cylinder turned about its axis and a sphere about any axis are fine") {
    m[1] = evtol::sliding::rotation_about({0.5, 0.5, 0.5}, {0.3, -1.0, 0.2}, 2.0);
    m[2] = evtol::sliding::rotation_about({0.5, 0.5, 0.5}, {1.0, 1.0, 0.0}, 5.0);
    CHECK_NOTHROW(evtol::sliding::check_motions(tree, m));
  }
}

TEST_CASE("a tree with a missing interface tag is refused", "[sliding][tree]") {
  evtol::sliding::DomainTree tree;
  tree.add_root("outer", evtol::mgfv::box_hexahedra(2, 2, 2));
  CHECK_THROWS_WITH(tree.add_child("sphere", evtol::mgfv::box_hexahedra(2, 2, 2), 0, evtol::sliding::DomainShape::sphere,
                                   {0.5, 0.5, 0.5}, {0.0, 0.0, 1.0}, "hole", "xmax"),
                    Catch::Contains("'sphere'") && Catch::Contains("'hole'"));
  CHECK_THROWS_WITH(tree.add_child("sphere", evtol::mgfv::box_hexahedra(2, 2, 2), 0, evtol::sliding::DomainShape::sphere,
                                   {0.5, 0.5, 0.5}, {0.0, 0.0, 1.0}, "xmin", "hole"),
                    Catch::Contains("parent 'outer'") && Catch::Contains("'hole'"));
}
