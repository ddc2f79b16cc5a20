#include <dlmfd/coupling/particle_blocks.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include <Epetra_CrsMatrix.h>

namespace dlmfd
{
  void ParticleBlocks::update(const SchurMatrix &schur, const MultiplierSupport &support,
                              const unsigned int n_particles)
  {
    const Epetra_CrsMatrix &A    = schur.matrix().trilinos_matrix();
    const auto             &rows = A.RowMap();
    const unsigned int      rank = Utilities::MPI::this_mpi_process(schur.communicator());
    const unsigned int      n_c  = support.n_components();

    // the owned particles' DoFs per component, and each DoF's place in its block
    particles.clear();
    std::vector<int> first_block(n_particles, -1);
    for (unsigned int p = 0; p < n_particles; ++p)
      if (schur.owner(p) == rank)
        {
          first_block[p] = particles.size() * n_c;
          particles.push_back(p);
        }
    blocks.assign(particles.size() * n_c, Block());
    // local: the index in the vectors (the place in the owned list);
    // matrix_rows: the row in A's own local numbering
    std::vector<int>                       place(support.n_dofs(), -1);
    std::vector<std::vector<int>>          matrix_rows(blocks.size());
    const auto                            &owned = schur.owned_list();
    for (unsigned int l = 0; l < owned.size(); ++l)
      {
        const auto         j = owned[l];
        const unsigned int b = first_block[support.particle_of_dof(j)] + support.component_of_dof(j);
        place[j]             = blocks[b].local.size();
        blocks[b].local.push_back(l);
        matrix_rows[b].push_back(rows.LID(static_cast<int>(j)));
      }

    for (unsigned int b = 0; b < blocks.size(); ++b)
      {
        auto              &block = blocks[b];
        const unsigned int n     = block.local.size();
        LAPACKFullMatrix<double> F(n, n);
        for (unsigned int i = 0; i < n; ++i)
          {
            int     n_entries;
            double *values;
            int    *columns;
            const int error = A.ExtractMyRowView(matrix_rows[b][i], n_entries, values, columns);
            AssertThrow(error == 0, ExcMessage("particle blocks: a row of the Schur matrix is not on its owner"));
            for (int k = 0; k < n_entries; ++k)
              {
                const int j = A.ColMap().GID(columns[k]);
                if (support.particle_of_dof(j) == particles[b / n_c] && support.component_of_dof(j) == b % n_c)
                  F(i, place[j]) = values[k];
              }
          }
        block.inverse_diagonal.reinit(n);
        for (unsigned int i = 0; i < n; ++i)
          block.inverse_diagonal(i) = F(i, i) > 0 ? 1. / F(i, i) : 0.;
        F.set_property(LAPACKSupport::symmetric);
        try
          {
            F.invert(); // Cholesky, then its inverse
            block.inverse.reinit(n, n); // (the assignment copies, it does not resize)
            block.inverse    = F;
            block.factorised = true;
          }
        catch (...)
          {
            // a multiplier DoF with no free node (a particle against a
            // wall): its block is singular; Jacobi for this block
            block.factorised = false;
          }
      }
  }

  void ParticleBlocks::apply_inverse(const TrilinosWrappers::MPI::Vector &r, TrilinosWrappers::MPI::Vector &z,
                                     const double dt) const
  {
    const double *r_values = r.trilinos_vector()[0];
    double       *z_values = z.trilinos_vector()[0];
    for (const auto &block : blocks)
      {
        const unsigned int n = block.local.size();
        in.reinit(n, true);
        out.reinit(n, true);
        for (unsigned int i = 0; i < n; ++i)
          in(i) = r_values[block.local[i]];
        if (block.factorised)
          block.inverse.vmult(out, in);
        else
          for (unsigned int i = 0; i < n; ++i)
            out(i) = block.inverse_diagonal(i) * in(i);
        for (unsigned int i = 0; i < n; ++i)
          z_values[block.local[i]] = out(i) / dt;
      }
  }
} // namespace dlmfd
