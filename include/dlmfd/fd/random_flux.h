// The random (Landau-Lifshitz) stress of fluctuating hydrodynamics on the
// finite-difference path (`brownian model = fluctuating hydrodynamics`,
// issue 19): a random forcing F of the velocity, per unit mass, added to the
// F of (54) that both half steps of the Peaceman-Rachford ADI step (59) hold.
//
// Per velocity component, with D_x, D_y the node-to-edge differences of unit
// spacing (D_x^T D_x + D_y^T D_y = K, the 5-point stencil times h^2, which
// equals the trapezoidal Q1 stiffness: doc/verification.md section 1), L_x =
// -D_x^T D_x, L_y = -D_y^T D_y, and a = nu dt / (2 h^2):
//
//   F = sqrt(2 k_B T nu / dt) / h^2 [D_x^T xi_x + D_y^T xi_y
//                                    + a (L_x D_y^T zeta_y + L_y D_x^T zeta_x)],
//
// xi and zeta independent standard Gaussians on the edges. The first pair
// alone has the covariance (2 k_B T nu / dt) M_L^-1 K M_L^-1 of the discrete
// fluctuation-dissipation balance, under which a Crank-Nicolson step keeps
// the velocity's equilibrium covariance at k_B T M_L^-1 for any dt. The ADI
// step is not Crank-Nicolson: on a mode with eigenvalues p = a l_x, q = a
// l_y of a L_x, a L_y (which commute on the tensor grid) its amplification
// is (1 + p)(1 + q) / ((1 - p)(1 - q)) and a forcing held over the step
// enters as dt / ((1 - p)(1 - q)), so the first pair alone would leave the
// variance at k_B T / (1 + p q): dt-dependent, 1/401 of it for the stiffest
// mode at nu dt / h^2 = 10. The zeta terms add the covariance of the first
// pair times p q (their covariance is a^2 (L_x L_y)(-(L_x + L_y)) on every
// mode, by the commutation), which restores k_B T on every mode, for any dt.
// The projection (55)-(56) would commute with the viscous step only on a grid
// periodic in both directions, which the FD path does not have: with its
// walls the whole step is close to, not exactly in, balance (measured in
// doc/verification.md, section 14).
//
// Only lines that are periodic or fixed at both ends (no-slip walls), as
// the FD velocity has. The Gaussians are counter-based, keyed on (seed,
// step, edge, component): the same sequence after a restart.
#pragma once

#include <dlmfd/fd/structured_grid.h>

#include <cstdint>
#include <vector>

namespace dlmfd::fd
{
  class RandomFlux
  {
  public:
    /// @p layout: the velocity's (both components); @p viscosity nu = 1/Re;
    /// @p thermal_energy k_B T.
    RandomFlux(const StructuredGrid &grid, const FieldLayout &layout, double viscosity, double thermal_energy,
               std::uint32_t seed);

    /// Adds the random forcing of step @p step (of length @p dt) at the free
    /// nodes of @p forcing_x and @p forcing_y (the periodic images get
    /// their masters' values).
    void add(std::uint64_t step, double dt, std::vector<double> &forcing_x, std::vector<double> &forcing_y) const;

  private:
    void add_component(std::uint64_t step, double dt, unsigned int component, std::vector<double> &forcing) const;
    /// The Gaussian pair (xi, zeta) of an edge: direction 0 (x-edge from
    /// node (i, j) to (i + 1, j)) or 1 (y-edge to (i, j + 1)).
    void edge_pair(std::uint64_t step, unsigned int component, unsigned int direction, unsigned int i, unsigned int j,
                   double &xi, double &zeta) const;

    const StructuredGrid &grid;
    FieldLayout           layout;
    double                viscosity, thermal_energy;
    std::uint32_t         seed;
    // nodal work arrays: D_x^T xi_x + D_y^T xi_y, D_x^T zeta_x, D_y^T zeta_y
    mutable std::vector<double> divergence, zeta_x, zeta_y;
  };
} // namespace dlmfd::fd
