// The exact nodal shift of a field by one cell upwards, for the infinite
// channel of Section 4.2: the value at every node (or cell centre) becomes
// the value one cell below it; where there is nothing below (the bottom
// row), the caller's far-field value is taken. The node one cell below a
// locally owned node always lies on a locally owned or ghost cell, so the
// shift needs only the ghosted vector: it is exact on any number of ranks.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <string>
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

  /// The channel shift of a nodal field's time levels (ghosted vectors):
  /// each shifted up one cell, the bottom row from the initial condition
  /// @p far_field (the expression of the prm entry @p entry), the wall and
  /// periodic constraints re-applied; @p scratch is an owned vector.
  template <int dim>
  void shift_levels_up(const CellShift<dim> &shift, const std::vector<TrilinosWrappers::MPI::Vector *> &levels,
                       const std::string &far_field, unsigned int n_components, const std::string &entry,
                       const AffineConstraints<double> &constraints, TrilinosWrappers::MPI::Vector &scratch);
} // namespace dlmfd
