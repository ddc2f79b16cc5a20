#include <dlmfd/particles/neighbour_list.h>

namespace dlmfd
{
  CellBins::CellBins(const GeometryParameters &geometry, const double width)
    : periodic_x(geometry.periodic_in_x)
    , periodic_y(geometry.periodic_in_y)
    , length(geometry.length)
    , height(geometry.height)
    , nx(std::max(1, static_cast<int>(std::floor(geometry.length / width))))
    , ny(std::max(1, static_cast<int>(std::floor(geometry.height / width))))
    , bins(nx * ny)
  {}

  std::pair<int, int> CellBins::bin(const Point<2> &x_in) const
  {
    double x = x_in[0], y = x_in[1];
    if (periodic_x)
      x -= length * std::floor(x / length);
    if (periodic_y)
      y -= height * std::floor(y / height);
    return {std::clamp(static_cast<int>(std::floor(x / (length / nx))), 0, nx - 1),
            std::clamp(static_cast<int>(std::floor(y / (height / ny))), 0, ny - 1)};
  }

  void CellBins::insert(const unsigned int index, const Point<2> &x)
  {
    const auto [I, J] = bin(x);
    bins[I + nx * J].push_back(index);
  }

  NeighbourList::NeighbourList(const GeometryParameters &geometry)
    : geometry(geometry)
  {}

  void NeighbourList::update(const std::vector<Particle> &particles, const double reach)
  {
    found.clear();
    const unsigned int n = particles.size();
    if (n < 2)
      return;
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    // bins at least as wide as the largest centre distance of a pair within reach
    CellBins bins(geometry, 2 * a_max + std::max(reach, 0.));
    for (unsigned int p = 0; p < n; ++p)
      bins.insert(p, particles[p].center);
    for (unsigned int p = 0; p < n; ++p)
      bins.for_each_near(particles[p].center, [&](const unsigned int q) {
        if (q <= p)
          return;
        const Tensor<1, 2> d   = geometry.separation(particles[p].center, particles[q].center);
        const double       gap = d.norm() - particles[p].radius - particles[q].radius;
        if (gap < reach)
          found.push_back({p, q, d, gap});
      });
    std::sort(found.begin(), found.end(),
              [](const Pair &a, const Pair &b) { return a.p < b.p || (a.p == b.p && a.q < b.q); });
  }
} // namespace dlmfd
