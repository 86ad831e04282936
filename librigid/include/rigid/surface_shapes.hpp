#pragma once
// Closed, outward-oriented triangulations of simple solids, centred at the origin. Used by the
// tests (their inertia is known) and as building blocks of the aircraft geometry.

#include <Eigen/Core>

#include "rigid/surface.hpp"

namespace evtol::rigid {

// Box with edge lengths size = (a, b, c) along x, y, z: 8 vertices, 12 triangles.
Surface box(const Eigen::Vector3d& size);

// Icosphere: the icosahedron inscribed in the sphere, each triangle split into four
// `subdivisions` times with new vertices projected onto the sphere: 20·4^n triangles, all
// vertices on the sphere (so the polyhedron is inscribed). 0 <= subdivisions <= 8.
Surface icosphere(double radius, int subdivisions);

// Closed cylinder with axis z from −length/2 to +length/2: the prism over the regular polygon
// of `segments` sides inscribed in the circle (a vertex on +x), with fan-triangulated caps:
// 2·segments + 2 vertices, 4·segments triangles. segments >= 3.
Surface cylinder(double radius, double length, int segments);

}  // namespace evtol::rigid
