// A seeded random configuration of non-overlapping particles: random
// sequential addition (uniform trial centres, rejected when they come closer
// than the minimum gap to a placed particle or a wall). The draw depends on
// the seed only (std::mt19937's integer sequence, turned into doubles here),
// so a case gives the same suspension on every rank and every run.
#pragma once

#include <dlmfd/core/parameters.h>

#include <vector>

namespace dlmfd
{
  /// Adds the particles @p random asks for to @p particles (which stay, and
  /// which the new ones keep clear of). Throws InputError naming the entry if
  /// the box cannot take them.
  /// @p dim: disks placed in the box's first two directions, or spheres in all three.
  void add_random_particles(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                            std::vector<ParticleDescription> &particles, unsigned int dim = 2);

  /// The number of particles of radius a the area (2D) or volume (3D) fraction asks for.
  unsigned int random_suspension_size(const GeometryParameters &geometry, const RandomSuspensionParameters &random,
                                      unsigned int dim = 2);
} // namespace dlmfd
