#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/particle_motion.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dlmfd
{
  namespace
  {
    /// The rotations in a checkpoint record: one number per body in 2D,
    /// three in 3D.
    void write_rotations(StateWriter &out, const std::string &name, const std::vector<double> &w)
    {
      out.write(name, w);
    }
    void write_rotations(StateWriter &out, const std::string &name, const std::vector<Tensor<1, 3>> &w)
    {
      out.write(name, w);
    }
    void read_rotations(StateReader &in, const std::string &name, const long n, std::vector<double> &w)
    {
      w = in.doubles(name, n);
    }
    void read_rotations(StateReader &in, const std::string &name, const long n, std::vector<Tensor<1, 3>> &w)
    {
      w = in.tensors<3>(name, n);
    }
    /// The orientations: the angle (2D) or the quaternion's four numbers (3D).
    void write_orientations(StateWriter &out, const std::vector<double> &angles)
    {
      out.write("particle_orientations", angles);
    }
    void write_orientations(StateWriter &out, const std::vector<Quaternion> &q)
    {
      std::vector<double> flat;
      for (const auto &o : q)
        flat.insert(flat.end(), {o.w, o.v[0], o.v[1], o.v[2]});
      out.write("particle_orientations", flat);
    }
    void read_orientations(StateReader &in, const long n, std::vector<double> &angles)
    {
      angles = in.doubles("particle_orientations", n);
    }
    void read_orientations(StateReader &in, const long n, std::vector<Quaternion> &q)
    {
      const auto flat = in.doubles("particle_orientations", 4 * n);
      q.resize(n);
      for (long p = 0; p < n; ++p)
        {
          q[p].w = flat[4 * p];
          for (unsigned int d = 0; d < 3; ++d)
            q[p].v[d] = flat[4 * p + 1 + d];
        }
    }
  } // namespace

  template <int dim>
  ParticleMotion<dim>::ParticleMotion(const Parameters &parameters, const double cell_size)
    : parameters(parameters)
    , h(cell_size)
  {
    for (const auto &d : parameters.particles.particles)
      {
        state.emplace_back(d);
        if (parameters.particles.motion == ParticleParameters::Motion::fixed)
          {
            state.back().velocity         = Tensor<1, dim>();
            state.back().angular_velocity = AngularVector<dim>();
          }
        old_velocity.push_back(state.back().velocity);
        old_angular_velocity.push_back(state.back().angular_velocity);
      }
    linear_acceleration.assign(state.size(), Tensor<1, dim>());
    rotational_acceleration.assign(state.size(), AngularVector<dim>());
    if (parameters.particles.brownian.model == BrownianParameters::Model::particle_force)
      brownian.emplace(parameters.particles.brownian, parameters.physics.reynolds, parameters.particles.density_ratio);
  }

  template <int dim>
  void ParticleMotion<dim>::particle_equations(const unsigned int step, const double dt, const Vector<double> &R_lambda,
                                               const std::vector<double>             &T_integral,
                                               const std::vector<AngularVector<dim>> &T_moment,
                                               Vector<double> &mass_over_dt, Vector<double> &rhs) const
  {
    constexpr unsigned int n_modes = n_rigid_modes(dim);
    const auto            &pp      = parameters.particles;
    const auto            &phys    = parameters.physics;
    const Tensor<1, dim>   g_hat   = to_dim<dim>(phys.gravity_direction);
    const double beta = (pp.density_ratio * pp.thermal_expansion_ratio - 1.) * phys.buoyancy_coefficient();
    mass_over_dt.reinit(n_modes * state.size());
    rhs.reinit(n_modes * state.size());
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        const auto          &P         = state[p];
        const double         volume    = P.volume();
        const double         excess    = pp.density_ratio - 1.;
        const Tensor<1, dim> F_applied = applied_force(step, p, dt);
        for (unsigned int k = 0; k < n_modes; ++k)
          {
            const double K     = excess * (k < dim ? volume : P.moment_of_inertia());
            const double V     = P.mode_velocity(k);
            const double V_old = k < dim ? old_velocity[p][k] : rotation_component(old_angular_velocity[p], k - dim);
            // gravity on the excess mass, the buoyancy of the particle's temperature, the applied force
            const double F = k < dim ? excess * volume * phys.froude * g_hat[k] - beta * T_integral[p] * g_hat[k] +
                                         F_applied[k] :
                                       -beta * rotation_component(T_moment[p], k - dim);
            const unsigned int i        = n_modes * p + k;
            const double       implicit = std::max(K, 0.), lagged = std::min(K, 0.);
            mass_over_dt(i)             = implicit / dt;
            rhs(i) = F - R_lambda(i) + implicit * V / dt - lagged * (V - V_old) / dt;
          }
      }
  }

  template <int dim>
  Tensor<1, dim> ParticleMotion<dim>::applied_force(const unsigned int step, const unsigned int p, const double dt) const
  {
    Tensor<1, dim> F = brownian ? brownian->force<dim>(step, p, state[p].volume(), dt) : Tensor<1, dim>();
    if (step == 1)
      F += to_dim<dim>(parameters.particles.impulse) / dt; // the impulse P at t = 0, as a force over the first step
    return F;
  }

  template <int dim>
  void ParticleMotion<dim>::set_velocities(const Vector<double> &V, const double dt)
  {
    constexpr unsigned int n_modes = n_rigid_modes(dim);
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        auto &P                 = state[p];
        old_velocity[p]         = P.velocity;
        old_angular_velocity[p] = P.angular_velocity;
        for (unsigned int k = 0; k < n_modes; ++k)
          P.set_mode_velocity(k, V(n_modes * p + k));
        linear_acceleration[p]     = (P.velocity - old_velocity[p]) / dt;
        rotational_acceleration[p] = (P.angular_velocity - old_angular_velocity[p]) / dt;
      }
  }

  template <int dim>
  void ParticleMotion<dim>::move(const double dt, const double time, const std::vector<Tensor<1, dim>> *displacement,
                                 const std::vector<AngularVector<dim>> *rotation)
  {
    if (parameters.particles.motion == ParticleParameters::Motion::fixed)
      return;
    const auto &geometry = parameters.geometry;
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        auto                    &P = state[p];
        const Tensor<1, dim>     U = free() ? 0.5 * (old_velocity[p] + P.velocity) : P.velocity;
        const AngularVector<dim> w =
          free() ? AngularVector<dim>(0.5 * (old_angular_velocity[p] + P.angular_velocity)) : P.angular_velocity;
        const Tensor<1, dim> step = displacement ? (*displacement)[p] : Tensor<1, dim>(dt * U);
        if (step.norm() > h)
          {
            char m[320];
            std::snprintf(m, sizeof(m),
                          "particle %u moved %.3g > one cell (h = %.3g) in one time step at t = %.6g "
                          "(|U| = %.3g): reduce the time step",
                          p, step.norm(), h, time, step.norm() / dt);
            throw RunError(m);
          }
        P.center += step;
        // the orientation turned by the rotation of the step (a quaternion in 3D)
        dlmfd::rotate(P.orientation, rotation ? (*rotation)[p] : AngularVector<dim>(dt * w));
        P.center = geometry.wrap(P.center);
      }
  }

  template <int dim>
  void ParticleMotion<dim>::shift_up(const double distance)
  {
    for (auto &P : state)
      P.center[1] += distance;
  }

  template <int dim>
  void ParticleMotion<dim>::save(StateWriter &out) const
  {
    std::vector<Tensor<1, dim>>     centres, velocities;
    std::vector<Orientation<dim>>   orientations;
    std::vector<AngularVector<dim>> angular_velocities;
    for (const auto &P : state)
      {
        centres.push_back(P.center);
        velocities.push_back(P.velocity);
        orientations.push_back(P.orientation);
        angular_velocities.push_back(P.angular_velocity);
      }
    out.write("particle_centres", centres);
    write_orientations(out, orientations);
    out.write("particle_velocities", velocities);
    write_rotations(out, "particle_angular_velocities", angular_velocities);
    out.write("particle_old_velocities", old_velocity);
    write_rotations(out, "particle_old_angular_velocities", old_angular_velocity);
    out.write("particle_accelerations", linear_acceleration);
    write_rotations(out, "particle_angular_accelerations", rotational_acceleration);
  }

  template <int dim>
  void ParticleMotion<dim>::load(StateReader &in)
  {
    const long                      n        = state.size();
    const auto                      centres  = in.tensors<dim>("particle_centres", n);
    std::vector<Orientation<dim>>   orientations;
    read_orientations(in, n, orientations);
    const auto                      velocity = in.tensors<dim>("particle_velocities", n);
    std::vector<AngularVector<dim>> spin;
    read_rotations(in, "particle_angular_velocities", n, spin);
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        state[p].center           = Point<dim>(centres[p]);
        state[p].orientation      = orientations[p];
        state[p].velocity         = velocity[p];
        state[p].angular_velocity = spin[p];
      }
    old_velocity = in.tensors<dim>("particle_old_velocities", n);
    read_rotations(in, "particle_old_angular_velocities", n, old_angular_velocity);
    linear_acceleration = in.tensors<dim>("particle_accelerations", n);
    read_rotations(in, "particle_angular_accelerations", n, rotational_acceleration);
  }

  template class ParticleMotion<2>;
  template class ParticleMotion<3>;
} // namespace dlmfd
