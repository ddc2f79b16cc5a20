#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/mesh/constraint_tools.h>
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/fe/cell_dof_table.h>
#include <dlmfd/fe/cell_matrices.h>
#include <dlmfd/fe/cell_values.h>
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/linear_solve.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

namespace dlmfd
{

  template <int dim>
  FlowSolver<dim>::FlowSolver(const FluidMesh<dim> &mesh, const Parameters &parameters)
    : mesh(mesh)
    , parameters(parameters)
    , fe_u(FE_Q<dim>(1), dim)
    , fe_p(0)
    , dof_u(mesh.triangulation())
    , dof_p(mesh.triangulation())
  {}

  template <int dim>
  void FlowSolver<dim>::setup()
  {
    dof_u.distribute_dofs(fe_u);
    dof_p.distribute_dofs(fe_p);
    owned_u = dof_u.locally_owned_dofs();
    owned_p = dof_p.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_u, relevant_u);
    DoFTools::extract_locally_relevant_dofs(dof_p, relevant_p);

    momentum_source = make_function<dim>(parameters.sources.momentum_source, dim, "sources/momentum source");
    momentum_source_value = constant_value(parameters.sources.momentum_source, dim);

    make_constraints();
    assemble_operators();
    find_pressure_null_space();

    const MPI_Comm comm = mesh.communicator();
    // the vectors of one layout share one Epetra map (reinit from the
    // first), so that their assignments and imports compare the layouts in
    // O(1) (FieldExchange)
    u_current.reinit(owned_u, relevant_u, comm);
    u_previous.reinit(u_current);
    u_new.reinit(u_current);
    viscous_rhs.reinit(owned_u, comm);
    for (auto *v : {&u_sharp, &correction, &pressure_acceleration, &u_owned})
      v->reinit(viscous_rhs);
    velocity_cells = std::make_unique<CellDofTable<dim>>(dof_u, u_current, &viscous_rhs, &constraints_u);
    velocity_exchange = std::make_unique<FieldExchange>(constraints_u, viscous_rhs, u_current);
    rhs_p.reinit(owned_p, comm);
    for (auto *v : {&p_current, &p_new, &phi})
      v->reinit(rhs_p);
  }

  template <int dim>
  void FlowSolver<dim>::make_constraints()
  {
    make_velocity_constraints(dof_u, mesh, parameters.boundary, constraints_u);
    constraints_u_hom.copy_from(homogeneous_copy(constraints_u));
  }

  template <int dim>
  void FlowSolver<dim>::assemble_operators()
  {
    const MPI_Comm comm = mesh.communicator();
    const double   dt   = parameters.time.time_step;
    const double   nu   = 1. / parameters.physics.reynolds;

    // M, A and M/dt + nu A/2 couple each velocity component with itself
    // only (A is the vector Laplacian): half the entries of the full
    // pattern, and half the memory traffic of every product with them
    Table<2, DoFTools::Coupling> same_component(dim, dim);
    for (unsigned int c = 0; c < dim; ++c)
      for (unsigned int d = 0; d < dim; ++d)
        same_component[c][d] = c == d ? DoFTools::always : DoFTools::none;
    TrilinosWrappers::SparsityPattern sp_uu(owned_u, owned_u, relevant_u, comm);
    DoFTools::make_sparsity_pattern(dof_u, same_component, sp_uu, constraints_u, false,
                                    Utilities::MPI::this_mpi_process(comm));
    sp_uu.compress();
    mass.reinit(sp_uu);
    stiffness.reinit(sp_uu);
    viscous_matrix.reinit(sp_uu);

    AffineConstraints<double> no_constraints_p;
    no_constraints_p.close();
    TrilinosWrappers::SparsityPattern sp_up(owned_u, owned_p, relevant_u, comm);
    TrilinosWrappers::SparsityPattern sp_pu(owned_p, owned_u, relevant_p, comm);
    std::vector<types::global_dof_index> dofs_u(fe_u.n_dofs_per_cell()), dofs_p(1);
    for (const auto &cell : dof_u.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs_u);
          typename DoFHandler<dim>::active_cell_iterator cell_p(&mesh.triangulation(), cell->level(),
                                                                cell->index(), &dof_p);
          cell_p->get_dof_indices(dofs_p);
          constraints_u.add_entries_local_to_global(dofs_u, no_constraints_p, dofs_p, sp_up, false);
          sp_pu.add_entries(dofs_p[0], dofs_u.begin(), dofs_u.end());
        }
    sp_up.compress();
    sp_pu.compress();
    gradient.reinit(sp_up);
    divergence.reinit(sp_pu);

    // All cells are translates of one square: one set of local matrices.
    const Quadrature<dim> quadrature = cell_quadrature<dim>(parameters.fe.quadrature);
    {
      const CellMatrices local = cell_matrices(dof_u, quadrature, mass_quadrature<dim>(parameters.fe.mass_matrix));
      local_mass      = local.mass;
      local_stiffness = local.stiffness;
      local_viscous   = local.step_matrix(dt, 0.5 * nu);
    }
    if (parameters.particles.brownian.model == BrownianParameters::Model::fluctuating_hydrodynamics)
      random_stress = std::make_unique<RandomStress<dim>>(dof_u, constraints_u, local_stiffness, nu,
                                                          parameters.particles.thermal_energy(),
                                                          parameters.particles.brownian.seed);
    const unsigned int n = fe_u.n_dofs_per_cell();
    // G_i = int div phi_i: the Q1-P0 gradient (B^T) of the cell
    local_gradient.reinit(n, 1);
    {
      FEValues<dim> fe_values(fe_u, quadrature, update_gradients | update_JxW_values);
      fe_values.reinit(first_owned_cell(dof_u));
      const FEValuesExtractors::Vector velocities(0);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        for (unsigned int i = 0; i < n; ++i)
          local_gradient(i, 0) += fe_values[velocities].divergence(i, q) * fe_values.JxW(q);
    }
    FullMatrix<double> local_divergence(1, n);
    local_divergence.copy_transposed(local_gradient);

    for (const auto &cell : dof_u.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs_u);
          typename DoFHandler<dim>::active_cell_iterator cell_p(&mesh.triangulation(), cell->level(),
                                                                cell->index(), &dof_p);
          cell_p->get_dof_indices(dofs_p);
          constraints_u.distribute_local_to_global(local_mass, dofs_u, mass);
          constraints_u.distribute_local_to_global(local_stiffness, dofs_u, stiffness);
          constraints_u.distribute_local_to_global(local_viscous, dofs_u, viscous_matrix);
          constraints_u.distribute_local_to_global(local_gradient, dofs_u, no_constraints_p, dofs_p, gradient);
          divergence.add(dofs_p, dofs_u, local_divergence);
        }
    mass.compress(VectorOperation::add);
    stiffness.compress(VectorOperation::add);
    viscous_matrix.compress(VectorOperation::add);
    gradient.compress(VectorOperation::add);
    divergence.compress(VectorOperation::add);
    lumped_mass_vector = dlmfd::lumped_mass(dof_u, constraints_u, mesh.cell_size(), comm);

    // M_L^-1, zero on constrained rows: those velocities are not corrected
    inverse_lumped_mass = inverse_on_unconstrained(lumped_mass_vector, constraints_u);

    gradient.Tmmult(pressure_poisson, gradient, inverse_lumped_mass);

    {
      std::vector<std::vector<bool>> constant_modes;
      DoFTools::extract_constant_modes(dof_u, ComponentMask(), constant_modes);
      using FE = FiniteElementParameters;
      viscous_preconditioner.initialize(
        viscous_matrix, dt * nu / std::pow(mesh.cell_size(), 2), constant_modes,
        GridSolver::diffusion(dof_u, constraints_u, mesh, viscous_matrix, dt, 0.5 * nu,
                              parameters.fe.mass_matrix == FE::MassMatrix::lumped));
    }
    // B M_L^-1 B^T of a uniform box: the fast diagonalisation solves it
    pressure_grid = GridSolver::pressure(dof_p, dof_u, constraints_u, mesh, pressure_poisson);
    if (!pressure_grid)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = true;
      data.higher_order_elements = false;
      data.smoother_sweeps       = 1; // Chebyshev degree 1: more, cheaper V-cycles (doc/benchmarks.md)
      data.aggregation_threshold = 0.02;
      // S = B M_L^-1 B^T is singular in a closed box, and ML's coarse solve
      // fails on a singular matrix. The AMG is therefore built on S + eps I,
      // eps a 1e-4 fraction of the smallest nonzero eigenvalue (~ pi^2 h^2
      // for a unit box), while CG iterates on S itself with a consistent rhs.
      pressure_preconditioner_matrix.copy_from(pressure_poisson);
      const double eps = 1e-4 * std::pow(mesh.cell_size(), 2);
      for (const auto i : owned_p)
        pressure_preconditioner_matrix.add(i, i, eps);
      pressure_preconditioner_matrix.compress(VectorOperation::add);
      pressure_preconditioner.initialize(pressure_preconditioner_matrix, data);
    }
  }

  template <int dim>
  void FlowSolver<dim>::find_pressure_null_space()
  {
    if constexpr (dim == 3)
      {
        // the kernel has 3n - 1 modes in a closed n^3 box: applied in its
        // structured form, never stored (fe/pressure_kernel.h)
        kernel = std::make_unique<PressureKernel<dim>>(dof_p, mesh, gradient, owned_u);
        return;
      }
    const MPI_Comm                comm = mesh.communicator();
    const double                  h    = mesh.cell_size();
    TrilinosWrappers::MPI::Vector constant(owned_p, comm), checkerboard(owned_p, comm);
    std::vector<types::global_dof_index> dof(1);
    for (const auto &cell : dof_p.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dof);
          const Point<dim> c      = cell->center();
          long             parity = 0;
          for (unsigned int d = 0; d < dim; ++d)
            parity += static_cast<long>(std::floor(c[d] / h));
          constant[dof[0]]     = 1.;
          checkerboard[dof[0]] = parity % 2 == 0 ? 1. : -1.;
        }
    constant.compress(VectorOperation::insert);
    checkerboard.compress(VectorOperation::insert);

    // A candidate is a null vector if the discrete gradient B^T maps it to
    // zero (closed box: both; an open or odd periodic box: fewer).
    null_space.clear();
    TrilinosWrappers::MPI::Vector image(owned_u, comm);
    for (TrilinosWrappers::MPI::Vector *z : {&constant, &checkerboard})
      {
        gradient.vmult(image, *z);
        if (image.linfty_norm() > 1e-10 * h)
          continue;
        for (const auto &y : null_space)
          z->add(-(*z * y), y);
        const double norm = z->l2_norm();
        if (norm < 1e-8)
          continue;
        *z /= norm;
        null_space.push_back(*z);
      }
  }

  template <int dim>
  void FlowSolver<dim>::remove_null_space(TrilinosWrappers::MPI::Vector &v) const
  {
    if (kernel)
      kernel->remove_from(v);
    for (const auto &z : null_space)
      v.add(-(v * z), z);
  }

  template <int dim>
  void FlowSolver<dim>::set_initial_conditions(const Function<dim> &velocity,
                                               const Function<dim> &pressure)
  {
    const MPI_Comm                comm = mesh.communicator();
    TrilinosWrappers::MPI::Vector u(owned_u, comm);
    VectorTools::interpolate(dof_u, velocity, u);
    constraints_u.distribute(u);
    u_current  = u;
    u_previous = u;
    u_new      = u;
    VectorTools::interpolate(dof_p, pressure, p_current);
    remove_null_space(p_current);
    p_new = p_current;
    phi   = 0.;
  }

  template <int dim>
  void FlowSolver<dim>::assemble_viscous_rhs(const FieldLevels<dim> &temperature, const double time)
  {
    const double dt     = parameters.time.time_step;
    const double nu     = 1. / parameters.physics.reynolds;
    const double c_buoy = parameters.physics.buoyancy_coefficient();
    const Tensor<1, dim> g_hat =
      to_dim<dim>(parameters.physics.gravity_direction) / parameters.physics.gravity_direction.norm();

    viscous_rhs = 0.;
    momentum_source->set_time(time - 0.5 * dt);

    // All cells are translates of one square: the shape values and
    // gradients at the quadrature points of the first cell hold for all
    // (the quadrature points themselves only for a source that needs them).
    const Quadrature<dim> quadrature = cell_quadrature<dim>(parameters.fe.quadrature);
    FEValues<dim>         fe_values(fe_u, quadrature, update_values | update_gradients | update_JxW_values);
    FEValues<dim>         fe_values_T(temperature.dof_handler->get_fe(), quadrature, update_values);
    FEValues<dim>         fe_points(fe_u, quadrature, update_quadrature_points);
    const unsigned int               n   = fe_u.n_dofs_per_cell();
    const unsigned int               n_q = quadrature.size();
    if (!temperature_cells || &temperature_cells->dof_handler() != temperature.dof_handler)
      temperature_cells = std::make_unique<CellDofTable<dim>>(*temperature.dof_handler, *temperature.current);
    // (the layout checks are collective: every rank, with cells or not)
    const double *u_n_array   = velocity_cells->values_of(u_current);
    const double *u_nm1_array = velocity_cells->values_of(u_previous);
    const double *T_n_array   = temperature_cells->values_of(*temperature.current);
    const double *T_nm1_array = temperature_cells->values_of(*temperature.previous);
    double       *rhs_array   = velocity_cells->owned_values_of(viscous_rhs);
    if (velocity_cells->n_cells() > 0)
      {
        const auto first = first_owned_cell(dof_u);
        fe_values.reinit(first);
        fe_values_T.reinit(typename DoFHandler<dim>::active_cell_iterator(&mesh.triangulation(), first->level(),
                                                                         first->index(), temperature.dof_handler));
      }

    using Shapes                   = Q1CellShapes<dim, dim>;
    using ShapesT                  = Q1CellShapes<dim, 1>;
    constexpr unsigned int n_dofs  = Shapes::n_dofs;
    constexpr unsigned int n_dofsT = ShapesT::n_dofs;
    AssertThrow(n == n_dofs && n_q == Shapes::n_q && temperature_cells->dofs_per_cell() == n_dofsT,
                ExcMessage("the fluid right-hand side expects Q1 velocity and temperature with 2 points per direction"));
    std::vector<Vector<double>> f(n_q, Vector<double>(dim));
    if (momentum_source_value)
      for (auto &f_q : f)
        f_q = *momentum_source_value;
    constexpr unsigned int q_points = Shapes::n_q;
    double u_n[q_points][dim], u_nm1[q_points][dim], grad_u_n[q_points][dim][dim], grad_u_nm1[q_points][dim][dim],
      T_n[q_points][1], T_nm1[q_points][1];
    double local_u[n_dofs], local_u_old[n_dofs], local_T[n_dofsT], local_T_old[n_dofsT], cell_rhs[n_dofs];
    Vector<double>                       boundary_rhs(n_dofs);
    std::vector<types::global_dof_index> dofs_u(n_dofs);
    // (fe_values is set on a rank's first cell: a rank without cells has no table)
    const bool    has_cells = velocity_cells->n_cells() > 0;
    const Shapes  shapes    = has_cells ? Shapes(fe_values) : Shapes();
    const ShapesT shapes_T  = has_cells ? ShapesT(fe_values_T) : ShapesT();
    // M/dt - A/(2Re), formed once here rather than per cell (the same doubles)
    const ExplicitCellMatrix<dim, dim> explicit_matrix(shapes, local_mass, local_stiffness, dt, -0.5 * nu);

    unsigned int k = 0; // the cell's row in the tables
    for (const auto &cell : dof_u.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          velocity_cells->get(u_n_array, k, local_u);
          velocity_cells->get(u_nm1_array, k, local_u_old);
          temperature_cells->get(T_n_array, k, local_T);
          temperature_cells->get(T_nm1_array, k, local_T_old);
          shapes.values(local_u, u_n);
          shapes.values(local_u_old, u_nm1);
          shapes.gradients(local_u, grad_u_n);
          shapes.gradients(local_u_old, grad_u_nm1);
          shapes_T.values(local_T, T_n);
          shapes_T.values(local_T_old, T_nm1);
          if (!momentum_source_value)
            {
              fe_points.reinit(cell);
              momentum_source->vector_value_list(fe_points.get_quadrature_points(), f);
            }

          // (M/dt - A/(2Re)) u^n
          explicit_matrix.vmult(local_u, cell_rhs);
          // + 1/2 (3 G^n - G^{n-1}) + f, G = -u.grad u - (Gr/Re^2) T g/|g|  (49)
          for (unsigned int q = 0; q < q_points; ++q)
            {
              double rhs[dim];
              for (unsigned int c = 0; c < dim; ++c)
                {
                  // (grad u) u, summed over d in the order of Tensor<2>*Tensor<1>
                  double convection_n = grad_u_n[q][c][0] * u_n[q][0], convection_nm1 = grad_u_nm1[q][c][0] * u_nm1[q][0];
                  for (unsigned int d = 1; d < dim; ++d)
                    {
                      convection_n += grad_u_n[q][c][d] * u_n[q][d];
                      convection_nm1 += grad_u_nm1[q][c][d] * u_nm1[q][d];
                    }
                  const double G_n   = -convection_n - c_buoy * T_n[q][0] * g_hat[c];
                  const double G_nm1 = -convection_nm1 - c_buoy * T_nm1[q][0] * g_hat[c];
                  rhs[c]             = 1.5 * G_n - 0.5 * G_nm1 + f[q][c];
                }
              // rhs . phi_i: phi_i has the one component component[i]
              for (unsigned int i = 0; i < n_dofs; ++i)
                cell_rhs[i] += rhs[shapes.component[i]] * shapes.value[i][q] * shapes.JxW[q];
            }
          if (velocity_cells->is_interior(k))
            velocity_cells->add(cell_rhs, k, rhs_array);
          else
            {
              velocity_cells->get_dof_indices(k, dofs_u);
              std::copy(std::begin(cell_rhs), std::end(cell_rhs), boundary_rhs.begin());
              // the local viscous matrix carries the wall velocities into the rhs
              constraints_u.distribute_local_to_global(boundary_rhs, dofs_u, viscous_rhs, local_viscous);
            }
          ++k;
        }
    viscous_rhs.compress(VectorOperation::add);
    add_pressure_acceleration();
  }

  template <int dim>
  void FlowSolver<dim>::add_pressure_acceleration()
  {
    // + M M_L^-1 B^T p^n: the pressure acceleration -grad p^n as the nodal
    // field M_L^-1 B^T p^n, tested with the same mass M as du/dt. With a
    // lumped M this is B^T p^n. With a consistent M, the plain B^T p^n would
    // make the incremental projection amplify pressure errors by
    // I - S_L^-1 S_M, whose eigenvalues reach 1 - 9 for Q1: unstable.
    gradient.vmult(pressure_acceleration, p_current);
    pressure_acceleration.scale(inverse_lumped_mass);
    mass.vmult_add(viscous_rhs, pressure_acceleration);
  }

  template <int dim>
  void FlowSolver<dim>::solve_step(const FieldLevels<dim> &temperature, const double time,
                                   const TrilinosWrappers::MPI::Vector *multiplier_force)
  {
    const double   dt   = parameters.time.time_step;
    const auto    &sp   = parameters.solvers;

    // (54): the viscous step for u#
    {
      const ProfileScope scope("flow: assemble the viscous rhs");
      assemble_viscous_rhs(temperature, time);
    }
    if (random_stress)
      {
        // the step ending at time = step dt
        const ProfileScope scope("flow: random stress");
        random_stress->add(static_cast<std::uint64_t>(std::llround(time / dt)), dt, viscous_rhs);
      }
    if (multiplier_force)
      {
        // as the pressure term: the force as the nodal acceleration
        // M_L^-1 f tested with M, consistent with the multiplier step (51)
        pressure_acceleration = *multiplier_force;
        pressure_acceleration.scale(inverse_lumped_mass);
        mass.vmult_add(viscous_rhs, pressure_acceleration);
      }
    // first guess: u^n extrapolated, 2 u^n - u^{n-1}, O(dt^2) from u#
    // where u^n is O(dt) from it (fewer CG iterations to the same residual)
    velocity_exchange->copy_owned(u_previous, u_owned);
    velocity_exchange->copy_owned(u_current, u_sharp);
    u_sharp.sadd(2., -1., u_owned);
    {
      const ProfileScope scope("flow: viscous CG");
      velocity_iterations = solve_cg(viscous_matrix, u_sharp, viscous_rhs, viscous_preconditioner,
                                     sp.velocity_tolerance, sp.max_iterations, "viscous step", time);
    }
    velocity_exchange->distribute(u_sharp);

    // (55): B M_L^-1 B^T phi = -B u# / dt, null vectors filtered
    divergence.vmult(rhs_p, u_sharp);
    rhs_p *= -1. / dt;
    remove_null_space(rhs_p);
    // scale of B u# / dt before cancellation: entries of B are ~ h^(dim-1)
    const double rhs_scale = u_sharp.l2_norm() * std::pow(mesh.cell_size(), dim - 1) / dt;
    {
      const ProfileScope scope("flow: pressure CG");
      pressure_iterations =
        pressure_grid ? solve_cg(pressure_poisson, phi, rhs_p, *pressure_grid, sp.pressure_tolerance, sp.max_iterations,
                                 "pressure projection", time, rhs_scale) :
                        solve_cg(pressure_poisson, phi, rhs_p, pressure_preconditioner, sp.pressure_tolerance,
                                 sp.max_iterations, "pressure projection", time, rhs_scale);
    }
    remove_null_space(phi);

    // (56): u* = u# + dt M_L^-1 B^T phi
    gradient.vmult(correction, phi);
    correction.scale(inverse_lumped_mass);
    u_sharp.add(dt, correction);
    velocity_exchange->distribute(u_sharp);
    velocity_exchange->update_ghosts(u_sharp, u_new);

    // (57)
    p_new = p_current;
    p_new += phi;
  }

  template <int dim>
  FluidField<dim> FlowSolver<dim>::multiplier_field()
  {
    return {&dof_u, &constraints_u, &constraints_u_hom, &inverse_lumped_mass, &u_new};
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector FlowSolver<dim>::make_force_vector() const
  {
    return TrilinosWrappers::MPI::Vector(owned_u, mesh.communicator());
  }

  template <int dim>
  void FlowSolver<dim>::advance()
  {
    u_previous = u_current;
    u_current  = u_new;
    p_current  = p_new;
  }

  template <int dim>
  void FlowSolver<dim>::shift_up_one_cell()
  {
    if (!velocity_shift)
      {
        velocity_shift = std::make_unique<CellShift<dim>>(dof_u, mesh.cell_size());
        pressure_shift = std::make_unique<CellShift<dim>>(dof_p, mesh.cell_size());
      }
    shift_levels_up(*velocity_shift, {&u_current, &u_previous}, parameters.initial.fields.velocity, dim,
                    "initial conditions/velocity", constraints_u, u_owned);
    u_new = u_current;
    // the pressure of the bottom row stays (the far field is at rest)
    p_ghosted.reinit(owned_p, relevant_p, mesh.communicator());
    p_ghosted = p_current;
    pressure_shift->apply(p_ghosted, {});
    p_current = p_ghosted;
    remove_null_space(p_current);
    p_new = p_current;
    phi   = 0.;
  }

  template <int dim>
  double FlowSolver<dim>::kinetic_energy() const
  {
    return dlmfd::kinetic_energy(dof_u, u_current);
  }

  template <int dim>
  double FlowSolver<dim>::max_divergence() const
  {
    TrilinosWrappers::MPI::Vector div(owned_p, mesh.communicator());
    velocity_exchange->copy_owned(u_current, u_owned);
    divergence.vmult(div, u_owned);
    const double h = mesh.cell_size();
    return div.linfty_norm() / std::pow(h, dim);
  }

  template class FlowSolver<2>;
  template class FlowSolver<3>;
} // namespace dlmfd
