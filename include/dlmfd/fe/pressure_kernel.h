// The kernel of the discrete gradient B^T of Q1-P0 on a uniform box, and the
// orthogonal projection that filters it out of the pressure and of the
// projection's right-hand side (doc/method.md, "The pressure kernel").
//
// In 2D the kernel of a closed box is the constant and the checkerboard
// (-1)^(i+j). In 3D it is larger, O(n) modes (../shared/DESIGN.md section 7):
// besides the constant, every field that is a checkerboard in two
// directions and anything along the third, (-1)^(i+j) g(k) and its two
// permutations, the full checkerboard (-1)^(i+j+k) counted in all three.
// Periodic directions with an odd number of cells, or open boundaries,
// remove some of them. So the candidates are the constant and, for each pair
// of directions (d1, d2) with the third direction e (2D: none), the
// generators
//   z_{d1 d2, m}(cell i) = (-1)^(i_d1 + i_d2) [i_e = m],   m < n_e (2D: one),
// of which those that B^T maps to zero span the kernel.
//
// The generators are never stored: K^T v (their inner products with v) is
// one pass over the cells, accumulating by cell index, and K c the same pass
// back, so the projection
//   v <- v - K G^+ K^T v,   G = K^T K (its pseudo-inverse: the three
//   families share the full checkerboard),
// costs two passes and one reduction of 1 + sum_e n_e numbers, and its memory
// is that of G, not of the vectors (a stored orthonormal basis would take
// 1 + 3n vectors of n^3 entries: 400 MB at 64^3).
#pragma once

#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  class PressureKernel
  {
  public:
    /// The kernel of @p gradient (B^T: pressure -> velocity) among the
    /// candidates above, for the P0 pressure @p dof_p on the uniform @p mesh.
    PressureKernel(const DoFHandler<dim> &dof_p, const FluidMesh<dim> &mesh,
                   const TrilinosWrappers::SparseMatrix &gradient, const IndexSet &owned_u);

    /// v <- v minus its orthogonal projection on the kernel.
    void remove_from(TrilinosWrappers::MPI::Vector &v) const;

    /// The dimension of the kernel (2D closed box: 2; 3D closed n^3: 3n - 1).
    unsigned int dimension() const { return rank; }

  private:
    /// The candidates' inner products with v: a[0] the constant's, then per
    /// family (pair of directions) its n_e generators.
    std::vector<double> inner_products(const TrilinosWrappers::MPI::Vector &v) const;
    /// v += K c.
    void add_combination(const std::vector<double> &c, TrilinosWrappers::MPI::Vector &v) const;
    /// Candidate k as a vector.
    void candidate(unsigned int k, TrilinosWrappers::MPI::Vector &z) const;

    MPI_Comm comm;
    /// Per owned cell: its local pressure index and the column of each family
    /// (candidate index) and its sign.
    struct Cell
    {
      unsigned int                              local;
      std::array<unsigned int, dim == 2 ? 1 : 3> column;
      std::array<double, dim == 2 ? 1 : 3>       sign;
    };
    std::vector<Cell>  cells;
    unsigned int       n_candidates = 0;
    std::vector<bool>  in_kernel; // per candidate
    FullMatrix<double> gram_pseudo_inverse;
    unsigned int       rank = 0;
  };
} // namespace dlmfd
