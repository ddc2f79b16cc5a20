#include <dlmfd/core/input_error.h>
#include <dlmfd/mesh/uniform_cell_locator.h>

#include <cmath>

namespace dlmfd
{
  template <int dim>
  UniformCellLocator<dim>::UniformCellLocator(const FluidMesh<dim> &mesh)
    : mesh(mesh)
    , h(mesh.cell_size())
  {
    nx = static_cast<unsigned int>(std::lround(mesh.side_length(static_cast<unsigned int>(Side::bottom)) / h));
    ny = static_cast<unsigned int>(std::lround(mesh.side_length(static_cast<unsigned int>(Side::left)) / h));
    owned_cells.resize(nx * ny);
    is_owned.assign(nx * ny, false);
    for (const auto &cell : mesh.triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const Point<dim>   c = cell->center();
          const unsigned int I = static_cast<unsigned int>(std::floor(c[0] / h));
          const unsigned int J = static_cast<unsigned int>(std::floor(c[1] / h));
          owned_cells[I + nx * J] = cell;
          is_owned[I + nx * J]    = true;
        }
  }

  template <int dim>
  std::optional<typename UniformCellLocator<dim>::Location>
  UniformCellLocator<dim>::locate(const Point<dim> &x_in) const
  {
    Point<dim>   x      = x_in;
    const double length = nx * h, height = ny * h;
    if (mesh.periodic_in_x())
      x[0] -= length * std::floor(x[0] / length);
    if (mesh.periodic_in_y())
      x[1] -= height * std::floor(x[1] / height);
    // a particle in contact with a wall may overlap it slightly (the
    // collision model's overlap limit): its points up to one cell outside
    // couple to the wall cell, where the wall's Dirichlet nodes take none
    // of their force
    const double tol = h;
    if (x[0] < -tol || x[0] > length + tol || x[1] < -tol || x[1] > height + tol)
      throw RunError("a particle point (" + std::to_string(x_in[0]) + ", " + std::to_string(x_in[1]) +
                     ") is outside the fluid domain");
    x[0] = std::clamp(x[0], 0., length);
    x[1] = std::clamp(x[1], 0., height);
    const int I = std::clamp(static_cast<int>(std::floor(x[0] / h)), 0, static_cast<int>(nx) - 1);
    const int J = std::clamp(static_cast<int>(std::floor(x[1] / h)), 0, static_cast<int>(ny) - 1);
    if (!is_owned[I + nx * J])
      return std::nullopt;
    Location l;
    l.cell      = owned_cells[I + nx * J];
    l.reference = Point<dim>((x[0] - I * h) / h, (x[1] - J * h) / h);
    return l;
  }

  template class UniformCellLocator<2>;
} // namespace dlmfd
