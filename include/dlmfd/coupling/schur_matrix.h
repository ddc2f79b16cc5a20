// The Schur complement of a multiplier sub-problem (multiplier_constraint.h),
//
//   A = C^T M_L^-1 C   (per unit dt: the Uzawa operator is dt A),
//
// assembled as a sparse matrix over the multiplier DoFs, distributed over
// the ranks by cluster of particles, and factorised on each rank.
//
// Why assembled. Applied matrix-free, each Uzawa iteration spread a
// multiplier onto a full-length fluid vector, scaled it, exchanged its
// ghosts, sampled it back and summed the whole multiplier vector over the
// ranks: work of the size of the fluid mesh and a reduction of the size of
// the multiplier per iteration, for every particle count.
//
// Partition. A_ij != 0 only where the coupling entries of DoFs i and j
// share a fluid row. A cluster is a connected set of particles whose entries
// share fluid rows, directly or through other particles of the set, so A is
// block diagonal by cluster. All multiplier DoFs of a cluster belong to one
// rank: the one that holds most of the cluster's coupling points (the lowest
// such rank on a tie). A is then block diagonal by rank: its product, and
// the sparse direct solve with it (KLU, local_direct_solver.h), are work
// on the rank alone, exact, with no communication. (Owned particle by
// particle, the particles that share fluid nodes with a particle of another
// rank would couple the ranks' blocks, and the solves would have to iterate
// between the ranks.) Per-particle work (the blocks A_pp, R^T lambda, the particle's forces)
// needs no communication either, and the result does not depend on the
// partition, to round-off. A cluster that spans the whole suspension (a
// packed bed) lies on one rank: still exact, but not shared out.
//
// Assembly, local. Each rank holds the coupling entries of the points in
// its own cells (coupling_operator.h), in fluid rows it may not own:
//   1. the entries of rows owned elsewhere go to the row's owner, which so
//      has its rows complete; it scales them by M_L^-1/2;
//   2. the particles that share a row give the clusters (the pairs of
//      particles gathered on every rank, then connected components);
//   3. each complete row goes to the owner of its cluster (all entries of a
//      row belong to one cluster);
//   4. each rank forms its block of A = (M_L^-1/2 C)^T (M_L^-1/2 C) from the
//      rows it received, multiplier row by multiplier row (Gustavson's
//      sparse product), in the local numbering of its DoFs.
// C is the condensed coupling (rows of periodic copies moved to their
// masters, Dirichlet rows dropped). The matrix-free operator was
// C_plain^T D M_L^-1 C_cond with D the distribution of the homogeneous
// constraints, and C_plain^T D = C_cond^T: the same operator, to round-off
// (tests/coupling/schur_matrix).
//
// A multiplier DoF whose coupling points touch Dirichlet nodes only has an
// empty row: the constraint cannot act there, and the run stops with a line
// naming the particle. A singular block (more multiplier DoFs than the fluid
// rows they reach) stops the run with a line too.
#pragma once

#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/coupling/local_direct_solver.h>
#include <dlmfd/mesh/fluid_field.h>
#include <dlmfd/particles/multiplier_support.h>

#include <deal.II/base/index_set.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <string>
#include <vector>

namespace dlmfd
{
  class SchurMatrix
  {
  public:
    /// Partitions the multiplier DoFs by cluster and assembles this rank's
    /// block of A for the current coupling @p C of @p support with a fluid
    /// field: its locally owned DoFs and its inverse lumped mass.
    void reinit(const CouplingMatrix &C, const MultiplierDofs &support, const IndexSet &fluid_owned,
                const TrilinosWrappers::MPI::Vector &inverse_lumped_mass, MPI_Comm comm);
    /// Factorises this rank's block (after reinit()); @p name names the
    /// multiplier in the message of a singular block.
    void factorise(const std::string &name);

