#include "rigid/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>

namespace evtol::rigid {

SurfaceError::SurfaceError(Kind kind, const std::string& what, std::vector<int> vertices, std::vector<int> triangles)
    : std::invalid_argument("rigid surface: " + what),
      kind_(kind),
      vertices_(std::move(vertices)),
      triangles_(std::move(triangles)) {}

namespace {

using Kind = SurfaceError::Kind;

// One traversal of an edge by a triangle, keyed by the undirected edge (lo < hi).
struct EdgeUse {
  int lo;
  int hi;
  int triangle;
  bool forward;  // traversed lo -> hi
};

void check_indices_and_coordinates(const Surface& s) {
  if (s.triangles.rows() < 4 || s.vertices.rows() < 4) {
    std::ostringstream out;
    out << "degenerate input: a closed surface needs at least 4 vertices and 4 triangles, got " << s.vertices.rows()
        << " vertices and " << s.triangles.rows() << " triangles";
    throw SurfaceError(Kind::degenerate, out.str(), {}, {});
  }
  const int n = static_cast<int>(s.vertices.rows());
  // All vertices, used or not: the bounding box (the scale of the tolerances) includes them.
  for (int v = 0; v < n; ++v) {
    if (!s.vertices.row(v).allFinite()) {
      std::ostringstream out;
      out << "degenerate input: vertex " << v << " has a non-finite coordinate";
      throw SurfaceError(Kind::degenerate, out.str(), {v}, {});
    }
  }
  for (int t = 0; t < s.triangles.rows(); ++t) {
    const int a = s.triangles(t, 0), b = s.triangles(t, 1), c = s.triangles(t, 2);
    for (int v : {a, b, c}) {
      if (v < 0 || v >= n) {
        std::ostringstream out;
        out << "degenerate input: triangle " << t << " has vertex index " << v << " outside [0, " << n << ")";
        throw SurfaceError(Kind::degenerate, out.str(), {a, b, c}, {t});
      }
    }
    if (a == b || b == c || c == a) {
      std::ostringstream out;
      out << "degenerate input: triangle " << t << " repeats a vertex (" << a << ", " << b << ", " << c << ")";
      throw SurfaceError(Kind::degenerate, out.str(), {a, b, c}, {t});
    }
  }
}

void check_edges(const Surface& s) {
  std::vector<EdgeUse> uses;
  uses.reserve(static_cast<std::size_t>(3 * s.triangles.rows()));
  for (int t = 0; t < s.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int from = s.triangles(t, k), to = s.triangles(t, (k + 1) % 3);
      uses.push_back({std::min(from, to), std::max(from, to), t, from < to});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
  });
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const EdgeUse& e = uses[i];
    const std::vector<int> edge{e.lo, e.hi};
    if (j - i == 1) {
      std::ostringstream out;
      out << "open surface: edge (" << e.lo << ", " << e.hi << ") is used by triangle " << e.triangle << " only";
      throw SurfaceError(Kind::open_edge, out.str(), edge, {e.triangle});
    }
    if (j - i > 2) {
      std::ostringstream out;
      std::vector<int> tris;
      out << "non-manifold edge (" << e.lo << ", " << e.hi << ") is shared by " << (j - i) << " triangles:";
      for (std::size_t k = i; k < j; ++k) {
        out << " " << uses[k].triangle;
        tris.push_back(uses[k].triangle);
      }
      throw SurfaceError(Kind::non_manifold_edge, out.str(), edge, tris);
    }
    const EdgeUse& f = uses[i + 1];
    if (e.forward == f.forward) {
      const int from = e.forward ? e.lo : e.hi, to = e.forward ? e.hi : e.lo;
      std::ostringstream out;
      out << "inconsistently oriented surface: edge " << from << " -> " << to
          << " is traversed in the same direction by triangles " << e.triangle << " and " << f.triangle
          << " (one of them is flipped)";
      throw SurfaceError(Kind::inconsistent_orientation, out.str(), {from, to}, {e.triangle, f.triangle});
    }
    i = j;
  }
}

void check_areas(const Surface& s) {
  const Eigen::Vector3d lo = s.vertices.colwise().minCoeff();
  const Eigen::Vector3d hi = s.vertices.colwise().maxCoeff();
  const double diagonal2 = (hi - lo).squaredNorm();
  // Relative to the bounding box: a triangle this small is below the coordinates' resolution.
  const double min_area = 1e-14 * diagonal2;
  for (int t = 0; t < s.triangles.rows(); ++t) {
    const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0));
    const Eigen::Vector3d b = s.vertices.row(s.triangles(t, 1));
    const Eigen::Vector3d c = s.vertices.row(s.triangles(t, 2));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > min_area)) {
      std::ostringstream out;
      out << "degenerate input: triangle " << t << " (" << s.triangles(t, 0) << ", " << s.triangles(t, 1) << ", "
          << s.triangles(t, 2) << ") has zero area (" << area << " m^2)";
      throw SurfaceError(Kind::degenerate, out.str(), {s.triangles(t, 0), s.triangles(t, 1), s.triangles(t, 2)}, {t});
    }
  }
}

// Signed enclosed volume, sum of the tetrahedra (ref, a, b, c) with ref a vertex of the
// surface (any point gives the same sum for a closed surface; a near one keeps round-off low).
double signed_volume(const Surface& s) {
  const Eigen::Vector3d ref = s.vertices.row(s.triangles(0, 0));
  double six_v = 0.0;
  for (int t = 0; t < s.triangles.rows(); ++t) {
    const Eigen::Vector3d a = Eigen::Vector3d(s.vertices.row(s.triangles(t, 0))) - ref;
    const Eigen::Vector3d b = Eigen::Vector3d(s.vertices.row(s.triangles(t, 1))) - ref;
    const Eigen::Vector3d c = Eigen::Vector3d(s.vertices.row(s.triangles(t, 2))) - ref;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace

double check_closed_surface(const Surface& surface) {
  check_indices_and_coordinates(surface);
  check_edges(surface);
  check_areas(surface);
  const double volume = signed_volume(surface);
  const Eigen::Vector3d lo = surface.vertices.colwise().minCoeff();
  const Eigen::Vector3d hi = surface.vertices.colwise().maxCoeff();
  const double diagonal = (hi - lo).norm();
  if (std::abs(volume) <= 1e-12 * diagonal * diagonal * diagonal) {
    std::ostringstream out;
    out << "degenerate input: the closed surface encloses no volume (" << volume << " m^3)";
    throw SurfaceError(Kind::degenerate, out.str(), {}, {});
  }
  if (volume < 0.0) {
    std::ostringstream out;
    out << "surface is oriented inward: its enclosed volume is negative (" << volume
        << " m^3); reverse the vertex order of every triangle (evtol::rigid::flipped)";
    throw SurfaceError(Kind::inward, out.str(), {}, {});
  }
  return volume;
}

}  // namespace evtol::rigid
