#include <dlmfd/coupling/field_correction.h>
#include <dlmfd/core/profile.h>

#include <deal.II/dofs/dof_tools.h>

namespace dlmfd
{
  FieldCorrection::FieldCorrection(const FluidField<2> &field, const MPI_Comm comm)
    : field(field)
  {
    const IndexSet &owned_dofs = field.dof_handler->locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
    owned.reinit(owned_dofs, comm);
    ghosted.reinit(owned_dofs, relevant, comm);
    exchange = std::make_unique<FieldExchange>(*field.homogeneous_constraints, owned_dofs, relevant, comm);
  }

  const TrilinosWrappers::MPI::Vector &FieldCorrection::compute(const CouplingOperator &C, const Vector<double> &v,
                                                                 const double dt)
  {
    owned = 0.;
    C.spread(v, owned);
    owned.scale(*field.inverse_lumped_mass);
    owned *= dt;
    // the constraints: copies from their masters, Dirichlet rows 0 (homogeneous)
    exchange->distribute(owned);
    exchange->update_ghosts(owned, ghosted);
    return ghosted;
  }

  void FieldCorrection::add_to_field(const CouplingOperator &C, const Vector<double> &v, const double dt)
  {
    compute(C, v, dt);
    const int error = field.new_solution->trilinos_vector().Update(1., ghosted.trilinos_vector(), 1.);
    AssertThrow(error == 0, ExcMessage("the multiplier correction of the field failed"));
  }
} // namespace dlmfd
