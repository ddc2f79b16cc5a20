#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/core/input_error.h>

#include <cstdio>

#include <deal.II/dofs/dof_tools.h>

namespace dlmfd
{
  template <int lagdim>
  MultiplierConstraint<lagdim>::MultiplierConstraint(const std::string &name,
                                                     const LagrangianMesh<lagdim, 2> &lagrangian,
                                                     const FluidField<2> &field, const UniformCellLocator<2> &locator,
                                                     const ParticleParameters &parameters, MPI_Comm comm)
    : name(name)
    , lagrangian(lagrangian)
    , field(field)
    , C(lagrangian, *field.dof_handler, *field.constraints, locator, comm)
    , tolerance(parameters.uzawa_tolerance)
    , max_iterations(parameters.uzawa_max_iterations)
    , comm(comm)
    , lambda(lagrangian.dof_handler().n_dofs())
  {
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
    owned_scratch.reinit(field.dof_handler->locally_owned_dofs(), comm);
    solution_owned.reinit(field.dof_handler->locally_owned_dofs(), comm);
    ghosted_scratch.reinit(field.dof_handler->locally_owned_dofs(), relevant, comm);

    // Jacobi preconditioner of the Schur complement (per unit dt)
    TrilinosWrappers::MPI::Vector inverse_mass(field.dof_handler->locally_owned_dofs(), relevant, comm);
    inverse_mass           = *field.inverse_lumped_mass;
    inverse_schur_diagonal = C.schur_diagonal(inverse_mass);
    for (auto &d : inverse_schur_diagonal)
      d = d > 0 ? 1. / d : 0.;
  }

  template <int lagdim>
  void MultiplierConstraint<lagdim>::add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const
  {
    C.spread(lambda, f);
  }

  template <int lagdim>
  void MultiplierConstraint<lagdim>::correction(const Vector<double> &v, const double dt,
                                                TrilinosWrappers::MPI::Vector &ghosted) const
  {
    owned_scratch = 0.;
    C.spread(v, owned_scratch);
    owned_scratch.scale(*field.inverse_lumped_mass);
    owned_scratch *= dt;
    field.homogeneous_constraints->distribute(owned_scratch); // periodic copies
    ghosted = owned_scratch;
  }

  template <int lagdim>
  UzawaResult MultiplierConstraint<lagdim>::enforce(const Vector<double> &g, const double dt, const double time)
  {
    // residual of the constraint for the current field: r = g - C^T x*
    Vector<double> r(g.size()), s(g.size());
    C.sample(*field.new_solution, s);
    r = g;
    r -= s;

    // scale: the size C^T x would have if x were not constrained
    solution_owned       = *field.new_solution;
    const double x_size  = solution_owned.linfty_norm();
    const double scale   = std::max({g.l2_norm(), C.lumped_mass().l2_norm() * x_size, 1e-300});
    const double target  = tolerance * scale;

    // preconditioned CG on S dlambda = r, S = dt C^T M_L^-1 C, P = diag(S)
    Vector<double> dlambda(g.size()), z(g.size()), p(g.size()), Sp(g.size());
    auto           precondition = [&](const Vector<double> &in, Vector<double> &out) {
      for (unsigned int j = 0; j < in.size(); ++j)
        out(j) = in(j) * inverse_schur_diagonal(j) / dt;
    };
    precondition(r, z);
    p              = z;
    double       rz = r * z;
    double       rr = r * r;
    unsigned int k  = 0;
    while (std::sqrt(rr) > target)
      {
        if (k == max_iterations)
          {
            char m[256];
            std::snprintf(m, sizeof(m),
                          "Uzawa iteration for the %s multiplier did not converge in %u iterations "
                          "(residual %.3g of %.3g, target %.3g) at t = %.6g",
                          name.c_str(), k, std::sqrt(rr), scale, target, time);
            throw RunError(m);
          }
        correction(p, dt, ghosted_scratch);
        C.sample(ghosted_scratch, Sp);
        const double pSp = p * Sp;
        if (!(pSp > 0))
          throw RunError("Uzawa iteration for the " + name +
                         " multiplier broke down (the Schur complement is not positive: are "
                         "there more multiplier points than fluid nodes under a particle?)");
        const double alpha = rz / pSp;
        dlambda.add(alpha, p);
        r.add(-alpha, Sp);
        precondition(r, z);
        const double rz_new = r * z;
        p.sadd(rz_new / rz, 1., z);
        rz = rz_new;
        rr = r * r;
        ++k;
      }

    // x^{n+1} = x* + dt M_L^-1 C dlambda, lambda^{n+1} = lambda^n + dlambda
    if (k > 0)
      {
        correction(dlambda, dt, ghosted_scratch); // leaves dt M_L^-1 C dlambda in owned_scratch too
        solution_owned = *field.new_solution;
        solution_owned += owned_scratch;
        *field.new_solution = solution_owned;
        lambda += dlambda;
      }
    last_result = {k, std::sqrt(rr) / scale};
    return last_result;
  }

  template class MultiplierConstraint<1>;
  template class MultiplierConstraint<2>;
} // namespace dlmfd
