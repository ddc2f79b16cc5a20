// The random (Landau-Lifshitz) stress of fluctuating hydrodynamics in the
// viscous step (54), `brownian model = fluctuating hydrodynamics`: a random
// force f on the velocity right-hand side, over the whole mesh (particle
// interiors included), whose covariance is the discrete fluctuation-
// dissipation balance of the operator the step solves,
//
//   <f f^T> = (2 k_B T / dt) nu K,   K = sum over cells of K_c,
//
// K the assembled velocity stiffness of the viscous matrix M/dt + nu K/2.
// Per cell f_c = sqrt(2 k_B T nu / dt) K_c^{1/2} xi_c with xi_c standard
// Gaussians, K_c^{1/2} the symmetric square root of the (constant) local
// stiffness, so that the cells' independent contributions sum to that
// covariance; the constraints condense f as they condense K (periodic copies
// onto their masters, wall rows dropped). With the Crank-Nicolson viscous
// step the stationary covariance of the velocity is then k_B T M^-1 for any
// dt (on the divergence-free modes of a periodic box exactly: doc/method.md).
//
// The Gaussians are counter-based (particles/brownian_force.h): a function of
// (seed, step, global cell index), the same on any number of ranks and after
// a restart.
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  class RandomStress
  {
  public:
    /// @p local_stiffness: the velocity stiffness of one cell (every cell's);
    /// @p viscosity nu = 1/Re; @p thermal_energy k_B T.
    RandomStress(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                 const FullMatrix<double> &local_stiffness, double viscosity, double thermal_energy,
                 std::uint32_t seed);

    /// Adds the random force of step @p step (of length @p dt) to @p rhs
    /// (owned layout; compressed here).
    void add(std::uint64_t step, double dt, TrilinosWrappers::MPI::Vector &rhs) const;

  private:
    const DoFHandler<dim>           &dofs;
    const AffineConstraints<double> &constraints;
    FullMatrix<double>               root; // K_c^{1/2}
    double                           scale; // 2 k_B T nu
    std::uint32_t                    seed;
  };
} // namespace dlmfd
