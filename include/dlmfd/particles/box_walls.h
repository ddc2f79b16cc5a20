// The plane walls of the box, the sides that are not periodic: their
// distance from a point, their normal and their velocity (a moving wall's).
// Shared by the collision models and the overlap check.
#pragma once

#include <dlmfd/core/parameters.h>

#include <array>
#include <vector>

namespace dlmfd
{
  /// The plane walls of the box (its sides that are not periodic).
  template <int dim>
  struct BoxWalls
  {
    explicit BoxWalls(const Parameters &parameters);
    /// The distance of @p x to the wall @p side (dlmfd::Side).
    double distance(const Point<dim> &x, unsigned int side) const;
    /// The unit normal of @p side into the box.
    static Tensor<1, dim> normal(unsigned int side);
    GeometryParameters                  geometry;
    std::vector<unsigned int>           sides;
    std::array<Tensor<1, dim>, 2 * dim> velocity; // of a moving wall, else 0
  };
} // namespace dlmfd
