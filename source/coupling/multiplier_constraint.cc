#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/core/input_error.h>

#include <cstdio>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/full_matrix.h>

namespace dlmfd
{
  MultiplierConstraint::MultiplierConstraint(const std::string &name, const MultiplierSupport &multiplier,
                                             const FluidField<2> &field, const UniformCellLocator<2> &locator,
                                             const ParticleParameters &parameters, MPI_Comm comm)
    : name(name)
    , multiplier_support(multiplier)
    , field(field)
    , locator(locator)
    , tolerance(parameters.uzawa_tolerance)
    , max_iterations(parameters.uzawa_max_iterations)
    , comm(comm)
    , lambda(multiplier.n_dofs())
  {
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
    owned_scratch.reinit(field.dof_handler->locally_owned_dofs(), comm);
    solution_owned.reinit(field.dof_handler->locally_owned_dofs(), comm);
    ghosted_scratch.reinit(field.dof_handler->locally_owned_dofs(), relevant, comm);
    update_geometry();
  }

  void MultiplierConstraint::update_geometry()
  {
    C = std::make_unique<CouplingOperator>(multiplier_support, *field.dof_handler, *field.constraints, locator, comm);
    // Jacobi preconditioner of the Schur complement (per unit dt)
    ghosted_scratch        = *field.inverse_lumped_mass;
    inverse_schur_diagonal = C->schur_diagonal(ghosted_scratch);
    for (auto &d : inverse_schur_diagonal)
      d = d > 0 ? 1. / d : 0.;
  }

  void MultiplierConstraint::add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const
  {
    C->spread(lambda, f);
  }

  void MultiplierConstraint::correction(const Vector<double> &v, const double dt,
                                        TrilinosWrappers::MPI::Vector &ghosted) const
  {
    owned_scratch = 0.;
    C->spread(v, owned_scratch);
    owned_scratch.scale(*field.inverse_lumped_mass);
    owned_scratch *= dt;
    field.homogeneous_constraints->distribute(owned_scratch); // periodic copies
    ghosted = owned_scratch;
  }

  void MultiplierConstraint::apply_schur(const Vector<double> &v, const double dt, Vector<double> &Av) const
  {
    correction(v, dt, ghosted_scratch);
    C->sample(ghosted_scratch, Av);
  }

  void MultiplierConstraint::fail(const unsigned int iterations, const double residual, const double scale,
                                  const double target, const double time) const
  {
    char m[256];
    std::snprintf(m, sizeof(m),
                  "Uzawa iteration for the %s multiplier did not converge in %u iterations "
                  "(residual %.3g of %.3g, target %.3g) at t = %.6g",
                  name.c_str(), iterations, residual, scale, target, time);
    throw RunError(m);
  }

  unsigned int MultiplierConstraint::solve_cg(Vector<double> &r, const double target, const double dt,
                                              const double time, Vector<double> &dlambda)
  {
    // preconditioned CG on A dlambda = r, P = diag(A), from the given
    // dlambda (r its residual)
    const unsigned int n = r.size();
    Vector<double>     z(n), p(n), Ap(n);
    auto precondition = [&](const Vector<double> &in, Vector<double> &out) {
      for (unsigned int j = 0; j < n; ++j)
        out(j) = in(j) * inverse_schur_diagonal(j) / dt;
    };
    precondition(r, z);
    p               = z;
    double       rz = r * z;
    double       rr = r * r;
    unsigned int k  = 0;
    while (std::sqrt(rr) > target)
      {
        if (k == max_iterations)
          fail(k, std::sqrt(rr), target / tolerance, target, time);
        apply_schur(p, dt, Ap);
        const double pAp = p * Ap;
        if (!(pAp > 0))
          throw RunError("Uzawa iteration for the " + name +
                         " multiplier broke down (the Schur complement is not positive: are "
                         "there more multiplier points than fluid nodes under a particle?)");
        const double alpha = rz / pAp;
        dlambda.add(alpha, p);
        r.add(-alpha, Ap);
        precondition(r, z);
        const double rz_new = r * z;
        p.sadd(rz_new / rz, 1., z);
        rz = rz_new;
        rr = r * r;
        ++k;
      }
    return k;
  }

