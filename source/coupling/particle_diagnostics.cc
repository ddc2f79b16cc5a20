#include <dlmfd/coupling/particle_diagnostics.h>

namespace dlmfd
{
  template <int dim>
  std::vector<ParticleDiagnostics<dim>>
  particle_diagnostics(const ParticleMotion<dim> &motion, const MultiplierConstraint<dim> &rigid,
                       const std::vector<Vector<double>>                         &torque_weights,
                       const std::vector<std::array<double, n_rigid_modes(dim)>> &contact_forces,
                       const MultiplierConstraint<dim> *thermal, const SolidTemperature<dim> *solid, const double peclet)
  {
    const auto                           &state = motion.particles();
    std::vector<ParticleDiagnostics<dim>> d(state.size());
    const auto                           &lambda  = rigid.multiplier();
    const auto                           &m       = rigid.coupling().lumped_mass();
    const auto                           &support = rigid.support();
    for (unsigned int j = 0; j < lambda.size(); ++j)
      {
        auto &dp = d[support.particle_of_dof(j)];
        dp.force[support.component_of_dof(j)] -= lambda(j) * m(j);
        for (unsigned int k = 0; k < n_rotations(dim); ++k)
          rotation_component_of(dp.torque, k) -= lambda(j) * torque_weights[k](j);
      }
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        d[p].force += state[p].volume() * motion.acceleration(p);
        d[p].torque += state[p].moment_of_inertia() * motion.angular_acceleration(p);
        d[p].temperature = state[p].surface_temperature;
      }
    for (unsigned int p = 0; p < state.size() && contact_forces.size() == state.size(); ++p)
      for (unsigned int k = 0; k < n_rigid_modes(dim); ++k)
        if (k < dim)
          d[p].contact_force[k] = contact_forces[p][k];
        else
          rotation_component_of(d[p].contact_torque, k - dim) = contact_forces[p][k];
    if (thermal)
      {
        // Pe int_dP lambda_T
        const auto &lt = thermal->multiplier();
        const auto &mt = thermal->coupling().lumped_mass();
        for (unsigned int j = 0; j < lt.size(); ++j)
          d[thermal->support().particle_of_dof(j)].heat += peclet * lt(j) * mt(j);
      }
    if (solid)
      {
        const auto heat = solid->heat_to_fluid();
        const auto mean = solid->mean_temperature();
        for (unsigned int p = 0; p < state.size(); ++p)
          {
            d[p].heat        = heat[p];
            d[p].temperature = mean[p];
          }
      }
    return d;
  }

  template std::vector<ParticleDiagnostics<2>>
  particle_diagnostics(const ParticleMotion<2> &, const MultiplierConstraint<2> &, const std::vector<Vector<double>> &,
                       const std::vector<std::array<double, 3>> &, const MultiplierConstraint<2> *,
                       const SolidTemperature<2> *, double);
  template std::vector<ParticleDiagnostics<3>>
  particle_diagnostics(const ParticleMotion<3> &, const MultiplierConstraint<3> &, const std::vector<Vector<double>> &,
                       const std::vector<std::array<double, 6>> &, const MultiplierConstraint<3> *,
                       const SolidTemperature<3> *, double);
} // namespace dlmfd
