// A read-only view of a field on its DoFHandler, passed between the
// sub-problems of one time step (the velocity to the temperature step, the
// temperature to the buoyancy term).
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  struct FieldLevels
  {
    const DoFHandler<dim>              *dof_handler = nullptr;
    const TrilinosWrappers::MPI::Vector *current     = nullptr; // time level n (ghosted)
    const TrilinosWrappers::MPI::Vector *previous    = nullptr; // time level n-1 (ghosted)
  };
} // namespace dlmfd
