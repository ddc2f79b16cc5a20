// The exact nodal shift of a field by one cell upwards, for the infinite
// channel of Section 4.2: the value at every node (or cell centre) becomes
// the value one cell below it; where there is nothing below (the bottom
// row), the caller's far-field value is taken. The node one cell below a
// locally owned node always lies on a locally owned or ghost cell, so the
// shift needs only the ghosted vector: it is exact on any number of ranks.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  class CellShift
  {
  public:
    CellShift(const DoFHandler<dim> &dof_handler, double cell_size);

    /// v <- v shifted up one cell (v ghosted); @p far_field(x, component)
    /// gives the value where nothing is below (empty: the value stays).
    void apply(TrilinosWrappers::MPI::Vector &v,
               const std::function<double(const Point<dim> &, unsigned int)> &far_field) const;

  private:
    struct Move
    {
      types::global_dof_index target, source; // source invalid: far field
      Point<dim>              location;
      unsigned int            component;
    };
    std::vector<Move> moves;
    IndexSet          owned;
  };
} // namespace dlmfd
