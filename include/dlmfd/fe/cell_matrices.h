// The constant local matrices of the uniform fluid mesh: every cell is a
// translate of one square, so the Q1 mass and stiffness of one cell serve
// all of them. One place for the temperature (FE_Q) and the velocity
// (FESystem of FE_Q: the same scalar blocks on the diagonal of the
// components) so that the two fields use the same numbers.
#pragma once

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>

namespace dlmfd
{
  using namespace dealii;

  struct CellMatrices
  {
    FullMatrix<double> mass;      // int phi_i . phi_j, with the mass quadrature
    FullMatrix<double> stiffness; // int grad phi_i : grad phi_j, with the cell quadrature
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
