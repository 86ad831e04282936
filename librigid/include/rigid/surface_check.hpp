#pragma once
// Validation of a closed, consistently outward-oriented, manifold triangulated surface.

#include <stdexcept>
#include <string>
#include <vector>

#include "rigid/surface.hpp"

namespace evtol::rigid {

// What is wrong with a surface; thrown by check_closed_surface and the mass-property functions.
// `vertices` names the offending edge (two vertex indices) or triangle (three) where there is
// one, `triangles` the triangles involved; what() says the same in words.
class SurfaceError : public std::invalid_argument {
 public:
  enum class Kind {
    degenerate,                // empty input, bad index, repeated vertex, zero area, non-finite
                               // coordinate, zero enclosed volume
    open_edge,                 // an edge used by one triangle only (a hole)
    inconsistent_orientation,  // an edge traversed twice in the same direction
    non_manifold_edge,         // an edge shared by more than two triangles
    inward,                    // closed and consistent, but the enclosed volume is negative
  };

  SurfaceError(Kind kind, const std::string& what, std::vector<int> vertices, std::vector<int> triangles);

  Kind kind() const noexcept { return kind_; }
  const std::vector<int>& vertices() const noexcept { return vertices_; }
  const std::vector<int>& triangles() const noexcept { return triangles_; }

 private:
  Kind kind_;
  std::vector<int> vertices_;
  std::vector<int> triangles_;
};

// Throws SurfaceError unless the surface is closed (every edge used by exactly two triangles),
// consistently oriented (those two traverse it in opposite directions), free of degenerate
// triangles (repeated index, area below 1e-14 of the bounding-box diagonal squared) and
// non-finite coordinates, and encloses a positive volume (outward orientation). Checks are made
// in that order and the first failure found is reported. Returns the enclosed volume [m^3].
double check_closed_surface(const Surface& surface);

}  // namespace evtol::rigid
