// A particle for the unit tests of the collision models: its centre, radius,
// velocity and spin.
#pragma once

#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/particle.h>

#include <utility>
#include <vector>

namespace dlmfd_unit
{
  inline dlmfd::Particle<2> particle(const double x, const double y, const double a, const double ux, const double uy,
                                     const double omega = 0.)
  {
    dlmfd::Particle<2> P;
    P.center           = dealii::Point<2>(x, y);
    P.radius           = a;
    P.velocity         = dealii::Tensor<1, 2>({ux, uy});
    P.angular_velocity = omega;
    return P;
  }

  /// The pairs (p < q) the neighbour list finds within @p reach, and the
  /// pairs all-pairs finds: the two must agree.
  template <int dim>
  std::pair<std::vector<std::pair<unsigned int, unsigned int>>, std::vector<std::pair<unsigned int, unsigned int>>>
  neighbour_and_all_pairs(const dlmfd::GeometryParameters &g, const std::vector<dlmfd::Particle<dim>> &particles,
                          const double reach)
  {
    dlmfd::NeighbourList<dim> list(g);
    list.update(particles, reach);
    std::vector<std::pair<unsigned int, unsigned int>> found, expected;
    for (const auto &pair : list.pairs())
      found.emplace_back(pair.p, pair.q);
    for (unsigned int p = 0; p < particles.size(); ++p)
      for (unsigned int q = p + 1; q < particles.size(); ++q)
        if (g.separation(particles[p].center, particles[q].center).norm() - particles[p].radius -
              particles[q].radius <
            reach)
          expected.emplace_back(p, q);
    return {found, expected};
  }
} // namespace dlmfd_unit
