#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/random_configuration.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace dlmfd
{
  unsigned int random_suspension_size(const GeometryParameters &geometry, const RandomSuspensionParameters &random)
  {
    if (random.number > 0)
      return random.number;
    if (random.area_fraction <= 0.)
      return 0;
    return static_cast<unsigned int>(
      std::lround(random.area_fraction * geometry.length * geometry.height / (M_PI * random.radius * random.radius)));
  }

  void add_random_particles(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                            std::vector<ParticleDescription> &particles)
  {
    const unsigned int n = random_suspension_size(geometry, random);
    if (n == 0)
      return;
    const double a     = random.radius;
    const double gap   = random.minimum_gap * a;
    const double wall  = random.wall_gap * a;
    const double x_min = geometry.periodic_in_x ? 0. : a + wall;
    const double x_max = geometry.periodic_in_x ? geometry.length : geometry.length - a - wall;
    const double y_min = geometry.periodic_in_y ? 0. : a + wall;
    const double y_max = geometry.periodic_in_y ? geometry.height : geometry.height - a - wall;
    const std::string where = "entry <particles/random suspension/";
    if (a <= 0.)
      throw InputError(where + "radius>: must be positive");
    if (x_max <= x_min || y_max <= y_min)
      throw InputError(where + "radius>: particles of radius " + std::to_string(a) + " (with the wall gap) do not fit in the box");

    // bins of the placed centres, at least as wide as the largest excluded distance
    double a_max = a;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    CellBins bins(geometry, 2 * a_max + gap);
    for (unsigned int p = 0; p < particles.size(); ++p)
      bins.insert(p, particles[p].center);
    auto fits = [&](const Point<2> &c) {
      bool free = true;
      bins.for_each_near(c, [&](const unsigned int q) {
        if (geometry.separation(particles[q].center, c).norm() < a + particles[q].radius + gap)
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
        Point<2>      c;
        do
          {
            if (++attempt > max_attempts)
              throw InputError(where + (random.number > 0 ? "number of particles" : "area fraction") +
                               ">: could place only " + std::to_string(k) + " of " + std::to_string(n) +
                               " random particles (" + std::to_string(max_attempts) +
                               " attempts for the next one); random sequential placement jams near an "
                               "area fraction of 0.55, less with gaps");
            c = Point<2>(x_min + (x_max - x_min) * uniform(), y_min + (y_max - y_min) * uniform());
          }
        while (!fits(c));
        ParticleDescription d;
        d.center = c;
        d.radius = a;
        particles.push_back(d);
        bins.insert(particles.size() - 1, c);
      }
  }
} // namespace dlmfd
