// The tridiagonal systems of the ADI sweeps (59): (I - a delta^2) x = r on
// the free nodes of one line, delta^2 the 3-point second difference times
// h^2 (a = kappa dt / (2 h^2)), with the line's end conditions: a fixed end
// moves its known value to the right-hand side (done by the caller), a
// reflecting end has the Neumann row 1 + 2a, -2a, a periodic line is
// cyclic. All lines of a direction share the matrix, so it is factorised
// once (LAPACK dgttrf) and every sweep solves all its lines at once
// (dgttrs with one right-hand side per line); the cyclic corner is taken
// care of by the Sherman-Morrison formula.
#pragma once

#include <dlmfd/fd/structured_grid.h>

#include <vector>

namespace dlmfd::fd
{
  class LineSolver
  {
  public:
    LineSolver(const LineLayout &layout, double a);

    unsigned int size() const { return n; }
    /// Solves in place for @p n_lines right-hand sides stored one after the
    /// other (size() values each).
    void solve(std::vector<double> &rhs, unsigned int n_lines) const;

  private:
    int                 n = 0;
    bool                cyclic = false;
    std::vector<double> sub, diag, super, super2; // LU factors of dgttrf
    std::vector<int>    pivots;
    // Sherman-Morrison: A = T' + u v^T, z = T'^-1 u, v = (1, 0, ..., 0, v_last)
    std::vector<double> z;
    double              v_last = 0., denominator = 1.;
  };
} // namespace dlmfd::fd
