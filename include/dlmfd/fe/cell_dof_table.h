// The DoFs of the locally owned cells of one DoFHandler, in the order of
// active_cell_iterators(), as positions in the local arrays of its Trilinos
// vectors: the right-hand-side loops read a field's cell values and add a
// cell's contribution without a global-to-local lookup per entry.
//
// Why. DoFCellAccessor::get_dof_values on a ghosted Trilinos vector looks
// every entry up in the Epetra map (Epetra_BlockMap::LID), and
// AffineConstraints::distribute_local_to_global adds entry by entry through
// SumIntoGlobalValues: a sizeable part of the right-hand-side loops
// (doc/benchmarks.md, issue 18). The positions do not change while the mesh
// and the DoFs stay, so they are looked up once.
//
// A cell whose DoFs are all owned and unconstrained ("interior") adds its
// vector straight into the owned array; the others go through the
// constraints as before. The additions to each entry happen in the same
// cell order either way, so the sums are the same to the last bit.
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_BlockMap.h>

#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// The first locally owned active cell: the reference for the shape
  /// values and local matrices of a uniform mesh. A rank that owns no cell
  /// gets the first active cell it knows (every cell is a translate of it).
  template <int dim>
  typename DoFHandler<dim>::active_cell_iterator first_owned_cell(const DoFHandler<dim> &dof_handler)
  {
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        return cell;
    return dof_handler.begin_active();
  }

  template <int dim>
  class CellDofTable
  {
  public:
    /// @p ghosted is a vector of the layout the table reads from (owned +
    /// ghost entries). With @p owned (the layout add() adds into) and the
    /// field's @p constraints the table also marks the interior cells;
    /// without them no cell is interior (a table for reading only).
    CellDofTable(const DoFHandler<dim> &dof_handler, const TrilinosWrappers::MPI::Vector &ghosted,
                 const TrilinosWrappers::MPI::Vector *owned = nullptr,
                 const AffineConstraints<double>     *constraints = nullptr);

    const DoFHandler<dim> &dof_handler() const { return *dofs; }
    unsigned int           n_cells() const { return interior.size(); }
    unsigned int           dofs_per_cell() const { return n; }

    /// The local array of @p ghosted; throws if its layout is not the table's.
    const double *values_of(const TrilinosWrappers::MPI::Vector &ghosted) const;
    /// The local array of @p owned for add(); throws if its layout is not the table's.
    double *owned_values_of(TrilinosWrappers::MPI::Vector &owned) const;

    /// values[i] = the entry of DoF i of cell @p cell in @p array (from
    /// values_of()); n_dofs = dofs_per_cell().
    template <std::size_t n_dofs>
    void get(const double *array, const unsigned int cell, double (&values)[n_dofs]) const
    {
      const int *lid = &ghosted_lid[cell * n_dofs];
      for (unsigned int i = 0; i < n_dofs; ++i)
        values[i] = array[lid[i]];
    }
    /// Whether every DoF of @p cell is owned here and unconstrained.
    bool is_interior(const unsigned int cell) const { return interior[cell]; }
    /// array[DoF i of @p cell] += values[i], for an interior cell (owned_values_of()).
    template <std::size_t n_dofs>
    void add(const double (&values)[n_dofs], const unsigned int cell, double *array) const
    {
      const int *lid = &owned_lid[cell * n_dofs];
      for (unsigned int i = 0; i < n_dofs; ++i)
        array[lid[i]] += values[i];
    }
    /// The global DoF indices of @p cell, in the cell's local order.
    void get_dof_indices(const unsigned int cell, std::vector<types::global_dof_index> &indices) const
    {
      indices.assign(global.begin() + cell * n, global.begin() + (cell + 1) * n);
    }

  private:
    const DoFHandler<dim>               *dofs;
    unsigned int                          n;
    Epetra_BlockMap                       ghosted_map, owned_map;
    std::vector<int>                      ghosted_lid, owned_lid; // owned_lid: interior cells only
    std::vector<types::global_dof_index> global;
    std::vector<bool>                     interior;
  };
} // namespace dlmfd
