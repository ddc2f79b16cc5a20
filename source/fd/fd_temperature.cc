#include <dlmfd/core/expression.h>
#include <dlmfd/fd/fd_temperature.h>
#include <dlmfd/fd/stencils.h>
#include <dlmfd/mesh/constraint_tools.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools.h>

namespace dlmfd::fd
{
  namespace
  {
    LineLayout::End end_of(const SideCondition &side)
    {
      return side.temperature == SideCondition::Temperature::dirichlet ? LineLayout::End::fixed :
                                                                         LineLayout::End::reflect;
    }
  } // namespace

  FiniteDifferenceTemperature::FiniteDifferenceTemperature(const FluidMesh<2> &mesh, const Parameters &parameters)
    : mesh(mesh)
    , parameters(parameters)
    , fe(1)
    , dof_T(mesh.triangulation())
  {}

  void FiniteDifferenceTemperature::setup()
  {
    dof_T.distribute_dofs(fe);
    make_temperature_constraints(dof_T, mesh, parameters.boundary, constraints_T);
    constraints_T_hom.copy_from(homogeneous_copy(constraints_T));
    const MPI_Comm comm = mesh.communicator();
    inverse_lumped_mass = dlmfd::inverse_lumped_mass(dof_T, constraints_T, mesh.cell_size(), comm);
    wall_dofs           = wall_flux_dofs(dof_T, mesh, parameters.boundary);

    temperature_grid     = std::make_unique<StructuredGrid>(mesh, dof_T, nullptr);
    const auto &sides    = parameters.boundary.sides;
    const auto &g        = *temperature_grid;
    temperature_layout.x = {g.nx() + 1, mesh.periodic_in_x(), end_of(sides[0]), end_of(sides[1])};
    temperature_layout.y = {g.ny() + 1, false, end_of(sides[2]), end_of(sides[3])};
    diffusion = std::make_unique<AdiDiffusion>(g, temperature_layout, 1. / parameters.physics.peclet,
                                               parameters.time.time_step);
    nodal_area.assign(g.n_nodes(), g.h() * g.h());
    for (unsigned int j = 0; j <= g.ny(); ++j)
      for (unsigned int i = 0; i <= g.nx(); ++i)
        {
          double &m = nodal_area[g.node(i, j)];
          if (!g.periodic() && (i == 0 || i == g.nx()))
            m *= 0.5;
          if (j == 0 || j == g.ny())
            m *= 0.5;
        }
    heat_source = make_function<2>(parameters.sources.heat_source, 1, "sources/heat source");

    const IndexSet owned = dof_T.locally_owned_dofs();
    IndexSet       relevant;
    DoFTools::extract_locally_relevant_dofs(dof_T, relevant);
    for (auto *v : {&T_current, &T_previous, &T_new})
      v->reinit(owned, relevant, comm);
    T_owned.reinit(owned, comm);
    flux_force.reinit(owned, comm);
  }

  void FiniteDifferenceTemperature::set_initial_conditions(const Function<2> &temperature)
  {
    VectorTools::interpolate(dof_T, temperature, T_owned);
    constraints_T.distribute(T_owned);
    T_current  = T_owned;
    T_previous = T_owned;
    T_new      = T_owned;
  }

  void FiniteDifferenceTemperature::solve_step(const FieldLevels<2> &velocity, const double time,
                                               const TrilinosWrappers::MPI::Vector *multiplier_force)
  {
    assemble_step(velocity, time);
    solve_assembled(multiplier_force, time);
  }

  void FiniteDifferenceTemperature::assemble_step(const FieldLevels<2> &velocity, const double time)
  {
    const StructuredGrid &g  = *temperature_grid;
    const double          dt = parameters.time.time_step;
    if (velocity_dofs != velocity.dof_handler)
      {
        velocity_grid = std::make_unique<StructuredGrid>(mesh, *velocity.dof_handler, nullptr);
        velocity_dofs = velocity.dof_handler;
      }
    g.gather(T_current, 0, T);
    g.gather(T_previous, 0, T_old);
    velocity_grid->gather(*velocity.current, 0, ux);
    velocity_grid->gather(*velocity.current, 1, uy);
    velocity_grid->gather(*velocity.previous, 0, ux_old);
    velocity_grid->gather(*velocity.previous, 1, uy_old);
    if (parameters.fe.temperature_convection == FiniteElementParameters::Convection::conservative)
      {
        conservative_convection(g, temperature_layout, ux, uy, T, conv);
        conservative_convection(g, temperature_layout, ux_old, uy_old, T_old, conv_old);
      }
    else
      {
        convection(g, temperature_layout, ux, uy, T, conv);
        convection(g, temperature_layout, ux_old, uy_old, T_old, conv_old);
      }
    // F of (60): Adams-Bashforth convection and the heat source at t^{n+1/2}
    heat_source->set_time(time - 0.5 * dt);
    forcing.resize(g.n_nodes());
    for (unsigned int j = 0; j <= g.ny(); ++j)
      for (unsigned int i = 0; i <= g.nx(); ++i)
        {
          const unsigned int k = g.node(i, j);
          forcing[k]           = 1.5 * conv[k] - 0.5 * conv_old[k] + heat_source->value(Point<2>(i * g.h(), j * g.h()));
        }
    flux_force = 0.;
  }

