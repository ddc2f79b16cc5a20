// The fluid temperature step (60) by the paper's finite differences: ADI
// (59) with kappa = 1/Pe, Adams-Bashforth central-difference convection
// (advective, or conservative -div(u T)), the heat source, and the
// multiplier term spread with the 1/h^2 of (58). Dirichlet or adiabatic
// walls (the Neumann condition by reflection), periodic in x. Serial.
//
// For the solid-temperature schemes, the response of the step to a
// multiplier force is the ADI operator applied to it (solve_homogeneous),
// dt (I - a d_yy)^-1 (I - a d_xx)^-1 M_L^-1 f: symmetric positive definite
// on the tensor-product free nodes, so the coupled Uzawa CG (63)-(65) works
// on it unchanged.
//
// The wall heat flux is the residual of the step at the wall nodes, as in
// the FE solver: R_i = m_i ((T^{n+1}_i - T^n_i)/dt - kappa d^2 (T^{n+1} +
// T^n)_i / 2 - F_i) - f_i, m_i the nodal area, d^2 the reflected stencil.
#pragma once

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/fd/adi_diffusion.h>
#include <dlmfd/fd/structured_grid.h>
#include <dlmfd/mesh/cell_shift.h>
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>

#include <memory>

namespace dlmfd::fd
{
  class FiniteDifferenceTemperature : public TemperatureDiscretisation<2>
  {
  public:
    FiniteDifferenceTemperature(const FluidMesh<2> &mesh, const Parameters &parameters);

    void setup() override;
    void set_initial_conditions(const Function<2> &temperature) override;
    void solve_step(const FieldLevels<2> &velocity, double time,
                    const TrilinosWrappers::MPI::Vector *multiplier_force = nullptr) override;
    void assemble_step(const FieldLevels<2> &velocity, double time) override;
    void solve_assembled(const TrilinosWrappers::MPI::Vector *force, double time) override;
    /// Not formed by the ADI step: the input check refuses the scheme that needs it.
    void apply_homogeneous(const TrilinosWrappers::MPI::Vector &, TrilinosWrappers::MPI::Vector &) const override
    {
      AssertThrow(false, ExcMessage("the finite-difference temperature does not form its step operator"));
    }
    unsigned int solve_homogeneous(const TrilinosWrappers::MPI::Vector &f, TrilinosWrappers::MPI::Vector &x,
                                   double relative_tolerance, double time) const override;
    void make_mass_consistent(TrilinosWrappers::MPI::Vector &) override {} // the FD mass is lumped
    void add_to_flux_balance(const TrilinosWrappers::MPI::Vector &force) override;

    FluidField<2>                 multiplier_field() override;
    TrilinosWrappers::MPI::Vector make_force_vector() const override;
    void                          advance() override;
    void                          shift_up_one_cell() override;

    const DoFHandler<2>                 &dof_handler() const override { return dof_T; }
    FieldLevels<2>                       levels() const override { return {&dof_T, &T_current, &T_previous}; }
    const TrilinosWrappers::MPI::Vector &temperature() const override { return T_current; }
    const TrilinosWrappers::MPI::Vector &new_temperature() const override { return T_new; }
    unsigned int                         last_iterations() const override { return 0; } // tridiagonal solves
    double                               integral() const override;
    std::array<double, max_sides>        wall_nusselt_numbers() const override;
    std::array<double, max_sides>        wall_nusselt_numbers(const TrilinosWrappers::MPI::Vector &heat) const override;
    std::vector<std::pair<double, double>> local_wall_nusselt(unsigned int side) const override;

    /// T^n and T^{n-1}: the arrays of a step are gathered from them.
    std::vector<StateVector<2>> state() override
    {
      return {{"temperature", &dof_T, &T_current}, {"temperature_previous", &dof_T, &T_previous}};
    }
    void state_loaded() override { T_new = T_current; }

    const StructuredGrid &grid() const { return *temperature_grid; }
    const FieldLayout    &layout() const { return temperature_layout; }

  private:
    /// The nodal residual of the last step at the wall nodes (zero elsewhere).
    TrilinosWrappers::MPI::Vector wall_residual() const;

    const FluidMesh<2> &mesh;
    const Parameters   &parameters;

    FE_Q<2>                       fe;
    DoFHandler<2>                 dof_T;
    AffineConstraints<double>     constraints_T, constraints_T_hom;
    TrilinosWrappers::MPI::Vector inverse_lumped_mass;
    WallDofs                      wall_dofs;

    std::unique_ptr<StructuredGrid> temperature_grid;
    std::unique_ptr<StructuredGrid> velocity_grid; // of the velocity's DoFs, built at the first step
    const DoFHandler<2>            *velocity_dofs = nullptr;
    FieldLayout                     temperature_layout;
    std::unique_ptr<AdiDiffusion>   diffusion;
    std::vector<double>             nodal_area; // m_i: h^2, halved on each wall the node is on

    std::unique_ptr<FunctionParser<2>> heat_source;

    TrilinosWrappers::MPI::Vector T_current, T_previous, T_new; // ghosted
    mutable TrilinosWrappers::MPI::Vector T_owned;
    TrilinosWrappers::MPI::Vector flux_force; // the multiplier forces of the last step, for the wall fluxes

    // arrays of one step
    std::vector<double> T, T_old, ux, uy, ux_old, uy_old, conv, conv_old, forcing, spread_force, work;
    std::vector<double>         response;
    mutable std::vector<double> zero, homogeneous_force, homogeneous_response; // of solve_homogeneous

    std::unique_ptr<CellShift<2>> shift;
  };
} // namespace dlmfd::fd
