// The Schur complement of a multiplier sub-problem (multiplier_constraint.h),
//
//   A = C^T M_L^-1 C   (per unit dt: the Uzawa operator is dt A),
//
// assembled as a sparse matrix over the multiplier DoFs and distributed over
// the ranks by particle.
//
// Why assembled. Applied matrix-free, each Uzawa iteration spread a
// multiplier onto a full-length fluid vector, scaled it, exchanged its
// ghosts, sampled it back and summed the whole multiplier vector over the
// ranks: work of the size of the fluid mesh and a reduction of the size of
// the multiplier per iteration, for every particle count. Assembled, an
// iteration is a sparse product over the multiplier DoFs alone; between
// ranks it exchanges only the values of particles whose points share a
// fluid node with a particle of the other rank, and CG adds two scalar
// reductions. The matrix is rebuilt when the particles move, from the
// coupling entries each rank holds (the points in its own cells): C as a
// Trilinos matrix with fluid rows, A = C^T diag(M_L^-1) C by Trilinos'
// product (TrilinosWrappers::SparseMatrix::Tmmult).
//
// Exactness. C is the condensed coupling (rows of periodic copies moved to
// their masters, Dirichlet rows dropped). The matrix-free operator was
// C_plain^T D M_L^-1 C_cond with D the distribution of the homogeneous
// constraints, and C_plain^T D = C_cond^T: the same operator, to round-off
// (tests/coupling/schur_matrix).
//
// Partition. All multiplier DoFs of a particle belong to one rank: the one
// that holds most of the particle's coupling points (the lowest such rank on
// a tie). So per-particle work (the blocks A_pp, R^T lambda, the particle's
// forces) needs no communication, and the result does not depend on which
// rank does it.
//
// A multiplier DoF whose coupling points touch Dirichlet nodes only has an
// empty row: the constraint cannot act there, and the run stops with a line
// naming the particle.
#pragma once

#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/mesh/fluid_field.h>
#include <dlmfd/particles/multiplier_support.h>

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace dlmfd
{
  class SchurMatrix
  {
  public:
    /// Partitions the multiplier DoFs and assembles A for the current
    /// coupling @p C of @p support with @p field.
    void reinit(const CouplingOperator &C, const MultiplierSupport &support, const FluidField<2> &field,
                MPI_Comm comm);

    /// dst = A src (distributed vectors on owned_dofs()).
    void vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const;

    const TrilinosWrappers::SparseMatrix &matrix() const { return A; }
    /// The multiplier DoFs of this rank, and the same as a list in the local order.
    const IndexSet                             &owned_dofs() const { return owned; }
    const std::vector<types::global_dof_index> &owned_list() const { return owned_indices; }
    /// The rank that works on particle p's multiplier DoFs.
    unsigned int owner(const unsigned int p) const { return particle_owner[p]; }
    MPI_Comm     communicator() const { return comm; }

    /// The diagonal of A on every rank.
    const Vector<double> &diagonal() const { return diagonal_values; }

    /// A distributed vector with this rank's entries of the replicated @p src.
    void restrict_to_owned(const Vector<double> &src, TrilinosWrappers::MPI::Vector &dst) const;
    /// The replicated vector of the distributed @p src, on every rank: one
    /// MPI_Allgatherv of the values, in the layout planned by reinit()
    /// (deal.II's conversion to a replicated vector plans an Epetra import
    /// with a replicated map per call).
    void gather(const TrilinosWrappers::MPI::Vector &src, Vector<double> &dst) const;

  private:
    MPI_Comm                             comm = MPI_COMM_SELF;
    IndexSet                             owned;
    std::vector<types::global_dof_index> owned_indices;
    std::vector<unsigned int>            particle_owner;
    // gather(): the owned DoFs of all ranks, rank after rank, and where each rank's start
    std::vector<types::global_dof_index> all_owned_indices;
    std::vector<int>                     owned_counts, owned_offsets;
    mutable std::vector<double>          gather_buffer;
    TrilinosWrappers::SparseMatrix       A;
    Vector<double>                       diagonal_values;
  };
} // namespace dlmfd
