#include "mgfv/mesh_geometry.hpp"

#include <array>
#include <cmath>

namespace evtol::mgfv {
namespace {

void require_faces(const Mesh& mesh, const NodeCoords& x) {
  if (!mesh.faces_built()) throw MeshError("mesh geometry: the faces are not built (call Mesh::build_faces)");
  if (x.size() != mesh.num_nodes()) {
    throw MeshError("mesh geometry: node coordinates do not match the mesh's node count");
  }
}

// The mean of the cells' nodes: the reference point of the volume tetrahedra.
void cell_reference_points(const Mesh& mesh, const NodeCoords& x, std::vector<double>& rx, std::vector<double>& ry,
                           std::vector<double>& rz) {
  const auto n = static_cast<std::size_t>(mesh.num_cells());
  rx.assign(n, 0.0);
  ry.assign(n, 0.0);
  rz.assign(n, 0.0);
  for (Index c = 0; c < mesh.num_cells(); ++c) {
    const auto cn = mesh.cell_nodes(c);
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (const Index v : cn) {
      const auto i = static_cast<std::size_t>(v);
      sx += x.x[i];
      sy += x.y[i];
      sz += x.z[i];
    }
    const double w = 1.0 / static_cast<double>(cn.size());
    const auto i = static_cast<std::size_t>(c);
    rx[i] = sx * w;
    ry[i] = sy * w;
    rz[i] = sz * w;
  }
}

}  // namespace

void compute_face_geometry(const Mesh& mesh, const NodeCoords& x, FaceGeometry& out) {
  require_faces(mesh, x);
  const auto n = static_cast<std::size_t>(mesh.num_faces());
  out.sx.resize(n);
  out.sy.resize(n);
  out.sz.resize(n);
  out.area.resize(n);
  out.cx.resize(n);
  out.cy.resize(n);
  out.cz.resize(n);
  const auto& tri = mesh.triangles();
  const auto& toff = mesh.face_triangle_offsets();
  for (std::size_t f = 0; f < n; ++f) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    double wsum = 0.0;
    for (auto t = static_cast<std::size_t>(toff[f]); t < static_cast<std::size_t>(toff[f + 1]); ++t) {
      const Eigen::Vector3d a = x[tri[t][0]], b = x[tri[t][1]], c = x[tri[t][2]];
      const Eigen::Vector3d st = triangle_area_vector(a, b, c);
      const double w = st.norm();
      s += st;
      m += w * (a + b + c);
      wsum += w;
    }
    Eigen::Vector3d centroid;
    if (wsum > 0.0) {
      centroid = m / (3.0 * wsum);
    } else {  // degenerate face: the node mean
      centroid.setZero();
      const auto fn = mesh.face_nodes(static_cast<Index>(f));
      for (const Index v : fn) centroid += x[v];
      centroid /= static_cast<double>(fn.size());
    }
    out.sx[f] = s.x();
    out.sy[f] = s.y();
    out.sz[f] = s.z();
    out.area[f] = s.norm();
    out.cx[f] = centroid.x();
    out.cy[f] = centroid.y();
    out.cz[f] = centroid.z();
  }
}

FaceGeometry face_geometry(const Mesh& mesh, const NodeCoords& x) {
  FaceGeometry g;
  compute_face_geometry(mesh, x, g);
  return g;
}

