// The state of a rigid circular particle. Shared by every discretisation:
// nothing here knows the fluid mesh.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <string>
#include <vector>

namespace dlmfd
{
  /// The state of one particle: its description (core/parameters.h) plus
  /// what changes in time.
  struct Particle : ParticleDescription
  {
    double orientation = 0.;

    Particle() = default;
    explicit Particle(const ParticleDescription &d)
      : ParticleDescription(d)
    {}

    double area() const { return M_PI * radius * radius; }
    /// Moment of inertia per unit density about the centre (disk: area a^2 / 2).
    double moment_of_inertia() const { return 0.5 * area() * radius * radius; }

    /// The point at offset r from the centre in the particle frame (the
    /// frame turned by the orientation).
    Point<2> from_particle_frame(const Tensor<1, 2> &r) const
    {
      const double c = std::cos(orientation), s = std::sin(orientation);
      return center + Tensor<1, 2>({c * r[0] - s * r[1], s * r[0] + c * r[1]});
    }

    /// The offset of x from the centre in the particle frame.
    Tensor<1, 2> to_particle_frame(const Point<2> &x) const
    {
      const Tensor<1, 2> r = x - center;
      const double       c = std::cos(orientation), s = std::sin(orientation);
      return Tensor<1, 2>({c * r[0] + s * r[1], -s * r[0] + c * r[1]});
    }

    /// Rigid-body velocity U + omega x r at the point x.
    Tensor<1, 2> rigid_velocity(const Point<2> &x) const
    {
      const Tensor<1, 2> r = x - center;
      Tensor<1, 2>       v = velocity;
      v[0] -= angular_velocity * r[1];
      v[1] += angular_velocity * r[0];
      return v;
    }
  };

} // namespace dlmfd
