#pragma once
// The mesh size field of the grid (Eigen only): the size gmsh is asked for at a point of a
// domain. Each feature f (a domain's surface, the aircraft's walls, the blade surfaces and their
// leading and trailing edges, the narrow gaps) asks for its own size h_f at the feature, growing
// linearly with the distance from it at the growth rate of the domain the point lies in:
//
//     h_d(x) = min( max_d, min_f ( h_f + growth_d * dist_f(x) ) ).
//
// On a surface between two domains the smaller of the two applies, so both sides of an interface
// ask for the same size. Distances are exact for spheres, cylinders, discs and lines, and close
// upper estimates for the ellipsoid (along the ray from its centre) and the blades (to the chord
// ribbon); a size field needs no more.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "grid/grid_layout.hpp"
#include "grid/grid_params.hpp"

namespace evtol::grid {

class SizeField {
 public:
  SizeField(const GridLayout& layout, const MeshSizes& sizes, AeroMode mode);

  // The size at x in domain `domain` (kOuter .. kFirstProp + 7).
  [[nodiscard]] double size(int domain, const Eigen::Vector3d& x) const;
  // The smallest over several domains (a surface between them, or a curve or point they share).
  [[nodiscard]] double size(std::span<const int> domains, const Eigen::Vector3d& x) const;

  // The smallest size asked for anywhere (the blade edges in blades mode).
  [[nodiscard]] double smallest() const;

 private:
  enum class Kind { sphere, cylinder, disc, segment, capsule, ellipsoid, blade };
  struct Feature {
    Kind kind = Kind::sphere;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();  // centre, or a segment's first end
    Eigen::Vector3d b = Eigen::Vector3d::Zero();  // axis, semi-axes, or a segment's second end
    double r = 0.0, h = 0.0;                      // radius, height (cylinders)
    double size = 0.0;
    int blade_index = -1;                         // into blades_ for Kind::blade
  };
  static Feature feature(Kind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, double h,
                         double size, int blade_index = -1) {
    Feature f;
    f.kind = kind;
    f.a = a;
    f.b = b;
    f.r = r;
    f.h = h;
    f.size = size;
    f.blade_index = blade_index;
    return f;
  }
  // The features near one rotor (its blades and edges), skipped as a group far from the rotor.
  struct Group {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0, smallest = 0.0;
    std::vector<Feature> features;
  };
  struct BladeRibbon {
    Eigen::Vector3d centre, span_dir, motion;  // rotor centre, span direction, direction of motion
    double root = 0.0, tip = 0.0, semi_chord = 0.0, semi_thickness = 0.0;
    double twist_root = 0.0, twist_slope = 0.0;  // theta(s) = twist_root + twist_slope (s - root)
  };

  [[nodiscard]] double distance(const Feature& f, const Eigen::Vector3d& x) const;
  [[nodiscard]] double blade_distance(const BladeRibbon& b, const Eigen::Vector3d& x) const;

  std::vector<Feature> global_;
  std::vector<Group> groups_;
  std::vector<BladeRibbon> blades_;
  std::array<double, kDomainCount> max_{}, growth_{};
  double smallest_ = 0.0;
};

}  // namespace evtol::grid
