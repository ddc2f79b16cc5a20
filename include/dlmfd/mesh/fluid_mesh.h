// The uniform fluid mesh: a p4est-distributed box [0, L] x [0, H] (x [0, D]
// in 3D) of square (cubic) cells of size h, with boundary ids 0..2 dim - 1 =
// left, right, bottom, top (, front, back) (dlmfd::Side) and, optionally,
// periodic pairs of sides.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>

#include <array>
#include <memory>

namespace dlmfd
{
  template <int dim>
  class FluidMesh
  {
  public:
    FluidMesh(const GeometryParameters &geometry, MPI_Comm comm);

    const parallel::distributed::Triangulation<dim> &triangulation() const { return tria; }
    /// Replaces the partition by the one saved in @p file (a checkpoint,
    /// Triangulation::save, with the fields attached), on any number of
    /// ranks. Before any DoFHandler is distributed.
    void load(const std::string &file) { tria.load(file); }
    MPI_Comm                                         communicator() const { return comm; }

    /// Cell size h (cells are squares, or cubes).
    double cell_size() const { return h; }
    bool   periodic_in_x() const { return is_periodic[0]; }
    bool   periodic_in_y() const { return is_periodic[1]; }
    /// Whether direction d is periodic.
    bool periodic(const unsigned int d) const { return is_periodic[d]; }
    /// Whether side s (dlmfd::Side) is periodic (then it has no boundary condition).
    bool periodic_side(const unsigned int side) const { return is_periodic[side / 2]; }
    /// The extent of the box along direction d, and its cells.
    double       extent_along(const unsigned int d) const { return extent[d]; }
    unsigned int n_cells(const unsigned int d) const;
    /// The measure of side s of the box: its length in 2D, its area in 3D.
    double side_measure(unsigned int side) const;
    /// 2D: the length of side s of the box.
    double side_length(unsigned int side) const;

    /// The periodic face pairs, for DoFTools::make_periodicity_constraints.
    const std::vector<GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>> &
    periodic_faces() const
    {
      return face_pairs;
    }

  private:
    MPI_Comm                                                                          comm;
    parallel::distributed::Triangulation<dim>                                         tria;
    double                                                                            h;
    std::array<bool, dim>                                                             is_periodic;
    Point<dim>                                                                        extent;
    std::vector<GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>> face_pairs;
  };

  /// The cell quadrature of a FiniteElementParameters::Quadrature choice: the
  /// 2x2 Gauss rule, or the trapezoidal (vertex) rule that turns Q1
  /// operators into the finite-difference stencils of DESIGN.md section 2.
  template <int dim>
  Quadrature<dim> cell_quadrature(FiniteElementParameters::Quadrature choice);

  /// The quadrature of the mass matrices: 2x2 Gauss (consistent) or the
  /// trapezoidal rule (lumped), by FiniteElementParameters::MassMatrix.
  template <int dim>
  Quadrature<dim> mass_quadrature(FiniteElementParameters::MassMatrix choice);

} // namespace dlmfd