    /// dst = A src (distributed vectors on owned_dofs()); local work.
    void vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const;
    /// dst = A^-1 src, exact (the rank's block is all of A on its DoFs); local work.
    void solve(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const;

    /// This rank's block of A, in the order of owned_list().
    const SparseMatrix<double> &local_matrix() const { return A; }
    /// A distributed vector on owned_dofs(), zero: reinit other vectors from
    /// it (they then share its Epetra map, built once per reinit()).
    const TrilinosWrappers::MPI::Vector &layout() const { return layout_vector; }
    /// The multiplier DoFs of this rank, and the same as a list in the local order.
    const IndexSet                             &owned_dofs() const { return owned; }
    const std::vector<types::global_dof_index> &owned_list() const { return owned_indices; }
    /// The rank that works on particle p's multiplier DoFs.
    unsigned int owner(const unsigned int p) const { return particle_owner[p]; }
    /// How many clusters of coupled particles there are, and the particles of the largest.
    unsigned int clusters() const { return n_clusters; }
    unsigned int largest_cluster() const { return largest; }
    MPI_Comm     communicator() const { return comm; }

    /// The diagonal of A on every rank.
    const Vector<double> &diagonal() const { return diagonal_values; }

    /// The multiplier DoFs whose points couple to no free fluid node (every rank has the list):
    /// the points of a body that overlaps a wall in a contact, located in the wall's cells, where
    /// the wall's Dirichlet nodes hold the fluid. Their constraint cannot act and their
    /// multiplier is 0: A has the identity in their rows and columns, and mask() takes their
    /// entries out of a residual or a right-hand side.
    const std::vector<types::global_dof_index> &unreachable_dofs() const { return unreachable; }
    /// @p v (like layout()) with the unreachable DoFs' entries zero.
    void mask(TrilinosWrappers::MPI::Vector &v) const;
    bool reachable(const types::global_dof_index j) const { return reachable_values(j) != 0.; }

    /// dst = the sum over the ranks of @p partial (a multiplier vector with
    /// each rank's part, e.g. CouplingOperator::sample_on_this_rank), on
    /// this rank's DoFs: each rank sends the values of the DoFs it has
    /// points of but does not own to their owner, in an exchange planned by
    /// reinit() (not a reduction of the whole vector). dst like layout().
    void sum_to_owners(const Vector<double> &partial, TrilinosWrappers::MPI::Vector &dst) const;
    /// A distributed vector with this rank's entries of the replicated @p src.
    void restrict_to_owned(const Vector<double> &src, TrilinosWrappers::MPI::Vector &dst) const;
    /// The replicated vector of the distributed @p src, on every rank: one
    /// MPI_Allgatherv of the values, in the layout planned by reinit()
    /// (deal.II's conversion to a replicated vector plans an Epetra import
    /// with a replicated map per call).
    void gather(const TrilinosWrappers::MPI::Vector &src, Vector<double> &dst) const;

  private:
    std::vector<types::global_dof_index> unreachable;
    std::vector<unsigned int>            unreachable_local; // indices into owned_list()
    Vector<double>                       reachable_values;  // 1 or 0, every DoF
    MPI_Comm                             comm = MPI_COMM_SELF;
    IndexSet                             owned;
    TrilinosWrappers::MPI::Vector        layout_vector;
    std::vector<types::global_dof_index> owned_indices;
    std::vector<unsigned int>            particle_owner;
    unsigned int                         n_clusters = 0, largest = 0;
    // gather(): the owned DoFs of all ranks, rank after rank, and where each rank's start
    std::vector<types::global_dof_index> all_owned_indices;
    std::vector<int>                     owned_counts, owned_offsets;
    mutable std::vector<double>          gather_buffer;
    // sum_to_owners(): per other rank, the DoFs this rank sends it (global)
    // and those it receives from it (local indices), in the same order
    std::vector<std::pair<unsigned int, std::vector<types::global_dof_index>>> sent_dofs;
    std::vector<std::pair<unsigned int, std::vector<unsigned int>>>            received_dofs;
    mutable std::vector<std::vector<double>>                                   send_buffers, receive_buffers;
    SparsityPattern                      pattern;
    SparseMatrix<double>                 A;
    LocalDirectSolver                    inverse;
    mutable Vector<double>               work_in, work_out;
    Vector<double>                       diagonal_values;
  };
} // namespace dlmfd
