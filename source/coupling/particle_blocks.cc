#include <dlmfd/coupling/particle_blocks.h>

#include <algorithm>

namespace dlmfd
{
  void ParticleBlocks::update(const SchurMatrix &A, const MultiplierDofs &support)
  {
    // A's block of this rank with the entries between different particles
    // set to zero (the sparsity stays: it is A's)
    const SparseMatrix<double> &local = A.local_matrix();
    const auto                 &dofs  = A.owned_list();
    block_diagonal.clear();
    pattern.copy_from(local.get_sparsity_pattern());
    block_diagonal.reinit(pattern);
    block_diagonal.copy_from(local);
    for (unsigned int i = 0; i < block_diagonal.m(); ++i)
      {
        const unsigned int p = support.particle_of_dof(dofs[i]);
        for (auto entry = block_diagonal.begin(i); entry != block_diagonal.end(i); ++entry)
          if (support.particle_of_dof(dofs[entry->column()]) != p)
            entry->value() = 0.;
      }
    inverse.factorise(block_diagonal);
  }

  void ParticleBlocks::apply_inverse(const TrilinosWrappers::MPI::Vector &r, TrilinosWrappers::MPI::Vector &z,
                                     const double dt) const
  {
    AssertDimension(r.locally_owned_size(), inverse.size());
    AssertDimension(z.locally_owned_size(), inverse.size());
    if (inverse.size() == 0)
      return;
    inverse.solve(r.trilinos_vector()[0], z.trilinos_vector()[0]);
    z /= dt;
  }
} // namespace dlmfd
