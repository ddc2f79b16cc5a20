// The fluid sub-problem (49)-(50) by the paper's finite-difference
// projection on the half-staggered grid, Section 3.1.1, on plain arrays:
//
//   (54)/(59) u# by ADI from u^n with the forcing
//             F = lambda_P^n - grad p^n + 1/2 (3 G^n - G^{n-1}) + f
//                 (+ the random flux of fluctuating hydrodynamics, random_flux.h),
//             lambda_P^n = M_L^-1 int_P lambda^n . v (58: the 1/h^2 spreading),
//             G = -u.grad u - (Gr/Re^2) T g/|g|, central differences;
//   (55)      div grad phi = div u# / dt, Neumann (the gradient lives on the
//             free nodes only), solved directly by the fast diagonalisation
//             (the paper's "fast Poisson solver": cosine and Fourier
//             transforms, mesh/fast_diagonalisation.h), with the constant
//             and, in a closed box, the checkerboard pressure filtered;
//   (56)-(57) u* = u# - dt grad phi, p^{n+1} = p^n + phi.
//
// Serial. The fields are also kept as Trilinos vectors on the shared field
// layout, where the rigidity multiplier corrects u* into u^{n+1} (51).
#pragma once

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/fd/adi_diffusion.h>
#include <dlmfd/fd/random_flux.h>
#include <dlmfd/fd/structured_grid.h>
#include <dlmfd/mesh/cell_shift.h>
#include <dlmfd/mesh/fast_diagonalisation.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>

#include <memory>

namespace dlmfd::fd
{
  class FiniteDifferenceFlow : public FlowDiscretisation<2>
  {
  public:
    FiniteDifferenceFlow(const FluidMesh<2> &mesh, const Parameters &parameters);

    void setup() override;
    void set_initial_conditions(const Function<2> &velocity, const Function<2> &pressure) override;
    void solve_step(const FieldLevels<2> &temperature, double time,
                    const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) override;
    FluidField<2>                 multiplier_field() override;
    TrilinosWrappers::MPI::Vector make_force_vector() const override;
    void                          advance() override;
    void                          shift_up_one_cell() override;

    const DoFHandler<2> &velocity_dof_handler() const override { return dof_u; }
    const DoFHandler<2> &pressure_dof_handler() const override { return dof_p; }
    FieldLevels<2>       velocity_levels() const override { return {&dof_u, &u_current, &u_previous}; }
    const TrilinosWrappers::MPI::Vector &velocity() const override { return u_current; }
    const TrilinosWrappers::MPI::Vector &pressure() const override { return p_current; }
    const TrilinosWrappers::MPI::Vector &new_velocity() const override { return u_new; }

    double       kinetic_energy() const override;
    double       max_divergence() const override;
    unsigned int last_velocity_iterations() const override { return 0; } // tridiagonal solves
    unsigned int last_pressure_iterations() const override { return 0; } // sparse LU
    unsigned int n_pressure_null_vectors() const override { return null_space.size(); }

    /// u^n, u^{n-1} and p^n: the arrays of a step are gathered from them.
    std::vector<StateVector<2>> state() override
    {
      return {{"velocity", &dof_u, &u_current},
              {"velocity_previous", &dof_u, &u_previous},
              {"pressure", &dof_p, &p_current}};
    }
    void state_loaded() override
    {
      u_new = u_current;
      p_new = p_current;
    }

    const StructuredGrid &grid() const { return *velocity_grid; }
    const FieldLayout    &layout() const { return velocity_layout; }
    /// div grad of (55) as assembled (before the pinning of the null space).
    const SparseMatrix<double> &pressure_poisson_matrix() const { return poisson_unpinned; }

  private:
    void assemble_poisson();
    void check_poisson_solver() const;
    void remove_null_space(std::vector<double> &p) const;
    /// G = -u.grad u - (Gr/Re^2) T g/|g| at the nodes (both components).
    void nonlinear_term(const std::vector<double> &ux, const std::vector<double> &uy, const std::vector<double> &T,
                        std::vector<double> &gx, std::vector<double> &gy) const;

    const FluidMesh<2> &mesh;
    const Parameters   &parameters;

    FESystem<2>   fe_u;
    FE_DGQ<2>     fe_p;
    DoFHandler<2> dof_u, dof_p;

    AffineConstraints<double>     constraints_u, constraints_u_hom;
    TrilinosWrappers::MPI::Vector inverse_lumped_mass;

    std::unique_ptr<StructuredGrid> velocity_grid;
    std::unique_ptr<StructuredGrid> temperature_grid; // of the temperature's DoFs, built at the first step
    const DoFHandler<2>            *temperature_dofs = nullptr;
    FieldLayout                     velocity_layout;
    std::unique_ptr<AdiDiffusion>   viscous;
    std::unique_ptr<RandomFlux>     random_flux; // fluctuating hydrodynamics (issue 19)

    SparsityPattern                  poisson_pattern;
    SparseMatrix<double>             poisson_unpinned; // the assembled L, for the checks
    FastDiagonalisation              poisson_solver;
    std::vector<std::vector<double>> null_space; // orthonormal

    std::unique_ptr<FunctionParser<2>> momentum_source;

    TrilinosWrappers::MPI::Vector u_current, u_previous, u_new; // ghosted
    TrilinosWrappers::MPI::Vector p_current, p_new;             // owned
    TrilinosWrappers::MPI::Vector u_owned, p_ghosted;

    // arrays of one step, allocated once
    std::vector<double> ux, uy, ux_old, uy_old, T, T_old, p, forcing_x, forcing_y, gx, gy, gx_old, gy_old,
      sharp_x, sharp_y, divergence, phi, lambda_x, lambda_y;

    std::unique_ptr<CellShift<2>> velocity_shift, pressure_shift;
  };
} // namespace dlmfd::fd
