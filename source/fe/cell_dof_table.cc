#include <dlmfd/core/input_error.h>
#include <dlmfd/fe/cell_dof_table.h>

namespace dlmfd
{
  template <int dim>
  CellDofTable<dim>::CellDofTable(const DoFHandler<dim> &dof_handler, const TrilinosWrappers::MPI::Vector &ghosted,
                                  const TrilinosWrappers::MPI::Vector *owned,
                                  const AffineConstraints<double>     *constraints)
    : dofs(&dof_handler)
    , n(dof_handler.get_fe().n_dofs_per_cell())
    , ghosted_map(ghosted.trilinos_vector().Map())
    , owned_map(owned ? owned->trilinos_vector().Map() : ghosted.trilinos_vector().Map())
  {
    AssertThrow((owned == nullptr) == (constraints == nullptr),
                ExcMessage("CellDofTable: the owned layout and the constraints come together"));
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          bool inside = owned != nullptr;
          for (const auto i : indices)
            {
              const int lid = ghosted_map.LID(static_cast<TrilinosWrappers::types::int_type>(i));
              AssertThrow(lid >= 0, ExcMessage("CellDofTable: a DoF of an owned cell is not in the ghosted layout"));
              ghosted_lid.push_back(lid);
              global.push_back(i);
              inside = inside && owned_map.LID(static_cast<TrilinosWrappers::types::int_type>(i)) >= 0 &&
                       !constraints->is_constrained(i);
            }
          interior.push_back(inside);
          for (const auto i : indices)
            owned_lid.push_back(inside ? owned_map.LID(static_cast<TrilinosWrappers::types::int_type>(i)) : -1);
        }
  }

  template <int dim>
  const double *CellDofTable<dim>::values_of(const TrilinosWrappers::MPI::Vector &ghosted) const
  {
    AssertThrow(ghosted.trilinos_vector().Map().SameAs(ghosted_map),
                ExcMessage("CellDofTable: the vector does not have the ghosted layout of the table"));
    return ghosted.trilinos_vector()[0];
  }

  template <int dim>
  double *CellDofTable<dim>::owned_values_of(TrilinosWrappers::MPI::Vector &owned) const
  {
    AssertThrow(owned.trilinos_vector().Map().SameAs(owned_map),
                ExcMessage("CellDofTable: the vector does not have the owned layout of the table"));
    return owned.trilinos_vector()[0];
  }

  template class CellDofTable<2>;
  template class CellDofTable<3>;
} // namespace dlmfd
