// Fuzz target: a mesh handed over as arrays (node coordinates, cells by type and nodes, tagged
// boundary faces), as the gmsh and .vtu readers hand theirs to libmgfv, then built and checked
// as every command checks a mesh before it runs: faces, closure, volumes, tags. Bad input must
// end in a MeshError naming the cell or face, never in a crash or undefined behaviour.
//
// Input: u8 nodes (at most 64), 3 doubles per node; u8 cells (at most 48), each a u8 type (its
// value mod 4: tetra, pyramid, prism, hexa) and one u8 node index per node of the type; u8
// tagged faces (at most 48), each a u8 size (3 or 4 by its lowest bit), its node indices and a
// u8 tag (mod 4). Missing bytes read as 0.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "mgfv/mesh.hpp"
#include "mgfv/mesh_quality.hpp"
#include "mgfv/topology.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t byte() { return at_ < n_ ? d_[at_++] : 0; }
  double number() {
    double x = 0.0;
    if (at_ + sizeof x <= n_) std::memcpy(&x, d_ + at_, sizeof x);
    at_ += sizeof x;
    return x;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  evtol::mgfv::Mesh mesh;
  try {
    const int nodes = in.byte() % 65;
    for (int i = 0; i < nodes; ++i) {
      const double x = in.number(), y = in.number(), z = in.number();
      (void)mesh.add_node(x, y, z);
    }
    const int cells = in.byte() % 49;
    for (int c = 0; c < cells; ++c) {
      const auto type = static_cast<evtol::mgfv::CellType>(in.byte() % evtol::mgfv::num_cell_types);
      std::vector<evtol::mgfv::Index> ids(evtol::mgfv::cell_shape(type).num_nodes);
      for (evtol::mgfv::Index& id : ids) id = in.byte();
      (void)mesh.add_cell(type, ids);
    }
    const std::array<evtol::mgfv::Index, 4> tags = {mesh.add_tag("wall"), mesh.add_tag("far_field"), mesh.add_tag("ground"),
                                             mesh.add_tag("symmetry")};
    const int faces = in.byte() % 49;
    for (int f = 0; f < faces; ++f) {
      std::vector<evtol::mgfv::Index> ids((in.byte() & 1u) ? 4 : 3);
      for (evtol::mgfv::Index& id : ids) id = in.byte();
      mesh.tag_boundary_face(ids, tags[in.byte() % 4]);
    }
    mesh.build_faces();
    (void)evtol::mgfv::check_mesh(mesh);
    (void)evtol::mgfv::solver_topology(mesh);
  } catch (const evtol::mgfv::MeshError&) {
  }
  return 0;
}
