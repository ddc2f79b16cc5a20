// CG with a relative tolerance whose failure ends the run with a one-line
// RunError instead of an exception dump or a silently inaccurate step.
#pragma once

#include <dlmfd/core/input_error.h>
#include <dlmfd/fe/grid_solver.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace dlmfd
{
  /// The preconditioner of a diffusion system M/dt + nu A/2: the fast
  /// diagonalisation of the uniform box where the caller has one (@p grid:
  /// A's inverse, so CG takes one iteration), else point Jacobi while the
  /// diffusion number nu dt / h^2 is small (the matrix is then dominated by
  /// the mass and CG needs a few cheap iterations; Jacobi is also
  /// independent of the MPI partition), ML AMG when it is large.
  class DiffusionPreconditioner
  {
  public:
    void initialize(const dealii::TrilinosWrappers::SparseMatrix &A, const double diffusion_number,
                    const std::vector<std::vector<bool>> &constant_modes = {},
                    std::unique_ptr<GridSolver> grid = nullptr)
    {
      grid_solver = std::move(grid);
      if (grid_solver)
        return;
      use_amg = diffusion_number > amg_threshold;
      if (use_amg)
        {
          dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.constant_modes        = constant_modes;
          data.elliptic              = true;
          data.higher_order_elements = false;
          data.smoother_sweeps       = 1; // Chebyshev degree 1: more, cheaper V-cycles (doc/benchmarks.md)
          data.aggregation_threshold = 0.02;
          amg.initialize(A, data);
        }
      else
        jacobi.initialize(A);
    }
    void vmult(dealii::TrilinosWrappers::MPI::Vector &dst, const dealii::TrilinosWrappers::MPI::Vector &src) const
    {
      if (grid_solver)
        grid_solver->vmult(dst, src);
      else if (use_amg)
        amg.vmult(dst, src);
      else
        jacobi.vmult(dst, src);
    }
    /// Above this diffusion number nu dt / h^2 AMG pays off: the Jacobi-CG
    /// iterations grow like its square root, the AMG-CG ones hardly, and one
    /// V-cycle costs a few Jacobi-CG iterations (the crossover measured in
    /// doc/benchmarks.md and explained in doc/method.md).
    static constexpr double amg_threshold = 12.;

    /// The fast diagonalisation in use, or null.
    const GridSolver *grid() const { return grid_solver.get(); }

  private:
    std::unique_ptr<GridSolver>                 grid_solver;
    bool                                        use_amg = false;
    dealii::TrilinosWrappers::PreconditionAMG    amg;
    dealii::TrilinosWrappers::PreconditionJacobi jacobi;
  };

  namespace internal
  {
    inline std::string format(const double x)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.6g", x);
      return buffer;
    }
  } // namespace internal

  /// Solves A x = b to |r| <= relative_tolerance max(|b|, reference_norm)
  /// from the initial guess in x; returns the number of iterations.
  /// reference_norm is the size the right-hand side has before the terms in
  /// it cancel (the pressure rhs B u#/dt vanishes at a steady state; a
  /// tolerance relative to it alone would ask for less than round-off).
  template <typename Matrix, typename Preconditioner>
  unsigned int solve_cg(const Matrix &A, dealii::TrilinosWrappers::MPI::Vector &x,
                        const dealii::TrilinosWrappers::MPI::Vector &b, const Preconditioner &P,
                        const double relative_tolerance, const unsigned int max_iterations,
                        const std::string &what, const double time, const double reference_norm = 0.)
  {
    using internal::format;
    const double b_norm = b.l2_norm();
    if (!std::isfinite(b_norm))
      throw RunError(what + ": the right-hand side is not finite (NaN or Inf) at t = " +
                     format(time) + "; the run is unstable (reduce the time step?)");
    const double target = relative_tolerance * std::max(b_norm, reference_norm);
    if (b_norm <= target)
      {
        x = 0.;
        return 0;
      }
    dealii::SolverControl control(max_iterations, target);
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
