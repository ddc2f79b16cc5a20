// The diagonal blocks A_pp of a multiplier's Schur complement A (per unit
// dt, schur_matrix.h): each particle's own multiplier DoFs, per velocity
// component, taken from the assembled A on the rank that owns the particle,
// and inverted (Cholesky, LAPACK). They are what the free-particle step
// needs to be linear in N with few iterations:
// - block Jacobi for the Uzawa CG on A: exact for a particle whose multiplier
//   points share no fluid node with another particle's, so that CG then
//   converges in one iteration;
// - the particle blocks R_p^T A_pp^-1 R_p of S = R^T A^-1 R + K/dt, the
//   preconditioner of the CG on the particle velocities;
// - the first guess A_pp^-1 R_p V_p of every response A^-1 R V.
// The inverse is kept explicitly: applying it is one dense product per block
// (the blocks are small, about 60 x 60 at h = a/8, and nearly full), cheaper
// than two triangular solves through LAPACK for one vector.
#pragma once

#include <dlmfd/coupling/schur_matrix.h>
#include <dlmfd/particles/multiplier_support.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace dlmfd
{
  class ParticleBlocks
  {
  public:
    /// Extracts and inverts the blocks of the particles this rank owns in @p A.
    void update(const SchurMatrix &A, const MultiplierSupport &support, unsigned int n_particles);

    /// z = A_bd^-1 r, A_bd = blockdiag(A_pp) (blocks per unit dt: pass dt).
    /// r and z distributed like A.
    void apply_inverse(const TrilinosWrappers::MPI::Vector &r, TrilinosWrappers::MPI::Vector &z, double dt) const;

    /// The particles whose blocks this rank holds.
    const std::vector<unsigned int> &owned_particles() const { return particles; }

  private:
    struct Block
    {
      std::vector<unsigned int> local; // the block's DoFs: local indices in A's vectors
      FullMatrix<double>        inverse;
      Vector<double>            inverse_diagonal; // where the block is singular: Jacobi
      bool                      factorised = false;
    };
    std::vector<unsigned int>  particles;
    std::vector<Block>         blocks; // per owned particle and component
    mutable Vector<double>     in, out;
  };
} // namespace dlmfd
