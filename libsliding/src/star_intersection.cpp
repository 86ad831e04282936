#include "sliding/star_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace sliding {
namespace {

using Point = Eigen::Vector2d;
using Polygon = std::vector<Point>;

// The cone of a triangle: its mean direction and the largest angle from it to a vertex.
struct Cone {
  Eigen::Vector3d axis;
  double half_angle;
  double cos_half = 1.0, sin_half = 0.0;  // of the half angle with a small margin
};

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

Cone cone_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d da = a.normalized(), db = b.normalized(), dc = c.normalized();
  const Eigen::Vector3d axis = (da + db + dc).normalized();
  const double half = std::max({angle_between(axis, da), angle_between(axis, db), angle_between(axis, dc)});
  return {axis, half, std::cos(half + 1e-9), std::sin(half + 1e-9)};
}

double cross2(const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); }

double signed_area(const Polygon& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * s;
}

// Sutherland–Hodgman: the part of `subject` to the left of every edge of the convex,
// counter-clockwise `clip`.
Polygon clip_convex(Polygon subject, const Polygon& clip) {
  Polygon out;
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Point p = clip[e], q = clip[(e + 1) % clip.size()];
    const Point edge = q - p;
    out.clear();
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Point& s = subject[i];
      const Point& t = subject[(i + 1) % subject.size()];
      const double ds = cross2(edge, s - p), dt = cross2(edge, t - p);
      if (ds >= 0.0) out.push_back(s);
      if ((ds >= 0.0) != (dt >= 0.0)) out.push_back(s + (ds / (ds - dt)) * (t - s));
    }
    subject.swap(out);
  }
  return subject;
}

// The gnomonic chart normal to a direction: x -> (x.e1, x.e2) / (x.d), x relative to the centre.
struct Chart {
  Eigen::Vector3d d, e1, e2;
  explicit Chart(const Eigen::Vector3d& direction) : d(direction) {
    const Eigen::Vector3d helper = std::abs(d.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    e1 = d.cross(helper).normalized();
    e2 = d.cross(e1);  // e1 x e2 = d: counter-clockwise seen from outside stays counter-clockwise
  }
  [[nodiscard]] bool project(const Eigen::Vector3d& x, Point& p) const {
    const double w = x.dot(d);
    if (!(w > 0.0)) return false;
    p = Point(x.dot(e1) / w, x.dot(e2) / w);
    return true;
  }
  [[nodiscard]] Eigen::Vector3d ray(const Point& p) const { return d + p.x() * e1 + p.y() * e2; }
};

// A chart point lifted onto the plane through `origin` with normal `normal` (relative to the
// centre): where the ray from the centre through it meets the plane.
Eigen::Vector3d lift_point(const Chart& chart, const Point& p, const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& normal) {
  const Eigen::Vector3d r = chart.ray(p);
  return (origin.dot(normal) / r.dot(normal)) * r;
}

// A chart polygon lifted onto such a plane: its area vector and centroid.
void lift(const Chart& chart, const Polygon& poly, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
          Eigen::Vector3d& area, Eigen::Vector3d& centroid) {
  std::vector<Eigen::Vector3d> x(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) x[i] = lift_point(chart, poly[i], origin, normal);
  area.setZero();
  centroid.setZero();
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const Eigen::Vector3d s = 0.5 * (x[i] - x[0]).cross(x[i + 1] - x[0]);
    area += s;
    const double a = s.norm();
    centroid += a * (x[0] + x[i] + x[i + 1]) / 3.0;
    total += a;
  }
  centroid = total > 0.0 ? Eigen::Vector3d(centroid / total) : x[0];
}

std::int64_t cell_key(std::int64_t i, std::int64_t j, std::int64_t k) { return (i * 4096 + j) * 4096 + k; }

}  // namespace

