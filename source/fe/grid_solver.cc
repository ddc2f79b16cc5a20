#include <dlmfd/fe/grid_solver.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace dlmfd
{
  template <int dim>
  struct GridSolverBuilder
  {
    const FluidMesh<dim> &mesh;
    MPI_Comm              comm;
    double                h = 1.;
    Point<dim>            origin;
    unsigned int          n_cells[dim] = {};

    explicit GridSolverBuilder(const FluidMesh<dim> &mesh)
      : mesh(mesh)
      , comm(mesh.communicator())
      , h(mesh.cell_size())
    {
      // the box: its lower corner and cells per direction
      double low[dim], high[dim];
      for (unsigned int d = 0; d < dim; ++d)
        {
          low[d]  = std::numeric_limits<double>::max();
          high[d] = -std::numeric_limits<double>::max();
        }
      for (const auto &cell : mesh.triangulation().active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int d = 0; d < dim; ++d)
              {
                low[d]  = std::min(low[d], cell->vertex(v)[d]);
                high[d] = std::max(high[d], cell->vertex(v)[d]);
              }
      for (unsigned int d = 0; d < dim; ++d)
        {
          origin[d]  = Utilities::MPI::min(low[d], comm);
          n_cells[d] = static_cast<unsigned int>(std::lround((Utilities::MPI::max(high[d], comm) - origin[d]) / h));
        }
    }

    /// Whether the mesh is the full uniform box of n_cells[0] x ... cells.
    bool is_uniform_box() const
    {
      std::size_t n = 1;
      for (unsigned int d = 0; d < dim; ++d)
        n *= n_cells[d];
      return mesh.triangulation().n_global_active_cells() == n;
    }

    /// The grid index of a point on the nodes (or, shifted by h/2, cells).
    bool grid_index(const Point<dim> &x, const double shift, std::array<unsigned int, dim> &ij) const
    {
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double s = (x[d] - origin[d]) / h - shift;
          const long   k = std::lround(s);
          if (std::abs(s - k) > 1e-6 || k < 0)
            return false;
          ij[d] = static_cast<unsigned int>(k);
        }
      return true;
    }

    /// The flat index of grid point ij among the points n[0] x n[1] ..., the first fastest.
    static std::size_t flat(const std::array<unsigned int, dim> &ij, const std::array<unsigned int, dim> &n)
    {
      std::size_t k = 0;
      for (unsigned int d = dim; d-- > 0;)
        k = k * n[d] + ij[d];
      return k;
    }

    /// (index within the row, row) of a point ij among the free points of the lines.
    static std::pair<unsigned int, unsigned int> row_position(const std::array<unsigned int, dim> &ij,
                                                              const std::array<GridLine, dim> &lines)
    {
      unsigned int in_row = 0;
      for (unsigned int d = dim - 1; d-- > 0;)
        in_row = in_row * lines[d].n_free() + unsigned(lines[d].free_index[ij[d]]);
      return {in_row, unsigned(lines[dim - 1].free_index[ij[dim - 1]])};
    }

    struct NodalDof
    {
      types::global_dof_index       dof;
      unsigned int                  component;
      std::array<unsigned int, dim> ij;
      bool                          free;
    };

    /// The owned DoFs of a Q1 field with their nodes, and per component the
    /// free lines (empty if the free nodes are not a tensor product).
    bool nodal_layout(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                      std::vector<NodalDof> &owned_dofs, std::vector<std::array<GridLine, dim>> &lines) const
    {
      const unsigned int            n_comp = dofs.get_fe().n_components();
      const IndexSet               &owned  = dofs.locally_owned_dofs();
      std::array<unsigned int, dim> n_nodes;
      std::size_t                   n_total = 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          n_nodes[d] = n_cells[d] + 1;
          n_total *= n_nodes[d];
        }
      // per component and node: 0 not seen, 1 free, 2 constrained
      std::vector<int>  flags(std::size_t(n_comp) * n_total, 0);
      std::vector<bool> seen(owned.n_elements(), false);
      owned_dofs.clear();
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            {
              std::array<unsigned int, dim> ij;
              if (!grid_index(cell->vertex(v), 0., ij))
                return false;
              for (unsigned int d = 0; d < dim; ++d)
                if (ij[d] >= n_nodes[d])
                  return false;
              for (unsigned int c = 0; c < n_comp; ++c)
                {
                  const types::global_dof_index dof = cell->vertex_dof_index(v, c);
                  if (!owned.is_element(dof) || seen[owned.index_within_set(dof)])
                    continue;
                  seen[owned.index_within_set(dof)] = true;
                  const bool free = !constraints.is_constrained(dof);
                  owned_dofs.push_back({dof, c, ij, free});
                  flags[std::size_t(c) * n_total + flat(ij, n_nodes)] = free ? 1 : 2;
                }
            }
      MPI_Allreduce(MPI_IN_PLACE, flags.data(), int(flags.size()), MPI_INT, MPI_MAX, comm);

      lines.assign(n_comp, {});
      for (unsigned int c = 0; c < n_comp; ++c)
        {
          const int *flag = flags.data() + std::size_t(c) * n_total;
          // a direction's free node indices: those on which some free node lies
          std::array<std::vector<bool>, dim> free_along;
          for (unsigned int d = 0; d < dim; ++d)
            free_along[d].assign(n_nodes[d], false);
          std::array<unsigned int, dim> ij{};
          for (std::size_t k = 0; k < n_total; ++k)
            {
              std::size_t r = k;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  ij[d] = r % n_nodes[d];
                  r /= n_nodes[d];
                }
              if (flag[k] == 0)
                return false; // a node no rank owns: not the box we think
              if (flag[k] == 1)
                for (unsigned int d = 0; d < dim; ++d)
                  free_along[d][ij[d]] = true;
            }
          for (std::size_t k = 0; k < n_total; ++k)
            {
              std::size_t r       = k;
              bool        product = true;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  product = product && free_along[d][r % n_nodes[d]];
                  r /= n_nodes[d];
                }
              if ((flag[k] == 1) != product)
                return false; // the free nodes are not a tensor product
            }
          for (unsigned int d = 0; d < dim; ++d)
            {
              const std::vector<bool> &f    = free_along[d];
              GridLine                &line = lines[c][d];
              line.n_cells                  = n_cells[d];
              line.h                        = h;
              line.periodic                 = mesh.periodic(d);
              line.free_index.assign(n_cells[d] + 1, -1);
              int k = 0;
              for (unsigned int i = 0; i <= n_cells[d]; ++i)
                if (f[i])
                  line.free_index[i] = k++;
              if (k == 0)
                return false;
              if (line.periodic)
                {
                  // node n is node 0: exactly one of them is free
                  if (f[0] == f[n_cells[d]])
                    return false;
                  int &image = f[0] ? line.free_index[n_cells[d]] : line.free_index[0];
                  image      = f[0] ? line.free_index[0] : line.free_index[n_cells[d]];
                }
            }
        }
      return true;
    }

    void finish(GridSolver &solver) const
    {
      solver.comm                = comm;
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      // the free DoFs, grouped by the rank that holds their row
      std::vector<unsigned int> dest(solver.owned_free.size());
      for (std::size_t k = 0; k < dest.size(); ++k)
        dest[k] = solver.blocks[solver.owned_free[k].block]->row_owner(solver.owned_free[k].row);
      solver.send_order.resize(dest.size());
      for (std::size_t k = 0; k < dest.size(); ++k)
        solver.send_order[k] = k;
      std::stable_sort(solver.send_order.begin(), solver.send_order.end(),
                       [&](unsigned int a, unsigned int b) { return dest[a] < dest[b]; });
      solver.send_counts.assign(n_ranks, 0);
      for (const unsigned int d : dest)
        ++solver.send_counts[d];
      solver.receive_counts.assign(n_ranks, 0);
      MPI_Alltoall(solver.send_counts.data(), 1, MPI_INT, solver.receive_counts.data(), 1, MPI_INT, comm);
      auto offsets = [n_ranks](const std::vector<int> &counts) {
        std::vector<int> o(n_ranks, 0);
        for (unsigned int r = 1; r < n_ranks; ++r)
          o[r] = o[r - 1] + counts[r - 1];
        return o;
      };
      solver.send_offsets    = offsets(solver.send_counts);
      solver.receive_offsets = offsets(solver.receive_counts);
      // where each entry goes on the receiving rank: (block, position in its rows)
      std::vector<unsigned int> targets;
      for (const unsigned int k : solver.send_order)
        {
          const auto &f  = solver.owned_free[k];
          const auto &fd = *solver.blocks[f.block];
          targets.push_back(f.block);
          targets.push_back(f.in_row + fd.row_size() * (f.row - fd.row_begin(dest[k])));
        }
      std::vector<int> send2(n_ranks), offs2(n_ranks), receive2(n_ranks), roffs2(n_ranks);
      for (unsigned int r = 0; r < n_ranks; ++r)
        {
          send2[r]    = 2 * solver.send_counts[r];
          offs2[r]    = 2 * solver.send_offsets[r];
          receive2[r] = 2 * solver.receive_counts[r];
          roffs2[r]   = 2 * solver.receive_offsets[r];
        }
      const int                 n_receive = roffs2.back() + receive2.back();
      std::vector<unsigned int> received(n_receive);
      MPI_Alltoallv(targets.data(), send2.data(), offs2.data(), MPI_UNSIGNED, received.data(), receive2.data(),
                    roffs2.data(), MPI_UNSIGNED, comm);
      solver.receive_targets.clear();
      for (int k = 0; k < n_receive; k += 2)
        solver.receive_targets.emplace_back(received[k], received[k + 1]);
      solver.send.resize(dest.size());
      solver.receive.resize(solver.receive_targets.size());
      solver.rows.resize(solver.blocks.size());
      for (unsigned int b = 0; b < solver.blocks.size(); ++b)
        {
          const auto &fd = *solver.blocks[b];
          const auto  me = fd.this_rank();
          solver.rows[b].assign(std::size_t(fd.row_size()) * (fd.row_begin(me + 1) - fd.row_begin(me)), 0.);
        }
    }
  };

  template <int dim>
  std::unique_ptr<GridSolver> GridSolver::diffusion(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                                    const FluidMesh<dim> &mesh, const TrilinosWrappers::SparseMatrix &A,
                                                    const double dt, const double c, const bool lumped_mass)
  {
    GridSolverBuilder<dim> builder(mesh);
    if (!builder.is_uniform_box() || c <= 0.)
      return nullptr;
    std::vector<typename GridSolverBuilder<dim>::NodalDof> nodal;
    std::vector<std::array<GridLine, dim>>                 lines;
    const bool ok = builder.nodal_layout(dofs, constraints, nodal, lines);
    if (!Utilities::MPI::min(ok ? 1 : 0, mesh.communicator()))
      return nullptr;

    std::unique_ptr<GridSolver> solver(new GridSolver());
    // M/dt + c sum_d K_d prod_{e != d} M_e = c sum_d (K + M/(dim c dt))_d prod_{e != d} M_e
    // exactly when the stiffness' transverse mass is the mass (Gauss and
    // consistent, or trapezoidal and lumped); else M stands in for it
    for (const auto &l : lines)
      {
        std::vector<LinePencil> pencil(dim);
        for (unsigned int d = 0; d < dim; ++d)
          {
            pencil[d].Q = line_mass(l[d], lumped_mass);
            pencil[d].P = line_stiffness(l[d]);
            pencil[d].P.add(1. / (dim * c * dt), pencil[d].Q);
          }
        solver->blocks.push_back(std::make_unique<FastDiagonalisation>());
        solver->blocks.back()->initialize(pencil, c, mesh.communicator());
      }
    const IndexSet &owned = dofs.locally_owned_dofs();
    for (const auto &n : nodal)
      {
        const unsigned int local = owned.index_within_set(n.dof);
        if (n.free)
          {
            const auto [in_row, row] = GridSolverBuilder<dim>::row_position(n.ij, lines[n.component]);
            solver->owned_free.push_back({local, n.component, in_row, row});
          }
        else
          solver->owned_fixed.emplace_back(local, 1. / A.diag_element(n.dof));
      }
    builder.finish(*solver);
    solver->check_against(A, owned, mesh.communicator());
    return solver;
  }

  template <int dim>
  std::unique_ptr<GridSolver> GridSolver::pressure(const DoFHandler<dim> &dof_p, const DoFHandler<dim> &dof_u,
                                                   const AffineConstraints<double> &constraints_u,
                                                   const FluidMesh<dim> &mesh, const TrilinosWrappers::SparseMatrix &S)
  {
    GridSolverBuilder<dim> builder(mesh);
    if (!builder.is_uniform_box() || dof_u.get_fe().n_components() != dim)
      return nullptr;
    std::vector<typename GridSolverBuilder<dim>::NodalDof> nodal;
    std::vector<std::array<GridLine, dim>>                 lines;
    const bool ok = builder.nodal_layout(dof_u, constraints_u, nodal, lines);
    if (!Utilities::MPI::min(ok ? 1 : 0, mesh.communicator()))
      return nullptr;

    // S = sum_c B_c M_L^-1 B_c^T with B_c = D along c and W along the other directions
    // (2D: B_x = D_x (x) W_y, B_y = W_x (x) D_y), so with L = D M_L^-1 D^T and
    // N = W M_L^-1 W^T: S = sum_c L_c(u_c) prod_{e != c} N_e(u_c). It is the tensor
    // product sum_d P_d prod_{e != d} Q_e when every component other than e has
    // the same free nodes along e (2D: one other component; in 3D a slip wall
    // would break it): P_d = L_d(u_d), Q_e = N_e(u_c), c != e.
    std::vector<LinePencil> pencil(dim);
    for (unsigned int d = 0; d < dim; ++d)
      {
        pencil[d].P        = line_pressure_difference(lines[d][d]);
        const unsigned int other = (d + 1) % dim;
        pencil[d].Q        = line_pressure_average(lines[other][d]);
        for (unsigned int c = 0; c < dim; ++c)
          if (c != d && lines[c][d].free_index != lines[other][d].free_index)
            return nullptr;
      }
    std::unique_ptr<GridSolver> solver(new GridSolver());
    solver->blocks.push_back(std::make_unique<FastDiagonalisation>());
    solver->blocks.back()->initialize(pencil, 1., mesh.communicator());

    const IndexSet                      &owned = dof_p.locally_owned_dofs();
    std::vector<types::global_dof_index> dof(1);
    bool                                 placed = true;
    for (const auto &cell : dof_p.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dof);
          std::array<unsigned int, dim> ij;
          if (!builder.grid_index(cell->center(), 0.5, ij))
            placed = false;
          else
            {
              // the cells of a row: the first directions, the first fastest
              unsigned int in_row = 0;
              for (unsigned int d = dim - 1; d-- > 0;)
                in_row = in_row * builder.n_cells[d] + ij[d];
              solver->owned_free.push_back({unsigned(owned.index_within_set(dof[0])), 0u, in_row, ij[dim - 1]});
            }
        }
    if (!Utilities::MPI::min(placed ? 1 : 0, mesh.communicator()))
      return nullptr;
    builder.finish(*solver);
    solver->check_against(S, owned, mesh.communicator());
    return solver;
  }

  void GridSolver::vmult(TrilinosWrappers::MPI::Vector &dst, const TrilinosWrappers::MPI::Vector &src) const
  {
    const double *s = src.trilinos_vector()[0];
    double       *d = dst.trilinos_vector()[0];
    for (std::size_t k = 0; k < send_order.size(); ++k)
      send[k] = s[owned_free[send_order[k]].local];
    MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, receive.data(),
                  receive_counts.data(), receive_offsets.data(), MPI_DOUBLE, comm);
    for (std::size_t k = 0; k < receive_targets.size(); ++k)
      rows[receive_targets[k].first][receive_targets[k].second] = receive[k];
    for (unsigned int b = 0; b < blocks.size(); ++b)
      blocks[b]->solve_rows(rows[b]);
    // and back to the owners
    for (std::size_t k = 0; k < receive_targets.size(); ++k)
      receive[k] = rows[receive_targets[k].first][receive_targets[k].second];
    MPI_Alltoallv(receive.data(), receive_counts.data(), receive_offsets.data(), MPI_DOUBLE, send.data(),
                  send_counts.data(), send_offsets.data(), MPI_DOUBLE, comm);
    for (std::size_t k = 0; k < send_order.size(); ++k)
      d[owned_free[send_order[k]].local] = send[k];
    for (const auto &[local, inverse_diagonal] : owned_fixed)
      d[local] = s[local] * inverse_diagonal;
  }

  void GridSolver::check_against(const TrilinosWrappers::SparseMatrix &A, const IndexSet &owned, const MPI_Comm c)
  {
    // b = A x for a random x (the same on every partition: keyed on the DoF)
    TrilinosWrappers::MPI::Vector x(owned, c), b(owned, c), y(owned, c), r(owned, c);
    for (const auto i : owned)
      x[i] = std::sin(12.9898 * (i + 1.)) * 43758.5453 - std::floor(std::sin(12.9898 * (i + 1.)) * 43758.5453) - 0.5;
    A.vmult(b, x);
    vmult(y, b);
    A.vmult(r, y);
    r -= b;
    relative_residual = r.l2_norm() / b.l2_norm();
  }

  std::string GridSolver::description() const
  {
    std::string s;
    for (const auto &b : blocks)
      s += (s.empty() ? "" : ", ") + b->transform_names();
    return s;
  }

#define DLMFD_INSTANTIATE(dim)                                                                                   \
  template std::unique_ptr<GridSolver> GridSolver::diffusion(const DoFHandler<dim> &,                               \
                                                             const AffineConstraints<double> &,                     \
                                                             const FluidMesh<dim> &,                                \
                                                             const TrilinosWrappers::SparseMatrix &, double, double, \
                                                             bool);                                                 \
  template std::unique_ptr<GridSolver> GridSolver::pressure(const DoFHandler<dim> &, const DoFHandler<dim> &,        \
                                                            const AffineConstraints<double> &, const FluidMesh<dim> &, \
                                                            const TrilinosWrappers::SparseMatrix &);
  DLMFD_INSTANTIATE(2)
  DLMFD_INSTANTIATE(3)
#undef DLMFD_INSTANTIATE
} // namespace dlmfd
