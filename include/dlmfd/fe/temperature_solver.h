// The fluid temperature step (60) in FE form, without particles:
//
//   (M/dt + A/(2Pe)) T^{n+1} = (M/dt - A/(2Pe)) T^n
//                              - 1/2 (3 C(u^n) T^n - C(u^{n-1}) T^{n-1}) + Q_f,
//
// Crank-Nicolson diffusion (or, with `temperature theta` = theta, A/(2Pe)
// becomes theta A/Pe on the left and (1 - theta) A/Pe on the right),
// Adams-Bashforth convection, C(u)_{ij} = int (u . grad phi_j) phi_i. Walls are Dirichlet or adiabatic; the heat
// flux through a wall is recovered from the residual of this discrete
// equation at the wall nodes (the conservative "consistent flux"), so that
// the wall Nusselt numbers balance to round-off at a steady state.
#pragma once

#include <optional>

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/field_exchange.h>
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/mesh/fluid_field.h>
#include <dlmfd/mesh/fluid_mesh.h>
#include <dlmfd/fe/cell_dof_table.h>
#include <dlmfd/fe/linear_solve.h>
#include <dlmfd/mesh/cell_shift.h>
#include <dlmfd/mesh/field_levels.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>

namespace dlmfd
{
  template <int dim>
  class TemperatureSolver : public TemperatureDiscretisation<dim>
  {
  public:
    TemperatureSolver(const FluidMesh<dim> &mesh, const Parameters &parameters);

    void setup() override;
    void set_initial_conditions(const Function<dim> &temperature) override;

    /// (60) from t^n to t^{n+1} = time with the velocity levels n and n-1;
    /// @p multiplier_force (condensed, may be null) is the old multiplier's
    /// int lambda_T^n Y of (60).
    void solve_step(const FieldLevels<dim> &velocity, double time,
                    const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) override;

    /// The pieces of solve_step for the solid-temperature schemes (63) and
    /// (66), whose multiplier term int lambda_T Y enters as is:
    /// assemble_step() builds the right-hand side of (60) without it,
    /// solve_assembled() adds @p force (condensed, may be null) and solves
    /// for new_temperature().
    void assemble_step(const FieldLevels<dim> &velocity, double time) override;
    void solve_assembled(const TrilinosWrappers::MPI::Vector *force, double time) override;
    /// (M/dt + theta A/Pe) x = f with homogeneous wall values: the response of
    /// (63) to a change of the multiplier force f (condensed). x is owned;
    /// its initial value is the first guess. Returns the CG iterations.
    unsigned int solve_homogeneous(const TrilinosWrappers::MPI::Vector &f, TrilinosWrappers::MPI::Vector &x,
                                   double relative_tolerance, double time) const override;
    void apply_homogeneous(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const override
    {
      // the constrained rows of system_matrix are diagonal: zero where x is
      system_matrix.vmult(y, x);
    }
    /// f := M M_L^-1 f: an explicit multiplier force in the form that keeps
    /// the fluid's response dt M_L^-1 f as in the multiplier step (61).
    void make_mass_consistent(TrilinosWrappers::MPI::Vector &f) override;
    /// Counts @p force (condensed) in the wall heat fluxes of the last step,
    /// for a multiplier force added to the solution after solve_assembled().
    void add_to_flux_balance(const TrilinosWrappers::MPI::Vector &force) override;

    /// The temperature as a field a multiplier constraint acts on (61).
    FluidField<dim> multiplier_field() override;
    TrilinosWrappers::MPI::Vector make_force_vector() const override;
    /// Makes the last computed solution the current time level.
    void advance() override;
    /// Shifts the levels n and n-1 up by one cell (Section 4.2); the bottom
    /// row takes the initial condition as the far field.
    void shift_up_one_cell() override;

    const DoFHandler<dim> &dof_handler() const override { return dof_T; }
    FieldLevels<dim>       levels() const override { return {&dof_T, &T_current, &T_previous}; }
    const TrilinosWrappers::MPI::Vector &temperature() const override { return T_current; }
    const TrilinosWrappers::MPI::Vector &new_temperature() const override { return T_new; }
    unsigned int last_iterations() const override { return iterations; }
    /// int_Omega T of the current level.
    double integral() const override;

    /// Mean heat flux into the fluid through each side (in units of
    /// k_f (T_m - T_0)/L_c: the wall Nusselt number, positive on a heating
    /// wall) over the last step, from the residual of (60) at the wall nodes.
    /// A node on two Dirichlet walls counts half to each; adiabatic walls and
    /// periodic sides give zero up to round-off.
    std::array<double, max_sides> wall_nusselt_numbers() const override;
    std::array<double, max_sides> wall_nusselt_numbers(const TrilinosWrappers::MPI::Vector &heat) const override;

    /// The local Nusselt number at the nodes of side @p side, (coordinate
    /// along the side, Nu), sorted, gathered on rank 0 (empty elsewhere):
    /// the nodal residual over int phi_i ds.
    std::vector<std::pair<double, double>> local_wall_nusselt(unsigned int side) const override;

    const TrilinosWrappers::SparseMatrix &mass_matrix() const { return mass; }
    const TrilinosWrappers::SparseMatrix &stiffness_matrix() const { return stiffness; }
    const AffineConstraints<double>      &constraints() const { return constraints_T; }

    /// T^n and T^{n-1}.
    std::vector<StateVector<dim>> state() override
    {
      return {{"temperature", &dof_T, &T_current}, {"temperature_previous", &dof_T, &T_previous}};
    }
    void state_loaded() override { T_new = T_current; }

  private:
    /// R = (M/dt + theta A/Pe) T^{n+1} - rhs^n at the DoFs of boundary cells.
    TrilinosWrappers::MPI::Vector wall_residual() const;
    void make_constraints();
    void assemble_operators();

    const FluidMesh<dim> &mesh;
    const Parameters     &parameters;

    FE_Q<dim>       fe;
    DoFHandler<dim> dof_T;
    IndexSet        owned, relevant;

    AffineConstraints<double>      constraints_T, constraints_T_hom;
    // the constraints (inhomogeneous, homogeneous) and the ghosts of T, planned once
    std::unique_ptr<FieldExchange> temperature_exchange, homogeneous_exchange;
    TrilinosWrappers::MPI::Vector  inverse_lumped_mass; // 0 on constrained DoFs
    TrilinosWrappers::SparseMatrix mass, stiffness, system_matrix;
    DiffusionPreconditioner        preconditioner;
    FullMatrix<double>             local_mass, local_stiffness, local_system;

    TrilinosWrappers::MPI::Vector T_current, T_previous, T_new; // ghosted
    TrilinosWrappers::MPI::Vector rhs;                          // constrained, for the solve
    TrilinosWrappers::MPI::Vector rhs_unconstrained;            // for the wall fluxes
    TrilinosWrappers::MPI::Vector T_owned, source_scratch, T_guess; // scratch

    /// For every side, the locally owned DoFs on it with the weight they
    /// count with in that side's heat flux.
    WallDofs wall_dofs;

    std::unique_ptr<FunctionParser<dim>> heat_source;
    std::optional<Vector<double>>        heat_source_value; // if constant (no parser per point)
    std::unique_ptr<CellShift<dim>>      shift;
    // the temperature and velocity DoFs of the owned cells (right-hand side)
    std::unique_ptr<CellDofTable<dim>> temperature_cells, velocity_cells;
    unsigned int                         iterations = 0;
  };
} // namespace dlmfd
