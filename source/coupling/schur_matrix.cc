#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/schur_matrix.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Vector.h>

#include <cmath>
#include <cstdio>
#include <map>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

namespace dlmfd
{
  namespace
  {
    /// The fluid rows this rank owns that have coupling entries on any
    /// rank: its own rows among @p entries, and those in which other ranks
    /// have entries (each rank sends those rows to their owner).
    IndexSet rows_with_entries(const std::vector<CouplingOperator::Entry> &entries, const IndexSet &fluid_owned,
                               const MPI_Comm comm)
    {
      IndexSet                                                  rows(fluid_owned.size());
      const std::vector<IndexSet>                               owned_by = Utilities::MPI::all_gather(comm, fluid_owned);
      std::map<unsigned int, std::vector<types::global_dof_index>> elsewhere;
      unsigned int                                              owner = 0;
      for (unsigned int k = 0; k < entries.size(); ++k)
        {
          const auto row = entries[k].fluid_dof;
          if (k > 0 && entries[k - 1].fluid_dof == row)
            continue;
          if (fluid_owned.is_element(row))
            rows.add_index(row);
          else
            {
              // the entries are sorted by row: the owner changes rarely
              if (!owned_by[owner].is_element(row))
                for (owner = 0; owner < owned_by.size() && !owned_by[owner].is_element(row); ++owner)
                  ;
              AssertThrow(owner < owned_by.size(), ExcMessage("coupling: a fluid row that no rank owns"));
              elsewhere[owner].push_back(row);
            }
        }
      for (const auto &[rank, received] : Utilities::MPI::some_to_some(comm, elsewhere))
        for (const auto row : received)
          rows.add_index(row);
      rows.compress();
      return rows;
    }
  } // namespace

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
    {
      // where gather() puts each rank's values
      const int local = static_cast<int>(owned_indices.size());
      owned_counts.resize(ranks);
      MPI_Allgather(&local, 1, MPI_INT, owned_counts.data(), 1, MPI_INT, comm);
      owned_offsets.assign(ranks + 1, 0);
      for (unsigned int r = 0; r < ranks; ++r)
        owned_offsets[r + 1] = owned_offsets[r] + owned_counts[r];
      all_owned_indices.resize(owned_offsets[ranks]);
      MPI_Allgatherv(owned_indices.data(), local, DEAL_II_DOF_INDEX_MPI_TYPE,
                     all_owned_indices.data(), owned_counts.data(), owned_offsets.data(),
                     DEAL_II_DOF_INDEX_MPI_TYPE, comm);
      gather_buffer.resize(owned_offsets[ranks]);
    }

    // C (condensed) as a matrix with the fluid rows it has entries in: each
    // rank adds the entries of its points, some of them in rows another
    // rank owns. Only the rows with entries: a matrix over all fluid rows
    // made the assembly cost grow with the mesh, not with the particles.
    const auto    &entries     = C.condensed_entries(); // sorted by row, then column
    const IndexSet fluid_owned = field.dof_handler->locally_owned_dofs();
    const IndexSet rows        = rows_with_entries(entries, fluid_owned, comm);
    TrilinosWrappers::SparsityPattern    pattern(rows, owned, comm);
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

    // A = C^T diag(M_L^-1) C (M_L^-1 = 0 on constrained rows: they carry no
    // entries anyway) as (M_L^-1/2 C)^T (M_L^-1/2 C): Tmmult's own scaling
    // vector assumes a contiguous row range, and these rows are not one.
    // The rows are scaled in place in the Epetra matrix (deal.II gives it
    // only as const; its structure does not change).
    auto         &epetra_coupling = const_cast<Epetra_CrsMatrix &>(coupling.trilinos_matrix());
    Epetra_Vector root(epetra_coupling.RowMap());
    for (int l = 0; l < root.MyLength(); ++l)
      root[l] = std::sqrt((*field.inverse_lumped_mass)(epetra_coupling.RowMap().GID(l)));
    AssertThrow(epetra_coupling.LeftScale(root) == 0, ExcMessage("scaling the coupling matrix failed"));
    coupling.Tmmult(A, coupling);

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
    gather(d, diagonal_values);
  }

  void SchurMatrix::vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const
  {
    A.vmult(dst, src);
  }

  void SchurMatrix::gather(const TrilinosWrappers::MPI::Vector &src, Vector<double> &dst) const
  {
    const int local = static_cast<int>(owned_indices.size());
    MPI_Allgatherv(src.trilinos_vector()[0], local, MPI_DOUBLE, gather_buffer.data(), owned_counts.data(),
                   owned_offsets.data(), MPI_DOUBLE, comm);
    dst.reinit(all_owned_indices.size());
    for (unsigned int k = 0; k < all_owned_indices.size(); ++k)
      dst(all_owned_indices[k]) = gather_buffer[k];
  }

  void SchurMatrix::restrict_to_owned(const Vector<double> &src, TrilinosWrappers::MPI::Vector &dst) const
  {
    dst.reinit(owned, comm, true);
    double *values = dst.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned_indices.size(); ++l)
      values[l] = src(owned_indices[l]);
  }
} // namespace dlmfd
