#include "mgfv/mesh_generators.hpp"
#include "mgfv/mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "mgfv/log.hpp"

namespace evtol::mgfv {
namespace {

void require_counts(Index nx, Index ny, Index nz, Index min_nx, std::string_view what) {
  if (nx < min_nx || ny < 1 || nz < 1) {
    throw MeshError(fmt::format("{}: {} x {} x {} cells asked; at least {} x 1 x 1", what, nx, ny, nz, min_nx));
  }
}

// The structured nodes of the box.
void add_box_nodes(Mesh& mesh, Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths,
                   const Eigen::Vector3d& origin) {
  for (Index k = 0; k <= nz; ++k) {
    for (Index j = 0; j <= ny; ++j) {
      for (Index i = 0; i <= nx; ++i) {
        mesh.add_node(origin.x() + lengths.x() * (static_cast<double>(i) / nx),
                      origin.y() + lengths.y() * (static_cast<double>(j) / ny),
                      origin.z() + lengths.z() * (static_cast<double>(k) / nz));
      }
    }
  }
}

// The 8 nodes of cube (i, j, k) in hexahedron order.
std::array<Index, 8> cube_nodes(Index nx, Index ny, Index i, Index j, Index k) {
  const auto n = [&](Index a, Index b, Index c) { return a + (nx + 1) * (b + (ny + 1) * c); };
  return {n(i, j, k),         n(i + 1, j, k),         n(i + 1, j + 1, k),     n(i, j + 1, k),
          n(i, j, k + 1),     n(i + 1, j, k + 1),     n(i + 1, j + 1, k + 1), n(i, j + 1, k + 1)};
}

// Tags xmin..zmax (0..5) by the direction of the outward area vector: the box's boundary
// faces are axis-aligned.
void tag_box(Mesh& mesh) {
  for (const std::string_view name : box_tag_names) mesh.add_tag(name);
  tag_boundary_faces(mesh, [](const Eigen::Vector3d&, const Eigen::Vector3d& s) {
    Eigen::Index axis = 0;
    s.cwiseAbs().maxCoeff(&axis);
    return std::string(box_tag_names[static_cast<std::size_t>(2 * axis + (s[axis] > 0.0 ? 1 : 0))]);
  });
}

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1), from the top 53 bits.
double symmetric_unit(std::uint64_t& state) {
  return 2.0 * (static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53) - 1.0;
}

// Star-shaped about the node mean: every tetrahedron (mean, face triangle) positive.
bool cell_is_star_shaped(const Mesh& mesh, const NodeCoords& x, Index c) {
  for (const double v6 : own_face_tetrahedra(mesh, x, c)) {
    if (!(v6 > 0.0)) return false;
  }
  return true;
}

}  // namespace

Mesh box_hexahedra(Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths, const Eigen::Vector3d& origin) {
  require_counts(nx, ny, nz, 1, "box_hexahedra");
  Mesh mesh;
  add_box_nodes(mesh, nx, ny, nz, lengths, origin);
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const auto h = cube_nodes(nx, ny, i, j, k);
        mesh.add_cell(CellType::hexa, h);
      }
    }
  }
  tag_box(mesh);
  return mesh;
}

Mesh box_tetrahedra(Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths, const Eigen::Vector3d& origin) {
  require_counts(nx, ny, nz, 1, "box_tetrahedra");
  Mesh mesh;
  add_box_nodes(mesh, nx, ny, nz, lengths, origin);
  // Kuhn split: for each permutation (a, b, c) of the axes, the path 000 -> e_a -> e_a + e_b
  // -> 111. Corner bits: x = 1, y = 2, z = 4; hexahedron local node of each corner code.
  constexpr std::array<int, 8> local_of_code = {0, 1, 3, 2, 4, 5, 7, 6};
  constexpr std::array<std::array<int, 3>, 6> perms = {
      {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}}};  // 3 even, then 3 odd
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const auto h = cube_nodes(nx, ny, i, j, k);
        for (std::size_t p = 0; p < perms.size(); ++p) {
          const int c1 = 1 << perms[p][0];
          const int c2 = c1 | (1 << perms[p][1]);
          Index v1 = h[static_cast<std::size_t>(local_of_code[static_cast<std::size_t>(c1)])];
          Index v2 = h[static_cast<std::size_t>(local_of_code[static_cast<std::size_t>(c2)])];
          if (p >= 3) std::swap(v1, v2);  // odd permutation: keep the volume positive
          mesh.add_cell(CellType::tetra, {h[0], v1, v2, h[6]});
        }
      }
    }
  }
  tag_box(mesh);
  return mesh;
}

