// The check that stops a run whose particles overlap each other or a wall
// by more than a limit: shared by the collision models (collision_model.h)
// and by the cases without any (collision model = none, 3D).
#pragma once

#include <dlmfd/particles/box_walls.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/particle.h>

#include <vector>

namespace dlmfd
{
  /// Throws RunError naming the pair (or the particle and the wall) if two
  /// particles, or a particle and a wall, overlap by more than @p limit
  /// radii (of the smaller particle) at time @p time; @p why ends the
  /// message: what the limit is and the remedy that works.
  template <int dim>
  void check_overlaps(const std::vector<Particle<dim>> &particles, NeighbourList<dim> &neighbours,
                      const BoxWalls<dim> &walls, double limit, const char *why, double time);
} // namespace dlmfd
