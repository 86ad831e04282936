#include "mgfv/star_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include "common/checks.hpp"

namespace evtol::mgfv {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// |A^T A - I| above this: not orthonormal. Loose enough for axes typed with 16 digits or
// built by rotations, tight enough that the surface maps stay on the shapes to ~1e-9.
constexpr double orthonormal_tolerance = 1e-9;
// Two unit axes are parallel when |a . b| >= 1 - this (an angle below ~4e-5 rad).
constexpr double parallel_tolerance = 1e-9;
// An inner node must be inside the outer shape by more than this fraction of the ray's
// length: a node on the outer surface would give cells of zero volume.
constexpr double inside_margin = 1e-9;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

std::string vec(const Vector3d& v) { return fmt::format("({:.9g}, {:.9g}, {:.9g})", v.x(), v.y(), v.z()); }

std::string_view kind_name(StarKind kind) {
  switch (kind) {
    case StarKind::box: return "box";
    case StarKind::sphere: return "sphere";
    case StarKind::cylinder: return "cylinder";
  }
  return "?";
}

bool has_edges(StarKind kind) { return kind != StarKind::sphere; }

void validate_shape(const StarShape& s, std::string_view context) {
  if (!s.centre.allFinite()) fail(fmt::format("{}: the {}'s centre {} is not finite", context, kind_name(s.kind), vec(s.centre)));
  const double defect = (s.axes.transpose() * s.axes - Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(defect <= orthonormal_tolerance)) {
    fail(fmt::format("{}: the {}'s axes are not orthonormal (|A^T A - I| = {:.3g})", context, kind_name(s.kind), defect));
  }
  switch (s.kind) {
    case StarKind::box:
      for (int a = 0; a < 3; ++a) evtol::require_positive(s.half_extents[a], fmt::format("{}: the box's half extent {}", context, a));
      break;
    case StarKind::sphere: evtol::require_positive(s.radius, fmt::format("{}: the {}", context, "sphere's radius")); break;
    case StarKind::cylinder:
      evtol::require_positive(s.radius, fmt::format("{}: the {}", context, "cylinder's radius"));
      evtol::require_positive(s.half_height, fmt::format("{}: the {}", context, "cylinder's half height"));
      break;
  }
}

void validate_grid(const StarGrid& g, std::string_view context) {
  for (int a = 0; a < 3; ++a) {
    if (g.cells[static_cast<std::size_t>(a)] < 1) {
      fail(fmt::format("{}: at least one cell along each axis, got {} along axis {}", context,
                       g.cells[static_cast<std::size_t>(a)], a));
    }
  }
  if (g.layers < 1) fail(fmt::format("{}: at least one layer, got {}", context, g.layers));
  evtol::require_positive(g.growth, fmt::format("{}: the {}", context, "layer growth ratio"));
}

void validate_tag(std::string_view name, std::string_view context) {
  if (name.empty()) fail(fmt::format("{}: a tag name is empty", context));
}

// ---- surface maps ----------------------------------------------------------------------

// The cube surface point p (local, max |p_i| = 1) on the shape, in the shape's local frame.
Vector3d local_surface_point(const StarShape& s, const Vector3d& p) {
  switch (s.kind) {
    case StarKind::box: return p.cwiseProduct(s.half_extents);
    case StarKind::sphere: return s.radius * p.normalized();
    case StarKind::cylinder: {
      const Vector2d xy = p.head<2>();
      const double ring = xy.cwiseAbs().maxCoeff();
      const double n = xy.norm();
      // A cap when z dominates; on the rim (ring = |p_z| = 1) both branches give the same point.
      if (std::abs(p.z()) >= ring) {
        const Vector2d r = n > 0.0 ? Vector2d(xy * (s.radius * ring / n)) : Vector2d::Zero();
        return {r.x(), r.y(), std::copysign(s.half_height, p.z())};
      }
      const Vector2d r = xy * (s.radius / n);
      return {r.x(), r.y(), p.z() * s.half_height};
    }
  }
  return p;
}

Vector3d world_surface_point(const StarShape& s, const Vector3d& p) {
  return s.centre + s.axes * local_surface_point(s, p);
}

// Distance from `origin` (strictly inside the convex shape) to its surface along the unit
// direction d (world).
double ray_exit(const StarShape& s, const Vector3d& origin, const Vector3d& d) {
  const Vector3d q = s.axes.transpose() * (origin - s.centre);
  const Vector3d e = s.axes.transpose() * d;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // The slab |q_a + t e_a| <= h along one axis: where the ray leaves it.
  const auto slab = [](double qa, double ea, double h) { return ea == 0.0 ? inf : (std::copysign(h, ea) - qa) / ea; };
  // The ray leaving the circle |q + t e| = r (in the plane), e not necessarily unit.
  const auto circle = [](const Vector2d& q2, const Vector2d& e2, double r) {
    const double a = e2.squaredNorm();
    if (a == 0.0) return inf;
    const double b = q2.dot(e2);
    const double c = q2.squaredNorm() - r * r;  // < 0 inside
    return (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
  };
  switch (s.kind) {
    case StarKind::box:
      return std::min({slab(q.x(), e.x(), s.half_extents.x()), slab(q.y(), e.y(), s.half_extents.y()),
                       slab(q.z(), e.z(), s.half_extents.z())});
    case StarKind::sphere: {
      const double b = q.dot(e);
      return -b + std::sqrt(std::max(0.0, b * b - (q.squaredNorm() - s.radius * s.radius)));
    }
    case StarKind::cylinder:
      return std::min(slab(q.z(), e.z(), s.half_height), circle(q.head<2>(), e.head<2>(), s.radius));
  }
  return inf;
}

// The point's size relative to the shape seen from its centre: < 1 strictly inside.
double gauge(const StarShape& s, const Vector3d& x) {
  const Vector3d q = s.axes.transpose() * (x - s.centre);
  switch (s.kind) {
    case StarKind::box: return q.cwiseAbs().cwiseQuotient(s.half_extents).maxCoeff();
    case StarKind::sphere: return q.norm() / s.radius;
    case StarKind::cylinder: return std::max(q.head<2>().norm() / s.radius, std::abs(q.z()) / s.half_height);
  }
  return 0.0;
}

// ---- node spacing (see the header) --------------------------------------------------------

enum class Warp { none, sphere, cylinder };

Warp warp_of(StarKind kind) {
  switch (kind) {
    case StarKind::box: return Warp::none;
    case StarKind::sphere: return Warp::sphere;
    case StarKind::cylinder: return Warp::cylinder;
  }
  return Warp::none;
}

// Equal angles: u -> tan(pi/4 u); +-1 kept exactly (tan(pi/4) is not 1 in floating point), so
// the cube faces, edges and corners stay where they are.
double equal_angle(double u) { return std::abs(u) >= 1.0 ? u : std::tan(0.25 * std::numbers::pi * u); }

// The warp of the cube surface point p, in the frame whose shape gives the warp (a cylinder's
// axis is its z).
Vector3d warp(Warp w, const Vector3d& p) {
  switch (w) {
    case Warp::none: return p;
    case Warp::sphere: return {equal_angle(p.x()), equal_angle(p.y()), equal_angle(p.z())};
    case Warp::cylinder: {
      if (std::abs(p.z()) < 1.0) return {equal_angle(p.x()), equal_angle(p.y()), p.z()};
      // A cap: keep the square ring s = max(|x|, |y|), equal angles along it. On the rim
      // (s = 1) this is the sides' warp; on the ring's diagonals (|x| = |y|) it is the identity.
      const double ring = std::max(std::abs(p.x()), std::abs(p.y()));
      if (ring == 0.0) return p;
      Vector3d q = p;
      const int minor = std::abs(p.x()) >= std::abs(p.y()) ? 1 : 0;
      q[minor] = ring * equal_angle(p[minor] / ring);
      return q;
    }
  }
  return p;
}

// ---- the cube lattice ---------------------------------------------------------------------

// The lattice of cells[0] x cells[1] x cells[2] intervals on [-1, 1]^3, its surface points and
// the quadrilaterals of its surface.
class CubeLattice {
 public:
  struct Quad {
    int face = 0;                       // -x, +x, -y, +y, -z, +z
    std::array<Index, 4> surface{};     // surface point indices, counter-clockwise seen from outside
  };

  explicit CubeLattice(const std::array<Index, 3>& cells) : n_(cells) {
    surface_of_.assign(static_cast<std::size_t>(num_points()), -1);
    for (Index k = 0; k <= n_[2]; ++k) {
      for (Index j = 0; j <= n_[1]; ++j) {
        for (Index i = 0; i <= n_[0]; ++i) {
          if (i == 0 || i == n_[0] || j == 0 || j == n_[1] || k == 0 || k == n_[2]) {
            surface_of_[static_cast<std::size_t>(point(i, j, k))] = static_cast<Index>(surface_.size());
            surface_.push_back({i, j, k});
          }
        }
      }
    }
    for (int face = 0; face < 6; ++face) add_face_quads(face);
  }

  [[nodiscard]] Index cells(int axis) const { return n_[static_cast<std::size_t>(axis)]; }
  [[nodiscard]] Index num_points() const { return (n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1); }
  [[nodiscard]] Index point(Index i, Index j, Index k) const { return i + (n_[0] + 1) * (j + (n_[1] + 1) * k); }
  [[nodiscard]] Index point(const std::array<Index, 3>& ijk) const { return point(ijk[0], ijk[1], ijk[2]); }
  [[nodiscard]] Index num_surface() const { return static_cast<Index>(surface_.size()); }
  [[nodiscard]] const std::array<Index, 3>& surface_point(Index s) const { return surface_[static_cast<std::size_t>(s)]; }
  [[nodiscard]] const std::vector<Quad>& quads() const { return quads_; }

  // The coordinate of lattice line i along `axis`: (2 i - n) / n, exactly +-1 at the ends and
  // exactly antisymmetric.
  [[nodiscard]] double coordinate(int axis, Index i) const {
    const auto n = static_cast<double>(cells(axis));
    return (2.0 * static_cast<double>(i) - n) / n;
  }
  [[nodiscard]] Vector3d cube_point(const std::array<Index, 3>& ijk) const {
    return {coordinate(0, ijk[0]), coordinate(1, ijk[1]), coordinate(2, ijk[2])};
  }

 private:
  // The face's quads in its tangent axes (b, c) = (a + 1, a + 2) mod 3, e_b x e_c = e_a: the
  // cycle (u, v), (u+1, v), (u+1, v+1), (u, v+1) runs counter-clockwise seen from +e_a.
  void add_face_quads(int face) {
    const int a = face / 2, b = (a + 1) % 3, c = (a + 2) % 3;
    const bool plus = face % 2 == 1;
    for (Index v = 0; v < cells(c); ++v) {
      for (Index u = 0; u < cells(b); ++u) {
        std::array<Index, 4> q{};
        const std::array<std::array<Index, 2>, 4> uv = {{{u, v}, {u + 1, v}, {u + 1, v + 1}, {u, v + 1}}};
        for (std::size_t m = 0; m < 4; ++m) {
          std::array<Index, 3> ijk{};
          ijk[static_cast<std::size_t>(a)] = plus ? cells(a) : 0;
          ijk[static_cast<std::size_t>(b)] = uv[m][0];
          ijk[static_cast<std::size_t>(c)] = uv[m][1];
          q[m] = surface_of_[static_cast<std::size_t>(point(ijk))];
        }
        if (!plus) std::swap(q[1], q[3]);  // seen from -e_a: the other way round
        quads_.push_back({face, q});
      }
    }
  }

  std::array<Index, 3> n_;
  std::vector<Index> surface_of_;                // lattice point -> surface index, -1 inside
  std::vector<std::array<Index, 3>> surface_;    // surface index -> lattice point
  std::vector<Quad> quads_;
};

// ---- layers ---------------------------------------------------------------------------------

// The fraction of the segment at layer surface l of L: thicknesses in ratio `growth`. expm1
// keeps it accurate for a growth close to 1.
double layer_fraction(Index l, Index layers, double growth) {
  if (l <= 0) return 0.0;
  if (l >= layers) return 1.0;
  if (growth == 1.0) return static_cast<double>(l) / static_cast<double>(layers);
  const double lg = std::log(growth);
  return std::expm1(static_cast<double>(l) * lg) / std::expm1(static_cast<double>(layers) * lg);
}

// Adds a hexahedron given with (0,1,2,3) counter-clockwise seen from (4,5,6,7) in the grid's
// local frame; in a left-handed frame that order has negative volume, so it is reflected.
void add_hexa(Mesh& mesh, const std::array<Index, 8>& h, bool reflect) {
  if (!reflect) {
    mesh.add_cell(CellType::hexa, h);
    return;
  }
  const std::array<Index, 8> r = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
  mesh.add_cell(CellType::hexa, r);
}

// The layer surfaces between the inner points and the outer points (per cube surface point):
// nodes of surface l are node_of(l, s); surfaces first..L are added here. Adds the hexahedra
// of all the layers.
template <class NodeOf>
void add_layers(Mesh& mesh, const CubeLattice& lattice, const std::vector<Vector3d>& inner,
                const std::vector<Vector3d>& outer, const StarGrid& grid, Index first, bool reflect,
                const NodeOf& node_of) {
  for (Index l = first; l <= grid.layers; ++l) {
    const double t = layer_fraction(l, grid.layers, grid.growth);
    for (Index s = 0; s < lattice.num_surface(); ++s) {
      const auto i = static_cast<std::size_t>(s);
      // The end surfaces exactly on the shapes.
      const Vector3d x = l == 0 ? inner[i] : l == grid.layers ? outer[i] : Vector3d((1.0 - t) * inner[i] + t * outer[i]);
      mesh.add_node(x);  // node_of(l, s), by the numbering the callers use
    }
  }
  for (Index l = 0; l < grid.layers; ++l) {
    for (const auto& q : lattice.quads()) {
      const auto& f = q.surface;
      add_hexa(mesh,
               {node_of(l, f[0]), node_of(l, f[1]), node_of(l, f[2]), node_of(l, f[3]), node_of(l + 1, f[0]),
                node_of(l + 1, f[1]), node_of(l + 1, f[2]), node_of(l + 1, f[3])},
               reflect);
    }
  }
}

template <class NodeOf>
void tag_layer_surface(Mesh& mesh, const CubeLattice& lattice, Index l, const NodeOf& node_of,
                       const std::array<Index, 6>& tag_of_face) {
  for (const auto& q : lattice.quads()) {
    const auto& f = q.surface;
    mesh.tag_boundary_face({node_of(l, f[0]), node_of(l, f[1]), node_of(l, f[2]), node_of(l, f[3])},
                           tag_of_face[static_cast<std::size_t>(q.face)]);
  }
}

// ---- star_ball ------------------------------------------------------------------------------

// The core block's half extents: the shape's inscribed box (in its local frame) shrunk by half
// its smallest half extent on every side. For a cube or a sphere that is half the inscribed
// box; for an elongated shape the gap to the surface stays about the same all round, where
// halving the box would leave a long gap at the ends and shear the layers along the long axis.
Vector3d core_half_extents(const StarShape& s) {
  Vector3d inscribed = Vector3d::Zero();
  switch (s.kind) {
    case StarKind::box: inscribed = s.half_extents; break;
    case StarKind::sphere: inscribed = Vector3d::Constant(s.radius / std::sqrt(3.0)); break;
    case StarKind::cylinder: {
      const double r = s.radius / std::sqrt(2.0);
      inscribed = {r, r, s.half_height};
      break;
    }
  }
  return inscribed.array() - 0.5 * inscribed.minCoeff();
}

// ---- star_shell: the grid frame -------------------------------------------------------------

// One side of the shell: either mapped from the grid's cube point (a box or a cylinder
// expressed in the grid frame; a cylinder seen along grid axis `axis`), or a sphere sampled
// along the rays from the grid origin.
struct ShellSide {
  StarShape shape;
  bool direct = true;
  int axis = 2;  // direct cylinder: the grid axis that is the cylinder's
};

// Grid point p in the frame of a cylinder along grid axis a: (p_{a+1}, p_{a+2}, p_a), the
// cyclic shift that keeps the frame right-handed.
Vector3d shifted(const Vector3d& p, int a) { return {p[(a + 1) % 3], p[(a + 2) % 3], p[a]}; }
Matrix3d shifted_axes(const Matrix3d& g, int a) {
  Matrix3d m;
  m << g.col((a + 1) % 3), g.col((a + 2) % 3), g.col(a);
  return m;
}

// The grid axis parallel to the unit vector d, if any.
std::optional<int> parallel_axis(const Matrix3d& g, const Vector3d& d) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(g.col(a).dot(d)) >= 1.0 - parallel_tolerance) return a;
  }
  return std::nullopt;
}

