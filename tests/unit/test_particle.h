// A particle for the unit tests of the collision models: its centre, radius,
// velocity and spin.
#pragma once

#include <dlmfd/particles/particle.h>

namespace dlmfd_unit
{
  inline dlmfd::Particle particle(const double x, const double y, const double a, const double ux, const double uy,
                                  const double omega = 0.)
  {
    dlmfd::ParticleDescription d;
    d.center           = dealii::Point<2>(x, y);
    d.radius           = a;
    d.velocity         = dealii::Tensor<1, 2>({ux, uy});
    d.angular_velocity = omega;
    return dlmfd::Particle(d);
  }
} // namespace dlmfd_unit
