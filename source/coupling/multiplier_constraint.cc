#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>

#include <cstdio>

#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>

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
    , field_correction(field, comm)
  {
    update_geometry();
  }

  void MultiplierConstraint::update_geometry()
  {
    const ProfileScope scope(name + ": locate points, assemble and factorise A");
    {
      const ProfileScope locate(name + ": locate points, coupling entries");
      C = std::make_unique<CouplingOperator>(multiplier_support, *field.dof_handler, *field.constraints, locator, comm);
    }
    {
      const ProfileScope assemble(name + ": assemble A");
      schur_matrix.reinit(*C, multiplier_support, field, comm);
    }
    const ProfileScope factorise(name + ": factorise A");
    schur_matrix.factorise(name);
  }

  void MultiplierConstraint::add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const
  {
    C->spread(lambda, f);
  }

  std::string MultiplierConstraint::failure_message(const unsigned int iterations, const double residual,
                                                    const double target, const double time) const
  {
    char m[256];
    std::snprintf(m, sizeof(m),
                  "Uzawa iteration for the %s multiplier did not converge in %u iterations "
                  "(residual %.3g, target %.3g) at t = %.6g",
                  name.c_str(), iterations, residual, target, time);
    return m;
  }

  unsigned int MultiplierConstraint::solve(const TrilinosWrappers::MPI::Vector &b, const double target,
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

  unsigned int MultiplierConstraint::solve_with_bodies(const double target, const double dt, const double time,
                                                       FreeParticles &bodies, TrilinosWrappers::MPI::Vector &dlambda)
  {
    using VectorType             = TrilinosWrappers::MPI::Vector;
    const RigidMotions   &R      = *bodies.motions;
    const ParticleBlocks &blocks = *bodies.blocks;
    const VectorType     &layout = schur_matrix.layout();
    const auto           &owned_list = schur_matrix.owned_list();
    const unsigned int    N      = R.n_particles();
    const unsigned int    m      = 3 * N;
    const auto           &particle = R.particle_of_dof();
    unsigned int          iterations = 0;

    // the particle blocks R_p^T A_pp^-1 R_p + K_p/dt of S, from A_pp^-1 R e_k
    // over all particles at once (the blocks are apart), inverted
    std::vector<FullMatrix<double>> inverse_blocks(N, FullMatrix<double>(3, 3)), S_blocks(N, FullMatrix<double>(3, 3));
    {
      const ProfileScope scope(name + ": particle blocks of S");
      Vector<double> e(m), local(9 * N);
      VectorType     Re(layout), z(layout);
      for (unsigned int k = 0; k < 3; ++k)
        {
          e = 0.;
          for (unsigned int p = 0; p < N; ++p)
            e(3 * p + k) = 1.;
          R.apply(e, Re);
          blocks.apply_inverse(Re, z, dt);
          const double *z_values = z.trilinos_vector()[0];
          for (unsigned int i = 0; i < owned_list.size(); ++i)
            for (unsigned int l = 0; l < 3; ++l)
              local(9 * particle[owned_list[i]] + 3 * l + k) += R.weight(owned_list[i], l) * z_values[i];
        }
      // each particle's block comes from its owner alone
      Utilities::MPI::sum(local, comm, local);
      for (unsigned int p = 0; p < N; ++p)
        {
          for (unsigned int l = 0; l < 3; ++l)
            for (unsigned int k = 0; k < 3; ++k)
              S_blocks[p](l, k) = local(9 * p + 3 * l + k);
          for (unsigned int k = 0; k < 3; ++k)
            S_blocks[p](k, k) += bodies.mass_over_dt(3 * p + k);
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
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = 0; l < 3; ++l)
            z(3 * p + k) += inverse_blocks[p](k, l) * r(3 * p + l);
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

  UzawaResult MultiplierConstraint::enforce(const Vector<double> &g, const double dt, const double time,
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
        const RigidMotions &R = *bodies->motions;
        const unsigned int  N = R.n_particles();
        std::vector<double> RR(3 * N, 0.), RDR(3 * N, 0.);
        for (const auto j : owned_list)
          for (unsigned int k = 0; k < 3; ++k)
            {
              const double w = R.weight(j, k);
              RR[3 * R.particle_of_dof()[j] + k] += w * w;
              RDR[3 * R.particle_of_dof()[j] + k] += w * w / (schur_matrix.diagonal()(j) * dt);
            }
        for (unsigned int i = 0; i < 3 * N; ++i)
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
        r += RV;
      }
    last_result = {k, r.l2_norm() / scale};
    return last_result;
  }

  void RigidMotions::reinit(const MultiplierSupport &support, const Vector<double> &translation_weights,
                            const Vector<double> &rotation_weights, const unsigned int n_particles,
                            const SchurMatrix &multiplier_partition)
  {
    partition   = &multiplier_partition;
    n_particle  = n_particles;
    translation = translation_weights;
    rotation    = rotation_weights;
    const unsigned int n = translation.size();
    particle.resize(n);
    component.resize(n);
    for (unsigned int j = 0; j < n; ++j)
      {
        particle[j]  = support.particle_of_dof(j);
        component[j] = support.component_of_dof(j);
      }
  }

  void RigidMotions::apply(const Vector<double> &V, Vector<double> &RV) const
  {
    RV.reinit(translation.size());
    for (unsigned int j = 0; j < RV.size(); ++j)
      RV(j) = translation(j) * V(3 * particle[j] + component[j]) + rotation(j) * V(3 * particle[j] + 2);
  }

  void RigidMotions::apply_transpose(const Vector<double> &lambda, Vector<double> &RtL) const
  {
    RtL.reinit(3 * n_particle);
    for (unsigned int j = 0; j < lambda.size(); ++j)
      {
        RtL(3 * particle[j] + component[j]) += translation(j) * lambda(j);
        RtL(3 * particle[j] + 2) += rotation(j) * lambda(j);
      }
  }

  void RigidMotions::apply(const Vector<double> &V, TrilinosWrappers::MPI::Vector &RV) const
  {
    const auto &owned = partition->owned_list();
    double     *values = RV.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned.size(); ++l)
      {
        const auto j = owned[l];
        values[l]    = translation(j) * V(3 * particle[j] + component[j]) + rotation(j) * V(3 * particle[j] + 2);
      }
  }

  void RigidMotions::apply_transpose(const TrilinosWrappers::MPI::Vector &lambda, Vector<double> &RtL) const
  {
    // a particle's DoFs all lie on its owner: the sum over ranks adds zeros
    // to each particle's value, which is the same on every partition
    const auto   &owned  = partition->owned_list();
    const double *values = lambda.trilinos_vector()[0];
    RtL.reinit(3 * n_particle);
    for (unsigned int l = 0; l < owned.size(); ++l)
      {
        const auto j = owned[l];
        RtL(3 * particle[j] + component[j]) += translation(j) * values[l];
        RtL(3 * particle[j] + 2) += rotation(j) * values[l];
      }
    Utilities::MPI::sum(RtL, partition->communicator(), RtL);
  }
} // namespace dlmfd
