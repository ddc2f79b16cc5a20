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

  void CouplingPoints::close()
  {
    first_shape.push_back(shapes.size());
  }
} // namespace dlmfd
