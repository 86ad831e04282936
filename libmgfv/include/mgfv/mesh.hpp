#pragma once
// The unstructured mixed mesh of libmgfv: tetrahedra, pyramids, prisms and hexahedra.
//
// Storage is structure-of-arrays: node coordinates as three arrays x, y, z; cells as a type
// array plus node connectivity in CSR form (offsets + indices); faces, derived once from the
// cells by build_faces(), as CSR node lists with owner, neighbour and boundary tag arrays.
//
// Node ordering of the cells: Gmsh's (MSH 4, element types 4, 7, 6, 5). It coincides with
// VTK's for the tetrahedron, the pyramid and the hexahedron; VTK's wedge lists each triangle
// the other way round, so a VTK_WEDGE (v0..v5) becomes our prism (v0, v2, v1, v3, v5, v4)
// (vtk_wedge_to_prism below). A cell with positive volume in this ordering has:
//   tetra   (0,1,2) counter-clockwise seen from node 3;
//   pyramid base (0,1,2,3) counter-clockwise seen from the apex 4;
//   prism   (0,1,2) counter-clockwise seen from (3,4,5), node k+3 above node k;
//   hexa    (0,1,2,3) counter-clockwise seen from (4,5,6,7), node k+4 above node k.
//
// Faces: interior faces first, sorted by (owner, neighbour); then the boundary faces grouped
// by tag in tag order (tag_faces_begin/end), the faces without a tag last. The owner of an
// interior face is the lower cell index. A face's nodes run counter-clockwise seen from
// outside its owner (its area vector points out of the owner) and start at the face's smallest
// global node index. That fixes one canonical triangulation shared by both cells (docs/method-notes.md
// §1): a triangle is itself; a quadrilateral (n0, n1, n2, n3), n0 the smallest node, is split
// by the diagonal n0-n2 into (n0, n1, n2) and (n0, n2, n3). The neighbour, which runs the face
// the other way, gets exactly the same two triangles reversed, so its area vector is exactly
// the negative. The triangles are precomputed per face (face_triangles).
#include <array>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace evtol::mgfv {

using Index = std::int32_t;

/// The neighbour of a boundary face.
inline constexpr Index no_cell = -1;
/// The tag of an interior face, and of a boundary face that has none.
inline constexpr Index no_tag = -1;

/// A mesh that is inconsistent or invalid; the message names the cell or face and the value.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class CellType : std::uint8_t { tetra, pyramid, prism, hexa };

inline constexpr int num_cell_types = 4;

[[nodiscard]] std::string_view to_string(CellType type);

/// One face of a reference cell: its local nodes, counter-clockwise seen from outside.
struct LocalFace {
  std::uint8_t size = 0;                    // 3 or 4
  std::array<std::uint8_t, 4> nodes{};
};

struct CellShape {
  std::uint8_t num_nodes = 0;
  std::uint8_t num_faces = 0;
  std::array<LocalFace, 6> faces{};
};

/// The local faces of each cell type in the ordering above, oriented outward.
[[nodiscard]] const CellShape& cell_shape(CellType type);

/// Node k of our prism is node vtk_wedge_to_prism[k] of a VTK_WEDGE.
inline constexpr std::array<int, 6> vtk_wedge_to_prism = {0, 2, 1, 3, 5, 4};

/// Node coordinates, one array per coordinate. The geometry functions take a NodeCoords
/// argument so that a moving-grid solver can evaluate them at several node positions.
struct NodeCoords {
  std::vector<double> x, y, z;

  [[nodiscard]] Index size() const { return static_cast<Index>(x.size()); }
  void resize(Index n) {
    x.resize(static_cast<std::size_t>(n));
    y.resize(static_cast<std::size_t>(n));
    z.resize(static_cast<std::size_t>(n));
  }
  [[nodiscard]] Eigen::Vector3d operator[](Index n) const {
    const auto i = static_cast<std::size_t>(n);
    return {x[i], y[i], z[i]};
  }
  void set(Index n, const Eigen::Vector3d& p) {
    const auto i = static_cast<std::size_t>(n);
    x[i] = p.x();
    y[i] = p.y();
    z[i] = p.z();
  }
};

using Triangle = std::array<Index, 3>;

/// The canonical triangulation of a face given as its node cycle (3 or 4 nodes, any starting
/// node): rotated to start at the smallest node, a quad split along the diagonal through that
/// node. Writes the triangles (orientation of the cycle kept) and returns how many (1 or 2).
int triangulate_face(std::span<const Index> face, std::array<Triangle, 2>& triangles);

