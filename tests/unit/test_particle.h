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

  /// A closed box 8 x 8 (x 8 in 3D) without fluid forces that matter: the collisions of the
  /// sub-stepped particle equations alone (U* = U^n + dt F_c/M: the fluid step's particle
  /// equations carry only the last step's contact force), soft contact without lubrication.
  constexpr double dry_density_ratio = 2.;
  inline dlmfd::Parameters dry_box(const double e, const double mu_c, const unsigned int dimension = 2)
  {
    dlmfd::Parameters p;
    p.dimension                      = dimension;
    p.geometry.length                = 8.;
    p.geometry.height                = 8.;
    p.geometry.depth                 = 8.;
    p.geometry.cells_per_unit_length = 8;
    p.physics.reynolds               = 10.;
    p.time.time_step                 = 1e-3;
    p.particles.density_ratio        = dry_density_ratio;
    p.particles.motion               = dlmfd::ParticleParameters::Motion::free;
    auto &c                          = p.particles.collisions;
    c.model                          = dlmfd::CollisionParameters::Model::soft_contact;
    c.restitution_coefficient        = e;
    c.friction_coefficient           = mu_c;
    c.lubrication_activation         = 0.; // dry: no lubrication
    return p;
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
