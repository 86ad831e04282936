#include "flow_tree_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "mgfv/star_meshes.hpp"
#include "mgfv/topology.hpp"
#include "sliding/rigid_motion.hpp"

namespace evtol::app::flow {
namespace {

// Relative to a shape's size: two surfaces this close are the same surface.
constexpr double same_tolerance = 1e-9;

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

std::string point(const Eigen::Vector3d& x) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", x.x(), x.y(), x.z()); }

std::string join(const std::vector<std::string>& names) { return fmt::format("{}", fmt::join(names, ", ")); }

// What the reader learnt of a domain's mesh beyond the mesh itself: for a generated one its
// outer shape (the domain's own surface) and, for a shell, its inner shape (the hole).
struct DomainMesh {
  evtol::mgfv::Mesh mesh;
  std::string source;
  std::optional<evtol::mgfv::StarShape> outer, inner;
  std::string inner_tag;
};

double shape_size(const evtol::mgfv::StarShape& s) {
  switch (s.kind) {
    case evtol::mgfv::StarKind::box:
      return s.half_extents.maxCoeff();
    case evtol::mgfv::StarKind::sphere:
      return s.radius;
    case evtol::mgfv::StarKind::cylinder:
      return std::max(s.radius, s.half_height);
  }
  return 1.0;
}

std::string describe(const evtol::mgfv::StarShape& s) {
  switch (s.kind) {
    case evtol::mgfv::StarKind::box:
      return fmt::format("a box of half extents {} at {}", point(s.half_extents), point(s.centre));
    case evtol::mgfv::StarKind::sphere:
      return fmt::format("a sphere of radius {:.6g} at {}", s.radius, point(s.centre));
    case evtol::mgfv::StarKind::cylinder:
      return fmt::format("a cylinder of radius {:.6g} and half height {:.6g} along {} at {}", s.radius, s.half_height,
                         point(s.axes.col(2)), point(s.centre));
  }
  return "a shape";
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.normalized().cross(b.normalized()).norm() <= same_tolerance;
}

bool same_surface(const evtol::mgfv::StarShape& a, const evtol::mgfv::StarShape& b) {
  const double tol = same_tolerance * std::max(shape_size(a), shape_size(b));
  if (a.kind != b.kind || (a.centre - b.centre).norm() > tol) return false;
  switch (a.kind) {
    case evtol::mgfv::StarKind::box:
      return (a.half_extents - b.half_extents).cwiseAbs().maxCoeff() <= tol;
    case evtol::mgfv::StarKind::sphere:
      return std::abs(a.radius - b.radius) <= tol;
    case evtol::mgfv::StarKind::cylinder:
      return std::abs(a.radius - b.radius) <= tol && std::abs(a.half_height - b.half_height) <= tol &&
             parallel(a.axes.col(2), b.axes.col(2));
  }
  return false;
}

evtol::mgfv::StarShape read_shape(CaseFile& c, const std::string& file, const std::string& prefix) {
  const std::string kind = required_choice(c, file, prefix + ".kind");
  const Eigen::Vector3d centre = vec(c.vector3(prefix + ".centre"));
  try {
    if (kind == "box") return evtol::mgfv::star_box(centre, vec(c.vector3(prefix + ".half_extents")));
    if (kind == "sphere") return evtol::mgfv::star_sphere(centre, c.number(prefix + ".radius"));
    const Eigen::Vector3d axis = vec(c.vector3(prefix + ".axis"));
    if (!(axis.norm() > 0.0)) throw c.error_at(prefix + ".axis", "expected a nonzero axis");
    return evtol::mgfv::star_cylinder(centre, axis, c.number(prefix + ".radius"),
                               c.number(prefix + ".half_height"));
  } catch (const std::invalid_argument& e) {
    throw c.error_at(prefix, e.what());
  }
}

// The six outer tags of a shell: one name for all, or one per face of the grid frame's cube.
std::array<std::string, 6> read_outer_tags(CaseFile& c, const std::string& p) {
  const bool one = c.has(p + ".outer_tag"), each = c.has(p + ".outer_tags");
  if (one && each) throw c.error_at(p + ".outer_tags", "expected outer_tag or outer_tags, not both");
  if (!one && !each) {
    throw c.error_at(p, "missing key 'outer_tag' (one tag for the whole outer surface) or 'outer_tags' = { xmin = "
                        "\"..\", xmax = .., ymin, ymax, zmin, zmax } (one per face of the grid frame's cube)");
  }
  std::array<std::string, 6> tags;
  if (one) {
    tags.fill(c.text(p + ".outer_tag"));
    return tags;
  }
  const std::array<const char*, 6> faces{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  for (std::size_t i = 0; i < 6; ++i) tags[i] = c.text(p + ".outer_tags." + faces[i]);
  return tags;
}

DomainMesh read_domain_mesh(CaseFile& c, const std::string& file, const std::string& name) {
  const std::string p = "domain." + name + ".mesh";
  if (!c.has(p)) {
    throw c.error_at("domain." + name,
                     fmt::format("domain '{}' has no mesh: add [{}] with generator = \"star_ball\" or \"star_shell\", "
                                 "or file = \"...\"",
                                 name, p));
  }
  DomainMesh m;
  if (c.has(p + ".file")) {
    const std::filesystem::path path = c.folder() / c.text(p + ".file");
    m.mesh = read_mesh_file(c, p + ".file", path);
    m.source = path.string();
    return m;
  }
  m.source = required_choice(c, file, p + ".generator");
  evtol::mgfv::StarGrid g;
  const std::array<double, 3> n = c.vector3(p + ".cells");
  for (std::size_t i = 0; i < 3; ++i) {
    if (n[i] != std::floor(n[i])) {
      throw c.error_at(p + ".cells", fmt::format("expected whole numbers of cells; element {} is {:g}", i + 1, n[i]));
    }
    g.cells[i] = static_cast<evtol::mgfv::Index>(n[i]);
  }
  g.layers = integer_or(c, p + ".layers", static_cast<int>(g.layers));
  g.growth = c.number_or(p + ".growth", g.growth);
  g.equal_angle_spacing = c.boolean_or(p + ".equal_angle_spacing", g.equal_angle_spacing);
  const double surface = 2.0 * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0]);
  const double total = surface * static_cast<double>(g.layers) + (m.source == "star_ball" ? n[0] * n[1] * n[2] : 0.0);
  if (total > 5e7) {
    throw c.error_at(p + ".cells", fmt::format("{:.3g} cells is more than this command handles (5e7)", total));
  }
  if (m.source == "star_ball") {
    m.outer = read_shape(c, file, p + ".shape");
    const std::string tag = c.text(p + ".surface_tag");
    try {
      m.mesh = evtol::mgfv::star_ball(*m.outer, g, tag);
    } catch (const std::invalid_argument& e) {
      throw c.error_at(p, e.what());
    }
    return m;
  }
  m.inner = read_shape(c, file, p + ".inner");
  m.outer = read_shape(c, file, p + ".outer");
  m.inner_tag = c.text(p + ".inner_tag");
  const std::array<std::string, 6> outer_tags = read_outer_tags(c, p);
  try {
    m.mesh = evtol::mgfv::star_shell(*m.inner, *m.outer, g, m.inner_tag, outer_tags);
  } catch (const std::invalid_argument& e) {
    throw c.error_at(p, e.what());
  }
  return m;
}

// The domains' names, root first and every parent before its children (siblings by name).
std::vector<std::string> tree_order(CaseFile& c, const std::vector<std::string>& names,
                                    std::map<std::string, std::string>& parent_of) {
  std::vector<std::string> roots;
  for (const std::string& name : names) {
    const std::string key = "domain." + name + ".parent";
    const std::string parent = c.has(key) ? c.text(key) : std::string();
    if (parent.empty()) {
      roots.push_back(name);
      continue;
    }
    if (parent == name) throw c.error_at(key, fmt::format("domain '{}' cannot be its own parent", name));
    if (std::find(names.begin(), names.end(), parent) == names.end()) {
      throw c.error_at(key, fmt::format("no domain called '{}' (the domains: {})", parent, join(names)));
    }
    parent_of[name] = parent;
  }
  if (roots.empty()) {
    throw c.error_at("domain", fmt::format("no root: every domain ({}) names a parent; the outermost one must name none",
                                           join(names)));
  }
  if (roots.size() > 1) {
    throw c.error_at("domain." + roots[1],
                     fmt::format("domains {} have no parent; only the outermost domain (the root) may lack one",
                                 join(roots)));
  }
  std::vector<std::string> order{roots.front()};
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const std::string& name : names) {
      const auto it = parent_of.find(name);
      if (it != parent_of.end() && it->second == order[i]) order.push_back(name);
    }
  }
  for (const std::string& name : names) {
    if (std::find(order.begin(), order.end(), name) == order.end()) {
      throw c.error_at("domain." + name + ".parent",
                       fmt::format("the parents of domain '{}' never reach the root '{}' (a loop)", name, roots.front()));
    }
  }
  return order;
}

