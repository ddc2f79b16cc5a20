#include <dlmfd/coupling/particle_blocks.h>

#include <Epetra_CrsMatrix.h>

namespace dlmfd
{
  void ParticleBlocks::update(const SchurMatrix &A, const MultiplierSupport &support)
  {
    // A with the entries between different particles set to zero (the
    // sparsity stays: it is A's)
    block_diagonal.copy_from(A.matrix());
    const Epetra_CrsMatrix &M = A.matrix().trilinos_matrix();
    for (int row = 0; row < M.NumMyRows(); ++row)
      {
        int     n_entries;
        double *values;
        int    *columns;
        M.ExtractMyRowView(row, n_entries, values, columns);
        const auto         i = M.RowMap().GID(row);
        const unsigned int p = support.particle_of_dof(i);
        for (int k = 0; k < n_entries; ++k)
          if (const auto j = M.ColMap().GID(columns[k]); support.particle_of_dof(j) != p)
            block_diagonal.set(i, j, 0.);
      }
    block_diagonal.compress(VectorOperation::insert);
    inverse.initialize(block_diagonal);
  }

  void ParticleBlocks::apply_inverse(const TrilinosWrappers::MPI::Vector &r, TrilinosWrappers::MPI::Vector &z,
                                     const double dt) const
  {
    inverse.vmult(z, r);
    z /= dt;
  }
} // namespace dlmfd
