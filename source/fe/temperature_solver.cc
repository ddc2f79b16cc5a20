#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/fe/linear_solve.h>
#include <dlmfd/fe/temperature_solver.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

namespace dlmfd
{
  template <int dim>
  TemperatureSolver<dim>::TemperatureSolver(const FluidMesh<dim> &mesh, const Parameters &parameters)
    : mesh(mesh)
    , parameters(parameters)
    , fe(1)
    , dof_T(mesh.triangulation())
  {}

  template <int dim>
  void TemperatureSolver<dim>::setup()
  {
    dof_T.distribute_dofs(fe);
    owned = dof_T.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_T, relevant);
    heat_source = make_function<dim>(parameters.sources.heat_source, 1, "sources/heat source");

    make_constraints();
    assemble_operators();

    const MPI_Comm comm = mesh.communicator();
    T_current.reinit(owned, relevant, comm);
    T_previous.reinit(owned, relevant, comm);
    T_new.reinit(owned, relevant, comm);
    rhs.reinit(owned, comm);
    rhs_unconstrained.reinit(owned, comm);
    T_owned.reinit(owned, comm);

    // Wall DoFs and their weights for the flux of each side.
    std::vector<IndexSet> on_side(n_sides);
    for (unsigned int s = 0; s < n_sides; ++s)
      on_side[s] = DoFTools::extract_boundary_dofs(dof_T, ComponentMask(),
                                                   {static_cast<types::boundary_id>(s)});
    auto is_dirichlet = [&](const unsigned int s) {
      return !(mesh.periodic_in_x() && s < 2) &&
             parameters.boundary.sides[s].temperature == SideCondition::Temperature::dirichlet;
    };
    for (unsigned int s = 0; s < n_sides; ++s)
      {
        wall_dofs[s].clear();
        if (mesh.periodic_in_x() && s < 2)
          continue;
        for (const auto i : on_side[s])
          {
            if (!owned.is_element(i))
              continue;
            unsigned int n_dirichlet = 0;
            for (unsigned int r = 0; r < n_sides; ++r)
              if (is_dirichlet(r) && on_side[r].is_element(i))
                ++n_dirichlet;
            double weight;
            if (is_dirichlet(s))
              weight = 1. / n_dirichlet;
            else
              weight = n_dirichlet == 0 ? 1. : 0.; // a Dirichlet neighbour owns the corner
            if (weight > 0)
              wall_dofs[s].emplace_back(i, weight);
          }
      }
  }

  template <int dim>
  void TemperatureSolver<dim>::make_constraints()
  {
    constraints_T.clear();
    constraints_T.reinit(relevant);
    if (mesh.periodic_in_x())
      DoFTools::make_periodicity_constraints(dof_T, static_cast<types::boundary_id>(Side::left),
                                             static_cast<types::boundary_id>(Side::right), 0,
                                             constraints_T);
    for (unsigned int s = 0; s < n_sides; ++s)
      {
        if (mesh.periodic_in_x() && s < 2)
          continue;
        const SideCondition &c = parameters.boundary.sides[s];
        if (c.temperature == SideCondition::Temperature::dirichlet)
          VectorTools::interpolate_boundary_values(dof_T, static_cast<types::boundary_id>(s),
                                                   Functions::ConstantFunction<dim>(c.wall_temperature),
                                                   constraints_T);
      }
    constraints_T.close();
  }

  template <int dim>
  void TemperatureSolver<dim>::assemble_operators()
  {
    const MPI_Comm comm  = mesh.communicator();
    const double   dt    = parameters.time.time_step;
    const double   kappa = 1. / parameters.physics.peclet;

    TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
    DoFTools::make_sparsity_pattern(dof_T, sp, constraints_T, false,
                                    Utilities::MPI::this_mpi_process(comm));
    sp.compress();
    mass.reinit(sp);
    stiffness.reinit(sp);
    system_matrix.reinit(sp);

    const Quadrature<dim> quadrature = cell_quadrature<dim>(parameters.fe.quadrature);
    const Quadrature<dim> mass_quadrature =
      parameters.fe.mass_matrix == FiniteElementParameters::MassMatrix::lumped ?
        Quadrature<dim>(QTrapezoid<dim>()) :
        Quadrature<dim>(QGauss<dim>(2));
    FEValues<dim>      fe_values(fe, quadrature, update_gradients | update_JxW_values);
    FEValues<dim>      fe_values_mass(fe, mass_quadrature, update_values | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    local_mass.reinit(n, n);
    local_stiffness.reinit(n, n);
    local_system.reinit(n, n);
    std::vector<types::global_dof_index> dofs(n);
    bool                                 computed = false;

    for (const auto &cell : dof_T.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          if (!computed) // all cells are translates of one square
            {
              fe_values.reinit(cell);
              fe_values_mass.reinit(cell);
              for (unsigned int q = 0; q < mass_quadrature.size(); ++q)
                for (unsigned int i = 0; i < n; ++i)
                  for (unsigned int j = 0; j < n; ++j)
                    local_mass(i, j) += fe_values_mass.shape_value(i, q) *
                                        fe_values_mass.shape_value(j, q) * fe_values_mass.JxW(q);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                for (unsigned int i = 0; i < n; ++i)
                  for (unsigned int j = 0; j < n; ++j)
                    local_stiffness(i, j) += fe_values.shape_grad(i, q) * fe_values.shape_grad(j, q) *
                                             fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  local_system(i, j) = local_mass(i, j) / dt + 0.5 * kappa * local_stiffness(i, j);
              computed = true;
            }
          cell->get_dof_indices(dofs);
          constraints_T.distribute_local_to_global(local_mass, dofs, mass);
          constraints_T.distribute_local_to_global(local_stiffness, dofs, stiffness);
          constraints_T.distribute_local_to_global(local_system, dofs, system_matrix);
        }
    mass.compress(VectorOperation::add);
    stiffness.compress(VectorOperation::add);
    system_matrix.compress(VectorOperation::add);

    preconditioner.initialize(system_matrix, dt * kappa / std::pow(mesh.cell_size(), 2));
  }

  template <int dim>
  void TemperatureSolver<dim>::set_initial_conditions(const Function<dim> &temperature)
  {
    TrilinosWrappers::MPI::Vector T(owned, mesh.communicator());
    VectorTools::interpolate(dof_T, temperature, T);
    constraints_T.distribute(T);
    T_current  = T;
    T_previous = T;
    T_new      = T;
  }

  template <int dim>
  void TemperatureSolver<dim>::solve_step(const FieldLevels<dim> &velocity, const double time)
  {
    const double dt    = parameters.time.time_step;
    const double kappa = 1. / parameters.physics.peclet;

    rhs               = 0.;
    rhs_unconstrained = 0.;
    heat_source->set_time(time - 0.5 * dt);

    const Quadrature<dim> quadrature = cell_quadrature<dim>(parameters.fe.quadrature);
    FEValues<dim>         fe_values(fe, quadrature,
                            update_values | update_gradients | update_quadrature_points |
                              update_JxW_values);
    FEValues<dim>         fe_values_u(velocity.dof_handler->get_fe(), quadrature, update_values);
    const FEValuesExtractors::Vector velocities(0);
    const unsigned int               n   = fe.n_dofs_per_cell();
    const unsigned int               n_q = quadrature.size();
    std::vector<Tensor<1, dim>>      u_n(n_q), u_nm1(n_q), grad_T_n(n_q), grad_T_nm1(n_q);
    std::vector<double>              Q(n_q);
    Vector<double>                   local_T(n), cell_rhs(n);
    std::vector<types::global_dof_index> dofs(n);

    for (const auto &cell : dof_T.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          typename DoFHandler<dim>::active_cell_iterator cell_u(&mesh.triangulation(), cell->level(),
                                                                cell->index(), velocity.dof_handler);
          fe_values_u.reinit(cell_u);
          fe_values_u[velocities].get_function_values(*velocity.current, u_n);
          fe_values_u[velocities].get_function_values(*velocity.previous, u_nm1);
          fe_values.get_function_gradients(T_current, grad_T_n);
          fe_values.get_function_gradients(T_previous, grad_T_nm1);
          heat_source->value_list(fe_values.get_quadrature_points(), Q);

          cell->get_dof_values(T_current, local_T);
          for (unsigned int i = 0; i < n; ++i)
            {
              double s = 0;
              for (unsigned int j = 0; j < n; ++j)
                s += (local_mass(i, j) / dt - 0.5 * kappa * local_stiffness(i, j)) * local_T(j);
              cell_rhs(i) = s;
            }
          for (unsigned int q = 0; q < n_q; ++q)
            {
              // Adams-Bashforth convection and the heat source of (60)
              const double f = -(1.5 * (u_n[q] * grad_T_n[q]) - 0.5 * (u_nm1[q] * grad_T_nm1[q])) + Q[q];
              for (unsigned int i = 0; i < n; ++i)
                cell_rhs(i) += f * fe_values.shape_value(i, q) * fe_values.JxW(q);
            }
          cell->get_dof_indices(dofs);
          rhs_unconstrained.add(dofs, cell_rhs);
          constraints_T.distribute_local_to_global(cell_rhs, dofs, rhs, local_system);
        }
    rhs.compress(VectorOperation::add);
    rhs_unconstrained.compress(VectorOperation::add);

    TrilinosWrappers::MPI::Vector &T = T_owned;
    T          = T_current;
    iterations = solve_cg(system_matrix, T, rhs, preconditioner, parameters.solvers.temperature_tolerance,
                          parameters.solvers.max_iterations, "temperature step", time);
    constraints_T.distribute(T);
    T_new = T;
  }

  template <int dim>
  void TemperatureSolver<dim>::advance()
  {
    T_previous = T_current;
    T_current  = T_new;
  }

  template <int dim>
  std::array<double, n_sides> TemperatureSolver<dim>::wall_nusselt_numbers() const
  {
    // residual R = (M/dt + A/(2Pe)) T^{n+1} - rhs^n at the wall nodes: the
    // discrete form of int_wall (1/Pe) dT/dn phi_i (n outward)
    TrilinosWrappers::MPI::Vector residual(owned, mesh.communicator());
    const unsigned int            n = fe.n_dofs_per_cell();
    Vector<double>                local_T(n), local_r(n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_T.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        {
          cell->get_dof_values(T_current, local_T);
          local_system.vmult(local_r, local_T);
          cell->get_dof_indices(dofs);
          residual.add(dofs, local_r);
        }
    residual.compress(VectorOperation::add);
    residual -= rhs_unconstrained;

    std::array<double, n_sides> nusselt{};
    for (unsigned int s = 0; s < n_sides; ++s)
      {
        double flux = 0;
        for (const auto &[i, weight] : wall_dofs[s])
          flux += weight * residual[i];
        nusselt[s] = Utilities::MPI::sum(flux, mesh.communicator()) * parameters.physics.peclet /
                     mesh.side_length(s);
      }
    return nusselt;
  }

  template class TemperatureSolver<2>;
} // namespace dlmfd