std::string frame_mismatch(std::string_view detail) {
  return fmt::format("star_shell: the inner and the outer shape both have edges, so their frames must be the same: {}",
                     detail);
}

// A box in grid frame g: its axes must be g's in some order (signs free: a box is symmetric).
ShellSide box_in_frame(const StarShape& box, const Matrix3d& g) {
  ShellSide side{box, true, 2};
  side.shape.axes = g;
  for (int j = 0; j < 3; ++j) {
    const auto i = parallel_axis(box.axes, g.col(j));
    if (!i) fail(frame_mismatch(fmt::format("the grid axis {} is parallel to none of the box's axes", vec(g.col(j)))));
    side.shape.half_extents[j] = box.half_extents[*i];
  }
  return side;
}

// A cylinder in grid frame g: its axis must be one of g's (its rotation about the axis and its
// direction are free: a cylinder is symmetric).
ShellSide cylinder_in_frame(const StarShape& cylinder, const Matrix3d& g, std::string_view frame_owner) {
  const Vector3d axis = cylinder.axes.col(2);
  const auto a = parallel_axis(g, axis);
  if (!a) {
    fail(frame_mismatch(fmt::format("the cylinder's axis {} is parallel to none of the {}'s axes", vec(axis), frame_owner)));
  }
  ShellSide side{cylinder, true, *a};
  side.shape.axes = shifted_axes(g, *a);
  return side;
}

