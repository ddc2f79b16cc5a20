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

#include <array>
#include <vector>

namespace dlmfd
{
  template <int dim>
  struct ParticleDiagnostics
  {
    Tensor<1, dim>     force; // F^H = -int_P lambda + S_p dU/dt
    AngularVector<dim> torque{};
    double             heat        = 0.; // heat to the fluid per unit time, units k_f (T_m - T_0)
    double             temperature = 0.; // T_b, or the mean solid temperature
    Tensor<1, dim>     contact_force;    // F^s of (72): lubrication and repulsion
    AngularVector<dim> contact_torque{};
  };

  /// @p torque_weights: per rotation k, int psi_j (e_k x r)_c of each
  /// rigidity multiplier DoF (torque_k = -sum_j lambda_j torque_weights[k]_j);
  /// @p contact_forces: F^s per particle (force, then torque; empty: none);
  /// @p thermal and @p solid may be null.
  template <int dim>
  std::vector<ParticleDiagnostics<dim>>
  particle_diagnostics(const ParticleMotion<dim> &motion, const MultiplierConstraint<dim> &rigid,
                       const std::vector<Vector<double>>                             &torque_weights,
                       const std::vector<std::array<double, n_rigid_modes(dim)>>     &contact_forces,
                       const MultiplierConstraint<dim> *thermal, const SolidTemperature<dim> *solid, double peclet);
} // namespace dlmfd
