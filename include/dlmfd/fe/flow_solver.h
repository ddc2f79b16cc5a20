// The fluid sub-problem (49)-(50) in FE form, by the projection (54)-(57):
//
//   (M/dt + A/(2Re)) u# = (M/dt - A/(2Re)) u^n + M M_L^-1 B^T p^n
//                         + 1/2 (3G^n - G^{n-1}) + f,
//   B M_L^-1 B^T phi   = -B u# / dt,
//   u* = u# + dt M_L^-1 B^T phi,      p^{n+1} = p^n + phi,                   (57)
//
// with Q1 velocity, P0 pressure, G = -u.grad u - (Gr/Re^2) T g/|g| (49).
// Here B is the divergence, B_{Kj} = int_K div(phi_j), so that -B^T is the
// discrete gradient; M_L is the lumped mass. In a closed box B M_L^-1 B^T has
// the constant and the checkerboard pressure as null vectors; both are
// projected out of its right-hand side and solution.
#pragma once

#include <optional>

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/fluid_field.h>
#include <dlmfd/mesh/fluid_mesh.h>
#include <dlmfd/fe/cell_dof_table.h>
#include <dlmfd/fe/linear_solve.h>
#include <dlmfd/fe/pressure_kernel.h>
#include <dlmfd/fe/random_stress.h>
#include <dlmfd/mesh/cell_shift.h>
#include <dlmfd/mesh/field_exchange.h>
#include <dlmfd/mesh/field_levels.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dlmfd
{
  template <int dim>
  class FlowSolver : public FlowDiscretisation<dim>
  {
  public:
    FlowSolver(const FluidMesh<dim> &mesh, const Parameters &parameters);

    /// Distributes DoFs, builds constraints and the time-independent
    /// matrices (mass, viscous, divergence, pressure Poisson) once.
    void setup() override;

    /// Interpolates the initial velocity; p^0 = 0 unless given.
    void set_initial_conditions(const Function<dim> &velocity, const Function<dim> &pressure) override;

    /// One fluid sub-problem from t^n to t^{n+1} = time: viscous step (54),
    /// projection (55)-(56), pressure update (57). The temperature levels n
    /// and n-1 enter the buoyancy term of G; @p multiplier_force (condensed,
    /// may be null) is the old multiplier's int_P lambda^n . v of (49). The
    /// result is held as the new solution until advance() makes it the
    /// current level; a multiplier constraint may correct it before.
    void solve_step(const FieldLevels<dim> &temperature, double time,
                    const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) override;

    /// The velocity as a field a multiplier constraint acts on (51).
    FluidField<dim> multiplier_field() override;
    /// A zero non-ghosted velocity vector (for multiplier forces).
    TrilinosWrappers::MPI::Vector make_force_vector() const override;

    /// Makes the last computed solution the current time level.
    void advance() override;
    /// Shifts the levels n and n-1 up by one cell (Section 4.2); the bottom
    /// row takes the initial condition as the far field.
    void shift_up_one_cell() override;

    const DoFHandler<dim> &velocity_dof_handler() const override { return dof_u; }
    const DoFHandler<dim> &pressure_dof_handler() const override { return dof_p; }
    /// Velocity at the current level n and the previous level n-1 (ghosted).
    FieldLevels<dim> velocity_levels() const override { return {&dof_u, &u_current, &u_previous}; }
    const TrilinosWrappers::MPI::Vector &velocity() const override { return u_current; }
    const TrilinosWrappers::MPI::Vector &pressure() const override { return p_current; }
    /// The solution of the last solve_step() (not yet advanced).
    const TrilinosWrappers::MPI::Vector &new_velocity() const override { return u_new; }

    /// 1/2 int |u|^2 of the current level.
    double kinetic_energy() const override;
    /// max over cells of |int_K div u| / |K| for the current level.
    double max_divergence() const override;

    unsigned int last_velocity_iterations() const override { return velocity_iterations; }
    unsigned int last_pressure_iterations() const override { return pressure_iterations; }

    // The assembled operators, for the operator-identity tests.
    const TrilinosWrappers::SparseMatrix &mass_matrix() const { return mass; }
    const TrilinosWrappers::SparseMatrix &stiffness_matrix() const { return stiffness; }
    const TrilinosWrappers::SparseMatrix &divergence_matrix() const { return divergence; }
    const TrilinosWrappers::SparseMatrix &pressure_poisson_matrix() const { return pressure_poisson; }
    const TrilinosWrappers::MPI::Vector  &lumped_mass() const { return lumped_mass_vector; }
    const AffineConstraints<double>      &velocity_constraints() const { return constraints_u; }
    /// Orthonormal pressure null vectors that are filtered (constant, checkerboard).
    const std::vector<TrilinosWrappers::MPI::Vector> &pressure_null_space() const { return null_space; }
    unsigned int n_pressure_null_vectors() const override
    {
      return kernel ? kernel->dimension() : null_space.size();
    }

    /// u^n, u^{n-1}, p^n and the last pressure increment (the warm start of (55)).
    std::vector<StateVector<dim>> state() override
    {
      return {{"velocity", &dof_u, &u_current},
              {"velocity_previous", &dof_u, &u_previous},
              {"pressure", &dof_p, &p_current},
              {"pressure_increment", &dof_p, &phi}};
    }
    void state_loaded() override
    {
      u_new = u_current;
      p_new = p_current;
    }

  private:
    void make_constraints();
    void assemble_operators();
    void find_pressure_null_space();
    void remove_null_space(TrilinosWrappers::MPI::Vector &v) const;
    void assemble_viscous_rhs(const FieldLevels<dim> &temperature, double time);
    void add_pressure_acceleration();

    const FluidMesh<dim> &mesh;
    const Parameters     &parameters;

    FESystem<dim>   fe_u;
    FE_DGQ<dim>     fe_p;
    DoFHandler<dim> dof_u;
    DoFHandler<dim> dof_p;
    IndexSet        owned_u, relevant_u, owned_p, relevant_p;

    AffineConstraints<double> constraints_u;     // periodicity + wall velocities
    AffineConstraints<double> constraints_u_hom; // the same, homogeneous

    TrilinosWrappers::SparseMatrix mass;             // M (consistent or lumped, prm choice)
    TrilinosWrappers::SparseMatrix stiffness;        // A: int grad u : grad v
    TrilinosWrappers::SparseMatrix viscous_matrix;   // M/dt + A/(2Re), constrained
    TrilinosWrappers::SparseMatrix gradient;         // B^T, rows condensed with constraints_u
    TrilinosWrappers::SparseMatrix divergence;       // B, unconstrained
    TrilinosWrappers::SparseMatrix pressure_poisson; // B M_L^-1 B^T
    TrilinosWrappers::MPI::Vector  lumped_mass_vector, inverse_lumped_mass;

    DiffusionPreconditioner           viscous_preconditioner;
    std::unique_ptr<GridSolver>       pressure_grid; // the fast diagonalisation of a uniform box, or null:
    TrilinosWrappers::PreconditionAMG pressure_preconditioner;
    TrilinosWrappers::SparseMatrix    pressure_preconditioner_matrix; // S + eps I, kept for ML

    std::vector<TrilinosWrappers::MPI::Vector> null_space; // 2D: the constant and the checkerboard, stored
    std::unique_ptr<PressureKernel<dim>>       kernel;     // 3D: the O(n) kernel in its structured form

    TrilinosWrappers::MPI::Vector u_current, u_previous; // ghosted
    TrilinosWrappers::MPI::Vector u_new;                 // ghosted
    TrilinosWrappers::MPI::Vector p_current, p_new;      // owned (P0: no ghosts needed)
    TrilinosWrappers::MPI::Vector p_ghosted;
    TrilinosWrappers::MPI::Vector phi;                   // last pressure increment (warm start)
    TrilinosWrappers::MPI::Vector viscous_rhs;
    // scratch vectors of one step, allocated once
    TrilinosWrappers::MPI::Vector         u_sharp, rhs_p, correction, pressure_acceleration;
    mutable TrilinosWrappers::MPI::Vector u_owned;

    std::unique_ptr<FunctionParser<dim>> momentum_source;
    std::optional<Vector<double>>        momentum_source_value; // if constant (no parser per point)

    // Local matrices of the (uniform) mesh's square cell
    FullMatrix<double> local_mass, local_stiffness, local_viscous, local_gradient;

    // the velocity and temperature DoFs of the owned cells (right-hand sides)
    std::unique_ptr<CellDofTable<dim>> velocity_cells, temperature_cells;

    std::unique_ptr<CellShift<dim>> velocity_shift, pressure_shift;
    std::unique_ptr<FieldExchange>  velocity_exchange; // constraints_u and the ghosts of u, planned once
    std::unique_ptr<RandomStress<dim>> random_stress;  // fluctuating hydrodynamics, if on
    unsigned int velocity_iterations = 0;
    unsigned int pressure_iterations = 0;
  };
} // namespace dlmfd