StarIntersection intersect_star_surfaces(const StarTriangles& side_a, const StarTriangles& side_b,
                                         const Eigen::Vector3d& centre, bool with_contacts) {
  const auto cones_of = [&](const StarTriangles& s, const char* name) {
    std::vector<Cone> cones(static_cast<std::size_t>(s.size()));
    for (std::int32_t t = 0; t < s.size(); ++t) {
      const Eigen::Vector3d a = s.a.col(t) - centre, b = s.b.col(t) - centre, c = s.c.col(t) - centre;
      cones[t] = cone_of(a, b, c);
      // Facing away from the centre: the centre sees the triangle counter-clockwise from behind.
      if (!(a.dot((b - a).cross(c - a)) > 0.0) || !(cones[t].half_angle < 1.4)) {
        throw std::invalid_argument(fmt::format(
            "sliding interface: triangle {} of side {} (centroid {:.6g} {:.6g} {:.6g}) does not face away from the "
            "centre {:.6g} {:.6g} {:.6g}: the side is not star-shaped about it or not oriented outward",
            t, name, (s.a(0, t) + s.b(0, t) + s.c(0, t)) / 3.0, (s.a(1, t) + s.b(1, t) + s.c(1, t)) / 3.0,
            (s.a(2, t) + s.b(2, t) + s.c(2, t)) / 3.0, centre.x(), centre.y(), centre.z()));
      }
    }
    return cones;
  };
  const std::vector<Cone> ca = cones_of(side_a, "a"), cb = cones_of(side_b, "b");
  double widest_a = 0.0, widest_b = 0.0;
  for (const Cone& c : ca) widest_a = std::max(widest_a, c.half_angle);
  for (const Cone& c : cb) widest_b = std::max(widest_b, c.half_angle);
  // Buckets of side b's axes on a grid of unit-vector space whose spacing bounds the chord
  // between the axes of any two overlapping cones, so the 27 buckets around a point suffice.
  const double h = std::max(widest_a + widest_b, 1e-3);
  const auto index = [h](double v) { return static_cast<std::int64_t>(std::floor((v + 1.0) / h)); };
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> buckets;
  for (std::int32_t t = 0; t < side_b.size(); ++t) {
    const Eigen::Vector3d& d = cb[t].axis;
    buckets[cell_key(index(d.x()), index(d.y()), index(d.z()))].push_back(t);
  }
  StarIntersection result;
  std::vector<std::int32_t> candidates;
  for (std::int32_t ta = 0; ta < side_a.size(); ++ta) {
    const Cone& cone = ca[ta];
    candidates.clear();
    const std::int64_t i = index(cone.axis.x()), j = index(cone.axis.y()), k = index(cone.axis.z());
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          const auto it = buckets.find(cell_key(i + di, j + dj, k + dk));
          if (it != buckets.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        }
    // No sort needed: every triangle of side b sits in one bucket, the buckets are visited in a
    // fixed order and filled in triangle order, so the candidates come in the same order on
    // every run.
    const Chart chart(cone.axis);
    const Eigen::Vector3d a0 = side_a.a.col(ta) - centre, a1 = side_a.b.col(ta) - centre, a2 = side_a.c.col(ta) - centre;
    Polygon clip(3);
    if (!chart.project(a0, clip[0]) || !chart.project(a1, clip[1]) || !chart.project(a2, clip[2])) continue;
    const double clip_area = signed_area(clip);
    const Eigen::Vector3d normal_a = (a1 - a0).cross(a2 - a0);
    for (const std::int32_t tb : candidates) {
      // Cones apart: the angle between the axes exceeds the sum of the half angles, i.e. the
      // cosine of that angle is below cos(ha + hb) (the sum stays below pi: each is < 1.4).
      const Cone& other = cb[tb];
      if (cone.axis.dot(other.axis) < cone.cos_half * other.cos_half - cone.sin_half * other.sin_half) continue;
      const Eigen::Vector3d b0 = side_b.a.col(tb) - centre, b1 = side_b.b.col(tb) - centre,
                            b2 = side_b.c.col(tb) - centre;
      Polygon subject(3);
      if (!chart.project(b0, subject[0]) || !chart.project(b1, subject[1]) || !chart.project(b2, subject[2])) continue;
      const Polygon overlap = clip_convex(subject, clip);
      if (overlap.size() < 3 || !(signed_area(overlap) > 1e-14 * clip_area)) {
        if (!with_contacts) continue;
        // No area: a contact if, against a minutely grown clip (edges that coincide in exact
        // arithmetic may sit either side of each other in floating point), what is left spans
        // a stretch of edge.
        Polygon grown = clip;
        const Point mid = (clip[0] + clip[1] + clip[2]) / 3.0;
        for (Point& p : grown) p = mid + (1.0 + 1e-9) * (p - mid);
        const Polygon touch = clip_convex(subject, grown);
        std::size_t far0 = 0, far1 = 0;
        double longest = 0.0;
        for (std::size_t i = 0; i < touch.size(); ++i)
          for (std::size_t j = i + 1; j < touch.size(); ++j) {
            const double d = (touch[i] - touch[j]).squaredNorm();
            if (d > longest) {
              longest = d;
              far0 = i;
              far1 = j;
            }
          }
        if (longest > 1e-8 * clip_area) {
          TriangleContact contact;
          contact.tri_a = ta;
          contact.tri_b = tb;
          contact.end0 = centre + lift_point(chart, touch[far0], a0, normal_a);
          contact.end1 = centre + lift_point(chart, touch[far1], a0, normal_a);
          result.contacts.push_back(contact);
        }
        continue;
      }
      TriangleOverlap o;
      o.tri_a = ta;
      o.tri_b = tb;
      lift(chart, overlap, a0, normal_a, o.area_on_a, o.centroid_on_a);
      lift(chart, overlap, b0, (b1 - b0).cross(b2 - b0), o.area_on_b, o.centroid_on_b);
      o.centroid_on_a += centre;
      o.centroid_on_b += centre;
      result.overlaps.push_back(o);
    }
  }
  return result;
}

}  // namespace sliding
