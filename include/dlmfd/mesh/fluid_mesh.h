// The uniform fluid mesh: a p4est-distributed rectangle [0, L] x [0, H] of
// square cells of size h, with boundary ids 0..3 = left, right, bottom, top
// (dlmfd::Side) and, optionally, periodic left/right and bottom/top sides.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>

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

    /// Cell size h (cells are squares).
    double cell_size() const { return h; }
    bool   periodic_in_x() const { return periodic_x; }
    bool   periodic_in_y() const { return periodic_y; }
    /// Whether side s (dlmfd::Side) is periodic (then it has no boundary condition).
    bool periodic_side(const unsigned int side) const { return side < 2 ? periodic_x : periodic_y; }
    /// Length of side s of the box.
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
    bool                                                                              periodic_x, periodic_y;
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

  /// Copies a 2-vector of the parameter file into a Tensor<1, dim>.
  template <int dim>
  Tensor<1, dim> to_dim(const Tensor<1, 2> &v)
  {
    Tensor<1, dim> r;
    for (int d = 0; d < std::min(dim, 2); ++d)
      r[d] = v[d];
    return r;
  }
} // namespace dlmfd
