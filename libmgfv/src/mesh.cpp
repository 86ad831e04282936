#include "mgfv/mesh.hpp"

#include <algorithm>
#include <numeric>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "mgfv/log.hpp"

namespace evtol::mgfv {
namespace {

constexpr std::array<CellShape, num_cell_types> shapes = {{
    // tetra
    {4, 4, {{{3, {0, 2, 1, 0}}, {3, {0, 1, 3, 0}}, {3, {1, 2, 3, 0}}, {3, {0, 3, 2, 0}}, {}, {}}}},
    // pyramid
    {5, 5, {{{4, {0, 3, 2, 1}}, {3, {0, 1, 4, 0}}, {3, {1, 2, 4, 0}}, {3, {2, 3, 4, 0}}, {3, {3, 0, 4, 0}}, {}}}},
    // prism
    {6, 5, {{{3, {0, 2, 1, 0}}, {3, {3, 4, 5, 0}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}, {}}}},
    // hexa
    {8, 6, {{{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}}, {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}},
            {4, {3, 0, 4, 7}}}}},
}};

std::string key_string(const FaceKey& key) {
  const std::size_t n = key[3] < 0 ? 3 : 4;
  return fmt::format("({})", fmt::join(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(n), ", "));
}

// One local face of one cell, as found while deriving the faces.
struct FaceRecord {
  FaceKey key;
  Index cell;
  std::uint8_t local;
};

}  // namespace

std::string_view to_string(CellType type) {
  switch (type) {
    case CellType::tetra: return "tetra";
    case CellType::pyramid: return "pyramid";
    case CellType::prism: return "prism";
    case CellType::hexa: return "hexa";
  }
  return "unknown";
}

const CellShape& cell_shape(CellType type) { return shapes[static_cast<std::size_t>(type)]; }

int triangulate_face(std::span<const Index> face, std::array<Triangle, 2>& triangles) {
  const std::size_t n = face.size();
  const auto first = static_cast<std::size_t>(std::min_element(face.begin(), face.end()) - face.begin());
  const auto at = [&](std::size_t k) { return face[(first + k) % n]; };
  if (n == 3) {
    triangles[0] = {at(0), at(1), at(2)};
    return 1;
  }
  if (n == 4) {
    triangles[0] = {at(0), at(1), at(2)};
    triangles[1] = {at(0), at(2), at(3)};
    return 2;
  }
  throw MeshError(fmt::format("a face has {} nodes; faces have 3 or 4", n));
}

FaceKey face_key(std::span<const Index> face) {
  if (face.size() != 3 && face.size() != 4) {
    throw MeshError(fmt::format("a face has {} nodes; faces have 3 or 4", face.size()));
  }
  FaceKey key{-1, -1, -1, -1};
  std::copy(face.begin(), face.end(), key.begin());
  std::sort(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(face.size()));
  return key;
}

Index Mesh::add_node(double x, double y, double z) {
  nodes_.x.push_back(x);
  nodes_.y.push_back(y);
  nodes_.z.push_back(z);
  return nodes_.size() - 1;
}

Index Mesh::add_cell(CellType type, std::span<const Index> nodes) {
  const CellShape& shape = cell_shape(type);
  if (nodes.size() != shape.num_nodes) {
    throw MeshError(fmt::format("cell {} ({}): {} nodes given, {} expected", num_cells(), to_string(type),
                                nodes.size(), shape.num_nodes));
  }
  cell_types_.push_back(type);
  cell_node_indices_.insert(cell_node_indices_.end(), nodes.begin(), nodes.end());
  cell_offsets_.push_back(static_cast<Index>(cell_node_indices_.size()));
  invalidate_faces();
  return num_cells() - 1;
}

void Mesh::set_cell_nodes(Index cell, std::span<const Index> nodes) {
  if (cell < 0 || cell >= num_cells()) throw MeshError(fmt::format("cell {} does not exist", cell));
  const auto b = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(cell)]);
  const auto e = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(cell) + 1]);
  if (nodes.size() != e - b) {
    throw MeshError(fmt::format("cell {} ({}): {} nodes given, {} expected", cell, to_string(cell_type(cell)),
                                nodes.size(), e - b));
  }
  std::copy(nodes.begin(), nodes.end(), cell_node_indices_.begin() + static_cast<std::ptrdiff_t>(b));
  invalidate_faces();
}

