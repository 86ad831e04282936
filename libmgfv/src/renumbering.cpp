#include "mgfv/renumbering.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

#include <fmt/format.h>

#include "mgfv/log.hpp"

namespace evtol::mgfv {
namespace {

struct Graph {
  std::vector<Index> offsets, adjacent;
  [[nodiscard]] Index degree(Index v) const {
    return offsets[static_cast<std::size_t>(v) + 1] - offsets[static_cast<std::size_t>(v)];
  }
};

Graph cell_graph(const Mesh& mesh) {
  const auto n = static_cast<std::size_t>(mesh.num_cells());
  Graph g;
  g.offsets.assign(n + 1, 0);
  for (Index f = 0; f < mesh.num_interior_faces(); ++f) {
    ++g.offsets[static_cast<std::size_t>(mesh.owner(f)) + 1];
    ++g.offsets[static_cast<std::size_t>(mesh.neighbour(f)) + 1];
  }
  std::partial_sum(g.offsets.begin(), g.offsets.end(), g.offsets.begin());
  g.adjacent.resize(static_cast<std::size_t>(g.offsets.back()));
  std::vector<Index> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (Index f = 0; f < mesh.num_interior_faces(); ++f) {
    const auto o = static_cast<std::size_t>(mesh.owner(f));
    const auto nb = static_cast<std::size_t>(mesh.neighbour(f));
    g.adjacent[static_cast<std::size_t>(fill[o]++)] = mesh.neighbour(f);
    g.adjacent[static_cast<std::size_t>(fill[nb]++)] = mesh.owner(f);
  }
  return g;
}

// Breadth-first level structure from `root`, marking with `stamp`; returns the depth and the
// last level's vertices.
struct Levels {
  Index depth = 0;
  std::vector<Index> last;
};

Levels bfs_levels(const Graph& g, Index root, std::vector<Index>& mark, Index stamp) {
  Levels result;
  std::vector<Index> current{root}, next;
  mark[static_cast<std::size_t>(root)] = stamp;
  while (true) {
    next.clear();
    for (const Index v : current) {
      for (Index k = g.offsets[static_cast<std::size_t>(v)]; k < g.offsets[static_cast<std::size_t>(v) + 1]; ++k) {
        const Index w = g.adjacent[static_cast<std::size_t>(k)];
        if (mark[static_cast<std::size_t>(w)] != stamp) {
          mark[static_cast<std::size_t>(w)] = stamp;
          next.push_back(w);
        }
      }
    }
    if (next.empty()) break;
    ++result.depth;
    current.swap(next);
  }
  result.last = std::move(current);
  return result;
}

}  // namespace

Index cell_bandwidth(const Mesh& mesh) {
  if (!mesh.faces_built()) throw MeshError("cell bandwidth: the faces are not built (call Mesh::build_faces)");
  Index b = 0;
  for (Index f = 0; f < mesh.num_interior_faces(); ++f) b = std::max(b, std::abs(mesh.neighbour(f) - mesh.owner(f)));
  return b;
}

Index cell_bandwidth(const Mesh& mesh, std::span<const Index> new_to_old) {
  if (!mesh.faces_built()) throw MeshError("cell bandwidth: the faces are not built (call Mesh::build_faces)");
  std::vector<Index> old_to_new(new_to_old.size());
  for (std::size_t c = 0; c < new_to_old.size(); ++c) {
    old_to_new[static_cast<std::size_t>(new_to_old[c])] = static_cast<Index>(c);
  }
  Index b = 0;
  for (Index f = 0; f < mesh.num_interior_faces(); ++f) {
    b = std::max(b, std::abs(old_to_new[static_cast<std::size_t>(mesh.neighbour(f))] -
                             old_to_new[static_cast<std::size_t>(mesh.owner(f))]));
  }
  return b;
}

std::vector<Index> reverse_cuthill_mckee(const Mesh& mesh) {
  if (!mesh.faces_built()) throw MeshError("renumbering: the faces are not built (call Mesh::build_faces)");
  const Graph g = cell_graph(mesh);
  const Index n = mesh.num_cells();
  std::vector<Index> order;
  order.reserve(static_cast<std::size_t>(n));
  std::vector<char> placed(static_cast<std::size_t>(n), 0);
  std::vector<Index> mark(static_cast<std::size_t>(n), -1);
  Index stamp = 0;
  std::vector<Index> neighbours;

  for (Index seed = 0; seed < n; ++seed) {
    if (placed[static_cast<std::size_t>(seed)] != 0) continue;
    // Pseudo-peripheral start (George-Liu): restart from the lowest-degree vertex of the last
    // level while the eccentricity grows.
    Index root = seed;
    Levels levels = bfs_levels(g, root, mark, stamp++);
    while (true) {
      Index candidate = levels.last.front();
      for (const Index v : levels.last) {
        if (g.degree(v) < g.degree(candidate) || (g.degree(v) == g.degree(candidate) && v < candidate)) candidate = v;
      }
      Levels next = bfs_levels(g, candidate, mark, stamp++);
      if (next.depth <= levels.depth) break;
      root = candidate;
      levels = std::move(next);
    }
    // Cuthill-McKee from root.
    const std::size_t start = order.size();
    order.push_back(root);
    placed[static_cast<std::size_t>(root)] = 1;
    for (std::size_t head = start; head < order.size(); ++head) {
      const Index v = order[head];
      neighbours.clear();
      for (Index k = g.offsets[static_cast<std::size_t>(v)]; k < g.offsets[static_cast<std::size_t>(v) + 1]; ++k) {
        const Index w = g.adjacent[static_cast<std::size_t>(k)];
        if (placed[static_cast<std::size_t>(w)] == 0) {
          placed[static_cast<std::size_t>(w)] = 1;
          neighbours.push_back(w);
        }
      }
      std::sort(neighbours.begin(), neighbours.end(), [&](Index a, Index b) {
        return g.degree(a) != g.degree(b) ? g.degree(a) < g.degree(b) : a < b;
      });
      order.insert(order.end(), neighbours.begin(), neighbours.end());
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

CellRenumbering renumber_cells(Mesh& mesh) {
  if (!mesh.faces_built()) mesh.build_faces();
  CellRenumbering r;
  r.bandwidth_before = cell_bandwidth(mesh);
  std::vector<Index> order = reverse_cuthill_mckee(mesh);
  const Index candidate = cell_bandwidth(mesh, order);
  if (candidate < r.bandwidth_before) {
    mesh.permute_cells(order);
    r.new_to_old = std::move(order);
    r.bandwidth_after = cell_bandwidth(mesh);
    r.applied = true;
  } else {
    r.new_to_old.resize(static_cast<std::size_t>(mesh.num_cells()));
    std::iota(r.new_to_old.begin(), r.new_to_old.end(), Index{0});
    r.bandwidth_after = r.bandwidth_before;
  }
  r.old_to_new.resize(r.new_to_old.size());
  for (std::size_t c = 0; c < r.new_to_old.size(); ++c) {
    r.old_to_new[static_cast<std::size_t>(r.new_to_old[c])] = static_cast<Index>(c);
  }
  logger().info("cell renumbering (reverse Cuthill-McKee): bandwidth {} -> {}{}", r.bandwidth_before,
                r.bandwidth_after, r.applied ? "" : fmt::format(" (kept the current order; RCM gave {})", candidate));
  return r;
}

}  // namespace evtol::mgfv
