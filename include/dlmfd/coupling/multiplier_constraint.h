// A Lagrange-multiplier constraint C^T x = g on a fluid field x, enforced
// after the field's own step by the multiplier sub-problem of the paper,
//
//   M_L (x^{n+1} - x*) / dt = C (lambda^{n+1} - lambda^n),   C^T x^{n+1} = g,
//
// i.e. (51)+(53) for the rigidity multiplier (g the rigid-body velocity) and
// (61)-(62) for the surface temperature (g = T_b int psi_j). Eliminating
// x^{n+1} leaves the Schur problem A dlambda = g - C^T x*, A = dt C^T M_L^-1 C,
// solved by Uzawa CG (Glowinski et al. 1999): CG on the multiplier, with A
// assembled (schur_matrix.h), so that an iteration is a sparse product over
// the multiplier DoFs. The old multiplier lambda^n stays on
// the right of the field's own step (49)/(60): add_old_multiplier_force().
//
// Freely moving particles add their velocities V = (U, omega) as unknowns:
// g = g_0 + R V (R: the rigid motions projected like g) and the particle
// equations (52), K (V - V^n)/dt = F - R^T lambda^{n+1} (K = (rho_r - 1) x
// (area, area, inertia)). With W = -V the system is
//
//   [ A    R   ] [dlambda]   [ g_0 - C^T x*                ]
//   [ R^T -K/dt] [   W   ] = [ F - R^T lambda^n + K V^n/dt ].
//
// Glowinski's Uzawa CG on A + dt R K^-1 R^T needs rho_r > 1. Here the
// particle unknowns are eliminated exactly instead, with work linear in the
// number of particles N:
//   mu_0 = A^-1 (g_0 - C^T x*)                         (one Uzawa CG),
//   S W = R^T mu_0 - b,  S = R^T A^-1 R + K/dt          (CG on the n_modes N velocities),
//   dlambda = mu_0 - A^-1 R W                          (one Uzawa CG).
// R^T A^-1 R is the discrete mass of the fluid the particle drags, per dt, so
// S is regular for every rho_r > 0: neutrally buoyant (K = 0) and light
// (K < 0) particles included. Each application of S is one Uzawa CG. A is
// block diagonal by rank (schur_matrix.h), so the sparse factorisation of
// each rank's block is A^-1 itself: it preconditions the Uzawa CGs, which
// therefore take one iteration on any number of ranks, and gives the exact
// first guess of every response A^-1 R x (the CG then only checks the
// residual). The CG on S is preconditioned by its exact n_modes x n_modes
// blocks R_p^T A_pp^-1 R_p + K_p/dt (particle_blocks.h): A couples two
// particles only where their multiplier points share a fluid node, so for a
// particle apart from the others its block is exact.
//
// A is distributed by particle (schur_matrix.h): the Uzawa
// CGs run on distributed multiplier vectors, the CG on S on the n_modes N
// velocities, which every rank holds (R^T x is a sum over each particle's
// DoFs on its owner, then one reduction of n_modes N numbers). The constraint
// residual g - C^T x is formed on the owners of the multiplier DoFs (each
// rank samples at the points in its cells and sends the values of DoFs it
// does not own to their owner, SchurMatrix::sum_to_owners), not by a
// reduction of the whole multiplier vector. The multiplier lambda itself
// stays replicated between the solves: it is gathered once per solve, for
// the field correction and the diagnostics (SchurMatrix::gather).
#pragma once

#include <dlmfd/core/state_archive.h>
#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/coupling/field_correction.h>
#include <dlmfd/coupling/particle_blocks.h>
#include <dlmfd/coupling/schur_matrix.h>
#include <dlmfd/coupling/uzawa_cg.h>

#include <deal.II/lac/full_matrix.h>

#include <memory>
#include <string>

namespace dlmfd
{
  /// The rigid motions of the particles as multiplier vectors, the R of
  /// (51)-(53): (R V)_j = m_j U_{p(j), c(j)} + sum_k t^k_j omega^k_{p(j)},
  /// with m_j = int psi_j and t^k_j = int psi_j (e_k x r)_{c(j)}, r = x -
  /// X_{p(j)} (2D: one rotation, e_z; 3D: three). One value per multiplier
  /// DoF and mode kind, not one vector per mode. V holds n_modes() values per
  /// particle: U_0 .. U_{dim-1}, then the rotations.
  class RigidMotions
  {
  public:
    /// @p partition: how the multiplier DoFs are distributed.
    void reinit(const MultiplierDofs &support, const Vector<double> &translation_weights,
                const std::vector<Vector<double>> &rotation_weights, unsigned int n_particles,
                const SchurMatrix &partition);
    unsigned int n_particles() const { return n_particle; }
    /// Velocity unknowns per particle: 3 in 2D, 6 in 3D.
    unsigned int n_modes() const { return n_mode; }
    /// RV = R V.
    void apply(const Vector<double> &V, Vector<double> &RV) const;
    void apply(const Vector<double> &V, TrilinosWrappers::MPI::Vector &RV) const;
    /// RtL = R^T lambda (every rank gets all n_modes N values).
    void apply_transpose(const Vector<double> &lambda, Vector<double> &RtL) const;
    void apply_transpose(const TrilinosWrappers::MPI::Vector &lambda, Vector<double> &RtL) const;
    /// R_k(j): the weight of multiplier DoF j in mode k of its particle.
    double weight(unsigned int j, unsigned int k) const
    {
      const unsigned int dim = n_mode - rotation.size();
      return k >= dim ? rotation[k - dim](j) : (component[j] == k ? translation(j) : 0.);
    }
    const std::vector<unsigned int> &particle_of_dof() const { return particle; }

