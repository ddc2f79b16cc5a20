#include <dlmfd/particles/neighbour_list.h>

namespace dlmfd
{
  template <int dim>
  CellBins<dim>::CellBins(const GeometryParameters &geometry, const double width)
  {
    int n_bins = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        periodic[d] = geometry.periodic(d);
        extent[d]   = geometry.extent(d);
        n[d]        = std::max(1, static_cast<int>(std::floor(extent[d] / width)));
        n_bins *= n[d];
      }
    bins.resize(n_bins);
  }

  template <int dim>
  std::array<int, dim> CellBins<dim>::bin(const Point<dim> &x_in) const
  {
    std::array<int, dim> I;
    for (unsigned int d = 0; d < dim; ++d)
      {
        double x = x_in[d];
        if (periodic[d])
          x -= extent[d] * std::floor(x / extent[d]);
        I[d] = std::clamp(static_cast<int>(std::floor(x / (extent[d] / n[d]))), 0, n[d] - 1);
      }
    return I;
  }

  template <int dim>
  void CellBins<dim>::insert(const unsigned int index, const Point<dim> &x)
  {
    const std::array<int, dim> I = bin(x);
    int                        k = 0;
    for (int d = dim - 1; d >= 0; --d)
      k = k * n[d] + I[d];
    bins[k].push_back(index);
  }

  template <int dim>
  NeighbourList<dim>::NeighbourList(const GeometryParameters &geometry)
    : geometry(geometry)
  {}

  template <int dim>
  void NeighbourList<dim>::update(const std::vector<Particle<dim>> &particles, const double reach)
  {
    found.clear();
    const unsigned int n = particles.size();
    if (n < 2)
      return;
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    // bins at least as wide as the largest centre distance of a pair within reach
    CellBins<dim> bins(geometry, 2 * a_max + std::max(reach, 0.));
    for (unsigned int p = 0; p < n; ++p)
      bins.insert(p, particles[p].center);
    for (unsigned int p = 0; p < n; ++p)
      bins.for_each_near(particles[p].center, [&](const unsigned int q) {
        if (q <= p)
          return;
        const Tensor<1, dim> d   = geometry.separation(particles[p].center, particles[q].center);
        const double         gap = d.norm() - particles[p].radius - particles[q].radius;
        if (gap < reach)
          found.push_back({p, q, d, gap});
      });
    std::sort(found.begin(), found.end(),
              [](const Pair &a, const Pair &b) { return a.p < b.p || (a.p == b.p && a.q < b.q); });
  }

  template class CellBins<2>;
  template class CellBins<3>;
  template class NeighbourList<2>;
  template class NeighbourList<3>;
} // namespace dlmfd
