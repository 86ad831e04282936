#include "sliding/sliding_interface.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "mgfv/space_time.hpp"
#include "face_groups.hpp"
#include "sliding/star_intersection.hpp"

namespace evtol::sliding {
namespace {

std::vector<std::int32_t> faces_with_tag(const evtol::mgfv::SolverTopology& t, std::int32_t tag, std::int32_t begin,
                                         std::int32_t end) {
  std::vector<std::int32_t> faces;
  for (std::int32_t f = begin; f < end; ++f) {
    if (t.neighbour[f] < 0 && t.boundary_tag[f] == tag) faces.push_back(f);
  }
  return faces;
}

// The triangles of a side at t^{n+1/2} (oriented away from the child's centre: side a as
// stored, side b reversed) with their face, and each triangle's own 4-D normal out of the
// child region.
struct SideTriangles {
  StarTriangles tris;
  std::vector<std::int32_t> face;  // index into the side's face list
  Normals4 own;                    // per triangle
  std::vector<double> half_area;   // |area| at t^{n+1/2}
};

SideTriangles side_triangles(const evtol::mgfv::SolverTopology& t, const std::vector<std::int32_t>& faces,
                             const Eigen::Matrix3Xd& x0, const Eigen::Matrix3Xd& x1, bool reverse) {
  SideTriangles s;
  std::int32_t count = 0;
  for (const std::int32_t f : faces) count += t.tri_offset[f + 1] - t.tri_offset[f];
  s.tris.a.resize(3, count);
  s.tris.b.resize(3, count);
  s.tris.c.resize(3, count);
  s.own.resize(4, count);
  s.half_area.resize(static_cast<std::size_t>(count));
  std::int32_t k = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::int32_t f = faces[i];
    for (std::int32_t j = t.tri_offset[f]; j < t.tri_offset[f + 1]; ++j, ++k) {
      auto tri = t.tris[j];
      if (reverse) std::swap(tri[1], tri[2]);
      const evtol::mgfv::SpaceTimeArea st = evtol::mgfv::space_time_triangle(x0.col(tri[0]), x0.col(tri[1]), x0.col(tri[2]),
                                                               x1.col(tri[0]), x1.col(tri[1]), x1.col(tri[2]));
      s.tris.a.col(k) = 0.5 * (x0.col(tri[0]) + x1.col(tri[0]));
      s.tris.b.col(k) = 0.5 * (x0.col(tri[1]) + x1.col(tri[1]));
      s.tris.c.col(k) = 0.5 * (x0.col(tri[2]) + x1.col(tri[2]));
      s.own.col(k) << st.mean_area, st.swept_volume;
      s.half_area[k] = 0.5 * (s.tris.b.col(k) - s.tris.a.col(k)).cross(s.tris.c.col(k) - s.tris.a.col(k)).norm();
      s.face.push_back(static_cast<std::int32_t>(i));
    }
  }
  return s;
}

// A sub-face by (face of side a, face of side b; -1 for none): 4-D normal estimate, weight
// (area) and the area-weighted sum of centroids.
struct Sub {
  std::int32_t fa = 0, fb = 0;
  Eigen::Vector4d normal = Eigen::Vector4d::Zero();
  double weight = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};
bool key_less(const Sub& x, const Sub& y) { return x.fa != y.fa ? x.fa < y.fa : x.fb < y.fb; }

// The sub-faces in the order of their pairs (fa, fb), one per pair; those of side b alone
// (fa = -1) first, then per face of side a its own alone (fb = -1) and its pairs.
using SubFaces = std::vector<Sub>;

// Gathers contributions that come by nondecreasing face of side a (as the overlaps do, side
// a's triangles being listed face by face) into sub-faces in pair order: each pair's
// contributions are summed from zero in the order they came, as a map by pair summed them, so
// the sums are the same to the last bit, without a tree node per pair.
class Gatherer {
 public:
  explicit Gatherer(SubFaces& out) : out_(out) {}
  Gatherer(const Gatherer&) = delete;
  Gatherer& operator=(const Gatherer&) = delete;
  ~Gatherer() { flush(); }

