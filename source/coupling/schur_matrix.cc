#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/schur_matrix.h>

#include <cstdio>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

namespace dlmfd
{
  void SchurMatrix::reinit(const CouplingOperator &C, const MultiplierSupport &support, const FluidField<2> &field,
                           const MPI_Comm communicator)
  {
    comm                     = communicator;
    const unsigned int rank  = Utilities::MPI::this_mpi_process(comm);
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int n     = support.n_dofs();

    // the owner of each particle: the most coupling points, the lowest rank on a tie
    const auto                &count = C.local_points_per_particle();
    std::vector<unsigned long> key(count.size());
    for (unsigned int p = 0; p < count.size(); ++p)
      key[p] = static_cast<unsigned long>(count[p]) * ranks + (ranks - 1 - rank);
    Utilities::MPI::max(key, comm, key);
    particle_owner.resize(count.size());
    for (unsigned int p = 0; p < count.size(); ++p)
      particle_owner[p] = ranks - 1 - key[p] % ranks;
    owned = IndexSet(n);
    for (types::global_dof_index j = 0; j < n; ++j)
      if (particle_owner[support.particle_of_dof(j)] == rank)
        owned.add_index(j);
    owned.compress();
    owned.fill_index_vector(owned_indices);

    // C (condensed) as a matrix with the fluid's rows: each rank adds the
    // entries of its points, some of them in rows another rank owns
    const auto                          &entries = C.condensed_entries(); // sorted by row, then column
    const IndexSet                       fluid_owned = field.dof_handler->locally_owned_dofs();
    TrilinosWrappers::SparsityPattern    pattern(fluid_owned, owned, comm);
    std::vector<types::global_dof_index> columns;
    std::vector<double>                  values;
    auto for_each_row = [&](const auto &action) {
      for (unsigned int k = 0; k < entries.size();)
        {
          const auto row = entries[k].fluid_dof;
          columns.clear();
          values.clear();
          for (; k < entries.size() && entries[k].fluid_dof == row; ++k)
            {
              columns.push_back(entries[k].multiplier_dof);
              values.push_back(entries[k].value);
            }
          action(row);
        }
    };
    for_each_row([&](const types::global_dof_index row) {
      pattern.add_entries(row, columns.begin(), columns.end(), true);
    });
    pattern.compress();
    TrilinosWrappers::SparseMatrix coupling(pattern);
    for_each_row([&](const types::global_dof_index row) {
      coupling.add(row, columns.size(), columns.data(), values.data(), false, true);
    });
    coupling.compress(VectorOperation::add);

    // A = C^T diag(M_L^-1) C (M_L^-1 = 0 on constrained rows: they carry no entries anyway)
    coupling.Tmmult(A, coupling, *field.inverse_lumped_mass);

    // the diagonal, and a DoF the constraint cannot reach (collectively:
    // every rank stops with the same line)
    TrilinosWrappers::MPI::Vector d(owned, comm);
    double                       *d_values = d.trilinos_vector()[0];
    long                          empty    = -1;
    for (unsigned int l = 0; l < owned_indices.size(); ++l)
      {
        d_values[l] = A.diag_element(owned_indices[l]);
        if (!(d_values[l] > 0.) && empty < 0)
          empty = owned_indices[l];
      }
    empty = Utilities::MPI::max(empty, comm);
    if (empty >= 0)
      {
        char m[256];
        std::snprintf(m, sizeof(m),
                      "multiplier DoF %ld of particle %u couples to no free fluid node (its points touch only "
                      "Dirichlet nodes: a particle on or beyond a wall)",
                      empty, support.particle_of_dof(empty));
        throw RunError(m);
      }
    diagonal_values = Vector<double>(d);
  }

  void SchurMatrix::vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const
  {
    A.vmult(dst, src);
  }

  void SchurMatrix::restrict_to_owned(const Vector<double> &src, TrilinosWrappers::MPI::Vector &dst) const
  {
    dst.reinit(owned, comm, true);
    double *values = dst.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned_indices.size(); ++l)
      values[l] = src(owned_indices[l]);
  }
} // namespace dlmfd
