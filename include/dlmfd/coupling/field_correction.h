// The correction a multiplier makes to its fluid field, (51) and (61):
//
//   x += dt M_L^-1 C v
//
// on the ghosted new solution x: C v spread onto the condensed rows (the
// rows of periodic copies moved to their masters, Dirichlet rows dropped),
// scaled by the inverse lumped mass, the periodic copies set from their
// masters, and the ghost entries exchanged.
//
// Why a class. AffineConstraints::distribute() on a distributed vector
// builds a ghosted copy of the whole vector per call, and an assignment
// between the owned and the ghosted layouts plans its exchange per call;
// on several ranks both cost far more than the correction itself
// (doc/benchmarks.md, the profile of the many-particle case). Here both
// exchanges (the masters of this rank's periodic copies, and owned ->
// ghosted) are planned once per field, and the copies are set from a list
// made once.
#pragma once

#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/mesh/fluid_field.h>

#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>

#include <memory>
#include <vector>

namespace dlmfd
{
  class FieldCorrection
  {
  public:
    /// Plans the exchanges for @p field (its DoFs, homogeneous constraints,
    /// inverse lumped mass and the layout of its new solution).
    FieldCorrection(const FluidField<2> &field, MPI_Comm comm);

    /// dt M_L^-1 C v, constraints distributed, in the ghosted layout of
    /// the field's new solution (owned and ghost entries).
    const TrilinosWrappers::MPI::Vector &compute(const CouplingOperator &C, const Vector<double> &v, double dt);

    /// new solution += compute(C, v, dt), entry by entry (the ghosts are
    /// copies on both sides: no exchange).
    void add_to_field(const CouplingOperator &C, const Vector<double> &v, double dt);

  private:
    FluidField<2>                 field;
    TrilinosWrappers::MPI::Vector owned, ghosted;
    std::unique_ptr<Epetra_Import> owned_to_ghosted;

    // this rank's constrained DoFs (local index in the owned vector) with
    // their masters (index into master_values) and weights
    struct Copy
    {
      int                                 local;
      std::vector<std::pair<int, double>> masters;
    };
    std::vector<Copy>              copies;
    std::unique_ptr<Epetra_Map>    master_map;
    std::unique_ptr<Epetra_Vector> master_values;
    std::unique_ptr<Epetra_Import> owned_to_masters;
  };
} // namespace dlmfd
