// What a multiplier constraint needs of one fluid field (velocity or
// temperature): its DoFs, homogeneous constraints, lumped mass and the new
// solution it corrects in (51) or (61).
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  struct FluidField
  {
    const DoFHandler<dim>               *dof_handler              = nullptr;
    const AffineConstraints<double>     *constraints              = nullptr; // with the wall values
    const AffineConstraints<double>     *homogeneous_constraints  = nullptr; // for corrections
    const TrilinosWrappers::MPI::Vector *inverse_lumped_mass      = nullptr; // 0 on constrained DoFs
    TrilinosWrappers::MPI::Vector       *new_solution             = nullptr; // ghosted, corrected in place
  };
} // namespace dlmfd
