// One Peaceman-Rachford ADI step (59) for a nodal field phi with
// diffusivity kappa and a forcing F held over the step:
//
//   (phi^{n+1/2} - phi^n)/(dt/2) = kappa (dxx phi^{n+1/2} + dyy phi^n) + F,
//   (phi^#      - phi^{n+1/2})/(dt/2) = kappa (dxx phi^{n+1/2} + dyy phi^#) + F,
//
// an x sweep and a y sweep of tridiagonal solves (LineSolver), with the
// fixed nodes of the field's layout keeping their values.
#pragma once

#include <dlmfd/fd/line_solver.h>

namespace dlmfd::fd
{
  class AdiDiffusion
  {
  public:
    AdiDiffusion(const StructuredGrid &grid, const FieldLayout &layout, double kappa, double dt);

    /// phi_new from phi (whose fixed nodes hold the wall values) and F.
    void step(const std::vector<double> &phi, const std::vector<double> &forcing, std::vector<double> &phi_new) const;

    double time_step() const { return dt; }

  private:
    const StructuredGrid &grid;
    FieldLayout           layout;
    double                a, dt; // a = kappa dt / (2 h^2)
    LineSolver            x_lines, y_lines;
    mutable std::vector<double> half, buffer;
  };
} // namespace dlmfd::fd
