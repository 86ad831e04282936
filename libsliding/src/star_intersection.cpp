#include "sliding/star_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace evtol::sliding {
namespace {

using Point = Eigen::Vector2d;

// A chart polygon with room for all that clipping a triangle by a triangle can give, even in
// floating point (clipping by one edge at most doubles the count: 3 -> 6 -> 12 -> 24), so that
// no pair of triangles allocates.
class Polygon {
 public:
  static constexpr std::size_t capacity = 24;
  Polygon() = default;
  explicit Polygon(std::size_t n) : size_(n) {}
  // Copies only the points in use.
  Polygon(const Polygon& other) : size_(other.size_) { std::copy_n(other.points_.begin(), size_, points_.begin()); }
  Polygon& operator=(const Polygon& other) {
    size_ = other.size_;
    std::copy_n(other.points_.begin(), size_, points_.begin());
    return *this;
  }
  ~Polygon() = default;
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  void push_back(const Point& p) { points_[size_++] = p; }
  Point& operator[](std::size_t i) { return points_[i]; }
  const Point& operator[](std::size_t i) const { return points_[i]; }
  Point* begin() { return points_.data(); }
  Point* end() { return points_.data() + size_; }

 private:
  std::array<Point, capacity> points_;
  std::size_t size_ = 0;
};

// The cone of a triangle: its mean direction and the widest angle from it to a vertex, kept as
// the pair (sin, cos) up to a common factor, so that cones compare without an arctangent.
struct Cone {
  Eigen::Vector3d axis;
  double sin_wide = 0.0, cos_wide = 1.0;  // of the widest vertex: |axis x d|, axis.d (|d| = 1)
  double cos_half = 1.0, sin_half = 0.0;  // of the half angle with a small margin
};

// Angles in [0, pi] given as (sin, cos) pairs of one positive scale: is the first the larger?
bool wider(double sin1, double cos1, double sin2, double cos2) { return sin1 * cos2 > sin2 * cos1; }

// What the arctangent of the old half angle gave: the bucket spacing depends on it, and with
// it the order of the candidates and so the round-off of every sum over overlaps.
double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

Cone cone_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d da = a.normalized(), db = b.normalized(), dc = c.normalized();
  Cone cone;
  cone.axis = (da + db + dc).normalized();
  cone.sin_wide = cone.axis.cross(da).norm();
  cone.cos_wide = cone.axis.dot(da);
  for (const Eigen::Vector3d* d : {&db, &dc}) {
    const double s = cone.axis.cross(*d).norm(), co = cone.axis.dot(*d);
    if (wider(s, co, cone.sin_wide, cone.cos_wide)) {
      cone.sin_wide = s;
      cone.cos_wide = co;
    }
  }
  // The margin of 1e-9 by the addition theorem (cos 1e-9 is 1 in double precision).
  const double r = std::hypot(cone.sin_wide, cone.cos_wide), sin_h = cone.sin_wide / r, cos_h = cone.cos_wide / r;
  cone.cos_half = cos_h - 1e-9 * sin_h;
  cone.sin_half = sin_h + 1e-9 * cos_h;
  return cone;
}

// The widest cone's half angle, exactly the largest arctangent over all vertices as before: the
// arctangents are taken only for the cones that compare within a hair of the widest (near-equal
// angles may compare either way in floating point).
double widest_half_angle(const StarTriangles& s, const std::vector<Cone>& cones, const Eigen::Vector3d& centre) {
  double sin_max = 0.0, cos_max = 1.0;
  for (const Cone& c : cones) {
    if (wider(c.sin_wide, c.cos_wide, sin_max, cos_max)) {
      sin_max = c.sin_wide;
      cos_max = c.cos_wide;
    }
  }
  double widest = 0.0;
  for (std::size_t t = 0; t < cones.size(); ++t) {
    const Cone& c = cones[t];
    if (c.sin_wide * cos_max < (1.0 - 1e-12) * sin_max * c.cos_wide) continue;
    const auto k = static_cast<Eigen::Index>(t);
    for (const Eigen::Matrix3Xd* v : {&s.a, &s.b, &s.c}) {
      widest = std::max(widest, angle_between(c.axis, (v->col(k) - centre).normalized()));
    }
  }
  return widest;
}

