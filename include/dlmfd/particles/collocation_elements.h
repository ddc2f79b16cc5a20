// The paper's collocation-element discretisation of the rigidity multiplier
// (Section 3.1.2, Fig. 2): the disk is covered by small circular elements
// whose centres lie on concentric rings, and the multiplier is constant on
// each element (one vector DoF per element). An element's velocity is the
// weighted mean of the velocity at its centre (weight N/2) and at N points
// on its boundary (weight 1 each, the trapezoidal rule), so the element
// couples to the fluid through N + 1 points with weights
//   w_centre = A_e (N/2) / (3N/2),  w_boundary = A_e / (3N/2),
// A_e the area the element stands for.
//
// Rings: element radius rho = (collocation element radius) h, centres on
// rings k = 0..K of radius k D, D about (collocation ring spacing) h, the
// outer ring at a - rho so that the outer elements reach the particle
// surface (collocation outer ring = inside) or at a (on surface: where the
// collocation-point method has its boundary points); ring k has 2 round(pi k) elements (symmetric about both axes), each standing for an equal
// share of the annulus between the mid-radii (the outer one up to a). The
// paper takes the radius "slightly larger than the velocity mesh size" for
// the Uzawa convergence; the elements overlap.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/particles/multiplier_support.h>

namespace dlmfd
{
  class CollocationElements : public MultiplierSupport<2>
  {
  public:
    CollocationElements(const std::vector<Particle<2>> &particles, const ParticleParameters &parameters, double h);

    void                  move(const std::vector<Particle<2>> &particles) override;
    const CouplingPoints<2> &points() const override { return coupling_points; }
    unsigned int          n_dofs() const override { return 2 * element_particle.size(); }
    unsigned int          n_components() const override { return 2; }
    unsigned int particle_of_dof(types::global_dof_index j) const override { return element_particle[j / 2]; }
    unsigned int component_of_dof(types::global_dof_index j) const override { return j % 2; }

  private:
    /// The points at the placement of @p particles (the construction).
    void make_points(const std::vector<Particle<2>> &particles);

    unsigned int              n_boundary_points;
    std::vector<unsigned int> element_particle;
    std::vector<Point<2>>     element_offset; // centre in the particle frame
    std::vector<double>       element_area;
    std::vector<double>       radius; // per particle
    CouplingPoints<2>         coupling_points;
  };
} // namespace dlmfd
