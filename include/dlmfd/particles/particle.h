// The state of a rigid particle, a disk (2D) or a sphere (3D). Shared by
// every discretisation: nothing here knows the fluid mesh.
//
// The rotation is written once for both dimensions (doc/method.md): the
// angular velocity is a scalar omega about z in 2D and a vector in 3D
// (AngularVector<dim>), the rigid velocity U + omega x r and the torque r x F
// by cross() and moment(); the orientation is an angle in 2D and a unit
// quaternion in 3D (Orientation<dim>), turned by the rotation vector of a
// step (rotate()). A body has n_rigid_modes(dim) = dim (dim + 1) / 2
// velocity unknowns, numbered U_0 .. U_{dim-1}, then the rotations.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace dlmfd
{
  /// Rigid-body velocity unknowns of a body: 3 in 2D, 6 in 3D.
  constexpr unsigned int n_rigid_modes(const int dim) { return dim * (dim + 1) / 2; }
  /// Rotational unknowns: 1 in 2D (about z), 3 in 3D.
  constexpr unsigned int n_rotations(const int dim) { return dim == 2 ? 1 : 3; }

  /// The angular velocity (and torque) of a body: omega_z in 2D, a vector in 3D.
  template <int dim>
  using AngularVector = std::conditional_t<dim == 2, double, Tensor<1, 3>>;

  /// The rotation component k of @p w (2D: k = 0 only).
  inline double rotation_component(const double w, unsigned int) { return w; }
  inline double rotation_component(const Tensor<1, 3> &w, const unsigned int k) { return w[k]; }
  inline double &rotation_component_of(double &w, unsigned int) { return w; }
  inline double &rotation_component_of(Tensor<1, 3> &w, const unsigned int k) { return w[k]; }
  /// |w|
  inline double magnitude(const double w) { return std::abs(w); }
  inline double magnitude(const Tensor<1, 3> &w) { return w.norm(); }

  /// omega x r: the velocity of the rotation @p w at the offset @p r.
  inline Tensor<1, 2> cross(const double w, const Tensor<1, 2> &r) { return Tensor<1, 2>({-w * r[1], w * r[0]}); }
  inline Tensor<1, 3> cross(const Tensor<1, 3> &w, const Tensor<1, 3> &r) { return cross_product_3d(w, r); }
  /// r x f: the moment of the force @p f at the offset @p r (2D: its z component).
  inline double       moment(const Tensor<1, 2> &r, const Tensor<1, 2> &f) { return r[0] * f[1] - r[1] * f[0]; }
  inline Tensor<1, 3> moment(const Tensor<1, 3> &r, const Tensor<1, 3> &f) { return cross_product_3d(r, f); }

  /// A unit quaternion q = (w, v): the rotation by the angle 2 acos(w)
  /// about v / |v|.
  struct Quaternion
  {
    double       w = 1.;
    Tensor<1, 3> v;

    /// The rotation by the angle |theta| about theta / |theta|.
    static Quaternion from_rotation_vector(const Tensor<1, 3> &theta)
    {
      const double angle = theta.norm();
      Quaternion   q;
      q.w = std::cos(0.5 * angle);
      // sin(angle/2)/angle -> 1/2 for small angles, without the division
      const double s = angle > 1e-8 ? std::sin(0.5 * angle) / angle : 0.5 - angle * angle / 48.;
      q.v            = s * theta;
      return q;
    }
    /// q * p: the rotation p, then q.
    Quaternion operator*(const Quaternion &p) const
    {
      Quaternion r;
      r.w = w * p.w - v * p.v;
      r.v = w * p.v + p.w * v + cross_product_3d(v, p.v);
      return r;
    }
    /// R(q) x = x + 2 w (v x x) + 2 v x (v x x).
    Tensor<1, 3> rotate(const Tensor<1, 3> &x) const
    {
      const Tensor<1, 3> t = 2. * cross_product_3d(v, x);
      return x + w * t + cross_product_3d(v, t);
    }
    /// R(q)^T x, the inverse rotation.
    Tensor<1, 3> rotate_back(const Tensor<1, 3> &x) const
    {
      const Tensor<1, 3> t = -2. * cross_product_3d(v, x);
      return x + w * t - cross_product_3d(v, t);
    }
    double norm() const { return std::sqrt(w * w + v * v); }
  };

  /// The orientation of a body: its angle (2D) or a unit quaternion (3D).
  template <int dim>
  using Orientation = std::conditional_t<dim == 2, double, Quaternion>;

  /// The orientation @p q turned by the rotation vector @p theta (in the
  /// fixed frame: the rotation of a step, omega dt): exact for a constant
  /// angular velocity; renormalised so that round-off does not accumulate.
  inline void rotate(double &angle, const double theta) { angle += theta; }
  inline void rotate(Quaternion &q, const Tensor<1, 3> &theta)
  {
    q                  = Quaternion::from_rotation_vector(theta) * q;
    const double scale = 1. / q.norm();
    q.w *= scale;
    q.v *= scale;
  }

  /// The state of one particle: its description (core/parameters.h) in dim
  /// components plus what changes in time.
  template <int dim>
  struct Particle
  {
    Point<dim>         center;
    double             radius = 0.;
    Tensor<1, dim>     velocity;            // U
    AngularVector<dim> angular_velocity{};  // omega
    double             surface_temperature = 0.; // T_b of (48)
    Orientation<dim>   orientation{};

    Particle() = default;
    explicit Particle(const ParticleDescription &d)
      : radius(d.radius)
      , surface_temperature(d.surface_temperature)
    {
      for (unsigned int k = 0; k < dim; ++k)
        {
          center[k]   = d.center[k];
          velocity[k] = d.velocity[k];
        }
      if constexpr (dim == 2)
        angular_velocity = d.angular_velocity[2];
      else
        angular_velocity = d.angular_velocity;
    }

    /// |P|: the disk's area (per unit depth) or the sphere's volume.
    double volume() const
    {
      return dim == 2 ? M_PI * radius * radius : 4. / 3. * M_PI * radius * radius * radius;
    }
    /// The surface of the body: the circumference (2D) or the sphere's area.
    double surface() const { return dim == 2 ? 2. * M_PI * radius : 4. * M_PI * radius * radius; }
    /// Moment of inertia per unit density about any axis through the centre
    /// (disk: |P| a^2 / 2; sphere: 2 |P| a^2 / 5).
    double moment_of_inertia() const { return (dim == 2 ? 0.5 : 0.4) * volume() * radius * radius; }

    /// Velocity unknown k (0 .. dim-1: U_k; then the rotations).
    double mode_velocity(const unsigned int k) const
    {
      return k < dim ? velocity[k] : rotation_component(angular_velocity, k - dim);
    }
    void set_mode_velocity(const unsigned int k, const double value)
    {
      if (k < dim)
        velocity[k] = value;
      else
        rotation_component_of(angular_velocity, k - dim) = value;
    }

    /// The point at offset r from the centre in the particle frame (the
    /// frame turned by the orientation).
    Point<dim> from_particle_frame(const Tensor<1, dim> &r) const
    {
      if constexpr (dim == 2)
        {
          const double c = std::cos(orientation), s = std::sin(orientation);
          return center + Tensor<1, 2>({c * r[0] - s * r[1], s * r[0] + c * r[1]});
        }
      else
        return center + orientation.rotate(r);
    }

    /// The offset of x from the centre in the particle frame.
    Tensor<1, dim> to_particle_frame(const Point<dim> &x) const
    {
      const Tensor<1, dim> r = x - center;
      if constexpr (dim == 2)
        {
          const double c = std::cos(orientation), s = std::sin(orientation);
          return Tensor<1, 2>({c * r[0] + s * r[1], -s * r[0] + c * r[1]});
        }
      else
        return orientation.rotate_back(r);
    }

    /// Rigid-body velocity U + omega x r at the point x.
    Tensor<1, dim> rigid_velocity(const Point<dim> &x) const
    {
      if constexpr (dim == 2)
        {
          // (written out: the digits of the 2D cases)
          const Tensor<1, 2> r = x - center;
          Tensor<1, 2>       v = velocity;
          v[0] -= angular_velocity * r[1];
          v[1] += angular_velocity * r[0];
          return v;
        }
      else
        return velocity + cross(angular_velocity, x - center);
    }
  };

} // namespace dlmfd