void compute_cell_geometry(const Mesh& mesh, const NodeCoords& x, CellGeometry& out) {
  require_faces(mesh, x);
  const auto n = static_cast<std::size_t>(mesh.num_cells());
  std::vector<double> rx, ry, rz;
  cell_reference_points(mesh, x, rx, ry, rz);
  // Accumulate 6 V and 24 V (centroid - r) over the tetrahedra (r, a, b, c).
  std::vector<double> v6(n, 0.0), mx(n, 0.0), my(n, 0.0), mz(n, 0.0);
  const auto& tri = mesh.triangles();
  const auto& toff = mesh.face_triangle_offsets();
  const auto add = [&](std::size_t c, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& d,
                       double sign) {
    const Eigen::Vector3d r(rx[c], ry[c], rz[c]);
    const Eigen::Vector3d pa = a - r, pb = b - r, pc = d - r;
    const double v = sign * pa.dot(pb.cross(pc));
    const Eigen::Vector3d m = v * (pa + pb + pc);
    v6[c] += v;
    mx[c] += m.x();
    my[c] += m.y();
    mz[c] += m.z();
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const auto o = static_cast<std::size_t>(mesh.owner(f));
    const Index nb = mesh.neighbour(f);
    for (auto t = static_cast<std::size_t>(toff[static_cast<std::size_t>(f)]);
         t < static_cast<std::size_t>(toff[static_cast<std::size_t>(f) + 1]); ++t) {
      const Eigen::Vector3d a = x[tri[t][0]], b = x[tri[t][1]], c = x[tri[t][2]];
      add(o, a, b, c, 1.0);
      if (nb != no_cell) add(static_cast<std::size_t>(nb), a, b, c, -1.0);
    }
  }
  out.volume.resize(n);
  out.cx.resize(n);
  out.cy.resize(n);
  out.cz.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    out.volume[c] = v6[c] / 6.0;
    // centroid of tetrahedron (r, a, b, c) is r + (pa + pb + pc) / 4
    const double w = v6[c] != 0.0 ? 1.0 / (4.0 * v6[c]) : 0.0;
    out.cx[c] = rx[c] + mx[c] * w;
    out.cy[c] = ry[c] + my[c] * w;
    out.cz[c] = rz[c] + mz[c] * w;
  }
}

CellGeometry cell_geometry(const Mesh& mesh, const NodeCoords& x) {
  CellGeometry g;
  compute_cell_geometry(mesh, x, g);
  return g;
}

Eigen::Vector3d face_area_vector(const Mesh& mesh, const NodeCoords& x, Index f) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const Triangle& t : mesh.face_triangles(f)) s += triangle_area_vector(x[t[0]], x[t[1]], x[t[2]]);
  return s;
}

Eigen::Vector3d polygon_area_vector(std::span<const Index> face, const NodeCoords& x) {
  std::array<Triangle, 2> tri{};
  const int nt = triangulate_face(face, tri);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int k = 0; k < nt; ++k) {
    const Triangle& t = tri[static_cast<std::size_t>(k)];
    s += triangle_area_vector(x[t[0]], x[t[1]], x[t[2]]);
  }
  return s;
}

std::vector<double> own_face_tetrahedra(const Mesh& mesh, const NodeCoords& x, Index c) {
  const CellShape& shape = cell_shape(mesh.cell_type(c));
  const auto cn = mesh.cell_nodes(c);
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (const Index v : cn) r += x[v];
  r /= static_cast<double>(cn.size());
  std::vector<double> v6;
  for (std::size_t lf = 0; lf < shape.num_faces; ++lf) {
    const LocalFace& local = shape.faces[lf];
    std::array<Index, 4> fn{};
    for (std::size_t k = 0; k < local.size; ++k) fn[k] = cn[local.nodes[k]];
    std::array<Triangle, 2> tri{};
    const int nt = triangulate_face(std::span<const Index>(fn.data(), local.size), tri);
    for (int k = 0; k < nt; ++k) {
      const Triangle& t = tri[static_cast<std::size_t>(k)];
      v6.push_back((x[t[0]] - r).dot((x[t[1]] - r).cross(x[t[2]] - r)));
    }
  }
  return v6;
}

double cell_volume_from_own_faces(const Mesh& mesh, const NodeCoords& x, Index c) {
  double v6 = 0.0;
  for (const double t : own_face_tetrahedra(mesh, x, c)) v6 += t;
  return v6 / 6.0;
}

}  // namespace evtol::mgfv