void Mesh::permute_cells(std::span<const Index> new_to_old) {
  const Index n = num_cells();
  if (static_cast<Index>(new_to_old.size()) != n) {
    throw MeshError(fmt::format("cell permutation: {} entries for {} cells", new_to_old.size(), n));
  }
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (std::size_t c = 0; c < new_to_old.size(); ++c) {
    const Index old = new_to_old[c];
    if (old < 0 || old >= n || seen[static_cast<std::size_t>(old)] != 0) {
      throw MeshError(fmt::format("cell permutation: entry {} = {} is out of range or repeated", c, old));
    }
    seen[static_cast<std::size_t>(old)] = 1;
  }
  std::vector<CellType> types;
  std::vector<Index> offsets{0};
  std::vector<Index> indices;
  types.reserve(cell_types_.size());
  offsets.reserve(cell_offsets_.size());
  indices.reserve(cell_node_indices_.size());
  for (const Index old : new_to_old) {
    types.push_back(cell_type(old));
    const auto cn = cell_nodes(old);
    indices.insert(indices.end(), cn.begin(), cn.end());
    offsets.push_back(static_cast<Index>(indices.size()));
  }
  cell_types_ = std::move(types);
  cell_offsets_ = std::move(offsets);
  cell_node_indices_ = std::move(indices);
  const bool rebuild = faces_built_;
  invalidate_faces();
  if (rebuild) build_faces();
}

Index Mesh::add_tag(std::string_view name) {
  const Index found = find_tag(name);
  if (found != no_tag) return found;
  tag_names_.emplace_back(name);
  invalidate_faces();
  return num_tags() - 1;
}

Index Mesh::find_tag(std::string_view name) const {
  const auto it = std::find(tag_names_.begin(), tag_names_.end(), name);
  return it == tag_names_.end() ? no_tag : static_cast<Index>(it - tag_names_.begin());
}

void Mesh::tag_boundary_face(std::span<const Index> nodes, Index tag) {
  if (tag < 0 || tag >= num_tags()) {
    throw MeshError(fmt::format("boundary face ({}): tag {} does not exist ({} tags)", fmt::join(nodes, ", "), tag,
                                num_tags()));
  }
  tagged_.emplace_back(face_key(nodes), tag);
  invalidate_faces();
}

void Mesh::clear_boundary_face_tags() {
  tagged_.clear();
  invalidate_faces();
}

void Mesh::invalidate_faces() { faces_built_ = false; }

