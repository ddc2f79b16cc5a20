#include <dlmfd/particles/box_walls.h>

namespace dlmfd
{
  template <int dim>
  BoxWalls<dim>::BoxWalls(const Parameters &p)
    : geometry(p.geometry)
  {
    for (unsigned int s = 0; s < 2 * dim; ++s)
      {
        if (!geometry.periodic_side(s))
          sides.push_back(s);
        if (p.boundary.sides[s].velocity == SideCondition::Velocity::moving_wall)
          velocity[s] = to_dim<dim>(p.boundary.sides[s].wall_velocity);
      }
  }

  template <int dim>
  double BoxWalls<dim>::distance(const Point<dim> &x, const unsigned int side) const
  {
    // side 2d is at x_d = 0, side 2d + 1 at x_d = extent
    const unsigned int d = side / 2;
    return side % 2 == 0 ? x[d] : geometry.extent(d) - x[d];
  }

  template <int dim>
  Tensor<1, dim> BoxWalls<dim>::normal(const unsigned int side)
  {
    Tensor<1, dim> n;
    n[side / 2] = side % 2 == 0 ? 1. : -1.;
    return n;
  }

  template struct BoxWalls<2>;
  template struct BoxWalls<3>;
} // namespace dlmfd
