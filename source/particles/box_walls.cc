#include <dlmfd/particles/box_walls.h>

namespace dlmfd
{
  BoxWalls::BoxWalls(const Parameters &p)
    : geometry(p.geometry)
  {
    for (unsigned int s = 0; s < n_sides; ++s)
      {
        if (!geometry.periodic_side(s))
          sides.push_back(s);
        if (p.boundary.sides[s].velocity == SideCondition::Velocity::moving_wall)
          velocity[s] = to_dim<2>(p.boundary.sides[s].wall_velocity);
      }
  }

  double BoxWalls::distance(const Point<2> &x, const unsigned int side) const
  {
    switch (static_cast<Side>(side))
      {
        case Side::left:
          return x[0];
        case Side::right:
          return geometry.length - x[0];
        case Side::bottom:
          return x[1];
        default:
          return geometry.height - x[1];
      }
  }

  Tensor<1, 2> BoxWalls::normal(const unsigned int side)
  {
    Tensor<1, 2> n;
    n[side / 2] = side % 2 == 0 ? 1. : -1.;
    return n;
  }
} // namespace dlmfd