struct ShellPlan {
  Matrix3d axes;           // the grid frame
  Vector3d origin;         // the rays' origin: the centre of the shape that gives the frame
  Warp warp = Warp::none;  // by the shape that gives the frame
  const StarShape* frame_shape = nullptr;
  ShellSide inner, outer;
};

ShellPlan plan_shell(const StarShape& inner, const StarShape& outer) {
  ShellPlan plan;
  const auto ray_side = [](const StarShape& s) { return ShellSide{s, false, 2}; };
  const auto own_side = [](const StarShape& s) { return ShellSide{s, true, 2}; };
  if (!has_edges(inner.kind) || !has_edges(outer.kind)) {
    // At most one shape with edges: it gives the frame (two spheres: the outer).
    const bool inner_frames = has_edges(inner.kind);
    plan.frame_shape = inner_frames ? &inner : &outer;
    plan.inner = inner_frames ? own_side(inner) : ray_side(inner);
    plan.outer = inner_frames ? ray_side(outer) : own_side(outer);
    plan.axes = plan.frame_shape->axes;
  } else if (inner.kind == StarKind::box && outer.kind == StarKind::box) {
    plan.frame_shape = &outer;
    plan.axes = outer.axes;
    plan.inner = box_in_frame(inner, plan.axes);
    plan.outer = own_side(outer);
  } else if (inner.kind == StarKind::cylinder && outer.kind == StarKind::cylinder) {
    plan.frame_shape = &outer;
    plan.axes = outer.axes;
    plan.inner = cylinder_in_frame(inner, plan.axes, "outer cylinder");
    // Only the outer's axis is a meaningful axis of its frame (its local x, y are arbitrary).
    if (plan.inner.axis != 2) {
      fail(frame_mismatch(fmt::format("the cylinders' axes {} and {} are not parallel", vec(inner.axes.col(2)),
                                      vec(outer.axes.col(2)))));
    }
    plan.outer = own_side(outer);
  } else {
    // A box and a cylinder: the box's frame (all three of its axes matter), the cylinder seen
    // along the box axis it is parallel to.
    const bool inner_is_box = inner.kind == StarKind::box;
    plan.frame_shape = inner_is_box ? &inner : &outer;
    plan.axes = plan.frame_shape->axes;
    plan.inner = inner_is_box ? own_side(inner) : cylinder_in_frame(inner, plan.axes, "box");
    plan.outer = inner_is_box ? cylinder_in_frame(outer, plan.axes, "box") : own_side(outer);
  }
  plan.origin = plan.frame_shape->centre;
  plan.warp = warp_of(plan.frame_shape->kind);
  return plan;
}

