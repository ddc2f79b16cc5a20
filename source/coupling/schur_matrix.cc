#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/schur_matrix.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <deal.II/base/mpi.h>

namespace dlmfd
{
  namespace
  {
    using Entry = CouplingMatrix::Entry;

    /// Entries travel between ranks as (row, column, value) triples of
    /// doubles (DoF indices are below 2^53: exact).
    void pack(std::vector<double> &buffer, const Entry &e)
    {
      buffer.push_back(static_cast<double>(e.fluid_dof));
      buffer.push_back(static_cast<double>(e.multiplier_dof));
      buffer.push_back(e.value);
    }

    /// Sends each rank's @p outgoing entries, appends what arrives to @p entries (in the order of the senders).
    void exchange(std::map<unsigned int, std::vector<double>> &outgoing, std::vector<Entry> &entries, const MPI_Comm comm)
    {
      for (const auto &[from, buffer] : Utilities::MPI::some_to_some(comm, outgoing))
        for (unsigned int k = 0; k + 2 < buffer.size(); k += 3)
          entries.push_back({static_cast<types::global_dof_index>(buffer[k]),
                             static_cast<types::global_dof_index>(buffer[k + 1]), buffer[k + 2]});
      outgoing.clear();
    }

    /// Which rank owns a fluid DoF: the owned ranges of the fluid DoFs are
    /// contiguous (p4est numbering), one per rank.
    class FluidRowOwners
    {
    public:
      FluidRowOwners(const IndexSet &owned, const MPI_Comm comm)
      {
        AssertThrow(owned.is_contiguous(), ExcMessage("coupling: the fluid DoFs of a rank are not one contiguous range"));
        const types::global_dof_index first = owned.n_elements() > 0 ? owned.nth_index_in_set(0) : 0;
        const auto firsts = Utilities::MPI::all_gather(comm, first);
        const auto sizes  = Utilities::MPI::all_gather(comm, owned.n_elements());
        for (unsigned int r = 0; r < firsts.size(); ++r)
          if (sizes[r] > 0)
            ranges.push_back({firsts[r], firsts[r] + sizes[r], r});
        std::sort(ranges.begin(), ranges.end(), [](const auto &a, const auto &b) { return a.begin < b.begin; });
      }

      unsigned int operator()(const types::global_dof_index row) const
      {
        const auto next = std::upper_bound(ranges.begin(), ranges.end(), row,
                                           [](const types::global_dof_index i, const auto &r) { return i < r.begin; });
        AssertThrow(next != ranges.begin() && row < std::prev(next)->end,
                    ExcMessage("coupling: a fluid row that no rank owns"));
        return std::prev(next)->rank;
      }

    private:
      struct Range
      {
        types::global_dof_index begin, end;
        unsigned int            rank;
      };
      std::vector<Range> ranges;
    };

    /// Calls action(begin, end) for each run of @p entries with one fluid row.
    template <typename Action>
    void for_each_row(const std::vector<Entry> &entries, const Action &action)
    {
      for (unsigned int begin = 0; begin < entries.size();)
        {
          unsigned int end = begin + 1;
          while (end < entries.size() && entries[end].fluid_dof == entries[begin].fluid_dof)
            ++end;
          action(begin, end);
          begin = end;
        }
    }

    /// The connected components of the particles under @p pairs: for each
    /// particle the smallest particle of its component.
    std::vector<unsigned int> particle_clusters(const unsigned int n_particles, const std::vector<unsigned int> &pairs)
    {
      std::vector<unsigned int> root(n_particles);
      for (unsigned int p = 0; p < n_particles; ++p)
        root[p] = p;
      const auto find = [&](unsigned int p) {
        while (root[p] != p)
          p = root[p] = root[root[p]];
        return p;
      };
      for (unsigned int k = 0; k + 1 < pairs.size(); k += 2)
        {
          const unsigned int a = find(pairs[k]), b = find(pairs[k + 1]);
          root[std::max(a, b)] = std::min(a, b);
        }
      for (unsigned int p = 0; p < n_particles; ++p)
        root[p] = find(p);
      return root;
    }
  } // namespace