Mesh box_mixed(Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths, const Eigen::Vector3d& origin) {
  require_counts(nx, ny, nz, 3, "box_mixed");
  Mesh mesh;
  add_box_nodes(mesh, nx, ny, nz, lengths, origin);
  const CellShape& hex = cell_shape(CellType::hexa);
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const auto h = cube_nodes(nx, ny, i, j, k);
        if (i == 0) {
          mesh.add_cell(CellType::prism, {h[0], h[1], h[2], h[4], h[5], h[6]});
          mesh.add_cell(CellType::prism, {h[0], h[2], h[3], h[4], h[6], h[7]});
        } else if (i == nx - 1) {
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (const Index v : h) centre += mesh.nodes()[v];
          const Index apex = mesh.add_node(centre / 8.0);
          for (std::size_t lf = 0; lf < hex.num_faces; ++lf) {
            const auto& f = hex.faces[lf].nodes;
            // base counter-clockwise seen from the apex: the outward face reversed
            const std::array<Index, 5> p = {h[f[0]], h[f[3]], h[f[2]], h[f[1]], apex};
            if (k == 0 && lf == 0) {  // on zmin: two tetrahedra
              mesh.add_cell(CellType::tetra, {p[0], p[1], p[2], p[4]});
              mesh.add_cell(CellType::tetra, {p[0], p[2], p[3], p[4]});
            } else {
              mesh.add_cell(CellType::pyramid, p);
            }
          }
        } else {
          mesh.add_cell(CellType::hexa, h);
        }
      }
    }
  }
  tag_box(mesh);
  return mesh;
}

void jitter(Mesh& mesh, double amplitude_fraction, std::uint64_t seed) {
  if (!mesh.faces_built()) mesh.build_faces();
  NodeCoords& x = mesh.nodes();
  const auto n = static_cast<std::size_t>(mesh.num_nodes());

  std::vector<char> fixed(n, 0);
  for (Index f = mesh.num_interior_faces(); f < mesh.num_faces(); ++f) {
    for (const Index v : mesh.face_nodes(f)) fixed[static_cast<std::size_t>(v)] = 1;
  }
  std::vector<double> shortest(n, std::numeric_limits<double>::infinity());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const auto fn = mesh.face_nodes(f);
    for (std::size_t k = 0; k < fn.size(); ++k) {
      const Index a = fn[k], b = fn[(k + 1) % fn.size()];
      const double len = (x[a] - x[b]).norm();
      shortest[static_cast<std::size_t>(a)] = std::min(shortest[static_cast<std::size_t>(a)], len);
      shortest[static_cast<std::size_t>(b)] = std::min(shortest[static_cast<std::size_t>(b)], len);
    }
  }

  const NodeCoords original = x;
  std::vector<Eigen::Vector3d> displacement(n, Eigen::Vector3d::Zero());
  for (std::size_t v = 0; v < n; ++v) {
    if (fixed[v] != 0 || !std::isfinite(shortest[v])) continue;
    std::uint64_t state = seed ^ (0xd1b54a32d192ed03ULL * (static_cast<std::uint64_t>(v) + 1));
    const double a = amplitude_fraction * shortest[v];
    displacement[v] = a * Eigen::Vector3d(symmetric_unit(state), symmetric_unit(state), symmetric_unit(state));
  }

  const auto apply = [&]() {
    for (std::size_t v = 0; v < n; ++v) x.set(static_cast<Index>(v), original[static_cast<Index>(v)] + displacement[v]);
  };
  apply();
  std::vector<Index> bad;
  for (int round = 0; round < 60; ++round) {
    bad.clear();
    for (Index c = 0; c < mesh.num_cells(); ++c) {
      if (!cell_is_star_shaped(mesh, x, c)) bad.push_back(c);
    }
    if (bad.empty()) break;
    for (const Index c : bad) {
      for (const Index v : mesh.cell_nodes(c)) displacement[static_cast<std::size_t>(v)] *= 0.5;
    }
    if (round == 58) std::fill(displacement.begin(), displacement.end(), Eigen::Vector3d::Zero());
    apply();
  }
  logger().debug("jitter: amplitude {} of the shortest edge, seed {}", amplitude_fraction, seed);
}

}  // namespace evtol::mgfv