double cross2(const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); }

double signed_area(const Polygon& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * s;
}

// Sutherland–Hodgman: the part of `subject` to the left of every edge of the convex,
// counter-clockwise `clip`.
Polygon clip_convex(const Polygon& subject, const Polygon& clip) {
  std::array<Polygon, 2> buffer;
  const Polygon* from = &subject;
  std::array<double, Polygon::capacity> d{};
  for (std::size_t e = 0; e < clip.size() && !from->empty(); ++e) {
    const Point p = clip[e], q = clip[(e + 1) % clip.size()];
    const Point edge = q - p;
    Polygon& out = buffer[e % 2];
    out.clear();
    // Each vertex's side once (it is the start of one subject edge and the end of another).
    for (std::size_t i = 0; i < from->size(); ++i) d[i] = cross2(edge, (*from)[i] - p);
    for (std::size_t i = 0; i < from->size(); ++i) {
      const std::size_t j = (i + 1) % from->size();
      const Point& s = (*from)[i];
      const Point& t = (*from)[j];
      const double ds = d[i], dt = d[j];
      if (ds >= 0.0) out.push_back(s);
      if ((ds >= 0.0) != (dt >= 0.0)) out.push_back(s + (ds / (ds - dt)) * (t - s));
    }
    from = &out;
  }
  return *from;
}

// Whether all of `subject` lies strictly right of one edge of the counter-clockwise `clip`:
// then the two share no area, and most candidate pairs that the cones let through are settled
// by these nine signs without clipping.
bool apart(const Polygon& subject, const Polygon& clip) {
  for (std::size_t e = 0; e < clip.size(); ++e) {
    const Point p = clip[e], edge = clip[(e + 1) % clip.size()] - p;
    bool outside = true;
    for (std::size_t i = 0; i < subject.size() && outside; ++i) outside = cross2(edge, subject[i] - p) < 0.0;
    if (outside) return true;
  }
  return false;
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
  std::array<Eigen::Vector3d, Polygon::capacity> x;
  for (std::size_t i = 0; i < poly.size(); ++i) x[i] = lift_point(chart, poly[i], origin, normal);
  area.setZero();
  centroid.setZero();
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const Eigen::Vector3d s = 0.5 * (x[i] - x[0]).cross(x[i + 1] - x[0]);
    area += s;
    const double a = s.norm();
    centroid += a * (x[0] + x[i] + x[i + 1]) / 3.0;
    total += a;
  }
  centroid = total > 0.0 ? Eigen::Vector3d(centroid / total) : x[0];
}

// The cones of a side's triangles; refuses a triangle that does not face away from the centre.
std::vector<Cone> cones_of(const StarTriangles& s, const Eigen::Vector3d& centre, const char* name) {
  // Half angles below 1.4 keep the sum of two below pi (the test for cones apart needs it).
  const double sin_limit = std::sin(1.4), cos_limit = std::cos(1.4);
  std::vector<Cone> cones(static_cast<std::size_t>(s.size()));
  for (std::int32_t t = 0; t < s.size(); ++t) {
    const Eigen::Vector3d a = s.a.col(t) - centre, b = s.b.col(t) - centre, c = s.c.col(t) - centre;
    cones[t] = cone_of(a, b, c);
    // Facing away from the centre: the centre sees the triangle counter-clockwise from behind.
    if (!(a.dot((b - a).cross(c - a)) > 0.0) || !wider(sin_limit, cos_limit, cones[t].sin_wide, cones[t].cos_wide)) {
      throw std::invalid_argument(fmt::format(
          "sliding interface: triangle {} of side {} (centroid {:.6g} {:.6g} {:.6g}) does not face away from the "
          "centre {:.6g} {:.6g} {:.6g}: the side is not star-shaped about it or not oriented outward",
          t, name, (s.a(0, t) + s.b(0, t) + s.c(0, t)) / 3.0, (s.a(1, t) + s.b(1, t) + s.c(1, t)) / 3.0,
          (s.a(2, t) + s.b(2, t) + s.c(2, t)) / 3.0, centre.x(), centre.y(), centre.z()));
    }
  }
  return cones;
}

