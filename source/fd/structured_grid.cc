#include <dlmfd/core/input_error.h>
#include <dlmfd/fd/structured_grid.h>

#include <cmath>

namespace dlmfd::fd
{
  StructuredGrid::StructuredGrid(const FluidMesh<2> &mesh, const DoFHandler<2> &nodal, const DoFHandler<2> *cells)
    : spacing(mesh.cell_size())
    , is_periodic(mesh.periodic_in_x())
  {
    if (Utilities::MPI::n_mpi_processes(mesh.communicator()) != 1)
      throw InputError("discretisation = finite difference runs on one MPI rank (the paper's serial scheme); "
                       "run it without mpirun or with -np 1");
    n_x = static_cast<unsigned int>(std::lround(mesh.side_length(static_cast<unsigned int>(Side::bottom)) / spacing));
    n_y = static_cast<unsigned int>(std::lround(mesh.side_length(static_cast<unsigned int>(Side::left)) / spacing));

    const unsigned int n_components = nodal.get_fe().n_components();
    node_dofs.assign(n_components, std::vector<types::global_dof_index>(n_nodes(), numbers::invalid_dof_index));
    if (cells)
      cell_dofs.assign(n_cells(), numbers::invalid_dof_index);
    for (const auto &c : nodal.active_cell_iterators())
      {
        for (const unsigned int v : c->vertex_indices())
          {
            const Point<2>     x = c->vertex(v);
            const unsigned int i = static_cast<unsigned int>(std::lround(x[0] / spacing));
            const unsigned int j = static_cast<unsigned int>(std::lround(x[1] / spacing));
            for (unsigned int k = 0; k < n_components; ++k)
              node_dofs[k][node(i, j)] = c->vertex_dof_index(v, k);
          }
        if (cells)
          {
            const Point<2> x = c->center();
            typename DoFHandler<2>::active_cell_iterator pc(&mesh.triangulation(), c->level(), c->index(),
                                                            cells);
            std::vector<types::global_dof_index> dof(1);
            pc->get_dof_indices(dof);
            cell_dofs[cell(static_cast<unsigned int>(std::floor(x[0] / spacing)),
                           static_cast<unsigned int>(std::floor(x[1] / spacing)))] = dof[0];
          }
      }
    for (const auto &dofs : node_dofs)
      for (const auto d : dofs)
        AssertThrow(d != numbers::invalid_dof_index, ExcMessage("a grid node without a DoF: the mesh is not uniform"));
  }

  void StructuredGrid::gather(const TrilinosWrappers::MPI::Vector &v, const unsigned int component,
                              std::vector<double> &field) const
  {
    field.resize(n_nodes());
    const auto &dofs = node_dofs[component];
    for (unsigned int k = 0; k < n_nodes(); ++k)
      field[k] = v[dofs[k]];
  }

  void StructuredGrid::scatter(const std::vector<double> &field, const unsigned int component,
                               TrilinosWrappers::MPI::Vector &v) const
  {
    const auto &dofs = node_dofs[component];
    for (unsigned int k = 0; k < n_nodes(); ++k)
      v[dofs[k]] = field[k];
    v.compress(VectorOperation::insert);
  }

  void StructuredGrid::gather_cells(const TrilinosWrappers::MPI::Vector &v, std::vector<double> &field) const
  {
    field.resize(n_cells());
    for (unsigned int k = 0; k < n_cells(); ++k)
      field[k] = v[cell_dofs[k]];
  }

  void StructuredGrid::scatter_cells(const std::vector<double> &field, TrilinosWrappers::MPI::Vector &v) const
  {
    for (unsigned int k = 0; k < n_cells(); ++k)
      v[cell_dofs[k]] = field[k];
    v.compress(VectorOperation::insert);
  }

  void StructuredGrid::update_periodic_images(std::vector<double> &field) const
  {
    if (!is_periodic)
      return;
    for (unsigned int j = 0; j <= n_y; ++j)
      field[node(n_x, j)] = field[node(0, j)];
  }
} // namespace dlmfd::fd