  void add(std::int32_t fa, std::int32_t fb, const Eigen::Vector4d& normal, double weight,
           const Eigen::Vector3d& moment) {
    if (!run_.empty() && fa != run_.front().fa) flush();
    run_.push_back({fa, fb, normal, weight, moment});
  }

  // Ends the run of one face of side a: a stable insertion sort by face of side b (the runs
  // are short), then the sums per pair.
  void flush() {
    for (std::size_t i = 1; i < run_.size(); ++i) {
      for (std::size_t j = i; j > 0 && run_[j].fb < run_[j - 1].fb; --j) std::swap(run_[j], run_[j - 1]);
    }
    for (std::size_t i = 0; i < run_.size(); ++i) {
      if (i == 0 || run_[i].fb != run_[i - 1].fb) out_.push_back(Sub{run_[i].fa, run_[i].fb});
      Sub& s = out_.back();
      s.normal += run_[i].normal;
      s.weight += run_[i].weight;
      s.moment += run_[i].moment;
    }
    run_.clear();
  }

 private:
  SubFaces& out_;
  std::vector<Sub> run_;  // the contributions of the current face of side a
};

// The union of sub-face lists whose pairs differ, in pair order.
SubFaces merged(const SubFaces& x, const SubFaces& y) {
  SubFaces out(x.size() + y.size());
  std::merge(x.begin(), x.end(), y.begin(), y.end(), out.begin(), key_less);
  return out;
}

// The overlaps can fall into groups that only touch: a line of nodes of both sides in a plane
// through the centre that the rotation keeps in that plane (a cylinder's lattice circle at its
// middle, turning about its axis) splits both sides along one great circle, and no face crosses
// it. Each group alone is an open surface; with the nodes moving on chords during the step the
// two sides' groups do not have the same mean area vectors, so each group's closure would be
// inconsistent. Bridges join them: a sub-face for every pair of faces of different groups that
// touch along a stretch of edge, with no estimated normal and a small weight; the closure then
// puts on them the tiny flux through the strip the chords leave between the sides. Returns the
// number of bridges; throws InterfaceError if the groups still do not join.
std::int32_t bridge_components(const SideTriangles& a, const SideTriangles& b, const Eigen::Vector3d& centre,
                               const std::string& name, const Normals4& target_a, const Normals4& target_b,
                               SubFaces& subs) {
  const auto na = static_cast<std::int32_t>(target_a.cols()), nb = static_cast<std::int32_t>(target_b.cols());
  detail::FaceGroups groups(static_cast<std::size_t>(na + nb));
  for (const Sub& s : subs) {
    if (s.fa >= 0 && s.fb >= 0) groups.join(s.fa, na + s.fb);
  }
  if (groups.count() <= 1) return 0;
  // Only groups that nothing grounds (no one-sided sub-face) and whose two sides' totals differ
  // need joining; matching sides at rest fall into one group per face pair, each consistent.
  std::vector<char> grounded(static_cast<std::size_t>(na + nb), 0);
  for (const Sub& s : subs) {
    if (s.fb < 0) grounded[groups.find(s.fa)] = 1;
    if (s.fa < 0) grounded[groups.find(na + s.fb)] = 1;
  }
  std::vector<Eigen::Vector4d> imbalance(static_cast<std::size_t>(na + nb), Eigen::Vector4d::Zero());
  std::vector<double> size(static_cast<std::size_t>(na + nb), 0.0);
  for (std::int32_t f = 0; f < na; ++f) {
    imbalance[groups.find(f)] += target_a.col(f);
    size[groups.find(f)] += target_a.col(f).head<3>().norm();
  }
  for (std::int32_t f = 0; f < nb; ++f) imbalance[groups.find(na + f)] -= target_b.col(f);
  bool inconsistent = false;
  for (std::int32_t k = 0; k < na + nb; ++k) {
    if (groups.find(k) == k && !grounded[k] && imbalance[k].head<3>().norm() > 1e-12 * size[k]) inconsistent = true;
  }
  if (!inconsistent) return 0;
  const std::vector<std::int32_t> group = [&] {
    std::vector<std::int32_t> g(static_cast<std::size_t>(na + nb));
    for (std::int32_t k = 0; k < na + nb; ++k) g[k] = groups.find(k);
    return g;
  }();
  // The bridges' pairs join faces of different groups, so no sub-face has them yet.
  SubFaces bridging;
  {
    Gatherer gather(bridging);
    for (const TriangleContact& c : intersect_star_surfaces(a.tris, b.tris, centre, true).contacts) {
      const std::int32_t fa = a.face[c.tri_a], fb = b.face[c.tri_b];
      if (group[fa] == group[na + fb]) continue;
      const double length = (c.end1 - c.end0).norm();
      const double w = 0.1 * length * std::sqrt(a.half_area[c.tri_a]);
      gather.add(fa, fb, Eigen::Vector4d::Zero(), w, w * 0.5 * (c.end0 + c.end1));
      groups.join(fa, na + fb);
    }
  }
  const auto bridges = static_cast<std::int32_t>(bridging.size());
  subs = merged(subs, bridging);
  if (const std::int32_t left = groups.count(); left > 1 && bridges == 0) {
    throw InterfaceError(fmt::format("sliding interface of '{}': its two sides fall into {} groups of faces that "
                                     "neither overlap nor touch each other",
                                     name, left));
  }
  return bridges;
}

// Drops the sliver pairs (InterfaceSettings::sliver_fraction) from `pairs`, keeping at least one
// pair per face and the overlap graph's groups as they were: a dropped pair that would join two
// groups of the kept pairs is put back (in pair order, so the result is deterministic).
std::int32_t drop_slivers(SubFaces& pairs, double fraction, const std::vector<double>& area_a,
                          const std::vector<double>& area_b) {
  if (!(fraction > 0.0) || pairs.empty()) return 0;
  const auto na = static_cast<std::int32_t>(area_a.size()), nb = static_cast<std::int32_t>(area_b.size());
  std::vector<std::int32_t> left_a(static_cast<std::size_t>(na), 0), left_b(static_cast<std::size_t>(nb), 0);
  for (const Sub& s : pairs) {
    ++left_a[static_cast<std::size_t>(s.fa)];
    ++left_b[static_cast<std::size_t>(s.fb)];
  }
  std::vector<char> drop(pairs.size(), 0);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Sub& s = pairs[i];
    const auto fa = static_cast<std::size_t>(s.fa), fb = static_cast<std::size_t>(s.fb);
    if (s.weight >= fraction * std::min(area_a[fa], area_b[fb]) || left_a[fa] < 2 || left_b[fb] < 2) continue;
    drop[i] = 1;
    --left_a[fa];
    --left_b[fb];
  }
  detail::FaceGroups groups(static_cast<std::size_t>(na + nb));
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!drop[i]) groups.join(pairs[i].fa, na + pairs[i].fb);
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (drop[i] && groups.find(pairs[i].fa) != groups.find(na + pairs[i].fb)) {
      drop[i] = 0;
      groups.join(pairs[i].fa, na + pairs[i].fb);
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!drop[i]) pairs[kept++] = pairs[i];
  }
  const auto dropped = static_cast<std::int32_t>(pairs.size() - kept);
  pairs.resize(kept);
  return dropped;
}

