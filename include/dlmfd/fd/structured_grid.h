// The finite-difference view of the uniform fluid mesh (Section 3.1.1):
// nodes (i, j), i = 0..nx, j = 0..ny, at (i h, j h), carrying the velocity
// and the temperature, and cells (i, j), i < nx, j < ny, carrying the
// pressure (the half-staggered grid). Fields are plain arrays indexed
// node(i, j) = i + (nx + 1) j and cell(i, j) = i + nx j.
//
// Along each direction the nodes of a line are either all free (an
// adiabatic wall: the line end carries the homogeneous Neumann condition by
// reflection), fixed at the ends (a Dirichlet wall), or periodic (x only:
// node nx is the image of node 0). Because every side has one condition,
// the free nodes are a tensor product of a free range in x and one in y,
// and every line of a direction has the same tridiagonal matrix.
//
// The grid numbers its nodes and cells through the DoFs of the shared field
// layout (mesh/), which is how the fields reach the particles' multipliers
// and the VTU output: gather() and scatter() copy between the arrays and
// the (serial) Trilinos vectors.
#pragma once

#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace dlmfd::fd
{
  using namespace dealii;

  /// The condition at the two ends of the lines of one direction.
  struct LineLayout
  {
    enum class End
    {
      fixed,   // Dirichlet: the end node keeps its value
      reflect, // homogeneous Neumann: the end node is free, its outer neighbour its inner one
    };
    unsigned int n_nodes  = 0; // nodes per line, n_cells + 1
    bool         periodic = false;
    End          low = End::fixed, high = End::fixed;

    /// The first and one-past-the-last free node index along the line.
    unsigned int first_free() const { return periodic || low == End::reflect ? 0 : 1; }
    unsigned int end_free() const
    {
      return periodic ? n_nodes - 1 : (high == End::reflect ? n_nodes : n_nodes - 1);
    }
    unsigned int n_free() const { return end_free() - first_free(); }
    bool         is_free(unsigned int i) const { return i >= first_free() && i < end_free(); }

    /// The neighbours of node i along the line (reflected or wrapped).
    unsigned int below(unsigned int i) const
    {
      if (i > 0)
        return i - 1;
      return periodic ? n_nodes - 2 : 1;
    }
    unsigned int above(unsigned int i) const
    {
      if (i + 1 < n_nodes - (periodic ? 1 : 0))
        return i + 1;
      return periodic ? 0 : n_nodes - 2;
    }
  };

  /// The layout of one nodal field: a LineLayout per direction.
  struct FieldLayout
  {
    LineLayout x, y;
    bool       is_free(unsigned int i, unsigned int j) const { return x.is_free(i) && y.is_free(j); }
  };

  class StructuredGrid
  {
  public:
    /// @p nodal: a Q1 DoFHandler (scalar or vector) on @p mesh; @p cells: a
    /// P0 DoFHandler (may be null). Serial meshes only.
    StructuredGrid(const FluidMesh<2> &mesh, const DoFHandler<2> &nodal, const DoFHandler<2> *cells);

    unsigned int nx() const { return n_x; }
    unsigned int ny() const { return n_y; }
    double       h() const { return spacing; }
    bool         periodic() const { return is_periodic; }
    unsigned int n_nodes() const { return (n_x + 1) * (n_y + 1); }
    unsigned int n_cells() const { return n_x * n_y; }
    unsigned int node(unsigned int i, unsigned int j) const { return i + (n_x + 1) * j; }
    unsigned int cell(unsigned int i, unsigned int j) const { return i + n_x * j; }

    /// field[node] = v[DoF of component c at node] (v ghosted or owned).
    void gather(const TrilinosWrappers::MPI::Vector &v, unsigned int component, std::vector<double> &field) const;
    /// v[DoF of component c at node] = field[node] (v owned; compresses).
    void scatter(const std::vector<double> &field, unsigned int component, TrilinosWrappers::MPI::Vector &v) const;
    /// The same for the cell DoFs.
    void gather_cells(const TrilinosWrappers::MPI::Vector &v, std::vector<double> &field) const;
    void scatter_cells(const std::vector<double> &field, TrilinosWrappers::MPI::Vector &v) const;

    /// The DoF of component c at node (i, j), and of cell (i, j).
    types::global_dof_index node_dof(unsigned int node, unsigned int component) const
    {
      return node_dofs[component][node];
    }
    types::global_dof_index cell_dof(unsigned int c) const { return cell_dofs[c]; }

    /// Copies node 0 of every x-line to its periodic image nx.
    void update_periodic_images(std::vector<double> &field) const;

  private:
    unsigned int                                      n_x = 0, n_y = 0;
    double                                            spacing = 0;
    bool                                              is_periodic = false;
    std::vector<std::vector<types::global_dof_index>> node_dofs; // per component
    std::vector<types::global_dof_index>              cell_dofs;
  };
} // namespace dlmfd::fd