// Keys that a root does not take (it only translates), or a child (it only turns).
void reject_misplaced(CaseFile& c, const std::string& name, bool root) {
  const std::string d = "domain." + name;
  if (root) {
    for (const char* key : {"rate", "shape", "centre", "axis", "tag_in_self", "tag_in_parent"}) {
      if (c.has(d + "." + key)) {
        throw c.error_at(d + "." + key,
                         fmt::format("domain '{}' is the root (it has no parent), which only translates: it takes "
                                     "velocity and mesh, not {}",
                                     name, key));
      }
    }
  } else if (c.has(d + ".velocity")) {
    throw c.error_at(d + ".velocity", fmt::format("domain '{}' turns relative to its parent at `rate` about its "
                                                  "axis; only the root translates (velocity)",
                                                  name));
  }
}

// A generated child's outer surface must be the surface that its motion maps onto itself.
void check_child_shape(CaseFile& c, const std::string& name, evtol::sliding::DomainShape shape, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& axis, const DomainMesh& m) {
  if (!m.outer) return;
  const std::string d = "domain." + name;
  const evtol::mgfv::StarShape& s = *m.outer;
  const bool kind_ok = (shape == evtol::sliding::DomainShape::sphere && s.kind == evtol::mgfv::StarKind::sphere) ||
                       (shape == evtol::sliding::DomainShape::cylinder && s.kind == evtol::mgfv::StarKind::cylinder);
  if (!kind_ok) {
    throw c.error_at(d + ".shape", fmt::format("domain '{}' is a {}, but its mesh's outer surface is {}", name,
                                               evtol::sliding::to_string(shape), describe(s)));
  }
  if ((s.centre - centre).norm() > same_tolerance * shape_size(s)) {
    throw c.error_at(d + ".centre", fmt::format("the centre {} is not that of the domain's mesh, {}: turning about it "
                                                "would open a gap at the interface",
                                                point(centre), describe(s)));
  }
  if (shape == evtol::sliding::DomainShape::cylinder && !parallel(s.axes.col(2), axis)) {
    throw c.error_at(d + ".axis", fmt::format("the axis {} is not that of the domain's mesh, {}: a cylinder turns "
                                              "about its own axis only",
                                              point(axis), describe(s)));
  }
}

