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
  {
    std::vector<unsigned int> repetitions(dim);
    for (unsigned int d = 0; d < dim; ++d)
      {
        repetitions[d] = geometry.n_cells(d);
        extent[d]      = geometry.extent(d);
        is_periodic[d] = geometry.periodic(d);
      }
    GridGenerator::subdivided_hyper_rectangle(tria, repetitions, Point<dim>(), extent,
                                              /*colorize=*/true);
    for (unsigned int d = 0; d < dim; ++d)
      if (is_periodic[d])
        GridTools::collect_periodic_faces(tria, 2 * d, 2 * d + 1, d, face_pairs);
    if (!face_pairs.empty())
      tria.add_periodicity(face_pairs);
  }

  template <int dim>
  unsigned int FluidMesh<dim>::n_cells(const unsigned int d) const
  {
    return static_cast<unsigned int>(std::lround(extent[d] / h));
  }

  template <int dim>
  double FluidMesh<dim>::side_measure(const unsigned int side) const
  {
    // the product of the extents along the other directions
    double measure = 1.;
    for (unsigned int d = 0; d < dim; ++d)
      if (d != side / 2)
        measure *= extent[d];
    return measure;
  }

  template <int dim>
  double FluidMesh<dim>::side_length(const unsigned int side) const
  {
    Assert(dim == 2, ExcMessage("side_length: a 2D box; side_measure in any dimension"));
    return side_measure(side);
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
  template class FluidMesh<3>;
  template Quadrature<2> cell_quadrature<2>(FiniteElementParameters::Quadrature);
  template Quadrature<2> mass_quadrature<2>(FiniteElementParameters::MassMatrix);
  template Quadrature<3> cell_quadrature<3>(FiniteElementParameters::Quadrature);
  template Quadrature<3> mass_quadrature<3>(FiniteElementParameters::MassMatrix);
} // namespace dlmfd