  unsigned int MultiplierConstraint::solve_with_bodies(Vector<double> &r, const double target, const double dt,
                                                       const double time, RigidBodyModes &bodies,
                                                       Vector<double> &dlambda)
  {
    // dlambda = mu_0 - sum_k W_k mu_k with A mu_0 = r, A mu_k = R_k; then the
    // particle rows give (R^T A^-1 R + K/dt) W = R^T mu_0 - b.
    const unsigned int m = bodies.size();
    unsigned int       iterations = solve_cg(r, target, dt, time, dlambda);
    if (unit_responses.size() != m)
      unit_responses.assign(m, Vector<double>(r.size()));
    Vector<double> residual(r.size()), A_mu(r.size());
    for (unsigned int k = 0; k < m; ++k)
      {
        // warm start from the last step's response: the particle moved little
        auto &mu = unit_responses[k];
        apply_schur(mu, dt, A_mu);
        residual = bodies.modes[k];
        residual -= A_mu;
        iterations += solve_cg(residual, tolerance * bodies.modes[k].l2_norm(), dt, time, mu);
      }
    FullMatrix<double> S(m, m);
    Vector<double>     rhs(m), W(m);
    for (unsigned int k = 0; k < m; ++k)
      {
        for (unsigned int l = 0; l < m; ++l)
          S(k, l) = 0.5 * (bodies.modes[k] * unit_responses[l] + bodies.modes[l] * unit_responses[k]);
        S(k, k) += bodies.mass_over_dt(k);
        rhs(k) = bodies.modes[k] * dlambda - bodies.rhs(k);
      }
    FullMatrix<double> S_inverse(m, m);
    S_inverse.invert(S);
    S_inverse.vmult(W, rhs);
    for (unsigned int k = 0; k < m; ++k)
      dlambda.add(-W(k), unit_responses[k]);
    bodies.velocity.reinit(m);
    for (unsigned int k = 0; k < m; ++k)
      bodies.velocity(k) = -W(k);
    return iterations;
  }

  UzawaResult MultiplierConstraint::enforce(const Vector<double> &g, const double dt, const double time,
                                            RigidBodyModes *bodies)
  {
    // residual of the constraint for the current field: r = g - C^T x*
    Vector<double> r(g.size()), s(g.size());
    C->sample(*field.new_solution, s);
    r = g;
    r -= s;

    // scale: the size C^T x would have if x were not constrained
    solution_owned      = *field.new_solution;
    const double x_size = solution_owned.linfty_norm();
    double       scale  = std::max({g.l2_norm(), C->lumped_mass().l2_norm() * x_size, 1e-300});
    if (bodies)
      for (unsigned int k = 0; k < bodies->size(); ++k)
        {
          // |R_k V_k| for the velocity V_k the forcing alone would give
          const auto  &R = bodies->modes[k];
          double       RDR = 0;
          for (unsigned int j = 0; j < R.size(); ++j)
            RDR += R(j) * R(j) * inverse_schur_diagonal(j) / dt;
          const double V = std::abs(bodies->rhs(k)) / (RDR + std::abs(bodies->mass_over_dt(k)));
          scale          = std::max(scale, R.l2_norm() * V);
        }
    const double target = tolerance * scale;

    Vector<double> dlambda(g.size());
    unsigned int   k = 0;
    if (bodies && bodies->size() > 0)
      k = solve_with_bodies(r, target, dt, time, *bodies, dlambda);
    else
      k = solve_cg(r, target, dt, time, dlambda);

    // x^{n+1} = x* + dt M_L^-1 C dlambda, lambda^{n+1} = lambda^n + dlambda
    if (dlambda.linfty_norm() > 0)
      {
        correction(dlambda, dt, ghosted_scratch); // leaves dt M_L^-1 C dlambda in owned_scratch too
        solution_owned = *field.new_solution;
        solution_owned += owned_scratch;
        *field.new_solution = solution_owned;
        lambda += dlambda;
      }

    // the constraint residual actually reached
    C->sample(*field.new_solution, s);
    r = g;
    if (bodies)
      for (unsigned int m = 0; m < bodies->size(); ++m)
        r.add(bodies->velocity(m), bodies->modes[m]);
    r -= s;
    last_result = {k, r.l2_norm() / scale};
    return last_result;
  }
} // namespace dlmfd
