#include <dlmfd/core/input_error.h>
#include <dlmfd/fd/random_flux.h>
#include <dlmfd/particles/brownian_force.h>

#include <cmath>

namespace dlmfd::fd
{
  namespace
  {
    // the finite-difference path's own stream: (step, edge << 2 | component << 1 | direction)
    constexpr std::uint32_t edge_flux_stream = 0x46446678u; // "FDfx"

    bool supported(const LineLayout &line)
    {
      return line.periodic || (line.low == LineLayout::End::fixed && line.high == LineLayout::End::fixed);
    }
  } // namespace

  RandomFlux::RandomFlux(const StructuredGrid &grid, const FieldLayout &layout, const double viscosity,
                         const double thermal_energy, const std::uint32_t seed)
    : grid(grid)
    , layout(layout)
    , viscosity(viscosity)
    , thermal_energy(thermal_energy)
    , seed(seed)
  {
    // an adiabatic (reflecting) line end has half the lumped mass and a
    // non-symmetric stencil, which the factorisation above does not cover
    if (!supported(layout.x) || !supported(layout.y))
      throw RunError("fluctuating hydrodynamics on the finite-difference path needs every velocity line "
                     "periodic or fixed at both ends");
  }

  void RandomFlux::edge_pair(const std::uint64_t step, const unsigned int component, const unsigned int direction,
                             const unsigned int i, const unsigned int j, double &xi, double &zeta) const
  {
    // the edge from node (i, j): x-edges and y-edges numbered like the nodes
    const std::uint64_t edge = grid.node(i, j);
    const Tensor<1, 2>  g    = counter_gaussian_pair(seed, edge_flux_stream, step, (edge << 2) | (component << 1) | direction);
    xi                       = g[0];
    zeta                     = g[1];
  }

  void RandomFlux::add(const std::uint64_t step, const double dt, std::vector<double> &forcing_x,
                       std::vector<double> &forcing_y) const
  {
    add_component(step, dt, 0, forcing_x);
    add_component(step, dt, 1, forcing_y);
  }

  void RandomFlux::add_component(const std::uint64_t step, const double dt, const unsigned int component,
                                 std::vector<double> &forcing) const
  {
    const unsigned int nx = grid.nx(), ny = grid.ny();
    const LineLayout  &X = layout.x, &Y = layout.y;
    divergence.assign(grid.n_nodes(), 0.);
    zeta_x.assign(grid.n_nodes(), 0.);
    zeta_y.assign(grid.n_nodes(), 0.);
    // the far node of an edge along a line: node n_cells of a periodic line is node 0
    auto next = [](const LineLayout &line, const unsigned int i) { return line.periodic && i + 1 == line.n_nodes - 1 ? 0 : i + 1; };

    // D_x^T of the x-edges of the rows with free nodes: edge (i, i + 1) adds
    // its value at i + 1 and takes it from i (D u = u_{i+1} - u_i)
    for (unsigned int j = Y.first_free(); j < Y.end_free(); ++j)
      for (unsigned int i = 0; i < nx; ++i)
        {
          double xi, zeta;
          edge_pair(step, component, 0, i, j, xi, zeta);
          const unsigned int a = grid.node(i, j), b = grid.node(next(X, i), j);
          divergence[b] += xi;
          divergence[a] -= xi;
          zeta_x[b] += zeta;
          zeta_x[a] -= zeta;
        }
    // D_y^T of the y-edges of the columns with free nodes
    for (unsigned int i = X.first_free(); i < X.end_free(); ++i)
      for (unsigned int j = 0; j < ny; ++j)
        {
          double xi, zeta;
          edge_pair(step, component, 1, i, j, xi, zeta);
          const unsigned int a = grid.node(i, j), b = grid.node(i, next(Y, j));
          divergence[b] += xi;
          divergence[a] -= xi;
          zeta_y[b] += zeta;
          zeta_y[a] -= zeta;
        }

    // the second differences of unit spacing on the free nodes, the fixed
    // nodes counting as zero (the homogeneous condition of the fluctuations)
    auto value = [&](const std::vector<double> &w, const unsigned int i, const unsigned int j) {
      return layout.is_free(i, j) ? w[grid.node(i, j)] : 0.;
    };
    auto wrap = [](const LineLayout &line, const unsigned int i, const int offset) -> unsigned int {
      if (offset < 0)
        return line.periodic ? line.below(i) : i - 1;
      return line.periodic ? line.above(i) : i + 1;
    };
    const double amplitude = std::sqrt(2. * thermal_energy * viscosity / dt) / (grid.h() * grid.h());
    const double a         = viscosity * dt / (2. * grid.h() * grid.h());
    for (unsigned int j = Y.first_free(); j < Y.end_free(); ++j)
      for (unsigned int i = X.first_free(); i < X.end_free(); ++i)
        {
          const double lx_of_zeta_y =
            value(zeta_y, wrap(X, i, -1), j) - 2. * value(zeta_y, i, j) + value(zeta_y, wrap(X, i, +1), j);
          const double ly_of_zeta_x =
            value(zeta_x, i, wrap(Y, j, -1)) - 2. * value(zeta_x, i, j) + value(zeta_x, i, wrap(Y, j, +1));
          forcing[grid.node(i, j)] += amplitude * (divergence[grid.node(i, j)] + a * (lx_of_zeta_y + ly_of_zeta_x));
        }
    grid.update_periodic_images(forcing);
  }
} // namespace dlmfd::fd
