// The discretisation interface: what the time loop, the particles'
// multipliers and the output need of the fluid velocity-pressure and the
// fluid temperature, whatever discretises them. Two implementations:
// fe/ (Q1-P0 / Q1 finite elements, Trilinos, MPI) and fd/ (the paper's
// half-staggered finite differences with ADI, Section 3.1.1, serial).
//
// Both number their unknowns through the shared field layout of mesh/
// (the nodes of the uniform mesh as Q1 DoFs, the cells as P0 DoFs), so a
// multiplier constraint, a particle's coupling operator, the solid
// temperature and the VTU output work on either unchanged: with the
// trapezoidal coupling rule, C^T u is the paper's bilinear interpolation
// and M_L^-1 C lambda its spreading with the 1/h^2 of (58).
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/field_levels.h>
#include <dlmfd/mesh/fluid_field.h>

#include <deal.II/base/function.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// A vector of the state that the next time step reads (a field time
  /// level, a warm start that changes the iterations): what a checkpoint
  /// holds of a discretisation. The vector may be ghosted or not.
  template <int dim>
  struct StateVector
  {
    std::string                    name;
    const DoFHandler<dim>         *dof_handler;
    TrilinosWrappers::MPI::Vector *vector;
  };

  /// The fluid sub-problem (49)-(50): velocity and pressure.
  template <int dim>
  class FlowDiscretisation
  {
  public:
    virtual ~FlowDiscretisation() = default;

    /// DoFs, constraints and the time-independent operators, once.
    virtual void setup() = 0;
    virtual void set_initial_conditions(const Function<dim> &velocity, const Function<dim> &pressure) = 0;

    /// One fluid sub-problem from t^n to t^{n+1} = time, (54)-(57); the
    /// temperature levels n and n-1 enter the buoyancy of G; @p multiplier_force
    /// (condensed, may be null) is the old multiplier's int_P lambda^n . v of
    /// (49). The result is held as new_velocity() until advance().
    virtual void solve_step(const FieldLevels<dim> &temperature, double time,
                            const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) = 0;
    /// The velocity as a field a multiplier constraint corrects (51).
    virtual FluidField<dim>               multiplier_field()  = 0;
    virtual TrilinosWrappers::MPI::Vector make_force_vector() const = 0;
    virtual void                          advance()           = 0;
    /// The channel shift of Section 4.2 (the bottom row takes the far field).
    virtual void shift_up_one_cell() = 0;

    virtual const DoFHandler<dim>               &velocity_dof_handler() const = 0;
    virtual const DoFHandler<dim>               &pressure_dof_handler() const = 0;
    virtual FieldLevels<dim>                     velocity_levels() const      = 0;
    virtual const TrilinosWrappers::MPI::Vector &velocity() const             = 0; // ghosted
    virtual const TrilinosWrappers::MPI::Vector &pressure() const             = 0;
    virtual const TrilinosWrappers::MPI::Vector &new_velocity() const         = 0; // ghosted

    /// 1/2 int |u|^2 of the current level.
    virtual double kinetic_energy() const = 0;
    /// max over cells of |int_K div u| / |K| for the current level.
    virtual double       max_divergence() const           = 0;
    virtual unsigned int last_velocity_iterations() const = 0;
    virtual unsigned int last_pressure_iterations() const = 0;
    /// Number of pressure null vectors filtered (constant, checkerboard).
    virtual unsigned int n_pressure_null_vectors() const = 0;

    /// The vectors a checkpoint holds; after they have been overwritten by
    /// a resumed run, state_loaded() makes the rest consistent with them.
    virtual std::vector<StateVector<dim>> state() = 0;
    virtual void                          state_loaded() = 0;
  };

  /// The fluid temperature step (60), and its pieces for the
  /// solid-temperature schemes (63)-(67).
  template <int dim>
  class TemperatureDiscretisation
  {
  public:
    virtual ~TemperatureDiscretisation() = default;

    virtual void setup()                                             = 0;
    virtual void set_initial_conditions(const Function<dim> &temperature) = 0;

    /// (60) from t^n to t^{n+1} = time; @p multiplier_force (condensed, may
    /// be null) is the old multiplier's int lambda_T^n Y.
    virtual void solve_step(const FieldLevels<dim> &velocity, double time,
                            const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) = 0;
    /// The right-hand side of (60) without a multiplier term ...
    virtual void assemble_step(const FieldLevels<dim> &velocity, double time) = 0;
    /// ... and the solve with @p force (condensed, may be null) added.
    virtual void solve_assembled(const TrilinosWrappers::MPI::Vector *force, double time) = 0;
    /// y = (M/dt + theta A/Pe) x on a vector x that is zero on the
    /// constrained DoFs (y then is, too): the operator that solve_homogeneous()
    /// inverts, for solvers that add to it (the coupled primal scheme).
    virtual void apply_homogeneous(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const = 0;
    /// The response x of the step to a multiplier force f with homogeneous
    /// wall values, (63); x owned, its initial value the first guess.
    /// Returns the iterations (0 for a direct solve).
    virtual unsigned int solve_homogeneous(const TrilinosWrappers::MPI::Vector &f, TrilinosWrappers::MPI::Vector &x,
                                           double relative_tolerance, double time) const = 0;
    /// f := M M_L^-1 f (the identity where the mass is lumped).
    virtual void make_mass_consistent(TrilinosWrappers::MPI::Vector &f) = 0;
    /// Counts @p force in the wall heat fluxes of the last step.
    virtual void add_to_flux_balance(const TrilinosWrappers::MPI::Vector &force) = 0;

    virtual FluidField<dim>               multiplier_field()  = 0;
    virtual TrilinosWrappers::MPI::Vector make_force_vector() const = 0;
    virtual void                          advance()           = 0;
    virtual void                          shift_up_one_cell() = 0;

    virtual const DoFHandler<dim>               &dof_handler() const     = 0;
    virtual FieldLevels<dim>                     levels() const          = 0;
    virtual const TrilinosWrappers::MPI::Vector &temperature() const     = 0; // ghosted
    virtual const TrilinosWrappers::MPI::Vector &new_temperature() const = 0; // ghosted
    virtual unsigned int                         last_iterations() const = 0;
    /// int_Omega T of the current level.
    virtual double integral() const = 0;
    /// Mean heat flux into the fluid through each side over the last step
    /// (the wall Nusselt number, positive on a heating wall), from the
    /// residual of the discrete (60) at the wall nodes.
    virtual std::array<double, max_sides> wall_nusselt_numbers() const = 0;
    /// The same sum over the wall nodes for a nodal heat @p heat (condensed
    /// layout, owned): its part of each wall's Nusselt number.
    virtual std::array<double, max_sides> wall_nusselt_numbers(const TrilinosWrappers::MPI::Vector &heat) const = 0;
    /// The local Nusselt number along @p side, (coordinate, Nu), on rank 0.
    virtual std::vector<std::pair<double, double>> local_wall_nusselt(unsigned int side) const = 0;

    /// As for the flow: the checkpoint's vectors, and the rest made consistent.
    virtual std::vector<StateVector<dim>> state() = 0;
    virtual void                          state_loaded() = 0;
  };
} // namespace dlmfd
