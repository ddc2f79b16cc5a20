#include <dlmfd/coupling/solid_conduction.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace dlmfd
{
  namespace
  {
    /// The Q1 shape gradients on the unit square at (xi, eta), in deal.II's
    /// lexicographic vertex order, over the cell size h.
    std::array<Tensor<1, 2>, 4> q1_gradients(const double xi, const double eta, const double h)
    {
      return {{Tensor<1, 2>({-(1 - eta) / h, -(1 - xi) / h}), Tensor<1, 2>({(1 - eta) / h, -xi / h}),
               Tensor<1, 2>({-eta / h, (1 - xi) / h}), Tensor<1, 2>({eta / h, xi / h})}};
    }

    constexpr unsigned int deepest_level = 5; // sub-cells of h/32 where the circle cuts them

    /// Adds the integrals over the part of [x0, x1] x [y0, y1] (within the
    /// fluid cell of lower-left corner @p corner and size @p h) inside the
    /// circle (c, r): the 2 x 2 Gauss rule on the rectangle where it is
    /// inside, on its quarters where the circle cuts it.
    template <typename Part>
    void integrate(Part &part, const Point<2> &corner, const double h, const Point<2> &c, const double r, const double x0,
                   const double x1, const double y0, const double y1, const unsigned int level)
    {
      // nearest and farthest points of the rectangle from c
      const double nx = std::clamp(c[0], x0, x1) - c[0], ny = std::clamp(c[1], y0, y1) - c[1];
      if (nx * nx + ny * ny >= r * r)
        return;
      const double fx = std::max(std::abs(x0 - c[0]), std::abs(x1 - c[0]));
      const double fy = std::max(std::abs(y0 - c[1]), std::abs(y1 - c[1]));
      const bool   inside = fx * fx + fy * fy <= r * r;
      if (!inside && level < deepest_level)
        {
          const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
          integrate(part, corner, h, c, r, x0, xm, y0, ym, level + 1);
          integrate(part, corner, h, c, r, xm, x1, y0, ym, level + 1);
          integrate(part, corner, h, c, r, x0, xm, ym, y1, level + 1);
          integrate(part, corner, h, c, r, xm, x1, ym, y1, level + 1);
          return;
        }
      const double g = 0.5 / std::sqrt(3.);
      const double w = 0.25 * (x1 - x0) * (y1 - y0);
      for (const double sx : {0.5 - g, 0.5 + g})
        for (const double sy : {0.5 - g, 0.5 + g})
          {
            const Point<2> x(x0 + sx * (x1 - x0), y0 + sy * (y1 - y0));
            if (!inside && (x - c).norm_square() >= r * r)
              continue;
            const auto grad = q1_gradients((x[0] - corner[0]) / h, (x[1] - corner[1]) / h, h);
            part.area += w;
            for (unsigned int i = 0; i < 4; ++i)
              {
                part.gradient[i] += w * grad[i];
                for (unsigned int j = 0; j < 4; ++j)
                  part.matrix[i][j] += w * (grad[i] * grad[j]);
              }
          }
    }
  } // namespace

  SolidConduction::SolidConduction(const GeometryParameters &geometry, const MPI_Comm comm)
    : geometry(geometry)
    , comm(comm)
  {}

  void SolidConduction::locate(const std::vector<Particle<2>> &particles, const DoFHandler<2> &fluid_dofs,
                               const AffineConstraints<double> &fluid_constraints, const UniformCellLocator<2> &locator)
  {
    AssertThrow(fluid_dofs.get_fe().n_dofs_per_cell() == 4 && fluid_dofs.get_fe().n_components() == 1,
                ExcMessage("solid conduction: the fluid temperature element must be scalar Q1"));
    {
      // q1_gradients() numbers the shapes as the fluid element does
      const Point<2> x(0.3, 0.7);
      const auto     grad = q1_gradients(x[0], x[1], 1.);
      for (unsigned int i = 0; i < 4; ++i)
        AssertThrow((fluid_dofs.get_fe().shape_grad(i, x) - grad[i]).norm() < 1e-12,
                    ExcMessage("solid conduction: the fluid element is not Q1 in lexicographic order"));
    }
    n_particles = particles.size();
    parts.clear();
    condensed_targets.clear();
    dirichlet_targets.clear();
    const double h  = geometry.cell_size();
    const int    nx = geometry.n_cells_x(), ny = geometry.n_cells_y();
    // a cell index outside the box: wrapped where periodic, else no cell
    const auto wrap = [](const int i, const int n, const bool periodic) {
      return periodic ? ((i % n) + n) % n : (i >= 0 && i < n ? i : -1);
    };
    std::vector<types::global_dof_index> dofs(4);
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const Point<2> &c = particles[p].center;
        const double    r = particles[p].radius;
        for (int I = static_cast<int>(std::floor((c[0] - r) / h)); I <= static_cast<int>(std::floor((c[0] + r) / h)); ++I)
          for (int J = static_cast<int>(std::floor((c[1] - r) / h)); J <= static_cast<int>(std::floor((c[1] + r) / h)); ++J)
            {
              const int Iw = wrap(I, nx, geometry.periodic_in_x), Jw = wrap(J, ny, geometry.periodic_in_y);
              if (Iw < 0 || Jw < 0)
                continue;
              const auto location = locator.locate(Point<2>((Iw + 0.5) * h, (Jw + 0.5) * h));
              if (!location)
                continue; // another rank's cell
              CellPart part{};
              part.particle = p;
              // in the particle's (unwrapped) frame of the box
              const Point<2> corner(I * h, J * h);
              integrate(part, corner, h, c, r, corner[0], corner[0] + h, corner[1], corner[1] + h, 0);
              if (part.area == 0.)
                continue;
              const typename DoFHandler<2>::active_cell_iterator cell(&fluid_dofs.get_triangulation(),
                                                                      location->cell->level(), location->cell->index(),
                                                                      &fluid_dofs);
              cell->get_dof_indices(dofs);
              std::array<std::vector<Target>, 4> condensed, dirichlet;
              for (unsigned int i = 0; i < 4; ++i)
                {
                  part.dofs[i] = dofs[i];
                  if (!fluid_constraints.is_constrained(dofs[i]))
                    condensed[i].push_back({dofs[i], 1.});
                  else if (const auto *entries = fluid_constraints.get_constraint_entries(dofs[i]);
                           entries != nullptr && !entries->empty())
                    for (const auto &[master, a] : *entries) // a periodic copy: to its master
                      condensed[i].push_back({master, a});
                  else
                    dirichlet[i].push_back({dofs[i], 1.});
                }
              parts.push_back(part);
              condensed_targets.push_back(std::move(condensed));
              dirichlet_targets.push_back(std::move(dirichlet));
            }
      }
  }

  void SolidConduction::multiply(const TrilinosWrappers::MPI::Vector &u, const double factor,
                                 const std::vector<std::array<std::vector<Target>, 4>> &targets,
                                 TrilinosWrappers::MPI::Vector &f) const
  {
    rows.clear();
    values.clear();
    for (unsigned int k = 0; k < parts.size(); ++k)
      {
        const auto &part = parts[k];
        double      local[4];
        for (unsigned int j = 0; j < 4; ++j)
          local[j] = u(part.dofs[j]);
        for (unsigned int i = 0; i < 4; ++i)
          {
            double y = 0.;
            for (unsigned int j = 0; j < 4; ++j)
              y += part.matrix[i][j] * local[j];
            for (const auto &t : targets[k][i])
              {
                rows.push_back(t.row);
                values.push_back(factor * t.factor * y);
              }
          }
      }
    f.add(rows, values);
    f.compress(VectorOperation::add);
  }

  void SolidConduction::vmult_add(const TrilinosWrappers::MPI::Vector &u, const double factor,
                                  TrilinosWrappers::MPI::Vector &f) const
  {
    multiply(u, factor, condensed_targets, f);
  }

  void SolidConduction::vmult_add_on_dirichlet_rows(const TrilinosWrappers::MPI::Vector &u, const double factor,
                                                    TrilinosWrappers::MPI::Vector &f) const
  {
    multiply(u, factor, dirichlet_targets, f);
  }

  std::vector<Tensor<1, 2>> SolidConduction::gradient_integrals(const TrilinosWrappers::MPI::Vector &u) const
  {
    std::vector<double> sums(2 * n_particles, 0.);
    for (const auto &part : parts)
      for (unsigned int i = 0; i < 4; ++i)
        for (unsigned int d = 0; d < 2; ++d)
          sums[2 * part.particle + d] += u(part.dofs[i]) * part.gradient[i][d];
    Utilities::MPI::sum(sums, comm, sums);
    std::vector<Tensor<1, 2>> result(n_particles);
    for (unsigned int p = 0; p < n_particles; ++p)
      result[p] = Tensor<1, 2>({sums[2 * p], sums[2 * p + 1]});
    return result;
  }

  std::vector<double> SolidConduction::areas() const
  {
    std::vector<double> area(n_particles, 0.);
    for (const auto &part : parts)
      area[part.particle] += part.area;
    Utilities::MPI::sum(area, comm, area);
    return area;
  }
} // namespace dlmfd