// Side b's triangles by the bucket of their axes on a grid of unit-vector space whose spacing
// h bounds the chord between the axes of any two overlapping cones, so the 27 buckets around a
// point suffice. Kept as sorted keys with each bucket's cones in triangle order, side by side:
// a bucket is found by a binary search and its cones tested in one sweep, and the candidates
// come in the same order on every run (their order sets the round-off of every sum over
// overlaps).
class Buckets {
 public:
  Buckets(const std::vector<Cone>& cones, double h) : h_(h) {
    std::vector<std::pair<std::int64_t, std::int32_t>> order(cones.size());
    for (std::size_t t = 0; t < cones.size(); ++t) order[t] = {key_of(cones[t].axis, 0, 0, 0), static_cast<std::int32_t>(t)};
    std::sort(order.begin(), order.end());
    entry_.resize(order.size());
    for (std::size_t e = 0; e < order.size(); ++e) {
      if (key_.empty() || key_.back() != order[e].first) {
        key_.push_back(order[e].first);
        begin_.push_back(static_cast<std::int32_t>(e));
      }
      const Cone& c = cones[static_cast<std::size_t>(order[e].second)];
      entry_[e] = {c.axis, c.cos_half, c.sin_half, order[e].second};
    }
    begin_.push_back(static_cast<std::int32_t>(order.size()));
  }

  // Appends the triangles of the 27 buckets around the cone's axis, in key order, whose cones
  // are not apart from it: the angle between the axes exceeds the sum of the half angles, i.e.
  // its cosine is below cos(ha + hb) (the sum stays below pi: each is < 1.4). The keys of the
  // three buckets along the last index are consecutive, so one search finds the three.
  void gather(const Cone& cone, std::vector<std::int32_t>& out) const {
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const std::int64_t last = key_of(cone.axis, di, dj, 1);
        auto it = std::lower_bound(key_.begin(), key_.end(), key_of(cone.axis, di, dj, -1));
        for (; it != key_.end() && *it <= last; ++it) {
          const auto b = static_cast<std::size_t>(it - key_.begin());
          for (auto e = static_cast<std::size_t>(begin_[b]); e < static_cast<std::size_t>(begin_[b + 1]); ++e) {
            const Entry& other = entry_[e];
            if (cone.axis.dot(other.axis) < cone.cos_half * other.cos_half - cone.sin_half * other.sin_half) continue;
            out.push_back(other.tri);
          }
        }
      }
  }

 private:
  struct Entry {
    Eigen::Vector3d axis;
    double cos_half, sin_half;
    std::int32_t tri;
  };

  // The key of the bucket (di, dj, dk) away from the axis's own; the indices stay below 4096
  // (h >= 1e-3), so keys of different buckets never coincide.
  [[nodiscard]] std::int64_t key_of(const Eigen::Vector3d& d, std::int64_t di, std::int64_t dj, std::int64_t dk) const {
    const auto index = [this](double v) { return static_cast<std::int64_t>(std::floor((v + 1.0) / h_)); };
    return ((index(d.x()) + di) * 4096 + index(d.y()) + dj) * 4096 + index(d.z()) + dk;
  }

  double h_;
  std::vector<std::int64_t> key_;    // sorted, unique
  std::vector<std::int32_t> begin_;  // per key (and one past the last): its first entry
  std::vector<Entry> entry_;         // by key, each bucket's in triangle order
};

