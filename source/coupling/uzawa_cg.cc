#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/uzawa_cg.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

#include <cmath>

namespace dlmfd
{
  LinearOperator<Vector<double>> multiplier_operator(
    const unsigned int n, std::function<void(Vector<double> &, const Vector<double> &)> vmult)
  {
    LinearOperator<Vector<double>> op;
    op.vmult     = vmult;
    op.vmult_add = [vmult, n](Vector<double> &dst, const Vector<double> &src) {
      Vector<double> tmp(n);
      vmult(tmp, src);
      dst += tmp;
    };
    op.Tvmult     = op.vmult; // symmetric
    op.Tvmult_add = op.vmult_add;
    op.reinit_range_vector  = [n](Vector<double> &v, const bool omit) { v.reinit(n, omit); };
    op.reinit_domain_vector = op.reinit_range_vector;
    return op;
  }

  LinearOperator<TrilinosWrappers::MPI::Vector> multiplier_operator(
    const TrilinosWrappers::MPI::Vector &layout,
    std::function<void(TrilinosWrappers::MPI::Vector &, const TrilinosWrappers::MPI::Vector &)> vmult)
  {
    using VectorType = TrilinosWrappers::MPI::Vector;
    LinearOperator<VectorType> op;
    op.vmult     = vmult;
    op.vmult_add = [vmult, &layout](VectorType &dst, const VectorType &src) {
      VectorType tmp(layout);
      vmult(tmp, src);
      dst += tmp;
    };
    op.Tvmult               = op.vmult; // symmetric
    op.Tvmult_add           = op.vmult_add;
    op.reinit_range_vector  = [&layout](VectorType &v, const bool omit) { v.reinit(layout, omit); };
    op.reinit_domain_vector = op.reinit_range_vector;
    return op;
  }

  template <typename VectorType>
  unsigned int uzawa_cg(const LinearOperator<VectorType> &A, const LinearOperator<VectorType> &P, VectorType &x,
                        const VectorType &b, const double target,
                        const unsigned int max_iterations,
                        const std::function<std::string(unsigned int, double)> &failure)
  {
    // the residual of the first guess; CG on the correction from zero
    VectorType r(b);
    if (x.linfty_norm() > 0)
      {
        VectorType Ax(b);
        A.vmult(Ax, x);
        r -= Ax;
      }
    const double r0 = r.l2_norm();
    if (!std::isfinite(r0))
      throw RunError(failure(0, r0));
    if (r0 <= target)
      return 0;
    VectorType d(b);
    d = 0.;
    SolverControl        control(max_iterations, target, false, false);
    SolverCG<VectorType> cg(control);
    try
      {
        cg.solve(A, d, r, P);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        throw RunError(failure(e.last_step, e.last_residual));
      }
    x += d;
    return control.last_step();
  }

  template unsigned int uzawa_cg(const LinearOperator<Vector<double>> &, const LinearOperator<Vector<double>> &,
                                 Vector<double> &, const Vector<double> &, double, unsigned int,
                                 const std::function<std::string(unsigned int, double)> &);
  template unsigned int uzawa_cg(const LinearOperator<TrilinosWrappers::MPI::Vector> &,
                                 const LinearOperator<TrilinosWrappers::MPI::Vector> &,
                                 TrilinosWrappers::MPI::Vector &, const TrilinosWrappers::MPI::Vector &, double,
                                 unsigned int, const std::function<std::string(unsigned int, double)> &);
} // namespace dlmfd
