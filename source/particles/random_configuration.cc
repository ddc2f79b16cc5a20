#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/random_configuration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

namespace dlmfd
{
  unsigned int random_suspension_size(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                                      const unsigned int dim)
  {
    if (random.number > 0)
      return random.number;
    if (random.area_fraction <= 0.)
      return 0;
    const double a = random.radius;
    if (dim == 2)
      return static_cast<unsigned int>(
        std::lround(random.area_fraction * geometry.length * geometry.height / (M_PI * a * a)));
    return static_cast<unsigned int>(std::lround(random.area_fraction * geometry.length * geometry.height *
                                                 geometry.depth / (4. / 3. * M_PI * a * a * a)));
  }

  namespace
  {
    template <int dim>
    void place_random_particles(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                                std::vector<ParticleDescription> &particles)
    {
      const unsigned int n = random_suspension_size(geometry, random, dim);
      if (n == 0)
        return;
      const double      a     = random.radius;
      const double      gap   = random.minimum_gap * a;
      const double      wall  = random.wall_gap * a;
      const std::string where = "entry <particles/random suspension/";
      if (a <= 0.)
        throw InputError(where + "radius>: must be positive");
      // the centres' range in each direction
      std::array<double, dim> low, high;
      for (unsigned int d = 0; d < dim; ++d)
        {
          low[d]  = geometry.periodic(d) ? 0. : a + wall;
          high[d] = geometry.periodic(d) ? geometry.extent(d) : geometry.extent(d) - a - wall;
          if (high[d] <= low[d])
            throw InputError(where + "radius>: particles of radius " + std::to_string(a) +
                             " (with the wall gap) do not fit in the box");
        }

      // bins of the placed centres, at least as wide as the largest excluded distance
      double a_max = a;
      for (const auto &P : particles)
        a_max = std::max(a_max, P.radius);
      auto centre_of = [](const ParticleDescription &P) {
        Point<dim> c;
        for (unsigned int d = 0; d < dim; ++d)
          c[d] = P.center[d];
        return c;
      };
      CellBins<dim> bins(geometry, 2 * a_max + gap);
      for (unsigned int p = 0; p < particles.size(); ++p)
        bins.insert(p, centre_of(particles[p]));
      auto fits = [&](const Point<dim> &c) {
        bool free = true;
        bins.for_each_near(c, [&](const unsigned int q) {
          if (geometry.separation(centre_of(particles[q]), c).norm() < a + particles[q].radius + gap)
            free = false;
        });
        return free;
      };

      std::mt19937 generator(random.seed);
      // a double in [0, 1) from 53 bits of two draws: the same on every platform
      auto uniform = [&generator]() {
        const double hi = generator() >> 5, lo = generator() >> 6;
        return (hi * 67108864. + lo) / 9007199254740992.;
      };
      const unsigned long max_attempts = 100000;
      for (unsigned int k = 0; k < n; ++k)
        {
          unsigned long attempt = 0;
          Point<dim>    c;
          do
            {
              if (++attempt > max_attempts)
                throw InputError(where + (random.number > 0 ? "number of particles" : "area fraction") +
                                 ">: could place only " + std::to_string(k) + " of " + std::to_string(n) +
                                 " random particles (" + std::to_string(max_attempts) +
                                 " attempts for the next one); random sequential placement jams near " +
                                 (dim == 2 ? "an area fraction of 0.55" : "a volume fraction of 0.38") +
                                 ", less with gaps");
              // the last direction drawn first (the order in which the 2D
              // suspensions have always been drawn)
              for (int d = dim - 1; d >= 0; --d)
                c[d] = low[d] + (high[d] - low[d]) * uniform();
            }
          while (!fits(c));
          ParticleDescription P;
          for (unsigned int d = 0; d < dim; ++d)
            P.center[d] = c[d];
          P.radius = a;
          particles.push_back(P);
          bins.insert(particles.size() - 1, c);
        }
    }
  } // namespace

  void add_random_particles(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                            std::vector<ParticleDescription> &particles, const unsigned int dim)
  {
    if (dim == 2)
      place_random_particles<2>(geometry, random, particles);
    else
      place_random_particles<3>(geometry, random, particles);
  }
} // namespace dlmfd
