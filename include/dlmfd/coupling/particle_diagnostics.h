// What a run reports per particle (particles.csv): the hydrodynamic force
// and torque from the rigidity multiplier, F^H = -int_P lambda + S_p dU/dt
// (S_p = M / rho_r, the area in units of rho_f), the short-range forces F^s
// of (72), the heat the particle gives to the fluid per unit time (Pe
// int_dP lambda_T for a fixed surface temperature, from the solid
// temperature otherwise, in units of k_f (T_m - T_0)) and its temperature
// (T_b, or the mean solid temperature).
#pragma once

#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/coupling/solid_temperature.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/particle_motion.h>

#include <deal.II/base/tensor.h>

#include <vector>

namespace dlmfd
{
  struct ParticleDiagnostics
  {
    Tensor<1, 2> force;   // F^H = -int_P lambda + S_p dU/dt
    double       torque = 0.;
    double       heat   = 0.; // heat to the fluid per unit time, units k_f (T_m - T_0)
    double       temperature = 0.; // T_b, or the mean solid temperature
    Tensor<1, 2> contact_force;         // F^s of (72): lubrication and repulsion
    double       contact_torque = 0.;
  };

  /// @p torque_weights: int psi_j (e_z x r)_c of each rigidity multiplier DoF
  /// (torque = -sum_j lambda_j torque_weights_j); @p thermal and @p solid may be null.
  std::vector<ParticleDiagnostics> particle_diagnostics(const ParticleMotion &motion, const MultiplierConstraint &rigid,
                                                        const Vector<double> &torque_weights,
                                                        const CollisionModel &collisions,
                                                        const MultiplierConstraint *thermal,
                                                        const SolidTemperature *solid, double peclet);
} // namespace dlmfd
