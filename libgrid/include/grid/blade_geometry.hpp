#pragma once
// A rotor's blades as lofted sections (Eigen only): the gmsh model lofts them, the
// size field refines at their edges, the tests check their pitch against the spin sense.
//
// Blade b of a rotor with n blades points along e_s = (cos psi_b, 0, sin psi_b), psi_b = 2 pi b / n.
// The rotor turns about world y with the spin of evtol::control::kPropellerTable: counter-clockwise seen
// from above is +y, so a section at span s moves along t = spin (e_y x e_s). The section is a
// rounded flat plate of chord c and thickness t c (flat sides, semicircular edges of radius t c / 2)
// centred on the span axis, its chord pitched by the twist theta(s) with the leading edge up: chord
// direction (trailing to leading edge) cos theta t + sin theta e_y. Its height, (c - t c) sin theta
// / 2 + t c / 2 on each side, stays within flight::blade_half_height_m. Air meets the blade from ahead and below at a positive angle
// of attack, which pushes it down: the thrust points up for either spin sense.
//
// The twist runs linearly from root_twist at the hub radius to tip_twist at the tip. The loft
// starts inside the hub (at half its radius), so that the blade root is buried in the hub and the
// blade and hub make one solid.
#include <vector>

#include <Eigen/Core>

#include "flight/aircraft_geometry.hpp"

namespace evtol::grid {

struct BladeSection {
  double span_m = 0.0;                                   // s, distance from the rotor axis
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();      // on the span axis, world
  Eigen::Vector3d chord_dir = Eigen::Vector3d::UnitX();  // unit, trailing edge -> leading edge
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();     // unit, across the section (span x chord)
  Eigen::Vector3d span_dir = Eigen::Vector3d::UnitZ();   // unit, e_s
  double semi_chord_m = 0.0, semi_thickness_m = 0.0;
  [[nodiscard]] Eigen::Vector3d leading_edge() const { return centre + semi_chord_m * chord_dir; }
  [[nodiscard]] Eigen::Vector3d trailing_edge() const { return centre - semi_chord_m * chord_dir; }
};

struct Blade {
  std::vector<BladeSection> sections;  // root (inside the hub) to tip
};

// +y for a counter-clockwise rotor (seen from above), -y for a clockwise one.
[[nodiscard]] Eigen::Vector3d spin_axis(int propeller);

// Blade pitch at span s (linear from the hub radius to the tip; extended linearly inside the hub).
[[nodiscard]] double twist_rad(const flight::RotorParams& rotor, double span_m);

// The blades of propeller `propeller` (1..8) about the rotor centre `centre` (world), with
// `sections` stations from half the hub radius to the tip (at least 2).
[[nodiscard]] std::vector<Blade> rotor_blades(const flight::RotorParams& rotor, int propeller,
                                              const Eigen::Vector3d& centre, int sections = 6);

}  // namespace evtol::grid
