// The two exchanges a distributed FE field needs at every step, planned once:
//
// - distribute(x): the constraints on an owned vector, x_i = b_i + sum_j
//   a_ij x_j for each constrained DoF i this rank owns (Dirichlet values,
//   periodic copies), the masters x_j fetched from their owners;
// - update_ghosts(x, y): the owned vector x into the ghosted layout y.
//
// Why a class. AffineConstraints::distribute() on a distributed vector
// builds, at every call, the map of the masters it needs and a ghosted
// vector with its import; an assignment between the owned and the ghosted
// layouts plans its import at every call as well. With periodic
// constraints on several ranks that planning cost more than the rest of a
// particle-free fluid step (doc/benchmarks.md, "The constraints' exchanges
// planned once"). Here the exchanges are Epetra imports made once, and the
// constrained entries are set by the same sums in the same order.
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_BlockMap.h>
#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>

#include <memory>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// The local index in @p x of each DoF this rank owns, in the order of
  /// the owned layout (ascending global index): the owned entries of a
  /// ghosted vector, read without an exchange.
  std::vector<int> owned_entries(const TrilinosWrappers::MPI::Vector &x);

  class FieldExchange
  {
  public:
    /// For vectors with the locally owned DoFs @p owned (the distribute) and
    /// the ghosted layout @p relevant (the ghost update); @p constraints
    /// must be closed and must not change afterwards.
    FieldExchange(const AffineConstraints<double> &constraints, const IndexSet &owned, const IndexSet &relevant,
                  MPI_Comm comm);
    /// The same for the layouts of @p owned_layout and @p ghosted_layout,
    /// whose Epetra maps the exchange then shares: Epetra compares two maps
    /// that share their data in O(1), others entry by entry and then over
    /// all ranks (Epetra_BlockMap::SameAs, an MPI_Allreduce), and it does so
    /// in every import and assignment. Vectors made by reinit() from these
    /// two share the maps too.
    FieldExchange(const AffineConstraints<double> &constraints, const TrilinosWrappers::MPI::Vector &owned_layout,
                  const TrilinosWrappers::MPI::Vector &ghosted_layout);

    /// AffineConstraints::distribute(x) for a vector in the owned layout.
    void distribute(TrilinosWrappers::MPI::Vector &x) const;
    /// y = x, y in the ghosted layout (owned and ghost entries), x owned.
    void update_ghosts(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const;
    /// y = the owned entries of x, x ghosted, y owned: a local copy. (The
    /// assignment y = x between the two layouts builds an Epetra_Import at
    /// every call, with collective communication on several ranks.)
    void copy_owned(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const;

  private:
    void     plan(const AffineConstraints<double> &constraints, const TrilinosWrappers::MPI::Vector &owned_layout,
                  const TrilinosWrappers::MPI::Vector &ghosted_layout);
    IndexSet owned;
    // this rank's constrained DoFs: local index in the owned vector, the
    // inhomogeneity and the masters (index into master_values) with weights
    struct Copy
    {
      int                                 local;
      double                              inhomogeneity;
      std::vector<std::pair<int, double>> masters;
    };
    std::vector<Copy>              copies;
    std::vector<int>               owned_in_ghosted; // the ghosted local index of each owned entry
    std::unique_ptr<Epetra_BlockMap> owned_map, ghosted_map; // the layouts of deal.II's vectors
    std::unique_ptr<Epetra_Map>      master_map;
    std::unique_ptr<Epetra_Vector> master_values;
    std::unique_ptr<Epetra_Import> owned_to_masters, owned_to_ghosted;
  };
} // namespace dlmfd
