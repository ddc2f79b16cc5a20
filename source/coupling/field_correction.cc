#include <dlmfd/coupling/field_correction.h>
#include <dlmfd/core/profile.h>

#include <map>

namespace dlmfd
{
  FieldCorrection::FieldCorrection(const FluidField<2> &field, const MPI_Comm comm)
    : field(field)
  {
    const IndexSet &owned_dofs = field.dof_handler->locally_owned_dofs();
    owned.reinit(owned_dofs, comm);
    ghosted.reinit(*field.new_solution);
    owned_to_ghosted =
      std::make_unique<Epetra_Import>(ghosted.trilinos_vector().Map(), owned.trilinos_vector().Map());

    // the constrained DoFs this rank owns; their masters may be another
    // rank's (a periodic copy at x = L, its master at x = 0)
    const Epetra_BlockMap                                &map = owned.trilinos_vector().Map();
    std::map<types::global_dof_index, int>                master_index;
    std::vector<TrilinosWrappers::types::int_type>        master_gids;
    for (const auto &line : field.homogeneous_constraints->get_lines())
      {
        if (!owned_dofs.is_element(line.index))
          continue;
        Copy copy;
        copy.local = map.LID(static_cast<TrilinosWrappers::types::int_type>(line.index));
        for (const auto &[master, weight] : line.entries)
          {
            const auto [it, inserted] = master_index.emplace(master, static_cast<int>(master_gids.size()));
            if (inserted)
              master_gids.push_back(static_cast<TrilinosWrappers::types::int_type>(master));
            copy.masters.emplace_back(it->second, weight);
          }
        copies.push_back(std::move(copy));
      }
    master_map = std::make_unique<Epetra_Map>(TrilinosWrappers::types::int_type(-1),
                                              static_cast<int>(master_gids.size()), master_gids.data(), 0,
                                              map.Comm());
    master_values    = std::make_unique<Epetra_Vector>(*master_map);
    owned_to_masters = std::make_unique<Epetra_Import>(*master_map, map);
  }

  const TrilinosWrappers::MPI::Vector &FieldCorrection::compute(const CouplingOperator &C, const Vector<double> &v,
                                                                 const double dt)
  {
    owned = 0.;
    C.spread(v, owned);
    owned.scale(*field.inverse_lumped_mass);
    owned *= dt;
    // the constraints: copies from their masters, Dirichlet rows 0 (homogeneous)
    Epetra_MultiVector &x     = owned.trilinos_vector();
    int                 error = master_values->Import(x, *owned_to_masters, Insert);
    AssertThrow(error == 0, ExcMessage("the exchange of the periodic masters of a multiplier correction failed"));
    for (const auto &copy : copies)
      {
        double value = 0.;
        for (const auto &[m, weight] : copy.masters)
          value += weight * (*master_values)[m];
        x[0][copy.local] = value;
      }
    error = ghosted.trilinos_vector().Import(x, *owned_to_ghosted, Insert);
    AssertThrow(error == 0, ExcMessage("the ghost exchange of a multiplier correction failed"));
    return ghosted;
  }

  void FieldCorrection::add_to_field(const CouplingOperator &C, const Vector<double> &v, const double dt)
  {
    compute(C, v, dt);
    const int error = field.new_solution->trilinos_vector().Update(1., ghosted.trilinos_vector(), 1.);
    AssertThrow(error == 0, ExcMessage("the multiplier correction of the field failed"));
  }
} // namespace dlmfd
