#include <dlmfd/mesh/field_exchange.h>

#include <map>

namespace dlmfd
{
  FieldExchange::FieldExchange(const AffineConstraints<double> &constraints, const IndexSet &owned_dofs,
                               const IndexSet &relevant, const MPI_Comm comm)
    : owned(owned_dofs)
  {
    // the layouts deal.II gives these index sets (TrilinosWrappers::MPI::Vector::reinit)
    const TrilinosWrappers::MPI::Vector owned_layout(owned_dofs, comm), ghosted_layout(owned_dofs, relevant, comm);
    owned_map        = std::make_unique<Epetra_BlockMap>(owned_layout.trilinos_vector().Map());
    ghosted_map      = std::make_unique<Epetra_BlockMap>(ghosted_layout.trilinos_vector().Map());
    owned_to_ghosted = std::make_unique<Epetra_Import>(*ghosted_map, *owned_map);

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
} // namespace dlmfd