// Two triangles without a common area: a contact if, against a minutely grown clip (edges that
// coincide in exact arithmetic may sit either side of each other in floating point), what is
// left spans a stretch of edge. Returns whether it does, with the stretch's ends in the chart.
bool contact_of(const Polygon& subject, const Polygon& clip, double clip_area, Point& end0, Point& end1) {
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
  if (!(longest > 1e-8 * clip_area)) return false;
  end0 = touch[far0];
  end1 = touch[far1];
  return true;
}

// The intersection, each overlap (and with contacts each contact) handed on as it is found: in
// the order of side a's triangles and, for each, of its candidates.
template <class OnOverlap, class OnContact>
void intersect(const StarTriangles& side_a, const StarTriangles& side_b, const Eigen::Vector3d& centre,
               bool with_contacts, OnOverlap&& on_overlap, OnContact&& on_contact) {
  const std::vector<Cone> ca = cones_of(side_a, centre, "a"), cb = cones_of(side_b, centre, "b");
  const double h = std::max(widest_half_angle(side_a, ca, centre) + widest_half_angle(side_b, cb, centre), 1e-3);
  const Buckets buckets(cb, h);
  std::vector<std::int32_t> candidates;
  for (std::int32_t ta = 0; ta < side_a.size(); ++ta) {
    const Cone& cone = ca[ta];
    candidates.clear();
    buckets.gather(cone, candidates);
    const Chart chart(cone.axis);
    const Eigen::Vector3d a0 = side_a.a.col(ta) - centre, a1 = side_a.b.col(ta) - centre, a2 = side_a.c.col(ta) - centre;
    Polygon clip(3);
    if (!chart.project(a0, clip[0]) || !chart.project(a1, clip[1]) || !chart.project(a2, clip[2])) continue;
    const double clip_area = signed_area(clip);
    const Eigen::Vector3d normal_a = (a1 - a0).cross(a2 - a0);
    for (const std::int32_t tb : candidates) {
      const Eigen::Vector3d b0 = side_b.a.col(tb) - centre, b1 = side_b.b.col(tb) - centre,
                            b2 = side_b.c.col(tb) - centre;
      Polygon subject(3);
      if (!chart.project(b0, subject[0]) || !chart.project(b1, subject[1]) || !chart.project(b2, subject[2])) continue;
      // Apart, the clip would leave nothing, or a sliver of round-off whose area fails the test
      // below: the same outcome.
      const Polygon overlap = apart(subject, clip) ? Polygon() : clip_convex(subject, clip);
      if (overlap.size() < 3 || !(signed_area(overlap) > 1e-14 * clip_area)) {
        Point end0, end1;
        if (with_contacts && contact_of(subject, clip, clip_area, end0, end1)) {
          TriangleContact contact;
          contact.tri_a = ta;
          contact.tri_b = tb;
          contact.end0 = centre + lift_point(chart, end0, a0, normal_a);
          contact.end1 = centre + lift_point(chart, end1, a0, normal_a);
          on_contact(contact);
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
      on_overlap(o);
    }
  }
}

}  // namespace

StarIntersection intersect_star_surfaces(const StarTriangles& side_a, const StarTriangles& side_b,
                                         const Eigen::Vector3d& centre, bool with_contacts) {
  StarIntersection result;
  intersect(
      side_a, side_b, centre, with_contacts, [&](const TriangleOverlap& o) { result.overlaps.push_back(o); },
      [&](const TriangleContact& c) { result.contacts.push_back(c); });
  return result;
}

void for_each_overlap(const StarTriangles& side_a, const StarTriangles& side_b, const Eigen::Vector3d& centre,
                      const std::function<void(const TriangleOverlap&)>& visit) {
  intersect(side_a, side_b, centre, false, visit, [](const TriangleContact&) {});
}

}  // namespace evtol::sliding
