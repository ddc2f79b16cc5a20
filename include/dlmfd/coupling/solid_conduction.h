// The solid's excess conduction carried by the fluid's own temperature
// gradient (`solid conduction = fluid gradient`, issue 17): in place of
// (64)'s (k_r - 1)/Pe int_P grad T_s . grad psi on the solid mesh, the
// fluid equation gets the deficit
//
//   (k_r - 1)/Pe int_P grad T_f . grad phi_i = (k_r - 1)/Pe (G T_f)_i,
//   G_ij = int_P grad phi_i . grad phi_j,
//
// phi_i the fluid's Q1 shape functions, P the particles' disks. With it the
// fluid's stiffness is K_f + (k_r - 1) G = int k(x) grad T . grad v, k = k_r
// inside the particles and 1 outside: positive definite for every k_r > 0,
// where the solid mesh's (k_r - 1) P^T A_s P (P = D^-1 C^T) can outweigh the
// fluid's stiffness on the modes the solid mesh sees and the fluid mesh does
// not (doc/verification.md section 9).
//
// The integral is taken on the fluid cells, so that each cell's part is
// never more than its own stiffness (0 <= G_c <= K_c): a fluid cell inside a
// disk by the 2 x 2 Gauss rule (exact for the Q1 gradients), a cell the
// circle cuts by that rule on its quarters, halved again where the circle
// still cuts them (down to h/32), keeping the Gauss points inside the disk.
// The disk is the particle's exact circle, whatever the solid mesh: the
// conduction sees the real particle. Not the solid mesh's own quadrature
// points: their cells straddle the fluid cells' edges, across which the
// integrand jumps, so that rule does not converge (doc/method.md).
//
// The operator is rebuilt after every move from the particles' positions
// (each rank the cells it owns): the step uses G at the particles' current
// place for both halves of Crank-Nicolson.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/uniform_cell_locator.h>
#include <dlmfd/particles/particle.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace dlmfd
{
  class SolidConduction
  {
  public:
    SolidConduction(const GeometryParameters &geometry, MPI_Comm comm);

    /// Builds G for the particles' current disks on this rank's cells.
    void locate(const std::vector<Particle<2>> &particles, const DoFHandler<2> &fluid_dofs,
                const AffineConstraints<double> &fluid_constraints, const UniformCellLocator<2> &locator);

    /// f += factor G u, condensed as CouplingOperator::spread() (Dirichlet
    /// rows dropped, periodic copies to their masters); u ghosted, with its
    /// periodic copies and wall values; compresses.
    void vmult_add(const TrilinosWrappers::MPI::Vector &u, double factor, TrilinosWrappers::MPI::Vector &f) const;
    /// The same on the rows that a Dirichlet condition constrains only: the
    /// heat the condensed form drops there (its part of the wall fluxes).
    void vmult_add_on_dirichlet_rows(const TrilinosWrappers::MPI::Vector &u, double factor,
                                     TrilinosWrappers::MPI::Vector &f) const;
    /// int_P grad u per particle, summed over the ranks.
    std::vector<Tensor<1, 2>> gradient_integrals(const TrilinosWrappers::MPI::Vector &u) const;
    /// int_P 1 per particle as the rule sees it, summed over the ranks.
    std::vector<double> areas() const;

  private:
    /// One particle's part of one fluid cell.
    struct CellPart
    {
      unsigned int                           particle;
      std::array<types::global_dof_index, 4> dofs;
      double                                 matrix[4][4]; // int_{P cap c} grad phi_i . grad phi_j
      std::array<Tensor<1, 2>, 4>            gradient;     // int_{P cap c} grad phi_i
      double                                 area;         // |P cap c|
    };
    struct Target
    {
      types::global_dof_index row;
      double                  factor;
    };
    void multiply(const TrilinosWrappers::MPI::Vector &u, double factor,
                  const std::vector<std::array<std::vector<Target>, 4>> &targets, TrilinosWrappers::MPI::Vector &f) const;

    const GeometryParameters &geometry;
    MPI_Comm                  comm;
    unsigned int              n_particles = 0;
    std::vector<CellPart>     parts;
    // per part and cell DoF: the condensed rows, and the Dirichlet rows
    std::vector<std::array<std::vector<Target>, 4>> condensed_targets, dirichlet_targets;
    mutable std::vector<types::global_dof_index>    rows;
    mutable std::vector<double>                     values;
  };
} // namespace dlmfd