/// A face's nodes sorted ascending, padded with -1: the identity of a face whatever the cell.
using FaceKey = std::array<Index, 4>;
[[nodiscard]] FaceKey face_key(std::span<const Index> face);

class Mesh {
 public:
  // ---- building -------------------------------------------------------------------------
  Index add_node(double x, double y, double z);
  Index add_node(const Eigen::Vector3d& p) { return add_node(p.x(), p.y(), p.z()); }

  /// Appends a cell; `nodes` in the ordering documented above. Returns its index.
  Index add_cell(CellType type, std::span<const Index> nodes);
  Index add_cell(CellType type, std::initializer_list<Index> nodes) {
    return add_cell(type, std::span<const Index>(nodes.begin(), nodes.size()));
  }
  /// Replaces the nodes of cell `cell` (same count). Faces must be rebuilt.
  void set_cell_nodes(Index cell, std::span<const Index> nodes);
  /// Reorders the cells: new cell c is old cell new_to_old[c] (a permutation, else MeshError).
  /// Nodes and tags are kept; the faces are rebuilt if they were built.
  void permute_cells(std::span<const Index> new_to_old);

  /// The index of tag `name`, added if new.
  Index add_tag(std::string_view name);
  /// The index of tag `name`, or no_tag.
  [[nodiscard]] Index find_tag(std::string_view name) const;

  /// Gives the boundary face with these nodes (any order) the tag `tag` (from add_tag). The
  /// assignment is kept across build_faces() and renumbering. Faces must be rebuilt.
  void tag_boundary_face(std::span<const Index> nodes, Index tag);
  void tag_boundary_face(std::initializer_list<Index> nodes, Index tag) {
    tag_boundary_face(std::span<const Index>(nodes.begin(), nodes.size()), tag);
  }
  /// Forgets all boundary tag assignments (not the tag names). Faces must be rebuilt.
  void clear_boundary_face_tags();

  /// Derives the faces from the cells (see the layout above) and their triangles. Throws
  /// MeshError for a node index out of range, a cell that repeats a node, a face shared by
  /// more than two cells, a tag given to a face that is not a boundary face, or one face given
  /// two different tags. Boundary faces without a tag are kept (last); check_mesh refuses them.
  void build_faces();
  [[nodiscard]] bool faces_built() const { return faces_built_; }

  // ---- nodes ----------------------------------------------------------------------------
  [[nodiscard]] const NodeCoords& nodes() const { return nodes_; }
  /// Mutable coordinates (moving or jittering nodes does not change the topology).
  [[nodiscard]] NodeCoords& nodes() { return nodes_; }
  [[nodiscard]] Index num_nodes() const { return nodes_.size(); }

