// The constant local matrices of the uniform fluid mesh: every cell is a
// translate of one square, so the Q1 mass and stiffness of one cell serve
// all of them. One place for the temperature (FE_Q) and the velocity
// (FESystem of FE_Q: the same scalar blocks on the diagonal of the
// components) so that the two fields use the same numbers.
#pragma once

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>

#include <utility>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  struct CellMatrices
  {
    FullMatrix<double> mass;      // int phi_i . phi_j, with the mass quadrature
    FullMatrix<double> stiffness; // int grad phi_i : grad phi_j, with the cell quadrature

    /// M/dt + diffusion A: the implicit part of a Crank-Nicolson diffusion
    /// step (the velocity's M/dt + nu A/2, the temperature's M/dt + theta kappa A).
    FullMatrix<double> step_matrix(const double dt, const double diffusion) const
    {
      FullMatrix<double> K(mass.m(), mass.n());
      for (unsigned int i = 0; i < mass.m(); ++i)
        for (unsigned int j = 0; j < mass.n(); ++j)
          K(i, j) = mass(i, j) / dt + diffusion * stiffness(i, j);
      return K;
    }
  };

  /// The local mass and stiffness of the first owned cell of @p dofs (an
  /// FE_Q or an FESystem of one FE_Q): @p mass_quadrature for the mass (2x2
  /// Gauss: consistent; trapezoidal: lumped), @p quadrature for the stiffness.
  /// A system's entries couple equal components only. Entries are the same
  /// sums in the same order as an FEValuesViews loop over the system.
  template <int dim>
  CellMatrices cell_matrices(const DoFHandler<dim> &dofs, const Quadrature<dim> &quadrature,
                             const Quadrature<dim> &mass_quadrature);
} // namespace dlmfd
