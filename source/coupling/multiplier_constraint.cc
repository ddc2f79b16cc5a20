#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>

#include <cstdio>

#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>

namespace dlmfd
{
  template <int dim>
  MultiplierConstraint<dim>::MultiplierConstraint(const std::string &name, const MultiplierSupport<dim> &multiplier,
                                                  const FluidField<dim> &field, const UniformCellLocator<dim> &locator,
                                                  const ParticleParameters &parameters, MPI_Comm comm)
    : name(name)
    , multiplier_support(multiplier)
    , field(field)
    , locator(locator)
    , tolerance(parameters.uzawa_tolerance)
    , max_iterations(parameters.uzawa_max_iterations)
    , comm(comm)
    , lambda(multiplier.n_dofs())
    , field_correction(field, comm)
  {
    update_geometry();
  }

  template <int dim>
  void MultiplierConstraint<dim>::update_geometry()
  {
    const ProfileScope scope(name + ": locate points, assemble and factorise A");
    {
      const ProfileScope locate(name + ": locate points, coupling entries");
      C = std::make_unique<CouplingOperator<dim>>(multiplier_support, *field.dof_handler, *field.constraints, locator, comm);
    }
    {
      const ProfileScope assemble(name + ": assemble A");
      schur_matrix.reinit(*C, multiplier_support, field.dof_handler->locally_owned_dofs(), *field.inverse_lumped_mass,
                          comm);
    }
    // a DoF in a wall's cells (a body in contact with the wall) has no constraint and no force
    for (const auto j : schur_matrix.unreachable_dofs())
      lambda(j) = 0.;
    const ProfileScope factorise(name + ": factorise A");
    schur_matrix.factorise(name);
  }

  template <int dim>
  void MultiplierConstraint<dim>::add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const
  {
    C->spread(lambda, f);
  }

  template <int dim>
  std::string MultiplierConstraint<dim>::failure_message(const unsigned int iterations, const double residual,
                                                    const double target, const double time) const
  {
    char m[256];
    std::snprintf(m, sizeof(m),
                  "Uzawa iteration for the %s multiplier did not converge in %u iterations "
                  "(residual %.3g, target %.3g) at t = %.6g",
                  name.c_str(), iterations, residual, target, time);
    return m;
  }

  template <int dim>
  unsigned int MultiplierConstraint<dim>::solve(const TrilinosWrappers::MPI::Vector &b, const double target,
                                           const double dt, const double time, TrilinosWrappers::MPI::Vector &x) const
  {
    using VectorType = TrilinosWrappers::MPI::Vector;
    const VectorType &layout = schur_matrix.layout();
    const auto        schur  = multiplier_operator(layout, [this, dt](VectorType &Av, const VectorType &v) {
      schur_matrix.vmult(Av, v);
      Av *= dt;
    });
    const auto precondition = multiplier_operator(layout, [this, dt](VectorType &z, const VectorType &r) {
      schur_matrix.solve(z, r);
      z /= dt;
    });
    return uzawa_cg(schur, precondition, x, b, target, max_iterations,
                    [&](const unsigned int k, const double residual) {
                      return failure_message(k, residual, target, time);
                    });
  }

