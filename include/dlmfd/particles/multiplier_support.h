// What a multiplier discretisation gives the coupling with a fluid field:
// the points x_q through which it is coupled, their weights w_q, and the
// multiplier shape functions psi_j that are nonzero at each point, so that
//
//   C_ij = sum_q phi_i(x_q) psi_j(x_q) w_q.
//
// Two discretisations provide it: the Lagrangian FE meshes (quadrature points
// of a Triangulation<1,2> or <2,2>, lagrangian_mesh.h) and the paper's
// collocation elements (Fig. 2, collocation_elements.h). Both follow the
// particles: move() re-places the points for the particles' new centres and
// orientations (in the particle frame nothing changes).
#pragma once

#include <dlmfd/particles/particle.h>

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <vector>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  struct CouplingPoints
  {
    struct Shape
    {
      types::global_dof_index dof;
      unsigned int            component; // the fluid component it couples to
      double                  value;     // psi_j(x_q)
    };
    std::vector<Point<dim>>   location;
    std::vector<double>       weight;
    std::vector<unsigned int> particle;
    std::vector<unsigned int> first_shape; // shapes of point q: [first_shape[q], first_shape[q+1])
    std::vector<Shape>        shapes;
    std::vector<Tensor<1, dim>> offset; // of each point from its particle's centre, in the particle frame

    unsigned int size() const { return location.size(); }
    void         clear();
    void         add_point(const Point<dim> &x, double w, unsigned int particle_index);
    void         add_shape(types::global_dof_index dof, unsigned int component, double value);
    /// After the last point: records each point in its particle's frame.
    void close(const std::vector<Particle<dim>> &particles);
    /// Places every point where the particles' current centres and
    /// orientations carry it; weights and shapes stay.
    void follow(const std::vector<Particle<dim>> &particles);
  };

  /// The multiplier's unknowns: which particle and fluid component each
  /// DoF belongs to (all the Schur complement and its blocks need to know).
  class MultiplierDofs
  {
  public:
    virtual ~MultiplierDofs() = default;
    virtual unsigned int n_dofs() const = 0;
    /// Multiplier components (1: temperature, dim: velocity).
    virtual unsigned int n_components() const = 0;
    virtual unsigned int particle_of_dof(types::global_dof_index j) const  = 0;
    virtual unsigned int component_of_dof(types::global_dof_index j) const = 0;
  };

  template <int dim>
  class MultiplierSupport : public MultiplierDofs
  {
  public:
    /// Re-places the points for the particles' current centres and orientations.
    virtual void move(const std::vector<Particle<dim>> &particles) = 0;
    virtual const CouplingPoints<dim> &points() const = 0;
  };
} // namespace dlmfd