  void SchurMatrix::reinit(const CouplingMatrix &C, const MultiplierDofs &support, const IndexSet &fluid_owned,
                           const TrilinosWrappers::MPI::Vector &inverse_lumped_mass, const MPI_Comm communicator)
  {
    comm                     = communicator;
    const unsigned int rank  = Utilities::MPI::this_mpi_process(comm);
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int n     = support.n_dofs();

    // 1. the complete fluid rows on their owners, scaled by M_L^-1/2
    const FluidRowOwners row_owner(fluid_owned, comm);
    std::vector<Entry>   rows;
    {
      std::map<unsigned int, std::vector<double>> outgoing;
      for (const auto &e : C.condensed_entries())
        if (fluid_owned.is_element(e.fluid_dof))
          rows.push_back(e);
        else
          pack(outgoing[row_owner(e.fluid_dof)], e);
      exchange(outgoing, rows, comm);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const Entry &a, const Entry &b) {
      return a.fluid_dof < b.fluid_dof || (a.fluid_dof == b.fluid_dof && a.multiplier_dof < b.multiplier_dof);
    });
    {
      std::vector<Entry> merged;
      for (const auto &e : rows)
        if (!merged.empty() && merged.back().fluid_dof == e.fluid_dof && merged.back().multiplier_dof == e.multiplier_dof)
          merged.back().value += e.value;
        else
          merged.push_back(e);
      rows.swap(merged);
    }
    const types::global_dof_index first_owned_row = fluid_owned.n_elements() > 0 ? fluid_owned.nth_index_in_set(0) : 0;
    const double                 *inverse_mass    = inverse_lumped_mass.trilinos_vector()[0];
    for (auto &e : rows)
      e.value *= std::sqrt(inverse_mass[e.fluid_dof - first_owned_row]);

    // 2. the clusters: the pairs of particles that share a row, from every rank
    const auto        &count       = C.local_points_per_particle();
    const unsigned int n_particles = count.size();
    std::vector<unsigned int> pairs, in_row;
    for_each_row(rows, [&](const unsigned int begin, const unsigned int end) {
      in_row.clear();
      for (unsigned int k = begin; k < end; ++k)
        in_row.push_back(support.particle_of_dof(rows[k].multiplier_dof));
      std::sort(in_row.begin(), in_row.end());
      in_row.erase(std::unique(in_row.begin(), in_row.end()), in_row.end());
      for (unsigned int a = 0; a < in_row.size(); ++a)
        for (unsigned int b = a + 1; b < in_row.size(); ++b)
          {
            pairs.push_back(in_row[a]);
            pairs.push_back(in_row[b]);
          }
    });
    std::vector<unsigned int> all_pairs;
    for (const auto &of_rank : Utilities::MPI::all_gather(comm, pairs))
      all_pairs.insert(all_pairs.end(), of_rank.begin(), of_rank.end());
    const std::vector<unsigned int> cluster = particle_clusters(n_particles, all_pairs);

