// The particles' state and motion, shared by both discretisations (nothing
// here knows the fluid): the particles (particle.h) with their velocities of
// the last step and accelerations, the right-hand side of the particle
// equations (52) for the multiplier sub-problem, and the move
// X^{n+1} = X^n + dt (U^n + U^{n+1})/2 (the orientation alike) with its
// checks.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/core/state_archive.h>
#include <dlmfd/particles/brownian_force.h>
#include <dlmfd/particles/particle.h>

#include <deal.II/lac/vector.h>

#include <optional>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class ParticleMotion
  {
  public:
    /// The particles of the prm (held fixed: at rest).
    ParticleMotion(const Parameters &parameters, double cell_size);

    std::vector<Particle<dim>>       &particles() { return state; }
    const std::vector<Particle<dim>> &particles() const { return state; }
    bool free() const { return parameters.particles.motion == ParticleParameters::Motion::free; }

    /// (52) of every free particle in step @p step, K (V^{n+1} - V^n)/dt = F - R^T lambda^{n+1},
    /// as the multiplier sub-problem takes it: K/dt (n_rigid_modes(dim) per particle) and
    /// F - R^T lambda^n + K V^n/dt. F: gravity on the excess mass, the
    /// buoyancy -beta (int_P T, int_P T g.(e_z x r)) of the temperature at
    /// t^{n+1/2}, and the random force F^B (88) of the step if the
    /// Brownian model is the particle force, and in step 1 the impulse
    /// of the prm as the force P/dt. A light particle (K < 0) takes its negative excess inertia
    /// with the last step's acceleration (V^n - V^{n-1})/dt: implicit, the
    /// fractional step is unstable (the velocity oscillates with a growing
    /// amplitude at any dt: the pressure's added-mass reaction lags one
    /// step, doc/method.md).
    void particle_equations(unsigned int step, double dt, const Vector<double> &R_lambda,
                            const std::vector<double> &T_integral, const std::vector<AngularVector<dim>> &T_moment,
                            Vector<double> &mass_over_dt, Vector<double> &rhs) const;

    /// The force of the step on particle @p p beside gravity and buoyancy:
    /// the random force F^B (88) of step @p step (particle-force model) and,
    /// in step 1, the impulse of the prm as P/dt. A pure function of
    /// (step, particle): the output reports it without storing it.
    Tensor<1, dim> applied_force(unsigned int step, unsigned int p, double dt) const;

    /// V^{n+1} (U, then omega, per particle) of the multiplier sub-problem:
    /// the last step's velocities become old, the accelerations are
    /// recorded (F^H sees U*, before the short-range forces).
    void set_velocities(const Vector<double> &V, double dt);

    /// Moves every particle (free: the trapezoidal rule of (52), or the
    /// @p displacement and @p rotation of the step where the collision
    /// sub-steps give them; prescribed: its given velocity), wrapping it into
    /// a periodic box. Throws RunError if one moved more than a cell in a step.
    void move(double dt, double time, const std::vector<Tensor<1, dim>> *displacement = nullptr,
              const std::vector<AngularVector<dim>> *rotation = nullptr);
    /// Moves every particle up by @p distance (the channel shift of Section 4.2).
    void shift_up(double distance);

    const std::vector<Tensor<1, dim>>     &old_velocities() const { return old_velocity; }
    const std::vector<AngularVector<dim>> &old_angular_velocities() const { return old_angular_velocity; }
    const Tensor<1, dim>                  &acceleration(unsigned int p) const { return linear_acceleration[p]; }
    const AngularVector<dim> &angular_acceleration(unsigned int p) const { return rotational_acceleration[p]; }

    /// The checkpoint: positions, orientations, velocities of this and the
    /// last step, accelerations (everything the next step reads).
    void save(StateWriter &out) const;
    void load(StateReader &in);

  private:
    const Parameters         &parameters;
    double                    h;
    std::vector<Particle<dim>>     state;
    std::vector<Tensor<1, dim>>     old_velocity;
    std::vector<AngularVector<dim>> old_angular_velocity;
    std::vector<Tensor<1, dim>>     linear_acceleration;
    std::vector<AngularVector<dim>> rotational_acceleration;
    std::optional<BrownianForce> brownian; // the paper's random force, if on
  };
} // namespace dlmfd
