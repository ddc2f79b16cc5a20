#include <dlmfd/fd/line_solver.h>

#include <deal.II/base/exceptions.h>

extern "C"
{
  void dgttrf_(const int *n, double *dl, double *d, double *du, double *du2, int *ipiv, int *info);
  void dgttrs_(const char *trans, const int *n, const int *nrhs, const double *dl, const double *d, const double *du,
               const double *du2, const int *ipiv, double *b, const int *ldb, int *info);
}

namespace dlmfd::fd
{
  LineSolver::LineSolver(const LineLayout &layout, const double a)
    : n(static_cast<int>(layout.n_free()))
    , cyclic(layout.periodic)
  {
    if (n == 0)
      return;
    AssertThrow(!cyclic || n >= 3, dealii::ExcMessage("a periodic direction needs at least 3 cells"));
    sub.assign(std::max(n - 1, 1), -a);
    super.assign(std::max(n - 1, 1), -a);
    diag.assign(n, 1. + 2. * a);
    if (!cyclic)
      {
        // the Neumann rows of a reflecting end: delta^2 x_0 = 2 (x_1 - x_0)
        if (layout.low == LineLayout::End::reflect && n > 1)
          super[0] = -2. * a;
        if (layout.high == LineLayout::End::reflect && n > 1)
          sub[n - 2] = -2. * a;
      }
    const double corner_top = -a, corner_bottom = -a; // A(0, n-1), A(n-1, 0)
    double       gamma = 0.;
    if (cyclic)
      {
        gamma = -diag[0];
        diag[0] -= gamma;
        diag[n - 1] -= corner_top * corner_bottom / gamma;
      }
    super2.resize(std::max(n - 2, 1));
    pivots.resize(n);
    int info = 0;
    dgttrf_(&n, sub.data(), diag.data(), super.data(), super2.data(), pivots.data(), &info);
    AssertThrow(info == 0, dealii::ExcMessage("dgttrf failed on an ADI line matrix"));
    if (cyclic)
      {
        z.assign(n, 0.);
        z[0]     = gamma;
        z[n - 1] = corner_bottom;
        const char trans = 'N';
        const int  one   = 1;
        dgttrs_(&trans, &n, &one, sub.data(), diag.data(), super.data(), super2.data(), pivots.data(), z.data(), &n,
                &info);
        v_last      = corner_top / gamma;
        denominator = 1. + z[0] + v_last * z[n - 1];
      }
  }

  void LineSolver::solve(std::vector<double> &rhs, const unsigned int n_lines) const
  {
    if (n == 0 || n_lines == 0)
      return;
    const char trans = 'N';
    const int  nrhs  = static_cast<int>(n_lines);
    int        info  = 0;
    dgttrs_(&trans, &n, &nrhs, sub.data(), diag.data(), super.data(), super2.data(), pivots.data(), rhs.data(), &n,
            &info);
    AssertThrow(info == 0, dealii::ExcMessage("dgttrs failed on an ADI sweep"));
    if (cyclic)
      for (unsigned int l = 0; l < n_lines; ++l)
        {
          double      *y     = rhs.data() + static_cast<std::size_t>(l) * n;
          const double scale = (y[0] + v_last * y[n - 1]) / denominator;
          for (int k = 0; k < n; ++k)
            y[k] -= scale * z[k];
        }
  }
} // namespace dlmfd::fd
