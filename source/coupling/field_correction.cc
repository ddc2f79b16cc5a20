#include <dlmfd/coupling/field_correction.h>
#include <dlmfd/core/profile.h>

#include <deal.II/dofs/dof_tools.h>

namespace dlmfd
{
  template <int dim>
  FieldCorrection::FieldCorrection(const FluidField<dim> &field, const MPI_Comm comm)
    : inverse_lumped_mass(field.inverse_lumped_mass)
    , new_solution(field.new_solution)
  {
    const IndexSet &owned_dofs = field.dof_handler->locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
    owned.reinit(owned_dofs, comm);
    ghosted.reinit(owned_dofs, relevant, comm);
    exchange = std::make_unique<FieldExchange>(*field.homogeneous_constraints, owned_dofs, relevant, comm);
  }

  const TrilinosWrappers::MPI::Vector &FieldCorrection::compute(const CouplingMatrix &C, const Vector<double> &v,
                                                                 const double dt)
  {
    owned = 0.;
    C.spread(v, owned);
    owned.scale(*inverse_lumped_mass);
    owned *= dt;
    // the constraints: copies from their masters, Dirichlet rows 0 (homogeneous)
    exchange->distribute(owned);
    exchange->update_ghosts(owned, ghosted);
    return ghosted;
  }

  void FieldCorrection::add_to_field(const CouplingMatrix &C, const Vector<double> &v, const double dt)
  {
    compute(C, v, dt);
    const int error = new_solution->trilinos_vector().Update(1., ghosted.trilinos_vector(), 1.);
    AssertThrow(error == 0, ExcMessage("the multiplier correction of the field failed"));
  }
  template FieldCorrection::FieldCorrection(const FluidField<2> &, MPI_Comm);
  template FieldCorrection::FieldCorrection(const FluidField<3> &, MPI_Comm);
} // namespace dlmfd
