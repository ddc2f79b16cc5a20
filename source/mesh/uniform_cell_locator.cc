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
    std::size_t n_total = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        n[d] = mesh.n_cells(d);
        n_total *= n[d];
      }
    owned_cells.resize(n_total);
    is_owned.assign(n_total, false);
    for (const auto &cell : mesh.triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const Point<dim> c     = cell->center();
          std::size_t      index = 0;
          for (int d = dim - 1; d >= 0; --d)
            index = index * n[d] + static_cast<unsigned int>(std::floor(c[d] / h));
          owned_cells[index] = cell;
          is_owned[index]    = true;
        }
  }

  template <int dim>
  std::optional<typename UniformCellLocator<dim>::Location>
  UniformCellLocator<dim>::locate(const Point<dim> &x_in) const
  {
    Point<dim> x = x_in;
    // a particle in contact with a wall may overlap it slightly (the
    // collision model's overlap limit): its points up to one cell outside
    // couple to the wall cell, where the wall's Dirichlet nodes take none
    // of their force
    const double tol = h;
    std::array<int, dim> I;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const double extent = n[d] * h;
        if (mesh.periodic(d))
          x[d] -= extent * std::floor(x[d] / extent);
        if (x[d] < -tol || x[d] > extent + tol)
          {
            std::string where = "(";
            for (unsigned int e = 0; e < dim; ++e)
              where += (e > 0 ? ", " : "") + std::to_string(x_in[e]);
            throw RunError("a particle point " + where + ") is outside the fluid domain");
          }
        x[d] = std::clamp(x[d], 0., extent);
        I[d] = std::clamp(static_cast<int>(std::floor(x[d] / h)), 0, static_cast<int>(n[d]) - 1);
      }
    std::size_t index = 0;
    for (int d = dim - 1; d >= 0; --d)
      index = index * n[d] + I[d];
    if (!is_owned[index])
      return std::nullopt;
    Location l;
    l.cell = owned_cells[index];
    for (unsigned int d = 0; d < dim; ++d)
      l.reference[d] = (x[d] - I[d] * h) / h;
    return l;
  }

  template class UniformCellLocator<2>;
  template class UniformCellLocator<3>;
} // namespace dlmfd