Vector3d direct_point(const ShellSide& side, const Vector3d& warped) {
  return world_surface_point(side.shape, side.shape.kind == StarKind::cylinder ? shifted(warped, side.axis) : warped);
}

}  // namespace

// ---- public ---------------------------------------------------------------------------------

StarShape star_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents) {
  StarShape s;
  s.kind = StarKind::box;
  s.centre = centre;
  s.half_extents = half_extents;
  validate_shape(s, "star_box");
  return s;
}

StarShape star_sphere(const Eigen::Vector3d& centre, double radius) {
  StarShape s;
  s.kind = StarKind::sphere;
  s.centre = centre;
  s.radius = radius;
  validate_shape(s, "star_sphere");
  return s;
}

StarShape star_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double half_height) {
  const double length = axis.norm();
  if (!(length > 0.0) || !std::isfinite(length)) fail(fmt::format("star_cylinder: the axis {} has no direction", vec(axis)));
  const Vector3d z = axis / length;
  // Local x from the world axis least aligned with z, so that it is far from parallel.
  Eigen::Index least = 0;
  z.cwiseAbs().minCoeff(&least);
  const Vector3d x = (Vector3d::Unit(least) - z[least] * z).normalized();
  StarShape s;
  s.kind = StarKind::cylinder;
  s.centre = centre;
  s.axes << x, z.cross(x), z;
  s.radius = radius;
  s.half_height = half_height;
  validate_shape(s, "star_cylinder");
  return s;
}

