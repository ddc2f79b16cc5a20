// Small pieces the FE flow and temperature solvers share.
#pragma once

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dlmfd
{
  /// The same constraints with every inhomogeneity zero: for corrections
  /// (projection, multiplier steps) that must not re-impose wall values.
  inline dealii::AffineConstraints<double> homogeneous_copy(const dealii::AffineConstraints<double> &c)
  {
    dealii::AffineConstraints<double> h;
    h.copy_from(c);
    for (const auto &line : c.get_lines())
      h.set_inhomogeneity(line.index, 0.);
    return h;
  }

  /// 1 / lumped mass on unconstrained DoFs, 0 on constrained ones (their
  /// values are fixed, or copied from a periodic master).
  inline dealii::TrilinosWrappers::MPI::Vector
  inverse_on_unconstrained(const dealii::TrilinosWrappers::MPI::Vector &lumped_mass,
                           const dealii::AffineConstraints<double>     &constraints)
  {
    dealii::TrilinosWrappers::MPI::Vector inverse(lumped_mass.locally_owned_elements(),
                                                  lumped_mass.get_mpi_communicator());
    for (const auto i : lumped_mass.locally_owned_elements())
      inverse[i] = constraints.is_constrained(i) ? 0. : 1. / lumped_mass[i];
    inverse.compress(dealii::VectorOperation::insert);
    return inverse;
  }
} // namespace dlmfd
