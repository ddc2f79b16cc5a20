// The Lagrangian FE meshes attached to the particles: the surface mesh
// (dim = spacedim - 1: in 2D a polygon of N segments with vertices on the
// circle, in 3D the refined six-cell hyper_sphere) that carries the
// temperature boundary multiplier of (47)-(48), and the ball mesh (dim =
// spacedim: a refined balanced ball, 12 cells in 2D, 32 in 3D) that carries
// the rigidity multiplier of (33)-(34) and the solid temperature. All particles share one Triangulation; a cell's
// material id is the index of its particle. Every rank holds the whole mesh.
// The mesh follows its particles rigidly: move() places every vertex at
// centre + R(orientation) (its position in the particle frame), and the
// coupling points, computed once by an FEValues pass, go along with it. It
// turns with the particle (angle or quaternion, particle.h) rather than
// staying put: a discrete sphere is not rotation-invariant (its cells are
// not), and a mesh that stayed would let the multiplier's discretisation
// error of a spinning body rotate against it; turning, a body's coupling is
// the same in its own frame at every step.
//
// Geometry::curved (the default): the cells on the particle surface are
// curved, their boundary edge (dim = 2) or the cell itself (dim = 1) lying
// on a SphericalManifold about the particle centre, and mapping() is a
// MappingQ(2) that follows it. With straight cells (Geometry::polygon,
// MappingQ1) the mesh covers the inscribed polygon only: a 16-gon has 2.5 %
// less area than the disk (at h = a/8 with cells of about 2 h), so a
// rigidity multiplier on it holds a smaller particle. On curved cells the
// mapped Q1 space no longer holds the linear functions, and the discrete
// identity k_e = k_d of (81)/(83) that rests on them is lost; the degree-2
// element (FE_Q(2) on the same MappingQ(2), isoparametric) holds them again
// (the solid temperature's `solid element`, doc/method.md). Everything
// integrated over the mesh uses mapping().
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/particles/multiplier_support.h>
#include <dlmfd/particles/particle.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <vector>

namespace dlmfd
{
  template <int dim, int spacedim>
  class LagrangianMesh : public MultiplierSupport<spacedim>
  {
  public:
    enum class Geometry
    {
      curved, // the surface cells on the circle (MappingQ(2))
      polygon // straight cells: the inscribed polygon (MappingQ1)
    };

    /// Builds the mesh of every particle for fluid cell size @p h, with
    /// @p n_components multiplier components (1: temperature, spacedim:
    /// velocity) of FE_Q(@p degree). The coupling rule for degree p: the
    /// trapezoidal rule is the nodal one (QTrapezoid for p = 1, the
    /// Gauss-Lobatto points of the Q2 nodes for p = 2), Gauss is QGauss(p + 1).
    LagrangianMesh(const std::vector<Particle<spacedim>> &particles, const ParticleParameters &parameters, double h,
                   unsigned int n_components, Geometry geometry = Geometry::curved, unsigned int degree = 1);

    void                  move(const std::vector<Particle<spacedim>> &particles) override;
    const CouplingPoints<spacedim> &points() const override { return coupling_points; }
    unsigned int          n_dofs() const override { return dofs.n_dofs(); }
    unsigned int          n_components() const override { return finite_element->n_components(); }
    unsigned int particle_of_dof(types::global_dof_index i) const override { return dof_particle[i]; }
    unsigned int component_of_dof(types::global_dof_index i) const override { return dof_component[i]; }

    const Triangulation<dim, spacedim> &triangulation() const { return tria; }
    const DoFHandler<dim, spacedim>    &dof_handler() const { return dofs; }
    const FiniteElement<dim, spacedim> &fe() const { return *finite_element; }
    /// The geometry of the cells at the current placement (curved: exact on
    /// the particle surface up to the MappingQ(2) interpolation of the arc).
    const Mapping<dim, spacedim> &mapping() const { return *cell_mapping; }
    /// The coupling rule on each Lagrangian cell (trapezoidal or Gauss).
    const Quadrature<dim> &quadrature() const { return rule; }
    /// A Gauss rule exact for the mass matrix on straight cells (degree + 1 points).
    unsigned int gauss_points() const { return finite_element->degree + 1; }
    unsigned int           n_particles() const { return n_particle; }

  private:
    /// The quadrature points, weights and shape values at the placement of
    /// @p particles (the construction: move() carries them along).
    void make_points(const std::vector<Particle<spacedim>> &particles);
    /// Attaches to manifold id p a SphericalManifold about particle p's centre.
    void attach_surface_manifolds(const std::vector<Particle<spacedim>> &particles);

    Triangulation<dim, spacedim>             tria;
    std::unique_ptr<FESystem<dim, spacedim>> finite_element;
    DoFHandler<dim, spacedim>                dofs;
    Quadrature<dim>                          rule;
    Geometry                                 geometry;
    std::unique_ptr<Mapping<dim, spacedim>>  cell_mapping;
    unsigned int                             n_particle;
    std::vector<unsigned int>                dof_particle, dof_component;
    std::vector<unsigned int>                vertex_particle; // by vertex index
    std::vector<Tensor<1, spacedim>>         vertex_offset;   // in the particle frame
    CouplingPoints<spacedim>                 coupling_points;
  };
} // namespace dlmfd
