#include "rigid/surface_shapes.hpp"

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>
#include "common/checks.hpp"

namespace evtol::rigid {
namespace {

Surface from_lists(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles) {
  Surface s;
  s.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    s.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  }
  s.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) s.triangles(static_cast<Eigen::Index>(i), k) = triangles[i][k];
  }
  return s;
}

}  // namespace

Surface box(const Eigen::Vector3d& size) {
  for (int k = 0; k < 3; ++k) evtol::require_positive(size[k], "evtol::rigid::box: each edge length");
  // Vertex i = ix + 2 iy + 4 iz at (±a/2, ±b/2, ±c/2).
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {
    v.emplace_back(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                   ((i & 4) ? 0.5 : -0.5) * size.z());
  }
  // Faces as quads, counter-clockwise seen from outside: −z, +z, −y, +y, −x, +x.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<std::array<int, 3>> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return from_lists(v, t);
}

Surface icosphere(double radius, int subdivisions) {
  evtol::require_positive(radius, "evtol::rigid::icosphere: radius");
  if (subdivisions < 0 || subdivisions > 8) {
    std::ostringstream out;
    out << "evtol::rigid::icosphere: subdivisions must be in [0, 8], got " << subdivisions;
    throw std::invalid_argument(out.str());
  }
  const double phi = std::numbers::phi;
  // clang-format off
  std::vector<Eigen::Vector3d> v = {
      {-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
      {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : v) p = radius * p.normalized();
  std::vector<std::array<int, 3>> t = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // clang-format on
  // Orient each base face outward explicitly (the icosahedron is convex and centred), so the
  // result does not rest on the table above being typed in the right order.
  for (auto& f : t) {
    const Eigen::Vector3d n = (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]);
    if (n.dot(v[f[0]] + v[f[1]] + v[f[2]]) < 0.0) std::swap(f[1], f[2]);
  }
  for (int level = 0; level < subdivisions; ++level) {
    // Each edge's midpoint is created once (shared by its two triangles), projected outward.
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      v.push_back(radius * (v[a] + v[b]).normalized());
      const int index = static_cast<int>(v.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * t.size());
    for (const auto& f : t) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      // The four children keep the parent's orientation.
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    t = std::move(finer);
  }
  return from_lists(v, t);
}

Surface cylinder(double radius, double length, int segments) {
  evtol::require_positive(radius, "evtol::rigid::cylinder: radius");
  evtol::require_positive(length, "evtol::rigid::cylinder: length");
  if (segments < 3) {
    std::ostringstream out;
    out << "evtol::rigid::cylinder: segments must be at least 3, got " << segments;
    throw std::invalid_argument(out.str());
  }
  const int n = segments;
  const double h = 0.5 * length;
  // 0..n−1 bottom ring, n..2n−1 top ring, 2n bottom centre, 2n+1 top centre.
  std::vector<Eigen::Vector3d> v;
  for (int ring = 0; ring < 2; ++ring) {
    for (int i = 0; i < n; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / n;
      v.emplace_back(radius * std::cos(angle), radius * std::sin(angle), ring == 0 ? -h : h);
    }
  }
  v.emplace_back(0.0, 0.0, -h);
  v.emplace_back(0.0, 0.0, h);
  const int bottom = 2 * n, top = 2 * n + 1;
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.push_back({i, j, n + j});  // side, counter-clockwise seen from outside
    t.push_back({i, n + j, n + i});
    t.push_back({bottom, j, i});       // bottom cap, normal −z
    t.push_back({top, n + i, n + j});  // top cap, normal +z
  }
  return from_lists(v, t);
}

}  // namespace evtol::rigid