void check_tag(CaseFile& c, const std::string& key, const std::string& tag, const std::string& domain,
               const evtol::mgfv::Mesh& mesh) {
  if (mesh.find_tag(tag) == evtol::mgfv::no_tag) {
    throw c.error_at(key, fmt::format("'{}' is not a tag of the mesh of domain '{}' (its tags: {})", tag, domain,
                                      join(mesh.tag_names())));
  }
}

}  // namespace

std::shared_ptr<TreeCase> read_tree_domains(CaseFile& c) {
  const std::string file = c.source();
  const std::vector<std::string> names = c.table_names("domain");
  if (names.empty()) {
    throw c.error_at("domain", "expected tables [domain.<name>]: one root without a parent, and its children");
  }
  std::map<std::string, std::string> parent_of;
  const std::vector<std::string> order = tree_order(c, names, parent_of);
  auto t = std::make_shared<TreeCase>();
  std::vector<DomainMesh> info;  // per domain in tree order, the mesh moved into the tree
  for (const std::string& name : order) {
    const std::string d = "domain." + name;
    const bool root = !parent_of.contains(name);
    reject_misplaced(c, name, root);
    TreeDomainInfo dom;
    dom.name = name;
    if (root) {
      dom.velocity = vec(c.vector3_or(d + ".velocity", {0.0, 0.0, 0.0}));
      DomainMesh m = read_domain_mesh(c, file, name);
      dom.mesh_source = m.source;
      try {
        t->tree.add_root(name, std::move(m.mesh));
      } catch (const std::exception& e) {
        throw c.error_at(d, e.what());
      }
      info.push_back(std::move(m));
      t->domains.push_back(std::move(dom));
      continue;
    }
    dom.parent = parent_of.at(name);
    const std::string shape_name = required_choice(c, file, d + ".shape");
    const evtol::sliding::DomainShape shape =
        shape_name == "sphere" ? evtol::sliding::DomainShape::sphere : evtol::sliding::DomainShape::cylinder;
    const Eigen::Vector3d centre = vec(c.vector3(d + ".centre"));
    const Eigen::Vector3d axis = vec(c.vector3(d + ".axis"));
    if (!(axis.norm() > 0.0)) throw c.error_at(d + ".axis", "expected a nonzero axis");
    dom.rate = c.number_or(d + ".rate", 0.0);
    const std::string tag_in_self = c.text(d + ".tag_in_self");
    const std::string tag_in_parent = c.text(d + ".tag_in_parent");
    DomainMesh m = read_domain_mesh(c, file, name);
    dom.mesh_source = m.source;
    const int parent = t->tree.find(dom.parent);
    const DomainMesh& pm = info.at(static_cast<std::size_t>(parent));
    check_tag(c, d + ".tag_in_self", tag_in_self, name, m.mesh);
    check_tag(c, d + ".tag_in_parent", tag_in_parent, dom.parent, t->tree.domain(parent).mesh);
    check_child_shape(c, name, shape, centre, axis, m);
    if (m.outer && pm.inner && pm.inner_tag == tag_in_parent && !same_surface(*m.outer, *pm.inner)) {
      throw c.error_at(d + ".tag_in_parent",
                       fmt::format("the hole '{}' in domain '{}' is {}, but domain '{}' is {}: the two sides of an "
                                   "interface must be the same surface",
                                   tag_in_parent, dom.parent, describe(*pm.inner), name, describe(*m.outer)));
    }
    try {
      t->tree.add_child(name, std::move(m.mesh), parent, shape, centre, axis, tag_in_self, tag_in_parent);
    } catch (const std::exception& e) {
      throw c.error_at(d, e.what());
    }
    info.push_back(std::move(m));
    t->domains.push_back(std::move(dom));
  }
  bool first = true;
  for (const evtol::sliding::Domain& dom : t->tree.domains()) {
    const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(dom.mesh.nodes());
    if (x.cols() == 0) continue;
    const Eigen::Vector3d lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
    t->box_min = first ? lo : Eigen::Vector3d(t->box_min.cwiseMin(lo));
    t->box_max = first ? hi : Eigen::Vector3d(t->box_max.cwiseMax(hi));
    first = false;
  }
  return t;
}