void Mesh::build_faces() {
  const Index n_cells = num_cells();
  const Index n_nodes = num_nodes();

  // Cells: node indices in range, no node twice.
  for (Index c = 0; c < n_cells; ++c) {
    const auto cn = cell_nodes(c);
    for (std::size_t i = 0; i < cn.size(); ++i) {
      if (cn[i] < 0 || cn[i] >= n_nodes) {
        throw MeshError(fmt::format("cell {} ({}): node index {} out of range [0, {})", c, to_string(cell_type(c)),
                                    cn[i], n_nodes));
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (cn[i] == cn[j]) {
          throw MeshError(fmt::format("cell {} ({}): node {} appears twice", c, to_string(cell_type(c)), cn[i]));
        }
      }
    }
  }

  // Tag assignments: sorted by key, one tag per face.
  std::sort(tagged_.begin(), tagged_.end());
  tagged_.erase(std::unique(tagged_.begin(), tagged_.end()), tagged_.end());
  for (std::size_t i = 1; i < tagged_.size(); ++i) {
    if (tagged_[i].first == tagged_[i - 1].first) {
      throw MeshError(fmt::format("boundary face {} is given two tags, '{}' and '{}'", key_string(tagged_[i].first),
                                  tag_names_[static_cast<std::size_t>(tagged_[i - 1].second)],
                                  tag_names_[static_cast<std::size_t>(tagged_[i].second)]));
    }
  }

  // Every local face of every cell, grouped by its node set.
  std::vector<FaceRecord> records;
  records.reserve(cell_node_indices_.size());
  for (Index c = 0; c < n_cells; ++c) {
    const CellShape& shape = cell_shape(cell_type(c));
    const auto cn = cell_nodes(c);
    for (std::uint8_t lf = 0; lf < shape.num_faces; ++lf) {
      const LocalFace& local = shape.faces[lf];
      std::array<Index, 4> fn{};
      for (std::size_t k = 0; k < local.size; ++k) fn[k] = cn[local.nodes[k]];
      records.push_back({face_key(std::span<const Index>(fn.data(), local.size)), c, lf});
    }
  }
  std::sort(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.cell != b.cell) return a.cell < b.cell;
    return a.local < b.local;
  });

  struct Found {
    Index owner, neighbour, tag;
    std::uint8_t local;
  };
  std::vector<Found> found;
  found.reserve(records.size() / 2 + 1);
  const Index n_tags = num_tags();
  for (std::size_t i = 0; i < records.size();) {
    std::size_t j = i + 1;
    while (j < records.size() && records[j].key == records[i].key) ++j;
    const std::size_t count = j - i;
    const FaceKey& key = records[i].key;
    const auto tag_it = std::lower_bound(tagged_.begin(), tagged_.end(), std::make_pair(key, Index{-1}));
    const bool tagged = tag_it != tagged_.end() && tag_it->first == key;
    if (count > 2) {
      std::vector<Index> cells;
      for (std::size_t k = i; k < j; ++k) cells.push_back(records[k].cell);
      throw MeshError(fmt::format("face {} is shared by {} cells: {}", key_string(key), count, fmt::join(cells, ", ")));
    }
    if (count == 2) {
      if (records[i].cell == records[i + 1].cell) {
        throw MeshError(fmt::format("cell {} ({}): face {} appears twice in the cell", records[i].cell,
                                    to_string(cell_type(records[i].cell)), key_string(key)));
      }
      if (tagged) {
        throw MeshError(fmt::format("face {} is given tag '{}' but is an interior face between cells {} and {}",
                                    key_string(key), tag_names_[static_cast<std::size_t>(tag_it->second)],
                                    records[i].cell, records[i + 1].cell));
      }
      found.push_back({records[i].cell, records[i + 1].cell, no_tag, records[i].local});
    } else {
      found.push_back({records[i].cell, no_cell, tagged ? tag_it->second : no_tag, records[i].local});
    }
    i = j;
  }
  // A tag given to a node set that is no face at all.
  for (const auto& [key, tag] : tagged_) {
    const auto it = std::lower_bound(records.begin(), records.end(), key,
                                     [](const FaceRecord& r, const FaceKey& k) { return r.key < k; });
    if (it == records.end() || it->key != key) {
      throw MeshError(fmt::format("face {} is given tag '{}' but is no face of any cell", key_string(key),
                                  tag_names_[static_cast<std::size_t>(tag)]));
    }
  }
  records.clear();
  records.shrink_to_fit();

  // Layout: interior faces by (owner, neighbour), then boundary faces by (tag, owner), the
  // untagged ones last.
  const auto group = [n_tags](const Found& f) { return f.neighbour != no_cell ? -1 : (f.tag == no_tag ? n_tags : f.tag); };
  std::sort(found.begin(), found.end(), [&](const Found& a, const Found& b) {
    const Index ga = group(a), gb = group(b);
    if (ga != gb) return ga < gb;
    if (a.owner != b.owner) return a.owner < b.owner;
    if (a.neighbour != b.neighbour) return a.neighbour < b.neighbour;
    return a.local < b.local;
  });

  const auto n_faces = found.size();
  face_offsets_.assign(1, 0);
  face_offsets_.reserve(n_faces + 1);
  face_node_indices_.clear();
  face_node_indices_.reserve(4 * n_faces);
  owner_.resize(n_faces);
  neighbour_.resize(n_faces);
  face_tag_.resize(n_faces);
  face_triangle_offsets_.assign(1, 0);
  face_triangle_offsets_.reserve(n_faces + 1);
  triangles_.clear();
  triangles_.reserve(2 * n_faces);
  tag_face_offsets_.assign(static_cast<std::size_t>(n_tags) + 2, 0);
  num_interior_faces_ = 0;

  for (std::size_t f = 0; f < n_faces; ++f) {
    const Found& fd = found[f];
    owner_[f] = fd.owner;
    neighbour_[f] = fd.neighbour;
    face_tag_[f] = fd.tag;
    if (fd.neighbour != no_cell) ++num_interior_faces_;
    else ++tag_face_offsets_[static_cast<std::size_t>(group(fd)) + 1];

    const LocalFace& local = cell_shape(cell_type(fd.owner)).faces[fd.local];
    const auto cn = cell_nodes(fd.owner);
    std::array<Index, 4> fn{};
    for (std::size_t k = 0; k < local.size; ++k) fn[k] = cn[local.nodes[k]];
    const auto first = static_cast<std::size_t>(std::min_element(fn.begin(), fn.begin() + local.size) - fn.begin());
    for (std::size_t k = 0; k < local.size; ++k) face_node_indices_.push_back(fn[(first + k) % local.size]);
    face_offsets_.push_back(static_cast<Index>(face_node_indices_.size()));

    std::array<Triangle, 2> tri{};
    const int nt = triangulate_face(std::span<const Index>(fn.data(), local.size), tri);
    for (int t = 0; t < nt; ++t) triangles_.push_back(tri[static_cast<std::size_t>(t)]);
    face_triangle_offsets_.push_back(static_cast<Index>(triangles_.size()));
  }
  tag_face_offsets_[0] = num_interior_faces_;
  std::partial_sum(tag_face_offsets_.begin(), tag_face_offsets_.end(), tag_face_offsets_.begin());

  // Cell -> faces.
  cell_face_offsets_.assign(static_cast<std::size_t>(n_cells) + 1, 0);
  for (std::size_t f = 0; f < n_faces; ++f) {
    ++cell_face_offsets_[static_cast<std::size_t>(owner_[f]) + 1];
    if (neighbour_[f] != no_cell) ++cell_face_offsets_[static_cast<std::size_t>(neighbour_[f]) + 1];
  }
  std::partial_sum(cell_face_offsets_.begin(), cell_face_offsets_.end(), cell_face_offsets_.begin());
  cell_face_indices_.resize(static_cast<std::size_t>(cell_face_offsets_.back()));
  std::vector<Index> fill(cell_face_offsets_.begin(), cell_face_offsets_.end() - 1);
  for (std::size_t f = 0; f < n_faces; ++f) {
    cell_face_indices_[static_cast<std::size_t>(fill[static_cast<std::size_t>(owner_[f])]++)] = static_cast<Index>(f);
    if (neighbour_[f] != no_cell) {
      cell_face_indices_[static_cast<std::size_t>(fill[static_cast<std::size_t>(neighbour_[f])]++)] =
          static_cast<Index>(f);
    }
  }

  faces_built_ = true;
  logger().debug("mesh: {} nodes, {} cells, {} faces ({} interior, {} boundary, {} without tag)", n_nodes, n_cells,
                 n_faces, num_interior_faces_, num_boundary_faces(), num_untagged_boundary_faces());
}

void tag_boundary_faces(Mesh& mesh, const BoundaryClassifier& name_of) {
  if (!mesh.faces_built()) mesh.build_faces();
  const NodeCoords& x = mesh.nodes();
  const Index untagged = mesh.num_tags();
  std::vector<std::pair<std::vector<Index>, std::string>> named;
  for (Index f = mesh.tag_faces_begin(untagged); f < mesh.tag_faces_end(untagged); ++f) {
    const auto fn = mesh.face_nodes(f);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Index n : fn) centroid += x[n];
    centroid /= static_cast<double>(fn.size());
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (const Triangle& t : mesh.face_triangles(f)) area += 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    std::string name = name_of(centroid, area);
    if (!name.empty()) named.emplace_back(std::vector<Index>(fn.begin(), fn.end()), std::move(name));
  }
  for (const auto& [fn, name] : named) mesh.tag_boundary_face(fn, mesh.add_tag(name));
  mesh.build_faces();
}

}  // namespace evtol::mgfv
