#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/coupling/solid_temperature.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_minres.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace dlmfd
{
  namespace
  {
    /// The particle parameters with the solid mesh's element size as the disk's.
    ParticleParameters solid_mesh_parameters(const ParticleParameters &p)
    {
      ParticleParameters q = p;
      q.disk_element_size  = p.solid_element_size;
      q.quadrature         = p.solid_quadrature;
      return q;
    }

    template <int dim>
    typename LagrangianMesh<dim, dim>::Geometry solid_geometry(const ParticleParameters &p)
    {
      return p.solid_element == ParticleParameters::SolidElement::polygon_q1 ? LagrangianMesh<dim, dim>::Geometry::polygon :
                                                                                LagrangianMesh<dim, dim>::Geometry::curved;
    }

    unsigned int solid_degree(const ParticleParameters &p)
    {
      return p.solid_element == ParticleParameters::SolidElement::curved_q2 ? 2 : 1;
    }
  } // namespace

  template <int dim>
  SolidTemperature<dim>::SolidTemperature(const std::vector<Particle<dim>> &particles, const Parameters &parameters,
                                     const double h, TemperatureDiscretisation<dim> &fluid_temperature,
                                     const UniformCellLocator<dim> &locator, MPI_Comm comm)
    : parameters(parameters)
    , fluid(fluid_temperature)
    , field(fluid_temperature.multiplier_field())
    , locator(locator)
    , comm(comm)
    , disk(particles, solid_mesh_parameters(parameters.particles), h, 1, solid_geometry<dim>(parameters.particles),
           solid_degree(parameters.particles))
    , dt(parameters.time.time_step)
  {
    fluid_heat_source = make_function<dim>(parameters.sources.heat_source, 1, "sources/heat source");
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
    const IndexSet &owned = field.dof_handler->locally_owned_dofs();
    for (auto *v : {&force, &owned_scratch, &T_f, &chi, &conduction_wall_heat})
      v->reinit(owned, comm);
    ghosted_scratch.reinit(owned, relevant, comm);
    fluid_mass_inverse = std::make_unique<FieldCorrection>(field, comm);
    homogeneous_exchange = std::make_unique<FieldExchange>(*field.homogeneous_constraints, owned, relevant, comm);

    const unsigned int n = disk.n_dofs();
    for (auto *v : {&T_s, &T_s_old, &T_s_new, &lambda, &b_s})
      v->reinit(n);
    // the solid starts at the initial temperature field: (65) holds at t = 0
    auto T0 = make_function<dim>(parameters.initial.fields.temperature, 1, "initial conditions/temperature");
    T0->set_time(0.);
    VectorTools::interpolate(disk.mapping(), disk.dof_handler(), *T0, T_s);
    T_s_old = T_s;
    T_s_new = T_s;
    if (parameters.particles.solid_conduction == ParticleParameters::SolidConduction::fluid_gradient)
      {
        conduction = std::make_unique<SolidConduction>(parameters.geometry, comm);
        conduction_moment.assign(particles.size(), 0.);
        conduction_moment_new = conduction_moment;
      }

    assemble_solid_operators();
    move(particles);

    if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled_primal && !conduction &&
        parameters.particles.conductivity_ratio < 1. && Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << "dlmfd: warning: solid conduction = solid mesh with k_r = " << parameters.particles.conductivity_ratio
                << " < 1 can make the coupled scheme's operator indefinite (doc/verification.md section 9); "
                   "solid conduction = fluid gradient keeps it definite"
                << std::endl;
    if (conduction && parameters.particles.conductivity_ratio > 1. && Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << "dlmfd: warning: solid conduction = fluid gradient with k_r = " << parameters.particles.conductivity_ratio
                << " > 1 overestimates the particle's conduction (the fluid's Q1 field cannot bend inside the cells "
                   "the particle cuts: doc/verification.md section 9); solid conduction = solid mesh is the "
                   "more accurate there"
                << std::endl;
    if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::simple)
      {
        // the heat-capacity part of the explicit coupling, in the limit of
        // small dt / (Pe h^2) where the fluid's diffusion does not damp it
        // (the paper: (1.8, 5, 1) unstable at any time step): above 1 the run
        // cannot work. The conduction part is not checked: with the fluid's
        // diffusion left out the same estimate is far too pessimistic (it
        // gives 792 for k_r = 0.1 at dt = 1, theta = 1, a run that is stable);
        // a run it destabilises stops at the NaN check.
        amplification = estimate_amplification();
        if (amplification > 1. + 1e-6)
          {
            char m[400];
            std::snprintf(m, sizeof(m),
                          "solid temperature scheme = simple is unstable here: its explicit multiplier "
                          "amplifies the excess heat capacity rho_r c_pr - 1 = %g by %.4g > 1 per step, at "
                          "any time step; use the coupled scheme",
                          parameters.particles.excess_heat_capacity(), amplification);
            throw RunError(m);
          }
      }
  }

  template <int dim>
  void SolidTemperature<dim>::assemble_solid_operators()
  {
    const auto        &pp = parameters.particles;
    const auto        &dh = disk.dof_handler();
    const unsigned int n  = dh.n_dofs();
    DynamicSparsityPattern dsp(n);
    DoFTools::make_sparsity_pattern(dh, dsp);
    pattern.copy_from(dsp);
    mass.reinit(pattern);
    stiffness.reinit(pattern);
    solid_system.reinit(pattern);
    coupling_mass.reinit(pattern);

    // M_s and A_s: consistent on the disk mesh (independent of where the particle is)
    const QGauss<dim>      quadrature(disk.gauss_points());
    FEValues<dim, dim>       values(disk.mapping(), disk.fe(), quadrature, update_values | update_gradients | update_JxW_values);
    const unsigned int   k = disk.fe().n_dofs_per_cell();
    FullMatrix<double>   local_mass(k, k), local_stiffness(k, k);
    std::vector<types::global_dof_index> dofs(k);
    area.assign(disk.n_particles(), 0.);
    for (const auto &cell : dh.active_cell_iterators())
      {
        values.reinit(cell);
        local_mass      = 0.;
        local_stiffness = 0.;
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            area[cell->material_id()] += values.JxW(q);
            for (unsigned int i = 0; i < k; ++i)
              for (unsigned int j = 0; j < k; ++j)
                {
                  local_mass(i, j) += values.shape_value(i, q) * values.shape_value(j, q) * values.JxW(q);
                  local_stiffness(i, j) += values.shape_grad(i, q) * values.shape_grad(j, q) * values.JxW(q);
                }
          }
        cell->get_dof_indices(dofs);
        mass.add(dofs, local_mass);
        stiffness.add(dofs, local_stiffness);
      }
    // S_s of (64); its conduction part in the fluid equation with `solid conduction = fluid gradient`
    solid_system.copy_from(mass);
    solid_system *= pp.excess_heat_capacity() / dt;
    if (!conduction)
      solid_system.add(parameters.fe.temperature_theta * pp.excess_conductivity() / parameters.physics.peclet, stiffness);

    // D_jk = sum_q w_q psi_j psi_k with the coupling rule: diagonal for the
    // trapezoidal rule (one shape per point), a mass matrix for Gauss
    const auto &points        = disk.points();
    coupling_mass_is_diagonal = true;
    for (unsigned int q = 0; q < points.size(); ++q)
      {
        const unsigned int first = points.first_shape[q], last = points.first_shape[q + 1];
        coupling_mass_is_diagonal = coupling_mass_is_diagonal && last - first == 1;
        for (unsigned int a = first; a < last; ++a)
          for (unsigned int b = first; b < last; ++b)
            coupling_mass.add(points.shapes[a].dof, points.shapes[b].dof,
                              points.weight[q] * points.shapes[a].value * points.shapes[b].value);
      }
    coupling_mass_diagonal.reinit(n);
    for (unsigned int j = 0; j < n; ++j)
      coupling_mass_diagonal(j) = coupling_mass.diag_element(j);
    if (!coupling_mass_is_diagonal)
      coupling_mass_solver.initialize(coupling_mass);

    if (pp.solid_scheme != ParticleParameters::SolidTemperatureScheme::coupled)
      return;
    solid_solver.initialize(solid_system); // once: S_s moves with the particle unchanged
    if (pp.solid_preconditioner == ParticleParameters::SolidMultiplierPreconditioner::particle)
      {
        // S_N and S_N + S_s for P^-1 = D^-1 S_s (S_N + S_s)^-1 S_N D^-1
        fluid_on_disk.reinit(pattern);
        fluid_on_disk.copy_from(mass);
        fluid_on_disk *= 1. / dt;
        fluid_on_disk.add(parameters.fe.temperature_theta / parameters.physics.peclet, stiffness);
        SparseMatrix<double> particle_system(pattern);
        particle_system.copy_from(fluid_on_disk);
        particle_system.add(1., solid_system);
        particle_solver.initialize(particle_system);
      }
    else
      {
        // diag(D S_s^-1 D), the solid part of the Schur complement's diagonal
        solid_schur_diagonal.reinit(n);
        Vector<double> column(n), response(n);
        for (unsigned int j = 0; j < n; ++j)
          {
            column = 0.;
            for (auto e = coupling_mass.begin(j); e != coupling_mass.end(j); ++e)
              column(e->column()) = e->value(); // D symmetric: row j is column j
            solid_solver.vmult(response, column);
            solid_schur_diagonal(j) = column * response;
          }
      }
  }

  template <int dim>
  void SolidTemperature<dim>::move(const std::vector<Particle<dim>> &particles)
  {
    disk.move(particles);
    C = std::make_unique<CouplingOperator<dim>>(disk, *field.dof_handler, *field.constraints, locator, comm);
    if constexpr (dim == 2) // (solid conduction = fluid gradient is 2D: Parameters::check)
      if (conduction)
        conduction->locate(particles, *field.dof_handler, *field.constraints, locator);
    if (parameters.particles.solid_scheme != ParticleParameters::SolidTemperatureScheme::coupled ||
        parameters.particles.solid_preconditioner != ParticleParameters::SolidMultiplierPreconditioner::jacobi)
      return;
    // Jacobi for the Schur complement C^T S_f^-1 C + D S_s^-1 D: the fluid
    // part with S_f ~ M_L/dt, the solid part exact (it does not move)
    ghosted_scratch        = *field.inverse_lumped_mass;
    inverse_schur_diagonal = C->schur_diagonal(ghosted_scratch);
    inverse_schur_diagonal *= dt;
    inverse_schur_diagonal += solid_schur_diagonal;
    for (auto &d : inverse_schur_diagonal)
      d = d > 0 ? 1. / d : 0.;
  }

  template <int dim>
  void SolidTemperature<dim>::assemble_solid_rhs(const double time)
  {
    const auto &pp = parameters.particles;
    // ((rho_r c_pr - 1) M_s/dt - (1 - theta)(k_r - 1)/Pe A_s) T_s^n (the
    // conduction part in the fluid equation with `solid conduction = fluid gradient`)
    Vector<double> scratch(T_s.size());
    mass.vmult(b_s, T_s);
    b_s *= pp.excess_heat_capacity() / dt;
    if (!conduction)
      {
        stiffness.vmult(scratch, T_s);
        b_s.add(-(1. - parameters.fe.temperature_theta) * pp.excess_conductivity() / parameters.physics.peclet, scratch);
      }
    // + int (Q_s - Q_f) psi at the mid-step time, as the fluid's source in (60)
    fluid_heat_source->set_time(time - 0.5 * dt);
    const QGauss<dim>    quadrature(disk.gauss_points());
    FEValues<dim, dim>     values(disk.mapping(), disk.fe(), quadrature,
                          update_values | update_quadrature_points | update_JxW_values);
    const unsigned int k = disk.fe().n_dofs_per_cell();
    std::vector<types::global_dof_index> dofs(k);
    for (const auto &cell : disk.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        cell->get_dof_indices(dofs);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            const double Q = pp.solid_heat_source - fluid_heat_source->value(values.quadrature_point(q));
            for (unsigned int i = 0; i < k; ++i)
              b_s(dofs[i]) += Q * values.shape_value(i, q) * values.JxW(q);
          }
      }
  }

  template <int dim>
  void SolidTemperature<dim>::apply_inverse_D(const Vector<double> &y, Vector<double> &x) const
  {
    if (coupling_mass_is_diagonal)
      for (unsigned int j = 0; j < y.size(); ++j)
        x(j) = y(j) / coupling_mass_diagonal(j);
    else
      coupling_mass_solver.vmult(x, y);
  }

  template <int dim>
  void SolidTemperature<dim>::step(const double time)
  {
    const Vector<double> lambda_old = lambda;
    assemble_solid_rhs(time);
    if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled)
      solve_coupled(time);
    else if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled_primal)
      solve_coupled_primal(time);
    else
      solve_simple(time);
    Vector<double> change = lambda;
    change -= lambda_old;
    const double size = lambda.l2_norm();
    lambda_change     = size > 0 ? change.l2_norm() / size : change.l2_norm();
    if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled_primal)
      {
        // The primal form's unknown is T_f: T_s and lambda_T follow from it
        // (T_s = D^-1 C^T T_f, D lambda_T = b_s - S_s T_s), and lambda_T,
        // a difference of near-equal terms, carries MINRES's stopping error
        // amplified, far above the change of T_f and T_s at a steady state
        // (doc/method.md, "Coupled scheme in primal form"). The
        // steady-state measure takes the change of T_s.
        Vector<double> solid_change = T_s_new;
        solid_change -= T_s;
        const double solid_size = T_s_new.l2_norm();
        lambda_change = solid_size > 0 ? solid_change.l2_norm() / solid_size : solid_change.l2_norm();
      }
    if (parameters.particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::simple)
      check_simple_scheme_oscillation(change, time);
  }

  template <int dim>
  void SolidTemperature<dim>::check_simple_scheme_oscillation(const Vector<double> &change, const double time)
  {
    // The start-up estimate covers the excess heat capacity only; the
    // explicit multiplier also carries the excess conduction (k_r - 1)/Pe A_s,
    // whose part grows with dt/h_s^2 and is not estimated (without the
    // fluid's diffusion that estimate is far too pessimistic). Measured: the
    // Gauss rule at h = a/16 with dt = 0.005 on the catalyst case, whose
    // lambda_T turns by about 144 degrees per step and grows 2-fold in 10
    // steps from t = 0.2 until T_f is NaN at t = 1.175. lambda_T is the same
    // on every rank, so is this decision.
    if (!multiplier_oscillation.add(change, lambda.l2_norm()))
      return;
    char m[400];
    std::snprintf(m, sizeof(m),
                  "solid temperature scheme = simple is unstable at this time step: its multiplier lambda_T "
                  "has oscillated from step to step for %u steps and the oscillation grew %.3g-fold (t = %.6g); "
                  "reduce the time step or use the coupled scheme",
                  multiplier_oscillation.detected_steps(), multiplier_oscillation.growth_factor(), time);
    throw RunError(m);
  }

  template <int dim>
  void SolidTemperature<dim>::apply_schur(const Vector<double> &p, Vector<double> &Sp, const double time) const
  {
    // S p = C^T S_f^-1 C p + D S_s^-1 D p
    const unsigned int n = p.size();
    Vector<double>     scratch(n), response(n);
    {
      const ProfileScope scope("solid temperature: spread C p");
      force = 0.;
      C->spread(p, force);
      chi = 0.;
    }
    {
      const ProfileScope scope("solid temperature: fluid response S_f^-1 C p");
      fluid.solve_homogeneous(force, chi, inner_tolerance(), time);
    }
    const ProfileScope scope("solid temperature: sample C^T, solid response");
    ghosted_scratch = chi;
    C->sample(ghosted_scratch, Sp);
    coupling_mass.vmult(scratch, p);
    solid_solver.vmult(response, scratch);
    coupling_mass.vmult_add(Sp, response);
  }

  template <int dim>
  void SolidTemperature<dim>::apply_preconditioner(const Vector<double> &v, Vector<double> &z) const
  {
    if (parameters.particles.solid_preconditioner == ParticleParameters::SolidMultiplierPreconditioner::jacobi)
      {
        z = v;
        z.scale(inverse_schur_diagonal);
        return;
      }
    // z = D^-1 S_s (S_N + S_s)^-1 S_N D^-1 v
    Vector<double> x(v.size()), y(v.size());
    apply_inverse_D(v, x);
    fluid_on_disk.vmult(y, x);
    particle_solver.vmult(x, y);
    solid_system.vmult(y, x);
    apply_inverse_D(y, z);
  }

  template <int dim>
  double SolidTemperature<dim>::inner_tolerance() const
  {
    // the fluid solves inside the Uzawa iteration, well below its tolerance
    return std::min(parameters.solvers.temperature_tolerance, 1e-2 * parameters.particles.uzawa_tolerance);
  }

  template <int dim>
  void SolidTemperature<dim>::solve_coupled(const double time)
  {
    const auto        &pp = parameters.particles;
    const unsigned int n  = disk.n_dofs();
    Vector<double>     r(n), s(n), scratch(n);

    // the first guess lambda^n: T_f = S_f^-1 (b_f + C lambda), T_s = S_s^-1 (b_s - D lambda)
    force = 0.;
    C->spread(lambda, force);
    fluid.solve_assembled(&force, time);
    T_f = *field.new_solution;
    coupling_mass.vmult(scratch, lambda);
    scratch.sadd(-1., 1., b_s);
    solid_solver.vmult(T_s_new, scratch);

    // (65) for the correction dlambda: S dlambda = r = D T_s - C^T T_f
    coupling_mass.vmult(r, T_s_new);
    C->sample(*field.new_solution, s);
    r -= s;
    const double size   = std::max(T_f.linfty_norm(), T_s_new.linfty_norm());
    const double scale  = std::max(C->lumped_mass().l2_norm() * size, 1e-300);
    const double target = pp.uzawa_tolerance * scale;

    const auto schur  = multiplier_operator(n, [&](Vector<double> &Sp, const Vector<double> &p) {
      apply_schur(p, Sp, time);
    });
    const auto preconditioner = multiplier_operator(n, [&](Vector<double> &z, const Vector<double> &v) {
      apply_preconditioner(v, z);
    });
    Vector<double>     dlambda(n);
    const unsigned int iterations =
      uzawa_cg(schur, preconditioner, dlambda, r, target, pp.uzawa_max_iterations, [&](const unsigned int k, const double res) {
        char m[256];
        std::snprintf(m, sizeof(m),
                      "Uzawa iteration of the coupled solid temperature (63)-(65) did not converge in %u "
                      "iterations (residual %.3g, target %.3g) at t = %.6g",
                      k, res, target, time);
        return std::string(m);
      });

    // lambda^{n+1} = lambda^n + dlambda and the responses of T_f and T_s to it
    lambda += dlambda;
    lambda_of_fluid_step = lambda;
    force = 0.;
    C->spread(dlambda, force);
    chi = 0.;
    fluid.solve_homogeneous(force, chi, inner_tolerance(), time);
    T_f += chi;
    *field.new_solution = T_f;
    fluid.add_to_flux_balance(force); // the wall fluxes see the whole multiplier force
    coupling_mass.vmult(scratch, dlambda);
    Vector<double> response(n);
    solid_solver.vmult(response, scratch);
    T_s_new -= response;

    coupling_mass.vmult(r, T_s_new);
    C->sample(*field.new_solution, s);
    r -= s;
    last_result = {iterations, r.l2_norm() / scale};
  }

  template <int dim>
  void SolidTemperature<dim>::apply_primal(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const
  {
    // y = S_f x + C D^-1 S_s D^-1 C^T x: C^T samples the field, so it needs
    // x with its periodic copies set and its ghosts
    const unsigned int n = T_s.size();
    Vector<double>     s(n), t(n), u(n);
    fluid.apply_homogeneous(x, y);
    owned_scratch = x;
    homogeneous_exchange->distribute(owned_scratch);
    homogeneous_exchange->update_ghosts(owned_scratch, ghosted_scratch);
    C->sample(ghosted_scratch, s);
    apply_inverse_D(s, t);
    solid_system.vmult(u, t);
    apply_inverse_D(u, t);
    C->spread(t, y); // condensed: zero on the constrained rows, as y
    if (conduction)
      conduction->vmult_add(ghosted_scratch,
                            parameters.fe.temperature_theta * parameters.particles.excess_conductivity() /
                              parameters.physics.peclet,
                            y);
  }

  template <int dim>
  void SolidTemperature<dim>::solve_coupled_primal(const double time)
  {
    const auto        &pp = parameters.particles;
    const unsigned int n  = disk.n_dofs();
    Vector<double>     s(n), t(n), g(n);

    // T_0 = S_f^-1 (b_f + C lambda^n): the wall values, and T_f = T_0 + delta
    // with delta homogeneous. (S_f + K) delta = C D^-1 (b_s - D lambda^n -
    // S_s D^-1 C^T T_0), K = C D^-1 S_s D^-1 C^T, since S_f T_0 already
    // carries C lambda^n.
    force = 0.;
    C->spread(lambda, force);
    fluid.solve_assembled(&force, time);
    T_f = *field.new_solution;
    C->sample(*field.new_solution, s);
    apply_inverse_D(s, T_s_new); // T_s of T_0
    coupling_mass.vmult(g, lambda);
    g.sadd(-1., 1., b_s);
    solid_system.vmult(t, T_s_new);
    g -= t; // b_s - D lambda^n - S_s T_s(T_0)
    apply_inverse_D(g, t);
    TrilinosWrappers::MPI::Vector rhs(force), delta(force);
    rhs   = 0.;
    delta = 0.;
    C->spread(t, rhs);
    const double theta = parameters.fe.temperature_theta;
    const double kappa = pp.excess_conductivity() / parameters.physics.peclet;
    if (conduction)
      {
        // the deficit's part that S_f T_0 does not carry: -kappa G (theta T_0 + (1 - theta) T_f^n)
        conduction->vmult_add(*field.new_solution, -theta * kappa, rhs);
        conduction->vmult_add(fluid.temperature(), -(1. - theta) * kappa, rhs);
      }
    // MINRES (the operator is positive definite for k_r >= 1, and may not
    // be for k_r < 1 where the solid mesh resolves modes the fluid mesh does
    // not) measures the residual in the norm of its preconditioner, |r|_{S_f^-1}.
    // The target: relative to the whole system's right-hand side in that
    // norm, |S_f T_0|_{S_f^-1} = (T_0^T S_f T_0)^1/2 on the free DoFs (rhs
    // itself vanishes at a steady state, and a target relative to it alone
    // would chase round-off), or a reduction of the initial residual by the
    // same factor where the field is still zero (a heat source switched on).
    TrilinosWrappers::MPI::Vector scale_vector(force);
    owned_scratch = T_f;
    field.homogeneous_constraints->set_zero(owned_scratch);
    fluid.apply_homogeneous(owned_scratch, scale_vector);
    const double scale  = std::sqrt(std::max(owned_scratch * scale_vector, 0.));
    const double target = pp.uzawa_tolerance * scale;

    struct Operator
    {
      const SolidTemperature *self;
      void vmult(TrilinosWrappers::MPI::Vector &y, const TrilinosWrappers::MPI::Vector &x) const { self->apply_primal(x, y); }
    } primal{this};
    struct FluidInverse
    {
      const SolidTemperature *self;
      double                  time;
      void vmult(TrilinosWrappers::MPI::Vector &z, const TrilinosWrappers::MPI::Vector &r) const
      {
        // S_f^-1 r with homogeneous walls; the periodic copies of z back to
        // zero, so that z stays in the condensed space of the MINRES vectors
        z = 0.;
        self->fluid.solve_homogeneous(r, z, self->inner_tolerance(), time);
        self->field.homogeneous_constraints->set_zero(z);
      }
    } preconditioner{this, time};
    ReductionControl control(pp.uzawa_max_iterations, target, pp.uzawa_tolerance, false, false);
    SolverMinRes<TrilinosWrappers::MPI::Vector> minres(control);
    try
      {
        minres.solve(primal, delta, rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        char m[320];
        std::snprintf(m, sizeof(m),
                      "MINRES of the coupled primal solid temperature did not converge in %u iterations "
                      "(residual %.3g, target %.3g) at t = %.6g",
                      e.last_step, e.last_residual, target, time);
        throw RunError(m);
      }

    // T_f = T_0 + delta, T_s = D^-1 C^T T_f (65), D lambda^{n+1} = b_s - S_s T_s (64)
    owned_scratch = delta;
    homogeneous_exchange->distribute(owned_scratch);
    T_f += owned_scratch;
    homogeneous_exchange->update_ghosts(T_f, *field.new_solution);
    C->sample(*field.new_solution, s);
    apply_inverse_D(s, T_s_new);
    solid_system.vmult(t, T_s_new);
    g = b_s;
    g -= t;
    Vector<double> dlambda(n);
    apply_inverse_D(g, dlambda);
    dlambda -= lambda;
    lambda += dlambda;
    lambda_of_fluid_step = lambda;
    // the wall fluxes see the whole multiplier force: C lambda^n went in
    // with T_0, the rest is S_f delta; and the deficit's heat, whose part
    // on the Dirichlet rows multiplier_wall_nusselt_numbers() adds
    force = 0.;
    C->spread(dlambda, force);
    if (conduction)
      {
        conduction_wall_heat = 0.;
        // -kappa G (theta T_f^{n+1} + (1 - theta) T_f^n)
        const std::pair<const TrilinosWrappers::MPI::Vector *, double> levels[] = {
          {&*field.new_solution, theta}, {&fluid.temperature(), 1. - theta}};
        for (const auto &[level, weight] : levels)
          {
            conduction->vmult_add(*level, -weight * kappa, force);
            conduction->vmult_add_on_dirichlet_rows(*level, -weight * kappa, conduction_wall_heat);
          }
        const auto integral = conduction->gradient_integrals(*field.new_solution);
        for (unsigned int p = 0; p < integral.size(); ++p)
          conduction_moment_new[p] = integral[p][1];
      }
    fluid.add_to_flux_balance(force);
    last_result = {control.last_step(), control.last_value() / std::max(scale, 1e-300)};
  }

  template <int dim>
  void SolidTemperature<dim>::solve_simple(const double time)
  {
    // (66): the fluid with the old multiplier lambda_T^n
    lambda_of_fluid_step = lambda;
    force = 0.;
    C->spread(lambda, force);
    fluid.make_mass_consistent(force);
    fluid.solve_assembled(&force, time);
    // T_s^{n+1} = T_f^{n+1} at the coupling points: D T_s = C^T T_f (65)
    const unsigned int n = disk.n_dofs();
    Vector<double>     s(n), scratch(n);
    C->sample(*field.new_solution, s);
    apply_inverse_D(s, T_s_new);
    // (67): D lambda^{n+1} = b_s - S_s T_s^{n+1}
    solid_system.vmult(scratch, T_s_new);
    scratch.sadd(-1., 1., b_s);
    apply_inverse_D(scratch, lambda);
    last_result = {0, 0.};
  }

  template <int dim>
  void SolidTemperature<dim>::advance()
  {
    T_s_old = T_s;
    T_s     = T_s_new;
    if (conduction)
      conduction_moment = conduction_moment_new;
  }

  template <int dim>
  void SolidTemperature<dim>::apply_fluid_mass_schur(const Vector<double> &w, Vector<double> &v) const
  {
    C->sample(fluid_mass_inverse->compute(*C, w, 1.), v);
  }

  template <int dim>
  double SolidTemperature<dim>::estimate_amplification() const
  {
    // The simple scheme without fluid diffusion and convection and without
    // the solid's conduction, for the DoFs of particle 0: T_f gains
    // dt M_L^-1 C lambda^n, so
    //   T_s^{n+1} = T_s^n + H lambda^n,  H = dt D^-1 C^T M_L^-1 C,
    //   lambda^{n+1} = -(rho_r c_pr - 1)/dt D^-1 M_s H lambda^n   (sources left out).
    // The map of (T_s, lambda) has the eigenvalue 1 (uniform T_s, lambda = 0)
    // and those of the lambda block, whose spectral radius is the factor.
    std::vector<unsigned int> dofs;
    for (unsigned int j = 0; j < disk.n_dofs(); ++j)
      if (disk.particle_of_dof(j) == 0)
        dofs.push_back(j);
    const unsigned int m = dofs.size(), n = disk.n_dofs();
    FullMatrix<double> H(m, m), DM(m, m);
    Vector<double>     unit(n), v(n), x(n);
    for (unsigned int c = 0; c < m; ++c)
      {
        unit          = 0.;
        unit(dofs[c]) = 1.;
        apply_fluid_mass_schur(unit, v);
        apply_inverse_D(v, x);
        for (unsigned int r = 0; r < m; ++r)
          H(r, c) = dt * x(dofs[r]);
        mass.vmult(v, unit);
        apply_inverse_D(v, x);
        for (unsigned int r = 0; r < m; ++r)
          DM(r, c) = x(dofs[r]);
      }
    FullMatrix<double> DMH(m, m);
    DM.mmult(DMH, H);
    LAPACKFullMatrix<double> G(m, m);
    const double             factor = parameters.particles.excess_heat_capacity() / dt;
    for (unsigned int r = 0; r < m; ++r)
      for (unsigned int c = 0; c < m; ++c)
        G(r, c) = -factor * DMH(r, c);
    G.compute_eigenvalues();
    double radius = 1.;
    for (unsigned int i = 0; i < m; ++i)
      radius = std::max(radius, std::abs(G.eigenvalue(i)));
    return radius;
  }

  template <int dim>
  std::vector<double>
  SolidTemperature<dim>::extrapolated_integral(const std::function<double(const Point<dim> &, unsigned int)> &f) const
  {
    std::vector<double> result(disk.n_particles(), 0.);
    const QGauss<dim>     quadrature(disk.gauss_points());
    FEValues<dim, dim>      values(disk.mapping(), disk.fe(), quadrature,
                          update_values | update_quadrature_points | update_JxW_values);
    std::vector<double> now(quadrature.size()), old(quadrature.size());
    for (const auto &cell : disk.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        values.get_function_values(T_s, now);
        values.get_function_values(T_s_old, old);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          result[cell->material_id()] +=
            f(values.quadrature_point(q), cell->material_id()) * (1.5 * now[q] - 0.5 * old[q]) * values.JxW(q);
      }
    return result;
  }

  template <int dim>
  std::vector<double> SolidTemperature<dim>::mean_temperature() const
  {
    // int_P T_s = 1^T M_s T_s
    Vector<double> integral(T_s.size());
    mass.vmult(integral, T_s);
    std::vector<double> result(disk.n_particles(), 0.);
    for (unsigned int j = 0; j < T_s.size(); ++j)
      result[disk.particle_of_dof(j)] += integral(j);
    for (unsigned int p = 0; p < result.size(); ++p)
      result[p] /= area[p];
    return result;
  }

  template <int dim>
  std::vector<double> SolidTemperature<dim>::boundary_flux_moment() const
  {
    if (conduction)
      return conduction_moment; // int_P dT_f/dy, where the conduction is evaluated
    // int_dP n_y T_s = int_P dT_s/dy (divergence theorem on the disk mesh)
    std::vector<double>         result(disk.n_particles(), 0.);
    const QGauss<dim>             quadrature(disk.gauss_points());
    FEValues<dim, dim>              values(disk.mapping(), disk.fe(), quadrature, update_gradients | update_JxW_values);
    std::vector<Tensor<1, dim>>   gradient(quadrature.size());
    for (const auto &cell : disk.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        values.get_function_gradients(T_s, gradient);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          result[cell->material_id()] += gradient[q][1] * values.JxW(q);
      }
    return result;
  }

  template <int dim>
  std::vector<double> SolidTemperature<dim>::heat_to_fluid() const
  {
    const auto    &pp = parameters.particles;
    Vector<double> change(T_s), integral(T_s.size());
    change -= T_s_old;
    mass.vmult(integral, change);
    std::vector<double> result(disk.n_particles(), 0.);
    for (unsigned int j = 0; j < T_s.size(); ++j)
      result[disk.particle_of_dof(j)] -= pp.density_ratio * pp.heat_capacity_ratio * integral(j) / dt;
    for (unsigned int p = 0; p < result.size(); ++p)
      result[p] = parameters.physics.peclet * (result[p] + pp.solid_heat_source * area[p]);
    return result;
  }

  template <int dim>
  double SolidTemperature<dim>::excess_heat_content() const
  {
    Vector<double> integral(T_s.size());
    mass.vmult(integral, T_s);
    double sum = 0.;
    for (const double x : integral)
      sum += x;
    return parameters.particles.excess_heat_capacity() * sum;
  }

  template <int dim>
  double SolidTemperature<dim>::constraint_defect(const TrilinosWrappers::MPI::Vector &T_fluid) const
  {
    const unsigned int n = T_s.size();
    Vector<double>     s(n), d(n);
    C->sample(T_fluid, s);
    coupling_mass.vmult(d, T_s);
    double defect = 0.;
    for (unsigned int j = 0; j < n; ++j)
      defect = std::max(defect, std::abs(s(j) - d(j)) / C->lumped_mass()(j));
    return defect;
  }

  template <int dim>
  void SolidTemperature<dim>::save(StateWriter &out) const
  {
    out.write("solid_temperature", T_s);
    out.write("solid_temperature_old", T_s_old);
    out.write("solid_temperature_multiplier", lambda);
    multiplier_oscillation.save(out, "solid_temperature_oscillation");
  }

  template <int dim>
  void SolidTemperature<dim>::load(StateReader &in)
  {
    in.read("solid_temperature", T_s);
    in.read("solid_temperature_old", T_s_old);
    in.read("solid_temperature_multiplier", lambda);
    multiplier_oscillation.load(in, "solid_temperature_oscillation");
    T_s_new = T_s;
  }

  template <int dim>
  std::array<double, max_sides> SolidTemperature<dim>::multiplier_wall_nusselt_numbers() const
  {
    if (lambda_of_fluid_step.size() != lambda.size())
      return {};
    owned_scratch = 0.;
    C->spread_on_dirichlet_rows(lambda_of_fluid_step, *field.constraints, owned_scratch);
    if (conduction)
      owned_scratch += conduction_wall_heat;
    return fluid.wall_nusselt_numbers(owned_scratch);
  }

  template class SolidTemperature<2>;
  template class SolidTemperature<3>;
} // namespace dlmfd