  template <int dim>
  unsigned int MultiplierConstraint<dim>::solve_with_bodies(const double target, const double dt, const double time,
                                                       FreeParticles &bodies, TrilinosWrappers::MPI::Vector &dlambda)
  {
    using VectorType             = TrilinosWrappers::MPI::Vector;
    const RigidMotions   &R      = *bodies.motions;
    const ParticleBlocks &blocks = *bodies.blocks;
    const VectorType     &layout = schur_matrix.layout();
    const auto           &owned_list = schur_matrix.owned_list();
    const unsigned int    N      = R.n_particles();
    const unsigned int    n_modes = R.n_modes();
    const unsigned int    m      = n_modes * N;
    const auto           &particle = R.particle_of_dof();
    unsigned int          iterations = 0;

    // the particle blocks R_p^T A_pp^-1 R_p + K_p/dt of S, from A_pp^-1 R e_k
    // over all particles at once (the blocks are apart), inverted
    std::vector<FullMatrix<double>> inverse_blocks(N, FullMatrix<double>(n_modes, n_modes)),
      S_blocks(N, FullMatrix<double>(n_modes, n_modes));
    {
      const ProfileScope scope(name + ": particle blocks of S");
      const unsigned int block_size = n_modes * n_modes;
      Vector<double>     e(m), local(block_size * N);
      VectorType         Re(layout), z(layout);
      for (unsigned int k = 0; k < n_modes; ++k)
        {
          e = 0.;
          for (unsigned int p = 0; p < N; ++p)
            e(n_modes * p + k) = 1.;
          R.apply(e, Re);
          schur_matrix.mask(Re);
          blocks.apply_inverse(Re, z, dt);
          const double *z_values = z.trilinos_vector()[0];
          for (unsigned int i = 0; i < owned_list.size(); ++i)
            for (unsigned int l = 0; l < n_modes; ++l)
              local(block_size * particle[owned_list[i]] + n_modes * l + k) += R.weight(owned_list[i], l) * z_values[i];
        }
      // each particle's block comes from its owner alone
      Utilities::MPI::sum(local, comm, local);
      for (unsigned int p = 0; p < N; ++p)
        {
          for (unsigned int l = 0; l < n_modes; ++l)
            for (unsigned int k = 0; k < n_modes; ++k)
              S_blocks[p](l, k) = local(block_size * p + n_modes * l + k);
          for (unsigned int k = 0; k < n_modes; ++k)
            S_blocks[p](k, k) += bodies.mass_over_dt(n_modes * p + k);
          S_blocks[p].symmetrize();
          inverse_blocks[p].invert(S_blocks[p]);
        }
    }

    // A^-1 R x from the first guess A_rank^-1 R x (exact: A is block
    // diagonal by rank; the Uzawa CG checks the residual)
    auto solve_response = [&](const Vector<double> &x, VectorType &y, const double response_target) {
      VectorType Rx(layout);
      y.reinit(layout);
      R.apply(x, Rx);
      schur_matrix.mask(Rx);
      schur_matrix.solve(y, Rx);
      y /= dt;
      iterations += solve(Rx, response_target < 0 ? response_tolerance() * Rx.l2_norm() : response_target, dt, time, y);
    };
    // S x = R^T A^-1 R x + K/dt x
    const auto S = [&](Vector<double> &Sx, const Vector<double> &x) {
      VectorType y;
      solve_response(x, y, -1.);
      R.apply_transpose(y, Sx);
      for (unsigned int i = 0; i < m; ++i)
        Sx(i) += bodies.mass_over_dt(i) * x(i);
    };
    const auto block_jacobi = [&](Vector<double> &z, const Vector<double> &r) {
      z.reinit(m);
      for (unsigned int p = 0; p < N; ++p)
        for (unsigned int k = 0; k < n_modes; ++k)
          for (unsigned int l = 0; l < n_modes; ++l)
            z(n_modes * p + k) += inverse_blocks[p](k, l) * r(n_modes * p + l);
    };

    // S W = R^T mu_0 - b
    Vector<double> b(m), W(m);
    R.apply_transpose(dlambda, b);
    b -= bodies.rhs;
    const double outer_target = tolerance * std::max(b.l2_norm(), 1e-300);
    const ProfileScope outer_scope(name + ": CG on the particle velocities");
    bodies.outer_iterations =
      uzawa_cg(multiplier_operator(m, S), multiplier_operator(m, block_jacobi), W, b, outer_target, max_iterations,
               [&](const unsigned int k, const double residual) {
                 char message[256];
                 std::snprintf(message, sizeof(message),
                               "the particle velocities of the %s multiplier (CG on R^T A^-1 R + K/dt) did not "
                               "converge in %u iterations (residual %.3g, target %.3g) at t = %.6g",
                               name.c_str(), k, residual, outer_target, time);
                 return std::string(message);
               });

    // dlambda = mu_0 - A^-1 R W, V = -W
    VectorType y;
    solve_response(W, y, target);
    dlambda -= y;
    bodies.velocity.reinit(m);
    for (unsigned int i = 0; i < m; ++i)
      bodies.velocity(i) = -W(i);
    return iterations;
  }

