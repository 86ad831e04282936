// Reverse Cuthill-McKee renumbering of cells: a permutation that keeps volumes, faces and tags,
// and does not widen the bandwidth; it narrows it on a shuffled mesh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

#include <spdlog/sinks/ostream_sink.h>

#include "mgfv/log.hpp"
#include "mgfv/mesh.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"
#include "mgfv/renumbering.hpp"

namespace {

using evtol::mgfv::Index;

// face key -> tag, over all faces (interior faces with no_tag)
std::map<evtol::mgfv::FaceKey, Index> face_set(const evtol::mgfv::Mesh& m) {
  std::map<evtol::mgfv::FaceKey, Index> s;
  for (Index f = 0; f < m.num_faces(); ++f) s.emplace(evtol::mgfv::face_key(m.face_nodes(f)), m.face_tag(f));
  return s;
}

bool is_permutation_of_cells(const std::vector<Index>& p, Index n) {
  std::vector<Index> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  std::vector<Index> iota(static_cast<std::size_t>(n));
  std::iota(iota.begin(), iota.end(), Index{0});
  return sorted == iota;
}

void check_renumbering(evtol::mgfv::Mesh& m) {
  const auto before_faces = face_set(m);
  const auto before_volume = evtol::mgfv::cell_geometry(m, m.nodes()).volume;
  const Index bandwidth = evtol::mgfv::cell_bandwidth(m);
  const auto r = evtol::mgfv::renumber_cells(m);
  REQUIRE(is_permutation_of_cells(r.new_to_old, m.num_cells()));
  for (Index c = 0; c < m.num_cells(); ++c) {
    REQUIRE(r.old_to_new[static_cast<std::size_t>(r.new_to_old[static_cast<std::size_t>(c)])] == c);
  }
  CHECK(r.bandwidth_before == bandwidth);
  CHECK(r.bandwidth_after == evtol::mgfv::cell_bandwidth(m));
  CHECK(r.bandwidth_after <= r.bandwidth_before);
  CHECK(face_set(m) == before_faces);
  const auto after_volume = evtol::mgfv::cell_geometry(m, m.nodes()).volume;
  for (Index c = 0; c < m.num_cells(); ++c) {
    CHECK(after_volume[static_cast<std::size_t>(c)] ==
          Approx(before_volume[static_cast<std::size_t>(r.new_to_old[static_cast<std::size_t>(c)])]).epsilon(1e-14));
  }
  CHECK_NOTHROW(evtol::mgfv::check_mesh(m));
}

std::vector<Index> shuffled(Index n, unsigned seed) {
  std::vector<Index> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), Index{0});
  std::mt19937 rng(seed);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

}  // namespace

TEST_CASE("renumbering a shuffled mesh narrows the bandwidth and keeps the mesh", "[mgfv][mesh][renumbering]") {
  auto m = evtol::mgfv::box_tetrahedra(5, 4, 4);
  evtol::mgfv::jitter(m, 0.2, 5);
  m.permute_cells(shuffled(m.num_cells(), 42));
  const Index shuffled_bandwidth = evtol::mgfv::cell_bandwidth(m);
  check_renumbering(m);
  CHECK(evtol::mgfv::cell_bandwidth(m) < shuffled_bandwidth / 4);

  auto mixed = evtol::mgfv::box_mixed(5, 4, 3);
  mixed.permute_cells(shuffled(mixed.num_cells(), 7));
  const Index mixed_shuffled = evtol::mgfv::cell_bandwidth(mixed);
  check_renumbering(mixed);
  CHECK(evtol::mgfv::cell_bandwidth(mixed) < mixed_shuffled);
}

TEST_CASE("renumbering never widens the bandwidth of an ordered mesh", "[mgfv][mesh][renumbering]") {
  for (auto m : {evtol::mgfv::box_hexahedra(6, 6, 6), evtol::mgfv::box_hexahedra(12, 3, 2), evtol::mgfv::box_tetrahedra(3, 3, 3)}) {
    check_renumbering(m);
  }
}

TEST_CASE("renumbering handles disconnected meshes and logs the bandwidth", "[mgfv][mesh][renumbering]") {
  // two separate boxes in one mesh
  auto m = evtol::mgfv::box_hexahedra(3, 3, 3);
  const Index offset = m.num_nodes();
  const auto other = evtol::mgfv::box_hexahedra(2, 2, 2, Eigen::Vector3d::Ones(), Eigen::Vector3d(5, 0, 0));
  for (Index v = 0; v < other.num_nodes(); ++v) m.add_node(other.nodes()[v]);
  for (Index c = 0; c < other.num_cells(); ++c) {
    std::vector<Index> nodes;
    for (const Index v : other.cell_nodes(c)) nodes.push_back(v + offset);
    m.add_cell(other.cell_type(c), nodes);
  }
  for (const auto& [key, tag] : other.boundary_face_tags()) {
    std::vector<Index> nodes;
    for (const Index v : key) if (v >= 0) nodes.push_back(v + offset);
    m.tag_boundary_face(nodes, tag);
  }
  m.build_faces();
  m.permute_cells(shuffled(m.num_cells(), 3));

  std::ostringstream captured;
  evtol::mgfv::set_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(captured)));
  const auto r = evtol::mgfv::renumber_cells(m);
  evtol::mgfv::set_logger(nullptr);
  CHECK(r.applied);
  CHECK(r.bandwidth_after < r.bandwidth_before);
  CHECK_THAT(captured.str(), Catch::Matchers::Contains("bandwidth " + std::to_string(r.bandwidth_before) + " -> " +
                                                       std::to_string(r.bandwidth_after)));
  CHECK(evtol::mgfv::check_mesh(m).total_volume == Approx(2.0).epsilon(1e-14));
}
