#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

namespace dlmfd
{
  template <int dim>
  FluidMesh<dim>::FluidMesh(const GeometryParameters &geometry, MPI_Comm comm)
    : comm(comm)
    , tria(comm)
    , h(geometry.cell_size())
    , periodic_x(geometry.periodic_in_x)
    , periodic_y(geometry.periodic_in_y)
  {
    static_assert(dim == 2, "the geometry parameters describe a 2D box; add a depth for 3D");
    const std::vector<unsigned int> repetitions = {geometry.n_cells_x(), geometry.n_cells_y()};
    extent = Point<dim>(geometry.length, geometry.height);
    GridGenerator::subdivided_hyper_rectangle(tria, repetitions, Point<dim>(), extent,
                                              /*colorize=*/true);
    if (periodic_x)
      GridTools::collect_periodic_faces(tria, static_cast<unsigned int>(Side::left),
                                        static_cast<unsigned int>(Side::right), 0, face_pairs);
    if (periodic_y)
      GridTools::collect_periodic_faces(tria, static_cast<unsigned int>(Side::bottom),
                                        static_cast<unsigned int>(Side::top), 1, face_pairs);
    if (!face_pairs.empty())
      tria.add_periodicity(face_pairs);
  }

  template <int dim>
  double FluidMesh<dim>::side_length(const unsigned int side) const
  {
    // left/right sides run along y, bottom/top along x
    return side < 2 ? extent[1] : extent[0];
  }

  template <int dim>
  Quadrature<dim> cell_quadrature(const FiniteElementParameters::Quadrature choice)
  {
    if (choice == FiniteElementParameters::Quadrature::trapezoidal)
      return QTrapezoid<dim>();
    return QGauss<dim>(2);
  }

  template <int dim>
  Quadrature<dim> mass_quadrature(const FiniteElementParameters::MassMatrix choice)
  {
    if (choice == FiniteElementParameters::MassMatrix::lumped)
      return QTrapezoid<dim>();
    return QGauss<dim>(2);
  }

  template class FluidMesh<2>;
  template Quadrature<2> cell_quadrature<2>(FiniteElementParameters::Quadrature);
  template Quadrature<2> mass_quadrature<2>(FiniteElementParameters::MassMatrix);
} // namespace dlmfd
