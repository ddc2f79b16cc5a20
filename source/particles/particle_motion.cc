#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/particle_motion.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dlmfd
{
  ParticleMotion::ParticleMotion(const Parameters &parameters, const double cell_size)
    : parameters(parameters)
    , h(cell_size)
  {
    for (const auto &d : parameters.particles.particles)
      {
        state.emplace_back(d);
        if (parameters.particles.motion == ParticleParameters::Motion::fixed)
          {
            state.back().velocity         = Tensor<1, 2>();
            state.back().angular_velocity = 0.;
          }
        old_velocity.push_back(state.back().velocity);
        old_angular_velocity.push_back(state.back().angular_velocity);
      }
    linear_acceleration.assign(state.size(), Tensor<1, 2>());
    rotational_acceleration.assign(state.size(), 0.);
    if (parameters.particles.brownian.model == BrownianParameters::Model::particle_force)
      brownian.emplace(parameters.particles.brownian, parameters.physics.reynolds, parameters.particles.density_ratio);
  }

  void ParticleMotion::particle_equations(const unsigned int step, const double dt, const Vector<double> &R_lambda,
                                          const std::vector<double> &T_integral, const std::vector<double> &T_moment,
                                          Vector<double> &mass_over_dt, Vector<double> &rhs) const
  {
    const auto  &pp    = parameters.particles;
    const auto  &phys  = parameters.physics;
    const Tensor<1, 2> g_hat = to_dim<2>(phys.gravity_direction);
    const double beta  = (pp.density_ratio * pp.thermal_expansion_ratio - 1.) * phys.buoyancy_coefficient();
    mass_over_dt.reinit(3 * state.size());
    rhs.reinit(3 * state.size());
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        const auto  &P        = state[p];
        const double area     = P.area();
        const double excess   = pp.density_ratio - 1.;
        const double K[3]     = {excess * area, excess * area, excess * P.moment_of_inertia()};
        const double V[3]     = {P.velocity[0], P.velocity[1], P.angular_velocity};
        const double V_old[3] = {old_velocity[p][0], old_velocity[p][1], old_angular_velocity[p]};
        const Tensor<1, 2> F_applied = applied_force(step, p, dt);
        const double F[3]     = {excess * area * phys.froude * g_hat[0] - beta * T_integral[p] * g_hat[0] + F_applied[0],
                                 excess * area * phys.froude * g_hat[1] - beta * T_integral[p] * g_hat[1] + F_applied[1],
                                 -beta * T_moment[p]};
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int i        = 3 * p + k;
            const double       implicit = std::max(K[k], 0.), lagged = std::min(K[k], 0.);
            mass_over_dt(i)             = implicit / dt;
            rhs(i) = F[k] - R_lambda(i) + implicit * V[k] / dt - lagged * (V[k] - V_old[k]) / dt;
          }
      }
  }

  Tensor<1, 2> ParticleMotion::applied_force(const unsigned int step, const unsigned int p, const double dt) const
  {
    Tensor<1, 2> F = brownian ? brownian->force(step, p, state[p].area(), dt) : Tensor<1, 2>();
    if (step == 1)
      F += parameters.particles.impulse / dt; // the impulse P at t = 0, as a force over the first step
    return F;
  }

  void ParticleMotion::set_velocities(const Vector<double> &V, const double dt)
  {
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        auto &P                    = state[p];
        old_velocity[p]            = P.velocity;
        old_angular_velocity[p]    = P.angular_velocity;
        P.velocity                 = Tensor<1, 2>({V(3 * p), V(3 * p + 1)});
        P.angular_velocity         = V(3 * p + 2);
        linear_acceleration[p]     = (P.velocity - old_velocity[p]) / dt;
        rotational_acceleration[p] = (P.angular_velocity - old_angular_velocity[p]) / dt;
      }
  }

  void ParticleMotion::move(const double dt, const double time, const std::vector<Tensor<1, 2>> *displacement,
                            const std::vector<double> *rotation)
  {
    if (parameters.particles.motion == ParticleParameters::Motion::fixed)
      return;
    const auto &geometry = parameters.geometry;
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        auto              &P    = state[p];
        const Tensor<1, 2> U    = free() ? 0.5 * (old_velocity[p] + P.velocity) : P.velocity;
        const double       w    = free() ? 0.5 * (old_angular_velocity[p] + P.angular_velocity) : P.angular_velocity;
        const Tensor<1, 2> step = displacement ? (*displacement)[p] : Tensor<1, 2>(dt * U);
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
        P.orientation += rotation ? (*rotation)[p] : dt * w;
        if (geometry.periodic_in_x)
          P.center[0] -= geometry.length * std::floor(P.center[0] / geometry.length);
        if (geometry.periodic_in_y)
          P.center[1] -= geometry.height * std::floor(P.center[1] / geometry.height);
      }
  }

  void ParticleMotion::shift_up(const double distance)
  {
    for (auto &P : state)
      P.center[1] += distance;
  }

  void ParticleMotion::save(StateWriter &out) const
  {
    std::vector<Tensor<1, 2>> centres, velocities;
    std::vector<double>       orientations, angular_velocities;
    for (const auto &P : state)
      {
        centres.push_back(P.center);
        velocities.push_back(P.velocity);
        orientations.push_back(P.orientation);
        angular_velocities.push_back(P.angular_velocity);
      }
    out.write("particle_centres", centres);
    out.write("particle_orientations", orientations);
    out.write("particle_velocities", velocities);
    out.write("particle_angular_velocities", angular_velocities);
    out.write("particle_old_velocities", old_velocity);
    out.write("particle_old_angular_velocities", old_angular_velocity);
    out.write("particle_accelerations", linear_acceleration);
    out.write("particle_angular_accelerations", rotational_acceleration);
  }

  void ParticleMotion::load(StateReader &in)
  {
    const long n        = state.size();
    const auto centres  = in.tensors("particle_centres", n);
    const auto angles   = in.doubles("particle_orientations", n);
    const auto velocity = in.tensors("particle_velocities", n);
    const auto spin     = in.doubles("particle_angular_velocities", n);
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        state[p].center           = Point<2>(centres[p]);
        state[p].orientation      = angles[p];
        state[p].velocity         = velocity[p];
        state[p].angular_velocity = spin[p];
      }
    old_velocity            = in.tensors("particle_old_velocities", n);
    old_angular_velocity    = in.doubles("particle_old_angular_velocities", n);
    linear_acceleration     = in.tensors("particle_accelerations", n);
    rotational_acceleration = in.doubles("particle_angular_accelerations", n);
  }
} // namespace dlmfd
