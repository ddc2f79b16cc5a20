// The particle blocks of a multiplier's Schur complement A (per unit dt,
// schur_matrix.h): A_bd = blockdiag(A_pp), each particle's own multiplier
// DoFs, as a sparse matrix on the rank that owns the particle (A's block
// with the entries between two particles removed) and its sparse direct
// factorisation (KLU, local_direct_solver.h; a particle's DoFs are all on one rank, so the
// rank-local factorisation is exact). They give the exact 3 x 3 blocks
// R_p^T A_pp^-1 R_p of S = R^T A^-1 R + K/dt, the preconditioner of the CG
// on the particle velocities (multiplier_constraint.h).
#pragma once

#include <dlmfd/coupling/schur_matrix.h>
#include <dlmfd/particles/multiplier_support.h>

#include <dlmfd/coupling/local_direct_solver.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

namespace dlmfd
{
  class ParticleBlocks
  {
  public:
    /// A_bd of @p A, factorised.
    void update(const SchurMatrix &A, const MultiplierDofs &support);

    /// z = A_bd^-1 r (blocks per unit dt: pass dt). r and z distributed like A.
    void apply_inverse(const TrilinosWrappers::MPI::Vector &r, TrilinosWrappers::MPI::Vector &z, double dt) const;

  private:
    SparsityPattern        pattern;
    SparseMatrix<double>   block_diagonal;
    LocalDirectSolver      inverse;
  };
} // namespace dlmfd
