// A particle for the unit tests of the collision models: its centre, radius,
// velocity and spin.
#pragma once

#include <dlmfd/particles/particle.h>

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
} // namespace dlmfd_unit
