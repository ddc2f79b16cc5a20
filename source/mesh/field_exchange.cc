#include <dlmfd/mesh/field_exchange.h>

#include <deal.II/lac/trilinos_index_access.h>

#include <map>

namespace dlmfd
{
  std::vector<int> owned_entries(const TrilinosWrappers::MPI::Vector &x)
  {
    const Epetra_BlockMap &map = x.trilinos_vector().Map();
    std::vector<int>       local;
    local.reserve(x.locally_owned_size());
    for (const auto i : x.locally_owned_elements())
      {
        local.push_back(map.LID(static_cast<TrilinosWrappers::types::int_type>(i)));
        AssertThrow(local.back() >= 0, ExcMessage("owned_entries: an owned DoF is not in the vector's layout"));
      }
    return local;
  }

  FieldExchange::FieldExchange(const AffineConstraints<double> &constraints, const IndexSet &owned_dofs,
                               const IndexSet &relevant, const MPI_Comm comm)
  {
    // the layouts deal.II gives these index sets (TrilinosWrappers::MPI::Vector::reinit)
    plan(constraints, TrilinosWrappers::MPI::Vector(owned_dofs, comm),
         TrilinosWrappers::MPI::Vector(owned_dofs, relevant, comm));
  }

  FieldExchange::FieldExchange(const AffineConstraints<double>     &constraints,
                               const TrilinosWrappers::MPI::Vector &owned_layout,
                               const TrilinosWrappers::MPI::Vector &ghosted_layout)
  {
    AssertThrow(!owned_layout.has_ghost_elements() &&
                  owned_layout.locally_owned_elements() == ghosted_layout.locally_owned_elements(),
                ExcMessage("FieldExchange: an owned and a ghosted layout of the same DoFs are needed"));
    plan(constraints, owned_layout, ghosted_layout);
  }

  void FieldExchange::plan(const AffineConstraints<double> &constraints, const TrilinosWrappers::MPI::Vector &owned_layout,
                           const TrilinosWrappers::MPI::Vector &ghosted_layout)
  {
    owned                              = owned_layout.locally_owned_elements();
    const IndexSet &owned_dofs         = owned;
    owned_map        = std::make_unique<Epetra_BlockMap>(owned_layout.trilinos_vector().Map());
    ghosted_map      = std::make_unique<Epetra_BlockMap>(ghosted_layout.trilinos_vector().Map());
    owned_to_ghosted = std::make_unique<Epetra_Import>(*ghosted_map, *owned_map);
    // deal.II's owned map lists the owned DoFs in ascending order, as
    // owned_entries() does
    owned_in_ghosted = owned_entries(ghosted_layout);
    AssertThrow(static_cast<int>(owned_in_ghosted.size()) == owned_map->NumMyElements(),
                ExcMessage("FieldExchange: the owned and the ghosted layouts do not own the same DoFs"));
    for (int i = 0; i < owned_map->NumMyElements(); ++i)
      AssertThrow(TrilinosWrappers::global_index(*ghosted_map, owned_in_ghosted[i]) ==
                    TrilinosWrappers::global_index(*owned_map, i),
                  ExcMessage("FieldExchange: the owned layout is not in ascending order"));

    std::map<types::global_dof_index, int>         master_index;
    std::vector<TrilinosWrappers::types::int_type> master_gids;
    for (const auto &line : constraints.get_lines())
      {
        if (!owned_dofs.is_element(line.index))
          continue;
        Copy copy;
        copy.local         = owned_map->LID(static_cast<TrilinosWrappers::types::int_type>(line.index));
        copy.inhomogeneity = line.inhomogeneity;
        for (const auto &[master, weight] : line.entries)
          {
            const auto [it, inserted] = master_index.emplace(master, static_cast<int>(master_gids.size()));
            if (inserted)
              master_gids.push_back(static_cast<TrilinosWrappers::types::int_type>(master));
            copy.masters.emplace_back(it->second, weight);
          }
        copies.push_back(std::move(copy));
      }
    master_map = std::make_unique<Epetra_Map>(TrilinosWrappers::types::int_type(-1), static_cast<int>(master_gids.size()),
                                              master_gids.data(), 0, owned_map->Comm());
    master_values    = std::make_unique<Epetra_Vector>(*master_map);
    owned_to_masters = std::make_unique<Epetra_Import>(*master_map, *owned_map);
  }

  void FieldExchange::distribute(TrilinosWrappers::MPI::Vector &x) const
  {
    AssertThrow(!x.has_ghost_elements() && x.locally_owned_elements() == owned,
                ExcMessage("FieldExchange::distribute needs a vector in the owned layout it was made for"));
    Epetra_MultiVector &v     = x.trilinos_vector();
    const int           error = master_values->Import(v, *owned_to_masters, Insert);
    AssertThrow(error == 0, ExcMessage("the exchange of the constraints' masters failed"));
    for (const auto &copy : copies)
      {
        double value = copy.inhomogeneity;
        for (const auto &[m, weight] : copy.masters)
          value += (*master_values)[m] * weight;
        v[0][copy.local] = value;
      }
  }

  void FieldExchange::update_ghosts(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const
  {
    AssertThrow(x.locally_owned_elements() == owned && y.locally_owned_elements() == owned,
                ExcMessage("FieldExchange::update_ghosts needs vectors of the layouts it was made for"));
    const int error = y.trilinos_vector().Import(x.trilinos_vector(), *owned_to_ghosted, Insert);
    AssertThrow(error == 0, ExcMessage("the ghost exchange of a field failed"));
  }

  namespace
  {
    /// Whether @p a and @p b have the same entries on this rank, without
    /// Epetra_BlockMap::SameAs (which takes an MPI_Allreduce unless the two
    /// share their data).
    bool same_local_layout(const Epetra_BlockMap &a, const Epetra_BlockMap &b)
    {
      if (a.SameBlockMapDataAs(b))
        return true;
      if (a.NumMyElements() != b.NumMyElements())
        return false;
      for (int i = 0; i < a.NumMyElements(); ++i)
        if (TrilinosWrappers::global_index(a, i) != TrilinosWrappers::global_index(b, i))
          return false;
      return true;
    }
  } // namespace

  void FieldExchange::copy_owned(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const
  {
    AssertThrow(same_local_layout(x.trilinos_vector().Map(), *ghosted_map) &&
                  same_local_layout(y.trilinos_vector().Map(), *owned_map),
                ExcMessage("FieldExchange::copy_owned needs vectors of the layouts it was made for"));
    const double *from = x.trilinos_vector()[0];
    double       *to   = y.trilinos_vector()[0];
    for (std::size_t i = 0; i < owned_in_ghosted.size(); ++i)
      to[i] = from[owned_in_ghosted[i]];
  }
} // namespace dlmfd