  private:
    /// (R V)_j
    double mode_sum(unsigned int j, const Vector<double> &V) const;
    /// RtL += lambda_j R_.(j)
    void add_transpose(unsigned int j, double lambda_j, Vector<double> &RtL) const;

    unsigned int                n_particle = 0, n_mode = 0;
    std::vector<unsigned int>   particle, component;
    Vector<double>              translation;
    std::vector<Vector<double>> rotation;
    const SchurMatrix          *partition = nullptr;
  };

  /// The free particles' equations (52) in the multiplier sub-problem.
  struct FreeParticles
  {
    const RigidMotions       *motions = nullptr;
    const ParticleBlocks     *blocks  = nullptr; // blockdiag(A_pp), factorised
    Vector<double>            mass_over_dt; // K/dt per particle and mode (n_modes N)
    Vector<double>            rhs;          // F - R^T lambda^n + K V^n/dt
    Vector<double>            velocity;     // V^{n+1}: the result
    unsigned int              outer_iterations = 0; // CG iterations on S (the result)
  };

  template <int dim>
  class MultiplierConstraint
  {
  public:
    MultiplierConstraint(const std::string &name, const MultiplierSupport<dim> &multiplier,
                         const FluidField<dim> &field, const UniformCellLocator<dim> &locator,
                         const ParticleParameters &parameters, MPI_Comm comm);

    /// Re-locates the multiplier points after the particles have moved
    /// (the multiplier values stay: they move with their points).
    void update_geometry();

    /// f += C lambda^n (condensed fluid vector): the old multiplier's force.
    void add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const;

    /// Solves the multiplier sub-problem for the target @p g (plus R V for
    /// the free particles in @p bodies, whose velocity it returns), corrects
    /// field.new_solution in place and updates lambda.
    UzawaResult enforce(const Vector<double> &g, double dt, double time, FreeParticles *bodies = nullptr);

    const Vector<double>    &multiplier() const { return lambda; }
    const CouplingOperator<dim> &coupling() const { return *C; }
    /// A = C^T M_L^-1 C per unit dt, assembled and distributed by particle.
    const SchurMatrix       &schur() const { return schur_matrix; }
    const MultiplierSupport<dim> &support() const { return multiplier_support; }
    const UzawaResult       &last() const { return last_result; }

    /// The checkpoint: lambda^n (the rest follows from the particles' positions).
    void save(StateWriter &out) const { out.write(record_name(name + " multiplier"), lambda); }
    void load(StateReader &in) { in.read(record_name(name + " multiplier"), lambda); }

  private:
    /// Uzawa CG on dt A x = b from the given x, to |b - dt A x| <= target,
    /// preconditioned by the exact inverse of each rank's part of A.
    unsigned int solve(const TrilinosWrappers::MPI::Vector &b, double target, double dt, double time,
                       TrilinosWrappers::MPI::Vector &x) const;
    /// The free particles' part: dlambda = mu_0 - A^-1 R W (mu_0 given in
    /// dlambda), V = -W into bodies.velocity.
    unsigned int solve_with_bodies(double target, double dt, double time, FreeParticles &bodies,
                                   TrilinosWrappers::MPI::Vector &dlambda);
    /// The relative tolerance of the responses A^-1 R x inside the CG on S:
    /// below the outer one, so that the inexact S does not stall it.
    double      response_tolerance() const { return 0.1 * tolerance; }
    std::string failure_message(unsigned int iterations, double residual, double target, double time) const;

    std::string                       name;
    const MultiplierSupport<dim>          &multiplier_support;
    FluidField<dim>                        field;
    const UniformCellLocator<dim>         &locator;
    std::unique_ptr<CouplingOperator<dim>> C;
    double                            tolerance;
    unsigned int                      max_iterations;
    MPI_Comm                          comm;
    Vector<double>                    lambda;
    SchurMatrix                       schur_matrix;
    // the Uzawa preconditioner: A restricted to this rank's multiplier DoFs,
    // and one overlap layer, factorised (additive Schwarz over the ranks; on
    // one rank A^-1 itself)
    UzawaResult                       last_result;
    FieldCorrection                   field_correction; // x^{n+1} = x* + dt M_L^-1 C dlambda
  };
} // namespace dlmfd