void read_tree_boundaries(CaseFile& c, TreeCase& t, const evtol::mgfv::Primitive& far) {
  const std::string file = c.source();
  const evtol::sliding::DomainTree& tree = t.tree;
  std::vector<std::string> names;
  for (const TreeDomainInfo& d : t.domains) names.push_back(d.name);
  // The interface tags of each domain, with what they join.
  std::vector<std::map<std::string, std::string>> interface(static_cast<std::size_t>(tree.size()));
  for (int k = 0; k < tree.size(); ++k) {
    const evtol::sliding::Domain& d = tree.domain(k);
    if (d.parent < 0) continue;
    const std::string& parent = tree.domain(d.parent).name;
    interface[static_cast<std::size_t>(k)][d.interface_tag_in_self] = fmt::format("its interface with '{}'", parent);
    interface[static_cast<std::size_t>(d.parent)][d.interface_tag_in_parent] =
        fmt::format("its interface with '{}'", d.name);
  }
  t.boundaries.assign(static_cast<std::size_t>(tree.size()), {});
  for (const std::string& name : c.table_names("boundary")) {
    const std::string prefix = "boundary." + name;
    const int k = tree.find(name);
    if (k < 0) {
      throw c.error_at(prefix, fmt::format("no domain called '{}' (the domains: {}); a case with [domain] tables "
                                           "gives its conditions as [boundary.<domain>.<tag>]",
                                           name, join(names)));
    }
    if (c.has(prefix + ".kind")) {
      throw c.error_at(prefix + ".kind", fmt::format("a case with [domain] tables gives its conditions per domain and "
                                                     "tag: [boundary.{}.<tag>]",
                                                     name));
    }
    const evtol::sliding::Domain& d = tree.domain(k);
    for (const std::string& tag : c.table_names(prefix)) {
      const std::string key = prefix + "." + tag;
      if (d.mesh.find_tag(tag) == evtol::mgfv::no_tag) {
        throw c.error_at(key, fmt::format("a boundary condition for tag '{}', which the mesh of domain '{}' lacks "
                                          "(its tags: {})",
                                          tag, name, join(d.mesh.tag_names())));
      }
      if (const auto it = interface[static_cast<std::size_t>(k)].find(tag);
          it != interface[static_cast<std::size_t>(k)].end()) {
        throw c.error_at(key, fmt::format("tag '{}' of domain '{}' is {}, which the tree couples: it takes no "
                                          "boundary condition",
                                          tag, name, it->second));
      }
      t.boundaries[static_cast<std::size_t>(k)].push_back(read_boundary(c, file, key, tag, far));
    }
  }
  for (int k = 0; k < tree.size(); ++k) {
    const evtol::sliding::Domain& d = tree.domain(k);
    std::vector<std::string> missing;
    for (const std::string& tag : d.mesh.tag_names()) {
      if (interface[static_cast<std::size_t>(k)].contains(tag)) continue;
      const auto& given = t.boundaries[static_cast<std::size_t>(k)];
      if (std::none_of(given.begin(), given.end(), [&](const Boundary& b) { return b.tag == tag; })) {
        missing.push_back(tag);
      }
    }
    if (!missing.empty()) {
      throw CaseError(fmt::format("{}: domain '{}': its boundary tag{} {} ha{} no boundary condition: add "
                                  "[boundary.{}.{}] with kind = \"slip_wall\", \"far_field\" or \"symmetry\"",
                                  file, d.name, missing.size() > 1 ? "s" : "", join(missing),
                                  missing.size() > 1 ? "ve" : "s", d.name, missing.front()));
    }
  }
}

evtol::sliding::RelativeMotions tree_motions(const TreeCase& t, double time) {
  evtol::sliding::RelativeMotions m;
  for (int k = 0; k < t.tree.size(); ++k) {
    const evtol::sliding::Domain& d = t.tree.domain(k);
    const TreeDomainInfo& info = t.domains[static_cast<std::size_t>(k)];
    m.push_back(d.parent < 0 ? evtol::sliding::translation(time * info.velocity)
                             : evtol::sliding::rotation_about(d.centre, d.axis, info.rate * time));
  }
  return m;
}

}  // namespace evtol::app::flow
