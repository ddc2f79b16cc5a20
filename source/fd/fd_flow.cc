#include <dlmfd/core/expression.h>
#include <dlmfd/fd/fd_flow.h>
#include <dlmfd/fd/stencils.h>
#include <dlmfd/mesh/constraint_tools.h>
#include <dlmfd/mesh/field_layout.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>

namespace dlmfd::fd
{
  FiniteDifferenceFlow::FiniteDifferenceFlow(const FluidMesh<2> &mesh, const Parameters &parameters)
    : mesh(mesh)
    , parameters(parameters)
    , fe_u(FE_Q<2>(1), 2)
    , fe_p(0)
    , dof_u(mesh.triangulation())
    , dof_p(mesh.triangulation())
  {}

  void FiniteDifferenceFlow::setup()
  {
    dof_u.distribute_dofs(fe_u);
    dof_p.distribute_dofs(fe_p);
    make_velocity_constraints(dof_u, mesh, parameters.boundary, constraints_u);
    constraints_u_hom.copy_from(homogeneous_copy(constraints_u));
    const MPI_Comm comm = mesh.communicator();
    inverse_lumped_mass = dlmfd::inverse_lumped_mass(dof_u, constraints_u, mesh.cell_size(), comm);

    velocity_grid = std::make_unique<StructuredGrid>(mesh, dof_u, &dof_p);
    // the velocity has walls (Dirichlet) on every side that is not periodic
    velocity_layout.x = {velocity_grid->nx() + 1, mesh.periodic_in_x(), LineLayout::End::fixed, LineLayout::End::fixed};
    velocity_layout.y = {velocity_grid->ny() + 1, false, LineLayout::End::fixed, LineLayout::End::fixed};
    viscous = std::make_unique<AdiDiffusion>(*velocity_grid, velocity_layout, 1. / parameters.physics.reynolds,
                                             parameters.time.time_step);
    if (parameters.particles.brownian.model == BrownianParameters::Model::fluctuating_hydrodynamics)
      random_flux = std::make_unique<RandomFlux>(*velocity_grid, velocity_layout, 1. / parameters.physics.reynolds,
                                                 parameters.particles.thermal_energy(),
                                                 parameters.particles.brownian.seed);
    momentum_source = make_function<2>(parameters.sources.momentum_source, 2, "sources/momentum source");
    assemble_poisson();

    const IndexSet owned_u = dof_u.locally_owned_dofs(), owned_p = dof_p.locally_owned_dofs();
    IndexSet       relevant_u;
    DoFTools::extract_locally_relevant_dofs(dof_u, relevant_u);
    for (auto *v : {&u_current, &u_previous, &u_new})
      v->reinit(owned_u, relevant_u, comm);
    u_owned.reinit(owned_u, comm);
    p_current.reinit(owned_p, comm);
    p_new.reinit(owned_p, comm);
  }

  void FiniteDifferenceFlow::assemble_poisson()
  {
    // (55) as div_h grad_h on the cells: L_KK' = -sum over the free nodes n
    // shared by K and K' of (t_x(n,K) t_x(n,K') + t_y(n,K) t_y(n,K')) / 4h^2,
    // t(n,K) = +-1 the side of K that n is on (the stencils of stencils.h)
    const StructuredGrid &g = *velocity_grid;
    const unsigned int    nx = g.nx(), ny = g.ny();
    struct Touch
    {
      unsigned int cell;
      double       tx, ty;
    };
    std::vector<std::vector<Touch>> at_node(g.n_nodes());
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int i = 0; i < nx; ++i)
        for (unsigned int v = 0; v < 4; ++v)
          {
            const unsigned int di = v % 2, dj = v / 2;
            unsigned int       ni = i + di;
            const unsigned int nj = j + dj;
            if (g.periodic() && ni == nx)
              ni = 0;
            if (!velocity_layout.is_free(ni, nj))
              continue;
            at_node[g.node(ni, nj)].push_back({g.cell(i, j), di ? 1. : -1., dj ? 1. : -1.});
          }
    DynamicSparsityPattern dsp(g.n_cells());
    for (const auto &touches : at_node)
      for (const auto &a : touches)
        for (const auto &b : touches)
          dsp.add(a.cell, b.cell);
    for (unsigned int c = 0; c < g.n_cells(); ++c)
      dsp.add(c, c);
    poisson_pattern.copy_from(dsp);
    poisson_unpinned.reinit(poisson_pattern);
    const double scale = 1. / (4. * g.h() * g.h());
    for (const auto &touches : at_node)
      for (const auto &a : touches)
        for (const auto &b : touches)
          poisson_unpinned.add(a.cell, b.cell, -(a.tx * b.tx + a.ty * b.ty) * scale);

