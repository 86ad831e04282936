#pragma once
// Mass properties of a solid bounded by a closed triangulated surface, at constant density, by
// the divergence theorem: exact (to round-off) for the polyhedron.

#include <Eigen/Core>

#include "rigid/model.hpp"
#include "rigid/principal_axes.hpp"
#include "rigid/surface.hpp"

namespace evtol::rigid {

// Geometric moments of the enclosed volume (unit density).
struct VolumeIntegrals {
  double volume;                  // [m^3]
  Eigen::Vector3d centroid;       // [m], in the surface's coordinates
  Eigen::Matrix3d second_moment;  // ∫ (x − c)(x − c)^T dV about the centroid [m^5]
};

// Validates the surface (check_closed_surface; throws SurfaceError) and integrates. Each
// triangle with the centroid-relative origin spans a signed tetrahedron; the sum of their exact
// moments is the polyhedron's. Two passes (first the centroid, then the moments about it) keep
// the round-off small for a body far from the origin.
VolumeIntegrals volume_integrals(const Surface& surface);

// The same solid with a total mass [kg] at constant density.
struct MassProperties {
  double mass;               // [kg]
  double volume;             // [m^3]
  double density;            // mass / volume [kg/m^3]
  Eigen::Vector3d centroid;  // centre of mass [m], surface coordinates
  Eigen::Matrix3d inertia;   // about the centre of mass, axes parallel to the surface's [kg m^2]
  PrincipalAxes principal;   // of `inertia`: ascending moments, right-handed axes
};

// Throws SurfaceError for an invalid surface and std::invalid_argument for a mass that is not
// finite and positive.
MassProperties mass_properties(const Surface& surface, double mass);

// A Model whose body frame has the surface's axes with its origin at the centroid: a State
// using it has its position at the centroid (mass_properties(...).centroid mapped to the world).
Model model_from_surface(const Surface& surface, double mass);

}  // namespace evtol::rigid