    // the owner of a cluster: the most coupling points, the lowest rank on a tie
    std::vector<unsigned long> key(n_particles, 0);
    for (unsigned int p = 0; p < n_particles; ++p)
      key[cluster[p]] += count[p];
    for (auto &k : key)
      k = k * ranks + (ranks - 1 - rank);
    Utilities::MPI::max(key, comm, key);
    particle_owner.resize(n_particles);
    std::vector<unsigned int> cluster_size(n_particles, 0);
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        particle_owner[p] = ranks - 1 - key[cluster[p]] % ranks;
        ++cluster_size[cluster[p]];
      }
    n_clusters = std::count_if(cluster_size.begin(), cluster_size.end(), [](const unsigned int s) { return s > 0; });
    largest    = n_particles > 0 ? *std::max_element(cluster_size.begin(), cluster_size.end()) : 0;

    // 3. each row to the owner of its cluster
    std::vector<Entry> local_rows;
    {
      std::map<unsigned int, std::vector<double>> outgoing;
      for_each_row(rows, [&](const unsigned int begin, const unsigned int end) {
        const unsigned int owner = particle_owner[support.particle_of_dof(rows[begin].multiplier_dof)];
        for (unsigned int k = begin; k < end; ++k)
          if (owner == rank)
            local_rows.push_back(rows[k]);
          else
            pack(outgoing[owner], rows[k]);
      });
      exchange(outgoing, local_rows, comm);
    }

    // the DoFs of this rank, and where gather() puts each rank's values
    owned = IndexSet(n);
    std::vector<int> local_of(n, -1);
    owned_indices.clear();
    for (types::global_dof_index j = 0; j < n; ++j)
      if (particle_owner[support.particle_of_dof(j)] == rank)
        {
          local_of[j] = owned_indices.size();
          owned_indices.push_back(j);
        }
    owned.add_indices(owned_indices.begin(), owned_indices.end());
    owned.compress();
    layout_vector.reinit(owned, comm);
    {
      const int local = static_cast<int>(owned_indices.size());
      owned_counts.resize(ranks);
      MPI_Allgather(&local, 1, MPI_INT, owned_counts.data(), 1, MPI_INT, comm);
      owned_offsets.assign(ranks + 1, 0);
      for (unsigned int r = 0; r < ranks; ++r)
        owned_offsets[r + 1] = owned_offsets[r] + owned_counts[r];
      all_owned_indices.resize(owned_offsets[ranks]);
      MPI_Allgatherv(owned_indices.data(), local, DEAL_II_DOF_INDEX_MPI_TYPE, all_owned_indices.data(),
                     owned_counts.data(), owned_offsets.data(), DEAL_II_DOF_INDEX_MPI_TYPE, comm);
      gather_buffer.resize(owned_offsets[ranks]);
    }

    // the plan of sum_to_owners(): the DoFs of the points in this rank's
    // cells that another rank owns
    {
      std::vector<char>                                            seen(n, 0);
      std::map<unsigned int, std::vector<types::global_dof_index>> to_send;
      for (const auto &e : C.plain_entries())
        if (!seen[e.multiplier_dof])
          {
            seen[e.multiplier_dof] = 1;
            const unsigned int owner = particle_owner[support.particle_of_dof(e.multiplier_dof)];
            if (owner != rank)
              to_send[owner].push_back(e.multiplier_dof);
          }
      sent_dofs.assign(to_send.begin(), to_send.end());
      received_dofs.clear();
      for (const auto &[from, dofs] : Utilities::MPI::some_to_some(comm, to_send))
        {
          std::vector<unsigned int> local(dofs.size());
          for (unsigned int k = 0; k < dofs.size(); ++k)
            {
              AssertThrow(local_of[dofs[k]] >= 0, ExcMessage("coupling: a rank was sent a multiplier DoF it does not own"));
              local[k] = local_of[dofs[k]];
            }
          received_dofs.emplace_back(from, std::move(local));
        }
      send_buffers.resize(sent_dofs.size());
      receive_buffers.resize(received_dofs.size());
      for (unsigned int r = 0; r < received_dofs.size(); ++r)
        receive_buffers[r].resize(received_dofs[r].second.size());
    }

    // 4. this rank's block, A_ij = sum_r c_ri c_rj over the (scaled) rows r
    // it holds, row i of A at a time (Gustavson): the rows r that column i
    // of C has entries in, then their entries j
    const unsigned int        n_local = owned_indices.size();
    std::vector<unsigned int> entry_column(local_rows.size()), row_of_entry(local_rows.size());
    std::vector<unsigned int> row_begin;
    for_each_row(local_rows, [&](const unsigned int begin, const unsigned int end) {
      for (unsigned int k = begin; k < end; ++k)
        {
          AssertThrow(local_of[local_rows[k].multiplier_dof] >= 0,
                      ExcMessage("coupling: a fluid row reached a rank that does not own all its multiplier DoFs"));
          entry_column[k] = local_of[local_rows[k].multiplier_dof];
          row_of_entry[k] = row_begin.size();
        }
      row_begin.push_back(begin);
    });
    row_begin.push_back(local_rows.size());
    std::vector<unsigned int> column_begin(n_local + 1, 0), column_entries(local_rows.size());
    for (const unsigned int j : entry_column)
      ++column_begin[j + 1];
    for (unsigned int j = 0; j < n_local; ++j)
      column_begin[j + 1] += column_begin[j];
    {
      std::vector<unsigned int> next(column_begin.begin(), column_begin.end() - 1);
      for (unsigned int k = 0; k < local_rows.size(); ++k)
        column_entries[next[entry_column[k]]++] = k;
    }
    using size_type = SparseMatrix<double>::size_type;
    std::vector<std::vector<size_type>> A_columns(n_local);
    std::vector<std::vector<double>>    A_values(n_local);
    std::vector<double>                 sum(n_local, 0.);
    std::vector<int>                    touched_by(n_local, -1);
    std::vector<unsigned int>           row_lengths(n_local);
    for (unsigned int i = 0; i < n_local; ++i)
      {
        auto &columns = A_columns[i];
        for (unsigned int c = column_begin[i]; c < column_begin[i + 1]; ++c)
          {
            const unsigned int k_i = column_entries[c], r = row_of_entry[k_i];
            for (unsigned int k_j = row_begin[r]; k_j < row_begin[r + 1]; ++k_j)
              {
                const unsigned int j = entry_column[k_j];
                if (touched_by[j] != static_cast<int>(i))
                  {
                    touched_by[j] = i;
                    sum[j]        = 0.;
                    columns.push_back(j);
                  }
                sum[j] += local_rows[k_i].value * local_rows[k_j].value;
              }
          }
        std::sort(columns.begin(), columns.end());
        for (const auto j : columns)
          A_values[i].push_back(sum[j]);
        row_lengths[i] = std::max<unsigned int>(columns.size(), 1);
      }
    A.clear();
    pattern.reinit(n_local, n_local, row_lengths);
    for (unsigned int i = 0; i < n_local; ++i)
      {
        pattern.add(i, i); // deal.II keeps the diagonal of a square pattern first
        pattern.add_entries(i, A_columns[i].begin(), A_columns[i].end(), true);
      }
    pattern.compress();
    A.reinit(pattern);
    for (unsigned int i = 0; i < n_local; ++i)
      if (!A_columns[i].empty())
        A.set(i, A_columns[i].size(), A_columns[i].data(), A_values[i].data(), false);
    work_in.reinit(n_local);
    work_out.reinit(n_local);

    // the diagonal, and the DoFs the constraint cannot reach: those of a body in contact with a
    // wall whose points lie in the wall's cells beyond its surface (a body beyond the contact
    // overlap limit has stopped the run before: the overlap check). Their rows become the
    // identity, their multiplier 0.
    TrilinosWrappers::MPI::Vector d(layout_vector), r(layout_vector);
    double                       *d_values = d.trilinos_vector()[0];
    double                       *r_values = r.trilinos_vector()[0];
    unreachable_local.clear();
    std::vector<types::global_dof_index> mine;
    for (unsigned int l = 0; l < n_local; ++l)
      {
        d_values[l] = A.diag_element(l);
        r_values[l] = 1.;
        if (!(d_values[l] > 0.))
          {
            A.set(l, l, 1.);
            d_values[l] = 1.;
            r_values[l] = 0.;
            unreachable_local.push_back(l);
            mine.push_back(owned_indices[l]);
          }
      }
    unreachable.clear();
    for (const auto &part : Utilities::MPI::all_gather(comm, mine))
      unreachable.insert(unreachable.end(), part.begin(), part.end());
    std::sort(unreachable.begin(), unreachable.end());
    gather(d, diagonal_values);
    gather(r, reachable_values);
  }

  void SchurMatrix::mask(TrilinosWrappers::MPI::Vector &v) const
  {
    double *values = v.trilinos_vector()[0];
    for (const unsigned int l : unreachable_local)
      values[l] = 0.;
  }

  void SchurMatrix::factorise(const std::string &name)
  {
    unsigned int failed = 0;
    if (A.m() > 0)
      try
        {
          inverse.factorise(A);
        }
      catch (const std::exception &)
        {
          failed = 1;
        }
    if (Utilities::MPI::max(failed, comm) > 0)
      throw RunError("the Schur complement C^T M_L^-1 C of the " + name +
                     " multiplier is singular (KLU): more multiplier DoFs than fluid nodes they reach");
  }

  void SchurMatrix::vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const
  {
    AssertDimension(src.locally_owned_size(), A.m());
    AssertDimension(dst.locally_owned_size(), A.m());
    if (A.m() == 0)
      return;
    const double *s = src.trilinos_vector()[0];
    std::copy(s, s + A.m(), work_in.begin());
    A.vmult(work_out, work_in);
    std::copy(work_out.begin(), work_out.end(), dst.trilinos_vector()[0]);
  }

  void SchurMatrix::solve(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const
  {
    AssertDimension(src.locally_owned_size(), A.m());
    AssertDimension(dst.locally_owned_size(), A.m());
    if (A.m() == 0)
      return;
    inverse.solve(src.trilinos_vector()[0], dst.trilinos_vector()[0]);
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

  void SchurMatrix::sum_to_owners(const Vector<double> &partial, TrilinosWrappers::MPI::Vector &dst) const
  {
    AssertDimension(dst.locally_owned_size(), owned_indices.size());
    const int                tag = 7201;
    std::vector<MPI_Request> requests(sent_dofs.size() + received_dofs.size());
    for (unsigned int r = 0; r < received_dofs.size(); ++r)
      MPI_Irecv(receive_buffers[r].data(), receive_buffers[r].size(), MPI_DOUBLE, received_dofs[r].first, tag, comm,
                &requests[r]);
    for (unsigned int r = 0; r < sent_dofs.size(); ++r)
      {
        send_buffers[r].resize(sent_dofs[r].second.size());
        for (unsigned int k = 0; k < sent_dofs[r].second.size(); ++k)
          send_buffers[r][k] = partial(sent_dofs[r].second[k]);
        MPI_Isend(send_buffers[r].data(), send_buffers[r].size(), MPI_DOUBLE, sent_dofs[r].first, tag, comm,
                  &requests[received_dofs.size() + r]);
      }
    double *values = dst.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned_indices.size(); ++l)
      values[l] = partial(owned_indices[l]);
    MPI_Waitall(requests.size(), requests.data(), MPI_STATUSES_IGNORE);
    // in the order of the sending ranks: the same sum on every partition of the same ranks
    for (unsigned int r = 0; r < received_dofs.size(); ++r)
      for (unsigned int k = 0; k < received_dofs[r].second.size(); ++k)
        values[received_dofs[r].second[k]] += receive_buffers[r][k];
  }

  void SchurMatrix::restrict_to_owned(const Vector<double> &src, TrilinosWrappers::MPI::Vector &dst) const
  {
    dst.reinit(layout_vector, true);
    double *values = dst.trilinos_vector()[0];
    for (unsigned int l = 0; l < owned_indices.size(); ++l)
      values[l] = src(owned_indices[l]);
  }
} // namespace dlmfd
