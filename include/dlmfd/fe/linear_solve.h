// CG with a relative tolerance whose failure ends the run with a one-line
// RunError instead of an exception dump or a silently inaccurate step.
#pragma once

#include <dlmfd/core/input_error.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace dlmfd
{
  namespace internal
  {
    inline std::string format(const double x)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.6g", x);
      return buffer;
    }
  } // namespace internal

  /// Solves A x = b to |r| <= relative_tolerance |b| from the initial guess
  /// in x; returns the number of iterations.
  template <typename Matrix, typename Preconditioner>
  unsigned int solve_cg(const Matrix &A, dealii::TrilinosWrappers::MPI::Vector &x,
                        const dealii::TrilinosWrappers::MPI::Vector &b, const Preconditioner &P,
                        const double relative_tolerance, const unsigned int max_iterations,
                        const std::string &what, const double time)
  {
    using internal::format;
    const double b_norm = b.l2_norm();
    if (!std::isfinite(b_norm))
      throw RunError(what + ": the right-hand side is not finite (NaN or Inf) at t = " +
                     format(time) + "; the run is unstable (reduce the time step?)");
    if (b_norm == 0.)
      {
        x = 0.;
        return 0;
      }
    dealii::SolverControl control(max_iterations, relative_tolerance * b_norm);
    dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(control);
    try
      {
        cg.solve(A, x, b, P);
      }
    catch (const dealii::SolverControl::NoConvergence &e)
      {
        throw RunError(what + ": CG did not converge in " + std::to_string(e.last_step) +
                       " iterations (residual " + format(e.last_residual) + ", target " +
                       format(control.tolerance()) + ") at t = " + format(time));
      }
    return control.last_step();
  }
} // namespace dlmfd