std::string unmatched(const char* side, const std::string& domain, const std::vector<std::int32_t>& faces,
                      const std::vector<char>& matched, const evtol::mgfv::StepGeometry& g) {
  std::string list;
  int listed = 0, total = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (matched[i]) continue;
    ++total;
    if (listed < 10) {
      const Eigen::Vector3d c = g.face_centre.col(faces[i]);
      list += fmt::format("\n  face {} at ({:.6g}, {:.6g}, {:.6g})", faces[i], c.x(), c.y(), c.z());
      ++listed;
    }
  }
  if (total == 0) return {};
  return fmt::format("\n{} face(s) of the {} side of the interface of '{}' overlap nothing on the other side:{}{}",
                     total, side, domain, list, total > listed ? "\n  ..." : "");
}

}  // namespace

SlidingInterface::SlidingInterface(const DomainTree& tree, const CompositeGrid& grid, int child,
                                   InterfaceSettings settings)
    : child_(child), settings_(settings) {
  const Domain& d = tree.domain(child);
  if (d.parent < 0) throw TreeError(fmt::format("domain '{}' is the root: it has no interface", d.name));
  name_ = d.name;
  const auto k = static_cast<std::size_t>(child), p = static_cast<std::size_t>(d.parent);
  faces_a_ = faces_with_tag(grid.topology, grid.global_tag(child, d.interface_tag_in_self), grid.face_begin[k],
                            grid.face_begin[k + 1]);
  faces_b_ = faces_with_tag(grid.topology, grid.global_tag(d.parent, d.interface_tag_in_parent), grid.face_begin[p],
                            grid.face_begin[p + 1]);
  if (faces_a_.empty() || faces_b_.empty()) {
    throw TreeError(fmt::format("domain '{}': its interface has no faces on the {} side", d.name,
                                faces_a_.empty() ? "child's" : "parent's"));
  }
}