  void FiniteDifferenceTemperature::solve_assembled(const TrilinosWrappers::MPI::Vector *force, double)
  {
    const StructuredGrid &g = *temperature_grid;
    work                    = forcing;
    if (force)
      {
        // (58): the multiplier term M_L^-1 int lambda_T Y, 1/h^2 at the free nodes
        T_owned = *force;
        T_owned.scale(inverse_lumped_mass);
        g.gather(T_owned, 0, spread_force);
        for (unsigned int k = 0; k < g.n_nodes(); ++k)
          work[k] += spread_force[k];
        flux_force += *force;
      }
    diffusion->step(T, work, response);
    g.scatter(response, 0, T_owned);
    constraints_T.distribute(T_owned);
    T_new = T_owned;
  }

  unsigned int FiniteDifferenceTemperature::solve_homogeneous(const TrilinosWrappers::MPI::Vector &f,
                                                              TrilinosWrappers::MPI::Vector &x, double, double) const
  {
    // the ADI step of a zero field with zero wall values, forced by M_L^-1 f
    const StructuredGrid &g = *temperature_grid;
    T_owned                 = f;
    T_owned.scale(inverse_lumped_mass);
    g.gather(T_owned, 0, homogeneous_force);
    zero.assign(g.n_nodes(), 0.);
    diffusion->step(zero, homogeneous_force, homogeneous_response);
    g.scatter(homogeneous_response, 0, x);
    constraints_T_hom.distribute(x);
    return 0;
  }

  void FiniteDifferenceTemperature::add_to_flux_balance(const TrilinosWrappers::MPI::Vector &force)
  {
    flux_force += force;
  }

  FluidField<2> FiniteDifferenceTemperature::multiplier_field()
  {
    return {&dof_T, &constraints_T, &constraints_T_hom, &inverse_lumped_mass, &T_new};
  }

  TrilinosWrappers::MPI::Vector FiniteDifferenceTemperature::make_force_vector() const
  {
    return TrilinosWrappers::MPI::Vector(dof_T.locally_owned_dofs(), mesh.communicator());
  }

  void FiniteDifferenceTemperature::advance()
  {
    T_previous = T_current;
    T_current  = T_new;
  }

  void FiniteDifferenceTemperature::shift_up_one_cell()
  {
    if (!shift)
      shift = std::make_unique<CellShift<2>>(dof_T, mesh.cell_size());
    shift_levels_up(*shift, {&T_current, &T_previous}, parameters.initial.fields.temperature, 1,
                    "initial conditions/temperature", constraints_T, T_owned);
    T_new = T_current;
  }

  double FiniteDifferenceTemperature::integral() const
  {
    return field_integral(dof_T, T_current);
  }

  TrilinosWrappers::MPI::Vector FiniteDifferenceTemperature::wall_residual() const
  {
    // after advance(): T_current is T^{n+1}, the arrays T and forcing are of step n
    const StructuredGrid &g     = *temperature_grid;
    const double          dt    = parameters.time.time_step;
    const double          kappa = 1. / parameters.physics.peclet;
    std::vector<double>   T_new_values, lap_new, lap_old;
    g.gather(T_current, 0, T_new_values);
    laplacian(g, temperature_layout, T_new_values, lap_new);
    laplacian(g, temperature_layout, T, lap_old);
    TrilinosWrappers::MPI::Vector residual(dof_T.locally_owned_dofs(), mesh.communicator());
    std::vector<double>           r(g.n_nodes());
    for (unsigned int k = 0; k < g.n_nodes(); ++k)
      r[k] = nodal_area[k] * ((T_new_values[k] - T[k]) / dt - 0.5 * kappa * (lap_new[k] + lap_old[k]) - forcing[k]);
    // a periodic image is the same node as its master, whose residual counts the whole node
    if (g.periodic())
      for (unsigned int j = 0; j <= g.ny(); ++j)
        r[g.node(g.nx(), j)] = 0.;
    g.scatter(r, 0, residual);
    residual -= flux_force;
    return residual;
  }

  std::array<double, max_sides> FiniteDifferenceTemperature::wall_nusselt_numbers() const
  {
    if (T.empty())
      return {};
    return wall_nusselt_numbers(wall_residual());
  }

  std::array<double, max_sides> FiniteDifferenceTemperature::wall_nusselt_numbers(const TrilinosWrappers::MPI::Vector &residual) const
  {
    std::array<double, max_sides> nusselt{}; // the four sides of the 2D box
    for (unsigned int s = 0; s < n_sides; ++s)
      {
        double flux = 0;
        for (const auto &[i, weight] : wall_dofs[s])
          flux += weight * residual[i];
        nusselt[s] = flux * parameters.physics.peclet / mesh.side_length(s);
      }
    return nusselt;
  }

  std::vector<std::pair<double, double>> FiniteDifferenceTemperature::local_wall_nusselt(const unsigned int side) const
  {
    if (T.empty())
      return {};
    auto residual = wall_residual();
    residual *= parameters.physics.peclet;
    return local_wall_values(dof_T, mesh, wall_dofs, side, residual);
  }
} // namespace dlmfd::fd
