// Particles held fixed (or moving as prescribed, with their meshes fixed in
// this version) in the FE fluid: the rigidity multiplier on each particle's
// disk mesh, (51)+(53) with U, omega given, and, for a fixed surface
// temperature, the temperature multiplier on its surface mesh, (60)-(62).
// Also the per-particle diagnostics: hydrodynamic force F = -int_P lambda and
// torque of a fixed particle, and the heat the particle gives to the fluid,
// Pe int lambda_T (in units of k_f (T_m - T_0)).
#pragma once

#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/temperature_solver.h>
#include <dlmfd/fe/uniform_cell_locator.h>
#include <dlmfd/particles/lagrangian_mesh.h>
#include <dlmfd/particles/particle.h>

#include <memory>
#include <vector>

namespace dlmfd
{
  class ParticleCoupling
  {
  public:
    ParticleCoupling(const Parameters &parameters, const FluidMesh<2> &mesh, FlowSolver<2> &flow,
                     TemperatureSolver<2> &temperature);

    bool has_thermal_multiplier() const { return thermal != nullptr; }

    /// int lambda_T^n Y on the temperature right-hand side of (60).
    void add_temperature_force(TrilinosWrappers::MPI::Vector &f) const;
    /// (61)-(62): T^{n+1} from T* with T = T_b on the particle surfaces.
    void enforce_surface_temperature(double dt, double time);
    /// int_P lambda^n . v on the viscous right-hand side of (49).
    void add_velocity_force(TrilinosWrappers::MPI::Vector &f) const;
    /// (51)+(53): u^{n+1} from u* with u = U + omega x r in the particles.
    void enforce_rigidity(double dt, double time);

    struct Diagnostics
    {
      Tensor<1, 2> force;   // -int_P lambda
      double       torque = 0.;
      double       heat   = 0.; // Pe int_dP lambda_T: heat to the fluid per unit time
    };
    std::vector<Diagnostics> diagnostics() const;

    const std::vector<Particle>           &particles() const { return state; }
    const MultiplierConstraint<2>         &rigidity() const { return *rigid; }
    const MultiplierConstraint<1>         *surface_temperature() const { return thermal.get(); }

    /// VTU of the disk meshes (lambda) and surface meshes (lambda_T), rank 0.
    void write_meshes(const std::string &directory, unsigned int step, double time);

  private:
    const Parameters     &parameters;
    std::vector<Particle> state;
    UniformCellLocator<2> locator;

    LagrangianMesh<2, 2>                     disk;
    std::unique_ptr<MultiplierConstraint<2>> rigid;
    std::unique_ptr<LagrangianMesh<1, 2>>    surface;
    std::unique_ptr<MultiplierConstraint<1>> thermal;

    Vector<double> rigid_target, temperature_target, torque_weights;
    std::vector<std::pair<double, std::string>> disk_series, surface_series;
    MPI_Comm                                    comm;
  };
} // namespace dlmfd
