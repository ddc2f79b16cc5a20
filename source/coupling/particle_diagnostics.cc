#include <dlmfd/coupling/particle_diagnostics.h>

namespace dlmfd
{
  std::vector<ParticleDiagnostics> particle_diagnostics(const ParticleMotion &motion, const MultiplierConstraint &rigid,
                                                        const Vector<double> &torque_weights,
                                                        const CollisionModel &collisions,
                                                        const MultiplierConstraint *thermal,
                                                        const SolidTemperature *solid, const double peclet)
  {
    const auto                      &state = motion.particles();
    std::vector<ParticleDiagnostics> d(state.size());
    const auto                      &lambda  = rigid.multiplier();
    const auto                      &m       = rigid.coupling().lumped_mass();
    const auto                      &support = rigid.support();
    for (unsigned int j = 0; j < lambda.size(); ++j)
      {
        auto &dp = d[support.particle_of_dof(j)];
        dp.force[support.component_of_dof(j)] -= lambda(j) * m(j);
        dp.torque -= lambda(j) * torque_weights(j);
      }
    for (unsigned int p = 0; p < state.size(); ++p)
      {
        d[p].force += state[p].area() * motion.acceleration(p);
        d[p].torque += state[p].moment_of_inertia() * motion.angular_acceleration(p);
        d[p].temperature = state[p].surface_temperature;
      }
    for (unsigned int p = 0; p < state.size() && collisions.last_force().size() == state.size(); ++p)
      {
        d[p].contact_force  = Tensor<1, 2>({collisions.last_force()[p][0], collisions.last_force()[p][1]});
        d[p].contact_torque = collisions.last_force()[p][2];
      }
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
} // namespace dlmfd