InterfaceReport SlidingInterface::couple(const evtol::mgfv::SolverTopology& t, const evtol::mgfv::StepGeometry& g,
                                         const Eigen::Matrix3Xd& x0, const Eigen::Matrix3Xd& x1,
                                         const Eigen::Vector3d& centre, evtol::mgfv::CouplingFaces& out) const {
  const SideTriangles a = side_triangles(t, faces_a_, x0, x1, false);
  const SideTriangles b = side_triangles(t, faces_b_, x0, x1, true);

  // One sub-face per pair of faces: the overlaps' shares of either triangle's own 4-D normal,
  // averaged over the two sides, their areas and centroids summed.
  SubFaces pairs;
  std::vector<double> covered_a(static_cast<std::size_t>(a.tris.size()), 0.0),
      covered_b(static_cast<std::size_t>(b.tris.size()), 0.0);
  {
    Gatherer gather(pairs);
    for_each_overlap(a.tris, b.tris, centre, [&](const TriangleOverlap& o) {
      const double area_a = o.area_on_a.norm(), area_b = o.area_on_b.norm();
      gather.add(a.face[o.tri_a], b.face[o.tri_b],
                 0.5 * (area_a / a.half_area[o.tri_a] * a.own.col(o.tri_a) +
                        area_b / b.half_area[o.tri_b] * b.own.col(o.tri_b)),
                 0.5 * (area_a + area_b), 0.5 * (area_a * o.centroid_on_a + area_b * o.centroid_on_b));
      covered_a[o.tri_a] += area_a;
      covered_b[o.tri_b] += area_b;
    });
  }
  std::vector<char> matched_a(faces_a_.size(), 0), matched_b(faces_b_.size(), 0);
  for (const Sub& s : pairs) {
    matched_a[s.fa] = 1;
    matched_b[s.fb] = 1;
  }
  const std::string missing = unmatched("child's", name_, faces_a_, matched_a, g) +
                              unmatched("parent's", name_, faces_b_, matched_b, g);
  if (!missing.empty()) throw InterfaceError("sliding interface: faces without a partner" + missing);
  std::int32_t slivers = 0;
  if (settings_.sliver_fraction > 0.0) {
    std::vector<double> area_a(faces_a_.size()), area_b(faces_b_.size());
    for (std::size_t i = 0; i < faces_a_.size(); ++i) area_a[i] = g.mean_area.col(faces_a_[i]).norm();
    for (std::size_t i = 0; i < faces_b_.size(); ++i) area_b[i] = g.mean_area.col(faces_b_[i]).norm();
    slivers = drop_slivers(pairs, settings_.sliver_fraction, area_a, area_b);
  }
  // What one side covers and the other does not (a strip along the rim of a hole in both sides,
  // e.g. where a hub crosses a turning cylinder's cap: the turning side's nodes move on chords,
  // so its hole shrinks during the step) becomes one-sided sub-faces: walls of that side's cells.
  const auto one_sided = [&](const SideTriangles& side, const std::vector<double>& covered, bool side_a) {
    SubFaces alone;
    Gatherer gather(alone);
    for (std::int32_t t = 0; t < side.tris.size(); ++t) {
      const double left = side.half_area[t] - covered[t];
      if (!(left > 1e-9 * side.half_area[t])) continue;
      // Side b's triangles come by face of side b, so (-1, face) comes in pair order too.
      gather.add(side_a ? side.face[t] : -1, side_a ? -1 : side.face[t], left / side.half_area[t] * side.own.col(t),
                 left, left * (side.tris.a.col(t) + side.tris.b.col(t) + side.tris.c.col(t)) / 3.0);
    }
    gather.flush();
    return alone;
  };
  SubFaces subs = merged(one_sided(b, covered_b, false), merged(pairs, one_sided(a, covered_a, true)));

  // Targets: each face's own 4-D normal out of the child region.
  InterfaceReport report;
  report.merged_slivers = slivers;
  Normals4 target_a(4, static_cast<Eigen::Index>(faces_a_.size())), target_b(4, static_cast<Eigen::Index>(faces_b_.size()));
  for (std::size_t i = 0; i < faces_a_.size(); ++i) {
    target_a.col(static_cast<Eigen::Index>(i)) << g.mean_area.col(faces_a_[i]), g.swept[faces_a_[i]];
    report.area_a += g.mean_area.col(faces_a_[i]).norm();
  }
  for (std::size_t i = 0; i < faces_b_.size(); ++i) {
    target_b.col(static_cast<Eigen::Index>(i)) << -g.mean_area.col(faces_b_[i]), -g.swept[faces_b_[i]];
    report.area_b += g.mean_area.col(faces_b_[i]).norm();
  }
  report.bridges = bridge_components(a, b, centre, name_, target_a, target_b, subs);

  ClosureGraph graph;
  graph.faces_a = static_cast<std::int32_t>(faces_a_.size());
  graph.faces_b = static_cast<std::int32_t>(faces_b_.size());
  Normals4 normals(4, static_cast<Eigen::Index>(subs.size()));
  Eigen::Matrix3Xd centres(3, static_cast<Eigen::Index>(subs.size()));
  Eigen::Index k = 0;
  for (const Sub& s : subs) {
    graph.face_a.push_back(s.fa);
    graph.face_b.push_back(s.fb);
    graph.weight.push_back(s.weight);
    normals.col(k) = s.normal;
    centres.col(k) = s.moment / s.weight;
    ++k;
  }
  report.before_a = closure_error(graph, target_a, normals, true);
  report.before_b = closure_error(graph, target_b, normals, false);
  close_sub_faces(graph, target_a, target_b, normals);
  report.after_a = closure_error(graph, target_a, normals, true);
  report.after_b = closure_error(graph, target_b, normals, false);
  report.sub_faces = static_cast<std::int32_t>(subs.size());

  const Eigen::Index m0 = out.size();
  const Eigen::Index m = m0 + normals.cols();
  out.mean_area.conservativeResize(3, m);
  out.centre.conservativeResize(3, m);
  for (Eigen::Index s = 0; s < normals.cols(); ++s) {
    const std::int32_t fa = graph.face_a[s], fb = graph.face_b[s];
    // A one-sided part of a parent face is a wall of the parent's cell: its normal out of that
    // cell is the opposite of the sub-face's (which points out of the child region).
    const double sign = fa < 0 ? -1.0 : 1.0;
    out.cell_a.push_back(fa >= 0 ? t.owner[faces_a_[fa]] : t.owner[faces_b_[fb]]);
    out.cell_b.push_back(fa >= 0 && fb >= 0 ? t.owner[faces_b_[fb]] : -1);
    out.mean_area.col(m0 + s) = sign * normals.col(s).head<3>();
    out.swept.push_back(sign * normals(3, s));
    out.centre.col(m0 + s) = centres.col(s);
    if (fa < 0 || fb < 0) ++report.one_sided;
  }
  return report;
}

}  // namespace evtol::sliding