  template <int dim>
  UzawaResult MultiplierConstraint<dim>::enforce(const Vector<double> &g, const double dt, const double time,
                                            FreeParticles *bodies)
  {
    using VectorType = TrilinosWrappers::MPI::Vector;
    const ProfileScope scope(name + ": enforce");
    const auto        &owned_list = schur_matrix.owned_list();
    // residual of the constraint for the current field, on this rank's
    // DoFs: r = g - C^T x* (C^T x* summed on the owners, not over the whole
    // multiplier vector)
    auto           residual_scope = std::make_unique<ProfileScope>(name + ": residual and scale");
    Vector<double> partial;
    VectorType     r(schur_matrix.layout()), s(schur_matrix.layout());
    const auto     residual_of = [&](VectorType &residual) {
      C->sample_on_this_rank(*field.new_solution, partial);
      schur_matrix.sum_to_owners(partial, s);
      schur_matrix.restrict_to_owned(g, residual);
      residual -= s;
      schur_matrix.mask(residual);
    };
    residual_of(r);

    // scale: the size C^T x would have if x were not constrained
    // (the max over the owned and ghost entries: the ghosts are copies)
    double x_size = 0.;
    field.new_solution->trilinos_vector().NormInf(&x_size);
    double scale = std::max({g.l2_norm(), C->lumped_mass().l2_norm() * x_size, 1e-300});
    if (bodies)
      {
        // |R_k V_k| for the velocity V_k the forcing alone would give, per
        // particle and mode (each particle's DoFs on its owner; the max over the ranks)
        const RigidMotions &R       = *bodies->motions;
        const unsigned int  N       = R.n_particles();
        const unsigned int  n_modes = R.n_modes();
        std::vector<double> RR(n_modes * N, 0.), RDR(n_modes * N, 0.);
        for (const auto j : owned_list)
          for (unsigned int k = 0; k < n_modes && schur_matrix.reachable(j); ++k)
            {
              const double w = R.weight(j, k);
              RR[n_modes * R.particle_of_dof()[j] + k] += w * w;
              RDR[n_modes * R.particle_of_dof()[j] + k] += w * w / (schur_matrix.diagonal()(j) * dt);
            }
        for (unsigned int i = 0; i < n_modes * N; ++i)
          if (RR[i] > 0.)
            {
              const double V = std::abs(bodies->rhs(i)) / (RDR[i] + std::abs(bodies->mass_over_dt(i)));
              scale          = std::max(scale, std::sqrt(RR[i]) * V);
            }
        scale = Utilities::MPI::max(scale, comm);
      }
    const double target = tolerance * scale;
    residual_scope.reset();

    VectorType   dlambda_owned(schur_matrix.layout());
    const bool   free = bodies && bodies->motions->n_particles() > 0;
    unsigned int k    = 0;
    {
      const ProfileScope solve_scope(name + ": Uzawa solves");
      k = solve(r, target, dt, time, dlambda_owned);
      if (free)
        k += solve_with_bodies(target, dt, time, *bodies, dlambda_owned);
    }
    const ProfileScope gather_scope(name + ": gather dlambda, correct, sample the residual");
    Vector<double>     dlambda;
    schur_matrix.gather(dlambda_owned, dlambda); // on every rank

    // x^{n+1} = x* + dt M_L^-1 C dlambda, lambda^{n+1} = lambda^n + dlambda
    if (dlambda.linfty_norm() > 0)
      {
        const ProfileScope correction_scope(name + ": field correction dt M_L^-1 C dlambda");
        field_correction.add_to_field(*C, dlambda, dt);
        lambda += dlambda;
      }

    // the constraint residual actually reached, g + R V - C^T x^{n+1}
    residual_of(r);
    if (free)
      {
        VectorType RV(schur_matrix.layout());
        bodies->motions->apply(bodies->velocity, RV);
        schur_matrix.mask(RV);
        r += RV;
      }
    last_result = {k, r.l2_norm() / scale};
    return last_result;
  }

  void RigidMotions::reinit(const MultiplierDofs &support, const Vector<double> &translation_weights,
                            const std::vector<Vector<double>> &rotation_weights, const unsigned int n_particles,
                            const SchurMatrix &multiplier_partition)
  {
    partition   = &multiplier_partition;
    n_particle  = n_particles;
    translation = translation_weights;
    rotation    = rotation_weights;
    n_mode      = support.n_components() + rotation.size();
    const unsigned int n = translation.size();
    particle.resize(n);
    component.resize(n);
    for (unsigned int j = 0; j < n; ++j)
      {
        particle[j]  = support.particle_of_dof(j);
        component[j] = support.component_of_dof(j);
      }
  }

  double RigidMotions::mode_sum(const unsigned int j, const Vector<double> &V) const
  {
    const unsigned int first = n_mode * particle[j];
    double             v     = translation(j) * V(first + component[j]);
    const unsigned int dim   = n_mode - rotation.size();
    for (unsigned int r = 0; r < rotation.size(); ++r)
      v += rotation[r](j) * V(first + dim + r);
    return v;
  }

  void RigidMotions::add_transpose(const unsigned int j, const double lambda_j, Vector<double> &RtL) const
  {
    const unsigned int first = n_mode * particle[j];
    RtL(first + component[j]) += translation(j) * lambda_j;
    const unsigned int dim = n_mode - rotation.size();
    for (unsigned int r = 0; r < rotation.size(); ++r)
      RtL(first + dim + r) += rotation[r](j) * lambda_j;
  }

  void RigidMotions::apply(const Vector<double> &V, Vector<double> &RV) const
  {
    RV.reinit(translation.size());
    for (unsigned int j = 0; j < RV.size(); ++j)
      RV(j) = mode_sum(j, V);
  }

  void RigidMotions::apply_transpose(const Vector<double> &lambda, Vector<double> &RtL) const
  {
    RtL.reinit(n_mode * n_particle);
    for (unsigned int j = 0; j < lambda.size(); ++j)
      add_transpose(j, lambda(j), RtL);
  }

  void RigidMotions::apply(const Vector<double> &V, TrilinosWrappers::MPI::Vector &RV) const
  {
    const auto &owned = partition->owned_list();
    double     *values = RV.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned.size(); ++l)
      values[l] = mode_sum(owned[l], V);
  }

  void RigidMotions::apply_transpose(const TrilinosWrappers::MPI::Vector &lambda, Vector<double> &RtL) const
  {
    // a particle's DoFs all lie on its owner: the sum over ranks adds zeros
    // to each particle's value, which is the same on every partition
    const auto   &owned  = partition->owned_list();
    const double *values = lambda.trilinos_vector()[0];
    RtL.reinit(n_mode * n_particle);
    for (unsigned int l = 0; l < owned.size(); ++l)
      add_transpose(owned[l], values[l], RtL);
    Utilities::MPI::sum(RtL, partition->communicator(), RtL);
  }

  template class MultiplierConstraint<2>;
  template class MultiplierConstraint<3>;
} // namespace dlmfd