  // ---- cells ----------------------------------------------------------------------------
  [[nodiscard]] Index num_cells() const { return static_cast<Index>(cell_types_.size()); }
  [[nodiscard]] CellType cell_type(Index c) const { return cell_types_[static_cast<std::size_t>(c)]; }
  [[nodiscard]] std::span<const Index> cell_nodes(Index c) const {
    const auto b = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c)]);
    const auto e = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c) + 1]);
    return {cell_node_indices_.data() + b, e - b};
  }
  [[nodiscard]] const std::vector<CellType>& cell_types() const { return cell_types_; }
  [[nodiscard]] const std::vector<Index>& cell_offsets() const { return cell_offsets_; }
  [[nodiscard]] const std::vector<Index>& cell_node_indices() const { return cell_node_indices_; }

  /// The faces of cell c (CSR, built by build_faces); the cell owns face f iff owner(f) == c.
  [[nodiscard]] std::span<const Index> cell_faces(Index c) const {
    const auto b = static_cast<std::size_t>(cell_face_offsets_[static_cast<std::size_t>(c)]);
    const auto e = static_cast<std::size_t>(cell_face_offsets_[static_cast<std::size_t>(c) + 1]);
    return {cell_face_indices_.data() + b, e - b};
  }
  [[nodiscard]] const std::vector<Index>& cell_face_offsets() const { return cell_face_offsets_; }
  [[nodiscard]] const std::vector<Index>& cell_face_indices() const { return cell_face_indices_; }

  // ---- faces ----------------------------------------------------------------------------
  [[nodiscard]] Index num_faces() const { return static_cast<Index>(owner_.size()); }
  [[nodiscard]] Index num_interior_faces() const { return num_interior_faces_; }
  [[nodiscard]] Index num_boundary_faces() const { return num_faces() - num_interior_faces_; }
  [[nodiscard]] bool is_boundary_face(Index f) const { return f >= num_interior_faces_; }

  [[nodiscard]] std::span<const Index> face_nodes(Index f) const {
    const auto b = static_cast<std::size_t>(face_offsets_[static_cast<std::size_t>(f)]);
    const auto e = static_cast<std::size_t>(face_offsets_[static_cast<std::size_t>(f) + 1]);
    return {face_node_indices_.data() + b, e - b};
  }
  [[nodiscard]] const std::vector<Index>& face_offsets() const { return face_offsets_; }
  [[nodiscard]] const std::vector<Index>& face_node_indices() const { return face_node_indices_; }

  [[nodiscard]] Index owner(Index f) const { return owner_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] Index neighbour(Index f) const { return neighbour_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] Index face_tag(Index f) const { return face_tag_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const std::vector<Index>& owners() const { return owner_; }
  [[nodiscard]] const std::vector<Index>& neighbours() const { return neighbour_; }
  [[nodiscard]] const std::vector<Index>& face_tags() const { return face_tag_; }

  /// The triangles of face f (node triples, oriented like the face).
  [[nodiscard]] std::span<const Triangle> face_triangles(Index f) const {
    const auto b = static_cast<std::size_t>(face_triangle_offsets_[static_cast<std::size_t>(f)]);
    const auto e = static_cast<std::size_t>(face_triangle_offsets_[static_cast<std::size_t>(f) + 1]);
    return {triangles_.data() + b, e - b};
  }
  /// All face triangles, face by face: those of face f are [offsets[f], offsets[f+1]).
  [[nodiscard]] const std::vector<Triangle>& triangles() const { return triangles_; }
  [[nodiscard]] const std::vector<Index>& face_triangle_offsets() const { return face_triangle_offsets_; }

  // ---- tags -----------------------------------------------------------------------------
  [[nodiscard]] const std::vector<std::string>& tag_names() const { return tag_names_; }
  [[nodiscard]] Index num_tags() const { return static_cast<Index>(tag_names_.size()); }
  /// Boundary faces with tag t are [tag_faces_begin(t), tag_faces_end(t)); t = num_tags()
  /// gives the boundary faces without a tag.
  [[nodiscard]] Index tag_faces_begin(Index t) const { return tag_face_offsets_[static_cast<std::size_t>(t)]; }
  [[nodiscard]] Index tag_faces_end(Index t) const { return tag_face_offsets_[static_cast<std::size_t>(t) + 1]; }
  [[nodiscard]] Index num_untagged_boundary_faces() const {
    return faces_built_ ? tag_faces_end(num_tags()) - tag_faces_begin(num_tags()) : 0;
  }
  /// The boundary tag assignments (face key, tag), as given.
  [[nodiscard]] const std::vector<std::pair<FaceKey, Index>>& boundary_face_tags() const { return tagged_; }

 private:
  void invalidate_faces();

  NodeCoords nodes_;
  std::vector<CellType> cell_types_;
  std::vector<Index> cell_offsets_{0};
  std::vector<Index> cell_node_indices_;

  std::vector<std::string> tag_names_;
  std::vector<std::pair<FaceKey, Index>> tagged_;

  bool faces_built_ = false;
  Index num_interior_faces_ = 0;
  std::vector<Index> face_offsets_{0};
  std::vector<Index> face_node_indices_;
  std::vector<Index> owner_, neighbour_, face_tag_;
  std::vector<Index> face_triangle_offsets_{0};
  std::vector<Triangle> triangles_;
  std::vector<Index> tag_face_offsets_;
  std::vector<Index> cell_face_offsets_{0};
  std::vector<Index> cell_face_indices_;
};

/// Names the boundary faces that have no tag yet: `name_of(centroid, area_vector)` (node
/// mean, outward area vector) returns the tag name, or an empty string to leave the face
/// untagged. New names are added as tags in order of first use. Rebuilds the faces.
using BoundaryClassifier = std::function<std::string(const Eigen::Vector3d& centroid,
                                                     const Eigen::Vector3d& area_vector)>;
void tag_boundary_faces(Mesh& mesh, const BoundaryClassifier& name_of);

}  // namespace evtol::mgfv
