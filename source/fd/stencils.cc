#include <dlmfd/fd/stencils.h>

namespace dlmfd::fd
{
  void second_difference_x(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                           std::vector<double> &result)
  {
    const double inv_h2 = 1. / (grid.h() * grid.h());
    result.assign(grid.n_nodes(), 0.);
    for (unsigned int j = 0; j <= grid.ny(); ++j)
      for (unsigned int i = 0; i <= grid.nx(); ++i)
        result[grid.node(i, j)] = (f[grid.node(layout.x.below(i), j)] - 2. * f[grid.node(i, j)] +
                                   f[grid.node(layout.x.above(i), j)]) * inv_h2;
    grid.update_periodic_images(result);
  }

  void second_difference_y(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                           std::vector<double> &result)
  {
    const double inv_h2 = 1. / (grid.h() * grid.h());
    result.assign(grid.n_nodes(), 0.);
    for (unsigned int j = 0; j <= grid.ny(); ++j)
      for (unsigned int i = 0; i <= grid.nx(); ++i)
        result[grid.node(i, j)] = (f[grid.node(i, layout.y.below(j))] - 2. * f[grid.node(i, j)] +
                                   f[grid.node(i, layout.y.above(j))]) * inv_h2;
    grid.update_periodic_images(result);
  }

  void laplacian(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                 std::vector<double> &result)
  {
    std::vector<double> yy;
    second_difference_x(grid, layout, f, result);
    second_difference_y(grid, layout, f, yy);
    for (unsigned int k = 0; k < result.size(); ++k)
      result[k] += yy[k];
  }

  void convection(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &ux,
                  const std::vector<double> &uy, const std::vector<double> &f, std::vector<double> &result)
  {
    const double half_inv_h = 0.5 / grid.h();
    result.assign(grid.n_nodes(), 0.);
    for (unsigned int j = 0; j <= grid.ny(); ++j)
      for (unsigned int i = 0; i <= grid.nx(); ++i)
        {
          const unsigned int k  = grid.node(i, j);
          const double       dx = (f[grid.node(layout.x.above(i), j)] - f[grid.node(layout.x.below(i), j)]) * half_inv_h;
          const double       dy = (f[grid.node(i, layout.y.above(j))] - f[grid.node(i, layout.y.below(j))]) * half_inv_h;
          result[k]             = -(ux[k] * dx + uy[k] * dy);
        }
    grid.update_periodic_images(result);
  }

  void conservative_convection(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &ux,
                               const std::vector<double> &uy, const std::vector<double> &f,
                               std::vector<double> &result)
  {
    const double half_inv_h = 0.5 / grid.h();
    result.assign(grid.n_nodes(), 0.);
    // the normal flux through a reflecting end: its outer neighbour is minus its inner one
    auto flux = [&](const LineLayout &line, const unsigned int at, const unsigned int neighbour, const double value) {
      const bool outside = !line.periodic && ((at == 0 && neighbour == 1) || (at + 1 == line.n_nodes && neighbour + 2 == line.n_nodes));
      return outside ? -value : value;
    };
    for (unsigned int j = 0; j <= grid.ny(); ++j)
      for (unsigned int i = 0; i <= grid.nx(); ++i)
        {
          const unsigned int ia = layout.x.above(i), ib = layout.x.below(i);
          const unsigned int ja = layout.y.above(j), jb = layout.y.below(j);
          const unsigned int ka = grid.node(ia, j), kb = grid.node(ib, j), kn = grid.node(i, ja), ks = grid.node(i, jb);
          const double fx_a = i + 1 == layout.x.n_nodes ? flux(layout.x, i, ia, ux[ka] * f[ka]) : ux[ka] * f[ka];
          const double fx_b = i == 0 ? flux(layout.x, i, ib, ux[kb] * f[kb]) : ux[kb] * f[kb];
          const double fy_a = j + 1 == layout.y.n_nodes ? flux(layout.y, j, ja, uy[kn] * f[kn]) : uy[kn] * f[kn];
          const double fy_b = j == 0 ? flux(layout.y, j, jb, uy[ks] * f[ks]) : uy[ks] * f[ks];
          result[grid.node(i, j)] = -((fx_a - fx_b) + (fy_a - fy_b)) * half_inv_h;
        }
    grid.update_periodic_images(result);
  }

  void cell_gradient(const StructuredGrid &grid, const FieldLayout &velocity_layout, const std::vector<double> &p,
                     std::vector<double> &gx, std::vector<double> &gy)
  {
    const double half_inv_h = 0.5 / grid.h();
    const unsigned int nx = grid.nx();
    gx.assign(grid.n_nodes(), 0.);
    gy.assign(grid.n_nodes(), 0.);
    for (unsigned int j = velocity_layout.y.first_free(); j < velocity_layout.y.end_free(); ++j)
      for (unsigned int i = velocity_layout.x.first_free(); i < velocity_layout.x.end_free(); ++i)
        {
          // the four cells around the node; left of node 0 is cell nx-1 if periodic
          const unsigned int il = i > 0 ? i - 1 : nx - 1, ir = i < nx ? i : 0;
          const double       sw = p[grid.cell(il, j - 1)], se = p[grid.cell(ir, j - 1)];
          const double       nw = p[grid.cell(il, j)], ne = p[grid.cell(ir, j)];
          const unsigned int k = grid.node(i, j);
          gx[k]                = ((se + ne) - (sw + nw)) * half_inv_h;
          gy[k]                = ((nw + ne) - (sw + se)) * half_inv_h;
        }
    grid.update_periodic_images(gx);
    grid.update_periodic_images(gy);
  }

  void cell_divergence(const StructuredGrid &grid, const std::vector<double> &ux, const std::vector<double> &uy,
                       std::vector<double> &div)
  {
    const double half_inv_h = 0.5 / grid.h();
    div.assign(grid.n_cells(), 0.);
    for (unsigned int j = 0; j < grid.ny(); ++j)
      for (unsigned int i = 0; i < grid.nx(); ++i)
        {
          const unsigned int sw = grid.node(i, j), se = grid.node(i + 1, j);
          const unsigned int nw = grid.node(i, j + 1), ne = grid.node(i + 1, j + 1);
          div[grid.cell(i, j)] =
            ((ux[se] + ux[ne]) - (ux[sw] + ux[nw]) + (uy[nw] + uy[ne]) - (uy[sw] + uy[se])) * half_inv_h;
        }
  }
} // namespace dlmfd::fd
