#include <dlmfd/particles/multiplier_support.h>

namespace dlmfd
{
  template <int dim>
  void CouplingPoints<dim>::clear()
  {
    location.clear();
    weight.clear();
    particle.clear();
    first_shape.clear();
    shapes.clear();
    offset.clear();
  }

  template <int dim>
  void CouplingPoints<dim>::add_point(const Point<dim> &x, const double w, const unsigned int particle_index)
  {
    first_shape.push_back(shapes.size());
    location.push_back(x);
    weight.push_back(w);
    particle.push_back(particle_index);
  }

  template <int dim>
  void CouplingPoints<dim>::add_shape(const types::global_dof_index dof, const unsigned int component, const double value)
  {
    shapes.push_back({dof, component, value});
  }

  template <int dim>
  void CouplingPoints<dim>::close(const std::vector<Particle<dim>> &particles)
  {
    first_shape.push_back(shapes.size());
    offset.resize(size());
    for (unsigned int q = 0; q < size(); ++q)
      offset[q] = particles[particle[q]].to_particle_frame(location[q]);
  }

  template <int dim>
  void CouplingPoints<dim>::follow(const std::vector<Particle<dim>> &particles)
  {
    for (unsigned int q = 0; q < size(); ++q)
      location[q] = particles[particle[q]].from_particle_frame(offset[q]);
  }
  template struct CouplingPoints<2>;
  template struct CouplingPoints<3>;
} // namespace dlmfd
