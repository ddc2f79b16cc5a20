#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/overlap_check.h>

#include <cstdio>
#include <string>

namespace dlmfd
{
  namespace
  {
    template <int dim>
    std::string coordinates(const Point<dim> &x)
    {
      std::string s;
      char        c[32];
      for (unsigned int d = 0; d < dim; ++d)
        {
          std::snprintf(c, sizeof(c), "%s%.6g", d > 0 ? ", " : "", x[d]);
          s += c;
        }
      return s;
    }
  } // namespace

  template <int dim>
  void check_overlaps(const std::vector<Particle<dim>> &particles, NeighbourList<dim> &neighbours,
                      const BoxWalls<dim> &walls, const double limit, const char *why, const double time)
  {
    neighbours.update(particles, 0.);
    for (const auto &pair : neighbours.pairs())
      {
        const double a = std::min(particles[pair.p].radius, particles[pair.q].radius);
        if (pair.gap < -limit * a)
          {
            char m[320];
            std::snprintf(m, sizeof(m),
                          "particles %u and %u overlap by %.3g radii at t = %.6g (centre distance %.6g, sum of "
                          "radii %.6g; %s)",
                          pair.p, pair.q, -pair.gap / a, time, pair.separation.norm(),
                          particles[pair.p].radius + particles[pair.q].radius, why);
            throw RunError(m);
          }
      }
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const auto &P = particles[p];
        for (const unsigned int s : walls.sides)
          {
            const double distance = walls.distance(P.center, s);
            if (distance - P.radius < -limit * P.radius)
              {
                char m[400];
                std::snprintf(m, sizeof(m),
                              "particle %u left the box: it overlaps the %s wall by %.3g radii at t = %.6g (centre "
                              "(%s), radius %.3g; %s)",
                              p, side_name(s), (P.radius - distance) / P.radius, time,
                              coordinates(P.center).c_str(), P.radius, why);
                throw RunError(m);
              }
          }
      }
  }

  template void check_overlaps(const std::vector<Particle<2>> &, NeighbourList<2> &, const BoxWalls<2> &, double,
                               const char *, double);
  template void check_overlaps(const std::vector<Particle<3>> &, NeighbourList<3> &, const BoxWalls<3> &, double,
                               const char *, double);
} // namespace dlmfd
