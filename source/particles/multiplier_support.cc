#include <dlmfd/particles/multiplier_support.h>

namespace dlmfd
{
  void CouplingPoints::clear()
  {
    location.clear();
    weight.clear();
    particle.clear();
    first_shape.clear();
    shapes.clear();
    offset.clear();
  }

  void CouplingPoints::add_point(const Point<2> &x, const double w, const unsigned int particle_index)
  {
    first_shape.push_back(shapes.size());
    location.push_back(x);
    weight.push_back(w);
    particle.push_back(particle_index);
  }

  void CouplingPoints::add_shape(const types::global_dof_index dof, const unsigned int component, const double value)
  {
    shapes.push_back({dof, component, value});
  }

  void CouplingPoints::close(const std::vector<Particle> &particles)
  {
    first_shape.push_back(shapes.size());
    offset.resize(size());
    for (unsigned int q = 0; q < size(); ++q)
      offset[q] = particles[particle[q]].to_particle_frame(location[q]);
  }

  void CouplingPoints::follow(const std::vector<Particle> &particles)
  {
    for (unsigned int q = 0; q < size(); ++q)
      location[q] = particles[particle[q]].from_particle_frame(offset[q]);
  }
} // namespace dlmfd
