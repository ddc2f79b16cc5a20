// Uzawa CG: deal.II's SolverCG on a LinearOperator over multiplier vectors.
// One routine for every multiplier problem of the code: the rigidity
// multiplier (51)+(53) and its particle velocities, the surface temperature
// (61)-(62) and the coupled solid temperature (63)-(65).
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/lac/linear_operator.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <functional>
#include <string>

namespace dlmfd
{
  using namespace dealii;

  struct UzawaResult
  {
    unsigned int iterations = 0;
    double       residual   = 0.; // |C^T x - g| / scale at the end
  };

  /// A LinearOperator on multiplier vectors of size @p n from its action.
  LinearOperator<Vector<double>> multiplier_operator(unsigned int n,
                                                     std::function<void(Vector<double> &, const Vector<double> &)> vmult);

  /// A LinearOperator on multiplier vectors distributed like @p layout
  /// (its vectors share layout's Epetra map: a map built from a
  /// non-contiguous IndexSet costs a reduction and a hash table per vector).
  LinearOperator<TrilinosWrappers::MPI::Vector> multiplier_operator(
    const TrilinosWrappers::MPI::Vector &layout,
    std::function<void(TrilinosWrappers::MPI::Vector &, const TrilinosWrappers::MPI::Vector &)> vmult);

  /// Solves A x = b by preconditioned CG from the given x until
  /// |b - A x|_2 <= target, and returns the iterations (0 if x meets the
  /// target already). Not converged in @p max_iterations: throws RunError
  /// with the one-line message failure(iterations, residual).
  /// VectorType: Vector<double> (small replicated problems) or
  /// TrilinosWrappers::MPI::Vector (multipliers distributed by particle).
  template <typename VectorType>
  unsigned int uzawa_cg(const LinearOperator<VectorType> &A, const LinearOperator<VectorType> &P, VectorType &x,
                        const VectorType &b, double target, unsigned int max_iterations,
                        const std::function<std::string(unsigned int, double)> &failure);
} // namespace dlmfd
