#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/mesh/constraint_tools.h>
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/fe/linear_solve.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/fe/cell_matrices.h>
#include <dlmfd/fe/cell_values.h>
#include <dlmfd/fe/temperature_solver.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <map>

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
    heat_source_value = constant_value(parameters.sources.heat_source, 1);

    make_constraints();
    assemble_operators();

    const MPI_Comm comm = mesh.communicator();
    // the vectors of one layout share one Epetra map (FlowSolver::setup)
    T_current.reinit(owned, relevant, comm);
    T_previous.reinit(T_current);
    T_new.reinit(T_current);
    rhs.reinit(owned, comm);
    for (auto *v : {&rhs_unconstrained, &T_owned, &source_scratch, &T_guess})
      v->reinit(rhs);
    temperature_cells = std::make_unique<CellDofTable<dim>>(dof_T, T_current, &rhs, &constraints_T);
    temperature_exchange = std::make_unique<FieldExchange>(constraints_T, rhs, T_current);
    homogeneous_exchange = std::make_unique<FieldExchange>(constraints_T_hom, rhs, T_current);

    wall_dofs = wall_flux_dofs(dof_T, mesh, parameters.boundary);
  }

  template <int dim>
  void TemperatureSolver<dim>::make_constraints()
  {
    make_temperature_constraints(dof_T, mesh, parameters.boundary, constraints_T);
    constraints_T_hom.copy_from(homogeneous_copy(constraints_T));
  }

  template <int dim>
  void TemperatureSolver<dim>::assemble_operators()
  {
    const MPI_Comm comm  = mesh.communicator();
    const double   dt    = parameters.time.time_step;
    const double   kappa = 1. / parameters.physics.peclet;
    const double   theta = parameters.fe.temperature_theta; // 1/2: Crank-Nicolson (60)

    TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
    DoFTools::make_sparsity_pattern(dof_T, sp, constraints_T, false,
                                    Utilities::MPI::this_mpi_process(comm));
    sp.compress();
    mass.reinit(sp);
    stiffness.reinit(sp);
    system_matrix.reinit(sp);

    // all cells are translates of one square: one set of local matrices
    {
      const CellMatrices local = cell_matrices(dof_T, cell_quadrature<dim>(parameters.fe.quadrature),
                                               mass_quadrature<dim>(parameters.fe.mass_matrix));
      local_mass      = local.mass;
      local_stiffness = local.stiffness;
      local_system    = local.step_matrix(dt, theta * kappa);
    }
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_T.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          constraints_T.distribute_local_to_global(local_mass, dofs, mass);
          constraints_T.distribute_local_to_global(local_stiffness, dofs, stiffness);
          constraints_T.distribute_local_to_global(local_system, dofs, system_matrix);
        }
    mass.compress(VectorOperation::add);
    stiffness.compress(VectorOperation::add);
    system_matrix.compress(VectorOperation::add);

    // M_L^-1 for the multiplier step (61)
    inverse_lumped_mass = dlmfd::inverse_lumped_mass(dof_T, constraints_T, mesh.cell_size(), comm);

    using FE = FiniteElementParameters;
    preconditioner.initialize(system_matrix, dt * kappa / std::pow(mesh.cell_size(), 2), {},
                              GridSolver::diffusion(dof_T, constraints_T, mesh, system_matrix, dt, theta * kappa,
                                                    parameters.fe.mass_matrix == FE::MassMatrix::lumped));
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
  void TemperatureSolver<dim>::solve_step(const FieldLevels<dim> &velocity, const double time,
                                          const TrilinosWrappers::MPI::Vector *multiplier_force)
  {
    {
      const ProfileScope scope("temperature: assemble the step");
      assemble_step(velocity, time);
    }
    if (multiplier_force)
      {
        // the source as the nodal field M_L^-1 f tested with M, consistent
        // with the multiplier step (61) (with a consistent M, the plain f
        // makes the multiplier iteration amplify errors step by step)
        source_scratch = *multiplier_force;
        make_mass_consistent(source_scratch);
        solve_assembled(&source_scratch, time);
      }
    else
      solve_assembled(nullptr, time);
  }

  template <int dim>
  void TemperatureSolver<dim>::make_mass_consistent(TrilinosWrappers::MPI::Vector &f)
  {
    T_owned = f;
    T_owned.scale(inverse_lumped_mass);
    mass.vmult(f, T_owned);
  }

  template <int dim>
  void TemperatureSolver<dim>::assemble_step(const FieldLevels<dim> &velocity, const double time)
  {
    const double dt    = parameters.time.time_step;
    const double kappa = 1. / parameters.physics.peclet;
    const double theta = parameters.fe.temperature_theta;

    rhs               = 0.;
    rhs_unconstrained = 0.;
    heat_source->set_time(time - 0.5 * dt);

    // All cells are translates of one square: the shape values and
    // gradients at the quadrature points of the first cell hold for all
    // (the quadrature points themselves only for a source that needs them).
    const Quadrature<dim> quadrature = cell_quadrature<dim>(parameters.fe.quadrature);
    FEValues<dim>         fe_values(fe, quadrature, update_values | update_gradients | update_JxW_values);
    FEValues<dim>         fe_values_u(velocity.dof_handler->get_fe(), quadrature, update_values);
    FEValues<dim>         fe_points(fe, quadrature, update_quadrature_points);
    if (!velocity_cells || &velocity_cells->dof_handler() != velocity.dof_handler)
      velocity_cells = std::make_unique<CellDofTable<dim>>(*velocity.dof_handler, *velocity.current);
    // (the layout checks are collective: every rank, with cells or not)
    const double *u_n_array   = velocity_cells->values_of(*velocity.current);
    const double *u_nm1_array = velocity_cells->values_of(*velocity.previous);
    const double *T_n_array   = temperature_cells->values_of(T_current);
    const double *T_nm1_array = temperature_cells->values_of(T_previous);
    double       *rhs_array   = temperature_cells->owned_values_of(rhs);
    double       *rhs_unconstrained_array = temperature_cells->owned_values_of(rhs_unconstrained);
    if (temperature_cells->n_cells() > 0)
      {
        const auto first = first_owned_cell(dof_T);
        fe_values.reinit(first);
        fe_values_u.reinit(typename DoFHandler<dim>::active_cell_iterator(&mesh.triangulation(), first->level(),
                                                                         first->index(), velocity.dof_handler));
      }

    using Shapes                   = Q1CellShapes<dim, 1>;
    using ShapesU                  = Q1CellShapes<dim, dim>;
    constexpr unsigned int n_dofs  = Shapes::n_dofs;
    constexpr unsigned int n_dofsU = ShapesU::n_dofs;
    constexpr unsigned int n_q     = Shapes::n_q;
    AssertThrow(fe.n_dofs_per_cell() == n_dofs && quadrature.size() == n_q && velocity_cells->dofs_per_cell() == n_dofsU,
                ExcMessage("the temperature right-hand side expects Q1 velocity and temperature with 2 points per "
                           "direction"));
    std::vector<double> Q(n_q);
    if (heat_source_value)
      std::fill(Q.begin(), Q.end(), (*heat_source_value)[0]);
    const bool conservative = parameters.fe.temperature_convection == FiniteElementParameters::Convection::conservative;
    double     u_n[n_q][dim], u_nm1[n_q][dim], grad_T_n[n_q][1][dim], grad_T_nm1[n_q][1][dim], T_n_values[n_q][1],
      T_nm1_values[n_q][1];
    double                               local_T[n_dofs], local_T_old[n_dofs], local_u[n_dofsU], local_u_old[n_dofsU],
      cell_rhs[n_dofs];
    Vector<double>                       boundary_rhs(n_dofs);
    std::vector<types::global_dof_index> dofs(n_dofs);
    // (fe_values is set on a rank's first cell: a rank without cells has no table)
    const bool    has_cells = temperature_cells->n_cells() > 0;
    const Shapes  shapes    = has_cells ? Shapes(fe_values) : Shapes();
    const ShapesU shapes_u  = has_cells ? ShapesU(fe_values_u) : ShapesU();
    // M/dt - (1 - theta) kappa A, formed once here
    const ExplicitCellMatrix<dim, 1> explicit_matrix(shapes, local_mass, local_stiffness, dt, -(1. - theta) * kappa);

    unsigned int k = 0; // the cell's row in the tables
    for (const auto &cell : dof_T.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          velocity_cells->get(u_n_array, k, local_u);
          velocity_cells->get(u_nm1_array, k, local_u_old);
          temperature_cells->get(T_n_array, k, local_T);
          temperature_cells->get(T_nm1_array, k, local_T_old);
          shapes_u.values(local_u, u_n);
          shapes_u.values(local_u_old, u_nm1);
          if (conservative)
            {
              shapes.values(local_T, T_n_values);
              shapes.values(local_T_old, T_nm1_values);
            }
          else
            {
              shapes.gradients(local_T, grad_T_n);
              shapes.gradients(local_T_old, grad_T_nm1);
            }
          if (!heat_source_value)
            {
              fe_points.reinit(cell);
              heat_source->value_list(fe_points.get_quadrature_points(), Q);
            }

          explicit_matrix.vmult(local_T, cell_rhs);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              // Adams-Bashforth convection and the heat source of (60)
              if (conservative)
                {
                  // -int div(u T) Y = int T u . grad Y (u = 0 or periodic on the walls):
                  // sums to zero over all Y, whatever div u is
                  double flux[dim];
                  for (unsigned int d = 0; d < dim; ++d)
                    flux[d] = 1.5 * T_n_values[q][0] * u_n[q][d] - 0.5 * T_nm1_values[q][0] * u_nm1[q][d];
                  for (unsigned int i = 0; i < n_dofs; ++i)
                    {
                      // flux . grad Y_i, summed over d in the order of Tensor<1>*Tensor<1>
                      double flux_grad = flux[0] * shapes.grad[i][q][0];
                      for (unsigned int d = 1; d < dim; ++d)
                        flux_grad += flux[d] * shapes.grad[i][q][d];
                      cell_rhs[i] += (flux_grad + Q[q] * shapes.value[i][q]) * shapes.JxW[q];
                    }
                }
              else
                {
                  double convection_n = u_n[q][0] * grad_T_n[q][0][0], convection_nm1 = u_nm1[q][0] * grad_T_nm1[q][0][0];
                  for (unsigned int d = 1; d < dim; ++d)
                    {
                      convection_n += u_n[q][d] * grad_T_n[q][0][d];
                      convection_nm1 += u_nm1[q][d] * grad_T_nm1[q][0][d];
                    }
                  const double f = -(1.5 * convection_n - 0.5 * convection_nm1) + Q[q];
                  for (unsigned int i = 0; i < n_dofs; ++i)
                    cell_rhs[i] += f * shapes.value[i][q] * shapes.JxW[q];
                }
            }
          if (temperature_cells->is_interior(k))
            {
              temperature_cells->add(cell_rhs, k, rhs_unconstrained_array);
              temperature_cells->add(cell_rhs, k, rhs_array);
            }
          else
            {
              temperature_cells->get_dof_indices(k, dofs);
              std::copy(std::begin(cell_rhs), std::end(cell_rhs), boundary_rhs.begin());
              rhs_unconstrained.add(dofs, boundary_rhs);
              constraints_T.distribute_local_to_global(boundary_rhs, dofs, rhs, local_system);
            }
          ++k;
        }
    rhs.compress(VectorOperation::add);
    rhs_unconstrained.compress(VectorOperation::add);
  }

  template <int dim>
  void TemperatureSolver<dim>::solve_assembled(const TrilinosWrappers::MPI::Vector *force, const double time)
  {
    if (force)
      {
        rhs += *force;
        rhs_unconstrained += *force;
      }
    // first guess: T^n extrapolated, 2 T^n - T^{n-1} (O(dt^2) from T^{n+1})
    TrilinosWrappers::MPI::Vector &T = T_owned;
    temperature_exchange->copy_owned(T_previous, T_guess);
    temperature_exchange->copy_owned(T_current, T);
    T.sadd(2., -1., T_guess);
    {
      const ProfileScope scope("temperature: CG");
      iterations = solve_cg(system_matrix, T, rhs, preconditioner, parameters.solvers.temperature_tolerance,
                            parameters.solvers.max_iterations, "temperature step", time);
    }
    temperature_exchange->distribute(T);
    temperature_exchange->update_ghosts(T, T_new);
  }

  template <int dim>
  unsigned int TemperatureSolver<dim>::solve_homogeneous(const TrilinosWrappers::MPI::Vector &f,
                                                         TrilinosWrappers::MPI::Vector &x,
                                                         const double relative_tolerance, const double time) const
  {
    // the rows of constrained DoFs in system_matrix are diagonal and f is
    // zero there, so x is zero on the walls; periodic copies by distribute
    const unsigned int it = solve_cg(system_matrix, x, f, preconditioner, relative_tolerance,
                                     parameters.solvers.max_iterations, "temperature response (63)", time);
    homogeneous_exchange->distribute(x);
    return it;
  }

  template <int dim>
  void TemperatureSolver<dim>::add_to_flux_balance(const TrilinosWrappers::MPI::Vector &force)
  {
    rhs_unconstrained += force;
  }

  template <int dim>
  double TemperatureSolver<dim>::integral() const
  {
    return field_integral(dof_T, T_current);
  }

  template <int dim>
  FluidField<dim> TemperatureSolver<dim>::multiplier_field()
  {
    return {&dof_T, &constraints_T, &constraints_T_hom, &inverse_lumped_mass, &T_new};
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector TemperatureSolver<dim>::make_force_vector() const
  {
    return TrilinosWrappers::MPI::Vector(owned, mesh.communicator());
  }

  template <int dim>
  void TemperatureSolver<dim>::advance()
  {
    T_previous = T_current;
    T_current  = T_new;
  }

  template <int dim>
  void TemperatureSolver<dim>::shift_up_one_cell()
  {
    if (!shift)
      shift = std::make_unique<CellShift<dim>>(dof_T, mesh.cell_size());
    shift_levels_up(*shift, {&T_current, &T_previous}, parameters.initial.fields.temperature, 1,
                    "initial conditions/temperature", constraints_T, T_owned);
    T_new = T_current;
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector TemperatureSolver<dim>::wall_residual() const
  {
    // the discrete form of int_wall (1/Pe) dT/dn phi_i (n outward)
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
    return residual;
  }

  template <int dim>
  std::array<double, max_sides> TemperatureSolver<dim>::wall_nusselt_numbers() const
  {
    return wall_nusselt_numbers(wall_residual());
  }

  template <int dim>
  std::array<double, max_sides> TemperatureSolver<dim>::wall_nusselt_numbers(const TrilinosWrappers::MPI::Vector &residual) const
  {
    std::array<double, max_sides> nusselt{};
    for (unsigned int s = 0; s < sides_of(dim); ++s)
      {
        double flux = 0;
        for (const auto &[i, weight] : wall_dofs[s])
          flux += weight * residual[i];
        nusselt[s] = Utilities::MPI::sum(flux, mesh.communicator()) * parameters.physics.peclet /
                     mesh.side_measure(s);
      }
    return nusselt;
  }

  template <int dim>
  std::vector<std::pair<double, double>> TemperatureSolver<dim>::local_wall_nusselt(const unsigned int side) const
  {
    auto residual = wall_residual();
    residual *= parameters.physics.peclet;
    return local_wall_values(dof_T, mesh, wall_dofs, side, residual);
  }

  template class TemperatureSolver<2>;
  template class TemperatureSolver<3>;
} // namespace dlmfd