Eigen::Vector3d star_surface_point(const StarShape& shape, const Eigen::Vector3d& cube_point) {
  validate_shape(shape, "star_surface_point");
  const double m = cube_point.cwiseAbs().maxCoeff();
  if (!(std::abs(m - 1.0) <= 1e-12)) {
    fail(fmt::format("star_surface_point: {} is not on the unit cube's surface (max |p_i| = {})", vec(cube_point), m));
  }
  return world_surface_point(shape, cube_point);
}

double star_radius_along(const StarShape& shape, const Eigen::Vector3d& unit_direction) {
  validate_shape(shape, "star_radius_along");
  const double n = unit_direction.norm();
  if (!(n > 0.0) || !std::isfinite(n)) fail(fmt::format("star_radius_along: the direction {} is zero", vec(unit_direction)));
  return ray_exit(shape, shape.centre, unit_direction / n);
}

Mesh star_ball(const StarShape& shape, const StarGrid& grid, std::string_view surface_tag) {
  constexpr std::string_view context = "star_ball";
  validate_shape(shape, context);
  validate_grid(grid, context);
  validate_tag(surface_tag, context);
  const CubeLattice lattice(grid.cells);
  const bool reflect = shape.axes.determinant() < 0.0;
  const Warp w = grid.equal_angle_spacing ? warp_of(shape.kind) : Warp::none;
  const Vector3d core = core_half_extents(shape);

  Mesh mesh;
  // The core block: a tensor lattice, node (i, j, k) = lattice point (i, j, k).
  for (Index k = 0; k <= lattice.cells(2); ++k) {
    for (Index j = 0; j <= lattice.cells(1); ++j) {
      for (Index i = 0; i <= lattice.cells(0); ++i) {
        mesh.add_node(Vector3d(shape.centre + shape.axes * lattice.cube_point({i, j, k}).cwiseProduct(core)));
      }
    }
  }
  for (Index k = 0; k < lattice.cells(2); ++k) {
    for (Index j = 0; j < lattice.cells(1); ++j) {
      for (Index i = 0; i < lattice.cells(0); ++i) {
        const auto n = [&](Index a, Index b, Index c) { return lattice.point(i + a, j + b, k + c); };
        add_hexa(mesh, {n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0), n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)},
                 reflect);
      }
    }
  }

  // Layer surface 0 is the core's surface; 1..L are added.
  const Index core_nodes = lattice.num_points();
  const Index ns = lattice.num_surface();
  const auto node_of = [&](Index l, Index s) {
    return l == 0 ? lattice.point(lattice.surface_point(s)) : core_nodes + (l - 1) * ns + s;
  };
  std::vector<Vector3d> inner(static_cast<std::size_t>(ns)), outer(static_cast<std::size_t>(ns));
  for (Index s = 0; s < ns; ++s) {
    const Vector3d p = lattice.cube_point(lattice.surface_point(s));
    inner[static_cast<std::size_t>(s)] = shape.centre + shape.axes * p.cwiseProduct(core);
    outer[static_cast<std::size_t>(s)] = world_surface_point(shape, warp(w, p));
  }
  add_layers(mesh, lattice, inner, outer, grid, 1, reflect, node_of);

  const Index tag = mesh.add_tag(surface_tag);
  tag_layer_surface(mesh, lattice, grid.layers, node_of, {tag, tag, tag, tag, tag, tag});
  mesh.build_faces();
  return mesh;
}

