// A sparse direct solver for a symmetric matrix that lives on one rank: the
// blocks of the multiplier Schur complements (schur_matrix.h,
// particle_blocks.h), which are block diagonal by rank. SuiteSparse's KLU:
// its block triangular pre-ordering (BTF) finds the independent blocks of
// the matrix (clusters of particles, or single particles) and orders each
// with AMD, and its solves do no iterative refinement (SparseDirectUMFPACK's
// refinement multiplies by the matrix again; Trilinos' KLU goes through a
// copy of the matrix and Ifpack's Schwarz layer). The comparison:
// doc/method.md, "Particles" (factorisation).
#pragma once

#include <deal.II/lac/sparse_matrix.h>

#include <memory>
#include <string>

namespace dlmfd
{
  using namespace dealii;

  class LocalDirectSolver
  {
  public:
    LocalDirectSolver();
    ~LocalDirectSolver();
    LocalDirectSolver(const LocalDirectSolver &) = delete;
    LocalDirectSolver &operator=(const LocalDirectSolver &) = delete;

    /// Factorises the symmetric @p A (stored entries of value 0 off the
    /// diagonal are left out, unless @p keep_stored_zeros). A singular A:
    /// throws std::runtime_error.
    void factorise(const SparseMatrix<double> &A, bool keep_stored_zeros = false);
    /// Factorises a matrix with the values of @p A on the stored entries of
    /// the last factorise(A_0, true), A_0 of the same sparsity pattern: KLU's
    /// refactorisation, which keeps the analysis (ordering, blocks) and the
    /// pivot sequence, for a sequence of matrices that differ in their values
    /// only (the soft contact's sub-steps).
    void refactorise(const SparseMatrix<double> &A);
    /// dst = A^-1 src, size() values each (src == dst allowed).
    void solve(const double *src, double *dst) const;
    unsigned int size() const;

  private:
    struct Klu; // the KLU objects (klu.h stays out of this header)
    std::unique_ptr<Klu> klu;
  };
} // namespace dlmfd
