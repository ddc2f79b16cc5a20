// The fast diagonalisation solve (mesh/fast_diagonalisation.h) of an FE
// operator on the uniform box, applied to Trilinos vectors: the implicit
// diffusion step M/dt + c K of a Q1 field (one solve per velocity
// component) and the projection's B M_L^-1 B^T on the P0 pressure.
//
// Each free DoF is sent to the rank that holds its grid row (one
// all-to-all), the grid is solved row-distributed (see there) and the
// results go back to the DoFs' owners. Constrained DoFs, whose rows the
// assembly leaves diagonal, are divided by that diagonal.
//
// The factories return null where the operator is not a tensor product on
// the free nodes (a mesh that is not a uniform box, or constraints that do
// not make the free nodes of a field a tensor product of ranges). They
// compare the solve with the assembled matrix once, on a random vector:
// exact() says whether it is the matrix's inverse to round-off (then CG
// converges in one iteration) or, as with a consistent stiffness and a
// lumped mass, a spectrally close preconditioner.
#pragma once

#include <dlmfd/mesh/fast_diagonalisation.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  class GridSolver
  {
  public:
    /// M/dt + c K of a Q1 field (FE_Q or FE_Q^dim) with the matrix @p A
    /// assembled from them, @p lumped_mass for M (else consistent). The
    /// stiffness' transverse mass is taken to be M: exact for Gauss with a
    /// consistent M and for the trapezoidal rule with a lumped one.
    template <int dim>
    static std::unique_ptr<GridSolver> diffusion(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                                 const FluidMesh<dim> &mesh, const TrilinosWrappers::SparseMatrix &A,
                                                 double dt, double c, bool lumped_mass);

    /// B M_L^-1 B^T (the matrix @p S) of the P0 pressure @p dof_p, with the
    /// velocity's DoFs and constraints (its fixed nodes are not corrected).
    template <int dim>
    static std::unique_ptr<GridSolver> pressure(const DoFHandler<dim> &dof_p, const DoFHandler<dim> &dof_u,
                                                const AffineConstraints<double> &constraints_u,
                                                const FluidMesh<dim> &mesh, const TrilinosWrappers::SparseMatrix &S);

    /// dst = A^-1 src (a generalised inverse on the pressure's null vectors).
    void vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const;

    /// Whether the solve is A's inverse to round-off (see above).
    bool exact() const { return relative_residual < 1e-8; }
    /// |A x - b| / |b| of the solve on a random b, measured at set-up.
    double measured_relative_residual() const { return relative_residual; }
    /// e.g. "DST-I x DST-I" per block, for logs and tests.
    std::string description() const;

  private:
    GridSolver() = default;
    void check_against(const TrilinosWrappers::SparseMatrix &A, const IndexSet &owned, MPI_Comm comm);

    MPI_Comm comm = MPI_COMM_SELF;
    /// One solve per block (velocity component, or the one scalar field).
    std::vector<std::unique_ptr<FastDiagonalisation>> blocks;
    /// This rank's owned free DoFs: position in the local array, block, and
    /// grid point among the block's free points: its index within its row
    /// (the directions but the last, the first fastest) and its row (the
    /// index along the last direction).
    struct FreeDof
    {
      unsigned int local, block, in_row, row;
    };
    std::vector<FreeDof> owned_free;
    /// Owned constrained DoFs: position in the local array and 1/A_ii.
    std::vector<std::pair<unsigned int, double>> owned_fixed;
    /// owned_free in the order of the ranks they go to, the counts of the
    /// exchange, and where the received entries go (block, position in its rows).
    std::vector<unsigned int>                          send_order;
    std::vector<int>                                   send_counts, send_offsets, receive_counts, receive_offsets;
    std::vector<std::pair<unsigned int, unsigned int>> receive_targets;
    double                                             relative_residual = 1.;
    mutable std::vector<double>                        send, receive;
    mutable std::vector<std::vector<double>>           rows; // per block: this rank's grid rows

    template <int dim>
    friend struct GridSolverBuilder;
  };
} // namespace dlmfd
