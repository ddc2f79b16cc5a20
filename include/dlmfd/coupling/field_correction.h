// The correction a multiplier makes to its fluid field, (51) and (61):
//
//   x += dt M_L^-1 C v
//
// on the ghosted new solution x: C v spread onto the condensed rows (the
// rows of periodic copies moved to their masters, Dirichlet rows dropped),
// scaled by the inverse lumped mass, the periodic copies set from their
// masters, and the ghost entries exchanged.
//
// The exchanges (the masters of this rank's periodic copies, and owned ->
// ghosted) are planned once per field (FieldExchange: deal.II's
// distribute() and an assignment between the layouts plan theirs at every
// call, which on several ranks cost far more than the correction itself).
#pragma once

#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/mesh/field_exchange.h>
#include <dlmfd/mesh/fluid_field.h>

#include <memory>
#include <vector>

namespace dlmfd
{
  class FieldCorrection
  {
  public:
    /// Plans the exchanges for @p field (its DoFs, homogeneous constraints,
    /// inverse lumped mass and the layout of its new solution).
    template <int dim>
    FieldCorrection(const FluidField<dim> &field, MPI_Comm comm);

    /// dt M_L^-1 C v, constraints distributed, in the ghosted layout of
    /// the field's new solution (owned and ghost entries).
    const TrilinosWrappers::MPI::Vector &compute(const CouplingMatrix &C, const Vector<double> &v, double dt);

    /// new solution += compute(C, v, dt), entry by entry (the ghosts are
    /// copies on both sides: no exchange).
    void add_to_field(const CouplingMatrix &C, const Vector<double> &v, double dt);

  private:
    const TrilinosWrappers::MPI::Vector *inverse_lumped_mass;
    TrilinosWrappers::MPI::Vector       *new_solution;
    TrilinosWrappers::MPI::Vector owned, ghosted;
    std::unique_ptr<FieldExchange> exchange; // the homogeneous constraints and the ghosts
  };
} // namespace dlmfd