    // null vectors: the constant, and the checkerboard where grad_h kills it
    null_space.clear();
    std::vector<double> constant(g.n_cells(), 1.), checkerboard(g.n_cells());
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int i = 0; i < nx; ++i)
        checkerboard[g.cell(i, j)] = (i + j) % 2 == 0 ? 1. : -1.;
    std::vector<double> cx, cy;
    cell_gradient(g, velocity_layout, checkerboard, cx, cy);
    double max_gradient = 0.;
    for (unsigned int k = 0; k < g.n_nodes(); ++k)
      max_gradient = std::max({max_gradient, std::abs(cx[k]), std::abs(cy[k])});
    null_space.push_back(constant);
    if (max_gradient < 1e-10 / g.h())
      null_space.push_back(checkerboard);
    for (auto &z : null_space)
      {
        double norm = 0.;
        for (const double v : z)
          norm += v * v;
        for (double &v : z)
          v /= std::sqrt(norm);
      }

    // L = -(L_x (x) N_y + N_x (x) L_y) / h^2 with the 1D cell factors of
    // the free velocity nodes (every free node weighs 1 here): the fast
    // diagonalisation solves it directly, its null modes filtered
    LinePencil pencil[2];
    for (unsigned int d = 0; d < 2; ++d)
      {
        const LineLayout &layout = d == 0 ? velocity_layout.x : velocity_layout.y;
        GridLine          line;
        line.n_cells  = layout.n_nodes - 1;
        line.h        = g.h();
        line.periodic = layout.periodic;
        line.free_index.assign(layout.n_nodes, -1);
        for (unsigned int i = 0; i < layout.n_nodes; ++i)
          if (layout.is_free(i))
            line.free_index[i] = int(i - layout.first_free());
        if (line.periodic)
          line.free_index[line.n_cells] = line.free_index[0];
        pencil[d].P = line_pressure_difference(line, false);
        pencil[d].Q = line_pressure_average(line, false);
      }
    poisson_solver.initialize(pencil[0], pencil[1], -1. / (g.h() * g.h()));
    check_poisson_solver();
  }

  void FiniteDifferenceFlow::check_poisson_solver() const
  {
    // the transforms must reproduce the assembled L: L L^+ b = b for b = L x
    const unsigned int n = poisson_unpinned.m();
    Vector<double>     x(n), b(n), r(n);
    for (unsigned int k = 0; k < n; ++k)
      x[k] = std::sin(1.3 * k + 0.2);
    poisson_unpinned.vmult(b, x);
    std::vector<double> y(b.begin(), b.end());
    poisson_solver.solve(y);
    Vector<double> yv(y.begin(), y.end());
    poisson_unpinned.vmult(r, yv);
    r -= b;
    AssertThrow(r.l2_norm() <= 1e-9 * b.l2_norm(),
                ExcMessage("FD pressure: the fast diagonalisation does not invert the assembled operator "
                           "(relative residual " + std::to_string(r.l2_norm() / b.l2_norm()) + ")"));
  }

  void FiniteDifferenceFlow::remove_null_space(std::vector<double> &v) const
  {
    for (const auto &z : null_space)
      {
        double dot = 0.;
        for (unsigned int k = 0; k < v.size(); ++k)
          dot += v[k] * z[k];
        for (unsigned int k = 0; k < v.size(); ++k)
          v[k] -= dot * z[k];
      }
  }

  void FiniteDifferenceFlow::set_initial_conditions(const Function<2> &velocity, const Function<2> &pressure)
  {
    VectorTools::interpolate(dof_u, velocity, u_owned);
    constraints_u.distribute(u_owned);
    u_current  = u_owned;
    u_previous = u_owned;
    u_new      = u_owned;
    VectorTools::interpolate(dof_p, pressure, p_current);
    velocity_grid->gather_cells(p_current, p);
    remove_null_space(p);
    velocity_grid->scatter_cells(p, p_current);
    p_new = p_current;
  }

  void FiniteDifferenceFlow::nonlinear_term(const std::vector<double> &vx, const std::vector<double> &vy,
                                            const std::vector<double> &temperature, std::vector<double> &rx,
                                            std::vector<double> &ry) const
  {
    const double       c_buoy = parameters.physics.buoyancy_coefficient();
    const Tensor<1, 2> g_hat  = to_dim<2>(parameters.physics.gravity_direction) / parameters.physics.gravity_direction.norm();
    convection(*velocity_grid, velocity_layout, vx, vy, vx, rx);
    convection(*velocity_grid, velocity_layout, vx, vy, vy, ry);
    for (unsigned int k = 0; k < rx.size(); ++k)
      {
        rx[k] -= c_buoy * temperature[k] * g_hat[0];
        ry[k] -= c_buoy * temperature[k] * g_hat[1];
      }
  }

  void FiniteDifferenceFlow::solve_step(const FieldLevels<2> &temperature, const double time,
                                        const TrilinosWrappers::MPI::Vector *multiplier_force)
  {
    const StructuredGrid &g  = *velocity_grid;
    const double          dt = parameters.time.time_step;
    if (temperature_dofs != temperature.dof_handler)
      {
        temperature_grid = std::make_unique<StructuredGrid>(mesh, *temperature.dof_handler, nullptr);
        temperature_dofs = temperature.dof_handler;
      }

    g.gather(u_current, 0, ux);
    g.gather(u_current, 1, uy);
    g.gather(u_previous, 0, ux_old);
    g.gather(u_previous, 1, uy_old);
    temperature_grid->gather(*temperature.current, 0, T);
    temperature_grid->gather(*temperature.previous, 0, T_old);
    g.gather_cells(p_current, p);

    // F of (54): 1/2 (3 G^n - G^{n-1}) + f - grad p^n + lambda_P^n
    nonlinear_term(ux, uy, T, gx, gy);
    nonlinear_term(ux_old, uy_old, T_old, gx_old, gy_old);
    forcing_x.resize(g.n_nodes());
    forcing_y.resize(g.n_nodes());
    momentum_source->set_time(time - 0.5 * dt);
    for (unsigned int j = 0; j <= g.ny(); ++j)
      for (unsigned int i = 0; i <= g.nx(); ++i)
        {
          const unsigned int k = g.node(i, j);
          const Point<2>     x(i * g.h(), j * g.h());
          forcing_x[k] = 1.5 * gx[k] - 0.5 * gx_old[k] + momentum_source->value(x, 0);
          forcing_y[k] = 1.5 * gy[k] - 0.5 * gy_old[k] + momentum_source->value(x, 1);
        }
    cell_gradient(g, velocity_layout, p, gx, gy);
    for (unsigned int k = 0; k < g.n_nodes(); ++k)
      {
        forcing_x[k] -= gx[k];
        forcing_y[k] -= gy[k];
      }
    if (multiplier_force)
      {
        // (58): lambda_P^n = M_L^-1 int_P lambda^n . v, 1/h^2 at the free nodes
        u_owned = *multiplier_force;
        u_owned.scale(inverse_lumped_mass);
        g.gather(u_owned, 0, lambda_x);
        g.gather(u_owned, 1, lambda_y);
        for (unsigned int k = 0; k < g.n_nodes(); ++k)
          {
            forcing_x[k] += lambda_x[k];
            forcing_y[k] += lambda_y[k];
          }
      }

    if (random_flux) // the step ending at time = step dt, as the FE path's random stress
      random_flux->add(static_cast<std::uint64_t>(std::llround(time / dt)), dt, forcing_x, forcing_y);

    // (59): u# by the two ADI sweeps, per component
    viscous->step(ux, forcing_x, sharp_x);
    viscous->step(uy, forcing_y, sharp_y);

    // (55): div grad phi = div u# / dt, null vectors filtered
    cell_divergence(g, sharp_x, sharp_y, divergence);
    for (double &d : divergence)
      d /= dt;
    remove_null_space(divergence);
    phi = divergence;
    poisson_solver.solve(phi);
    remove_null_space(phi);

    // (56)-(57)
    cell_gradient(g, velocity_layout, phi, gx, gy);
    for (unsigned int k = 0; k < g.n_nodes(); ++k)
      {
        sharp_x[k] -= dt * gx[k];
        sharp_y[k] -= dt * gy[k];
      }
    g.scatter(sharp_x, 0, u_owned);
    g.scatter(sharp_y, 1, u_owned);
    constraints_u.distribute(u_owned);
    u_new = u_owned;
    for (unsigned int c = 0; c < g.n_cells(); ++c)
      p[c] += phi[c];
    g.scatter_cells(p, p_new);
  }

  FluidField<2> FiniteDifferenceFlow::multiplier_field()
  {
    return {&dof_u, &constraints_u, &constraints_u_hom, &inverse_lumped_mass, &u_new};
  }

  TrilinosWrappers::MPI::Vector FiniteDifferenceFlow::make_force_vector() const
  {
    return TrilinosWrappers::MPI::Vector(dof_u.locally_owned_dofs(), mesh.communicator());
  }

  void FiniteDifferenceFlow::advance()
  {
    u_previous = u_current;
    u_current  = u_new;
    p_current  = p_new;
  }

  void FiniteDifferenceFlow::shift_up_one_cell()
  {
    if (!velocity_shift)
      {
        velocity_shift = std::make_unique<CellShift<2>>(dof_u, mesh.cell_size());
        pressure_shift = std::make_unique<CellShift<2>>(dof_p, mesh.cell_size());
      }
    shift_levels_up(*velocity_shift, {&u_current, &u_previous}, parameters.initial.fields.velocity, 2,
                    "initial conditions/velocity", constraints_u, u_owned);
    u_new = u_current;
    IndexSet relevant_p;
    DoFTools::extract_locally_relevant_dofs(dof_p, relevant_p);
    p_ghosted.reinit(dof_p.locally_owned_dofs(), relevant_p, mesh.communicator());
    p_ghosted = p_current;
    pressure_shift->apply(p_ghosted, {});
    velocity_grid->gather_cells(p_ghosted, p);
    remove_null_space(p);
    velocity_grid->scatter_cells(p, p_current);
    p_new = p_current;
  }

  double FiniteDifferenceFlow::kinetic_energy() const
  {
    return dlmfd::kinetic_energy(dof_u, u_current);
  }

  double FiniteDifferenceFlow::max_divergence() const
  {
    std::vector<double> vx, vy, div;
    velocity_grid->gather(u_current, 0, vx);
    velocity_grid->gather(u_current, 1, vy);
    cell_divergence(*velocity_grid, vx, vy, div);
    double m = 0.;
    for (const double d : div)
      m = std::max(m, std::abs(d));
    return m;
  }
} // namespace dlmfd::fd
