#include <dlmfd/fd/adi_diffusion.h>

namespace dlmfd::fd
{
  AdiDiffusion::AdiDiffusion(const StructuredGrid &grid, const FieldLayout &layout, const double kappa, const double dt)
    : grid(grid)
    , layout(layout)
    , a(kappa * dt / (2. * grid.h() * grid.h()))
    , dt(dt)
    , x_lines(layout.x, a)
    , y_lines(layout.y, a)
  {}

  void AdiDiffusion::step(const std::vector<double> &phi, const std::vector<double> &forcing,
                          std::vector<double> &phi_new) const
  {
    const LineLayout &lx = layout.x, &ly = layout.y;
    const unsigned int nfx = lx.n_free(), nfy = ly.n_free();
    const unsigned int i0 = lx.first_free(), j0 = ly.first_free();
    const bool         fixed_low_x  = !lx.periodic && lx.low == LineLayout::End::fixed;
    const bool         fixed_high_x = !lx.periodic && lx.high == LineLayout::End::fixed;
    const bool         fixed_low_y  = ly.low == LineLayout::End::fixed;
    const bool         fixed_high_y = ly.high == LineLayout::End::fixed;

    // x sweep: implicit in x, explicit in y, one line per free row
    half = phi;
    buffer.resize(static_cast<std::size_t>(nfx) * nfy);
    for (unsigned int r = 0; r < nfy; ++r)
      {
        const unsigned int j = j0 + r;
        for (unsigned int q = 0; q < nfx; ++q)
          {
            const unsigned int i = i0 + q, k = grid.node(i, j);
            double rhs = phi[k] + a * (phi[grid.node(i, ly.below(j))] - 2. * phi[k] + phi[grid.node(i, ly.above(j))]) +
                         0.5 * dt * forcing[k];
            if (q == 0 && fixed_low_x)
              rhs += a * phi[grid.node(0, j)];
            if (q + 1 == nfx && fixed_high_x)
              rhs += a * phi[grid.node(lx.n_nodes - 1, j)];
            buffer[static_cast<std::size_t>(r) * nfx + q] = rhs;
          }
      }
    x_lines.solve(buffer, nfy);
    for (unsigned int r = 0; r < nfy; ++r)
      for (unsigned int q = 0; q < nfx; ++q)
        half[grid.node(i0 + q, j0 + r)] = buffer[static_cast<std::size_t>(r) * nfx + q];
    grid.update_periodic_images(half);

    // y sweep: implicit in y, explicit in x, one line per free column
    phi_new = half;
    for (unsigned int q = 0; q < nfx; ++q)
      {
        const unsigned int i = i0 + q;
        for (unsigned int r = 0; r < nfy; ++r)
          {
            const unsigned int j = j0 + r, k = grid.node(i, j);
            double rhs = half[k] +
                         a * (half[grid.node(lx.below(i), j)] - 2. * half[k] + half[grid.node(lx.above(i), j)]) +
                         0.5 * dt * forcing[k];
            if (r == 0 && fixed_low_y)
              rhs += a * half[grid.node(i, 0)];
            if (r + 1 == nfy && fixed_high_y)
              rhs += a * half[grid.node(i, ly.n_nodes - 1)];
            buffer[static_cast<std::size_t>(q) * nfy + r] = rhs;
          }
      }
    y_lines.solve(buffer, nfx);
    for (unsigned int q = 0; q < nfx; ++q)
      for (unsigned int r = 0; r < nfy; ++r)
        phi_new[grid.node(i0 + q, j0 + r)] = buffer[static_cast<std::size_t>(q) * nfy + r];
    grid.update_periodic_images(phi_new);
  }
} // namespace dlmfd::fd