Mesh star_shell(const StarShape& inner, const StarShape& outer, const StarGrid& grid, std::string_view inner_tag,
                const std::array<std::string, 6>& outer_tags) {
  constexpr std::string_view context = "star_shell";
  validate_shape(inner, "star_shell (inner shape)");
  validate_shape(outer, "star_shell (outer shape)");
  validate_grid(grid, context);
  validate_tag(inner_tag, context);
  for (const auto& t : outer_tags) validate_tag(t, context);

  ShellPlan plan = plan_shell(inner, outer);
  if (!grid.equal_angle_spacing) plan.warp = Warp::none;
  for (const ShellSide* side : {&plan.inner, &plan.outer}) {
    if (!side->direct && !(gauge(side->shape, plan.origin) < 1.0 - inside_margin)) {
      fail(fmt::format("star_shell: the rays start at the {} {}'s centre {}, which is not strictly inside the {} {}",
                       plan.frame_shape == &inner ? "inner" : "outer", kind_name(plan.frame_shape->kind), vec(plan.origin),
                       side == &plan.inner ? "inner" : "outer", kind_name(side->shape.kind)));
    }
  }

  const CubeLattice lattice(grid.cells);
  const Index ns = lattice.num_surface();
  std::vector<Vector3d> in(static_cast<std::size_t>(ns)), out(static_cast<std::size_t>(ns));
  for (Index s = 0; s < ns; ++s) {
    const Vector3d p = lattice.cube_point(lattice.surface_point(s));
    const Vector3d q = warp(plan.warp, p);
    const ShellSide& frame_side = plan.frame_shape == &inner ? plan.inner : plan.outer;
    const Vector3d d = (direct_point(frame_side, q) - plan.origin).normalized();
    const auto point_of = [&](const ShellSide& side) {
      return side.direct ? direct_point(side, q) : Vector3d(plan.origin + ray_exit(side.shape, plan.origin, d) * d);
    };
    const Vector3d xi = point_of(plan.inner);
    const Vector3d xo = point_of(plan.outer);
    // The inner node strictly inside the outer shape: along the ray from the outer's centre
    // through it (the outer shape is convex, so star-shaped about its centre).
    const Vector3d& co = plan.outer.shape.centre;
    const double di = (xi - co).norm();
    const Vector3d ray = di > 0.0 ? Vector3d((xi - co) / di) : Vector3d::UnitX();
    const double dout = ray_exit(plan.outer.shape, co, ray);
    if (!(di < (1.0 - inside_margin) * dout)) {
      fail(fmt::format("star_shell: the inner {} is not strictly inside the outer {}: its surface node {} (cube point "
                       "{}) is at distance {:.9g} from the outer's centre {} in direction {}, the outer surface at {:.9g}",
                       kind_name(inner.kind), kind_name(outer.kind), vec(xi), vec(p), di, vec(co), vec(ray), dout));
    }
    in[static_cast<std::size_t>(s)] = xi;
    out[static_cast<std::size_t>(s)] = xo;
  }

  Mesh mesh;
  const auto node_of = [&](Index l, Index s) { return l * ns + s; };
  add_layers(mesh, lattice, in, out, grid, 0, plan.axes.determinant() < 0.0, node_of);

  const Index itag = mesh.add_tag(inner_tag);
  tag_layer_surface(mesh, lattice, 0, node_of, {itag, itag, itag, itag, itag, itag});
  std::array<Index, 6> otags{};
  for (std::size_t f = 0; f < 6; ++f) otags[f] = mesh.add_tag(outer_tags[f]);
  tag_layer_surface(mesh, lattice, grid.layers, node_of, otags);
  mesh.build_faces();
  return mesh;
}

}  // namespace evtol::mgfv
