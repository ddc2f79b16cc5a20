// The layout of the fluid fields on the uniform mesh, shared by both
// discretisations: which DoFs the walls and the periodic sides constrain,
// the lumped (nodal) mass, the wall nodes that carry each side's heat flux,
// and field integrals. The FE solvers assemble their operators on this
// layout; the FD solvers number their grid nodes through it, so that the
// particles, multipliers and output see one and the same field.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <utility>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// Periodicity and the wall velocities (walls at rest win at a corner
  /// shared with a moving wall), on the locally relevant DoFs of @p dofs.
  template <int dim>
  void make_velocity_constraints(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                 const BoundaryParameters &boundary, AffineConstraints<double> &constraints);

  /// Periodicity and the Dirichlet wall temperatures.
  template <int dim>
  void make_temperature_constraints(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                    const BoundaryParameters &boundary, AffineConstraints<double> &constraints);

  /// The lumped mass M_L: int phi_i (the row sums of the Q1 mass, |K|/2^dim
  /// from every cell at node i), condensed with @p constraints. For a vector
  /// field every component gets the same. The one place M_L is formed.
  template <int dim>
  TrilinosWrappers::MPI::Vector lumped_mass(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                            double cell_size, MPI_Comm comm);

  /// 1/M_L on unconstrained DoFs and 0 on constrained ones (lumped_mass()).
  template <int dim>
  TrilinosWrappers::MPI::Vector inverse_lumped_mass(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                                    double cell_size, MPI_Comm comm);

  /// For every side, the locally owned temperature DoFs on it with the
  /// weight they count with in that side's heat flux: 1 on a Dirichlet side
  /// (1/2 at a node on two Dirichlet sides), 1 on an adiabatic side except
  /// where a Dirichlet neighbour owns the corner; periodic sides are empty.
  using WallDofs = std::array<std::vector<std::pair<types::global_dof_index, double>>, max_sides>;
  template <int dim>
  WallDofs wall_flux_dofs(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh, const BoundaryParameters &boundary);

  /// Sorted (coordinate along @p side, nodal flux / int_side phi_i ds) of
  /// the wall DoFs, gathered on rank 0 (empty elsewhere).
  template <int dim>
  std::vector<std::pair<double, double>> local_wall_values(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                                           const WallDofs &walls, unsigned int side,
                                                           const TrilinosWrappers::MPI::Vector &nodal_flux);

  /// 1/2 int |u|^2 (2x2 Gauss) of a ghosted vector field.
  template <int dim>
  double kinetic_energy(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &u);

  /// int u (2x2 Gauss) of a ghosted vector field.
  template <int dim>
  Tensor<1, dim> velocity_integral(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &u);

  /// int T (2x2 Gauss) of a ghosted scalar field.
  template <int dim>
  double field_integral(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &T);

  /// int u_y T over the domain (the y component, the direction across the
  /// plates, in 2D and 3D; the particles' interiors included): the convected
  /// heat of a plate system, times the height. @p u and @p T are ghosted
  /// fields of two DoF handlers on one triangulation.
  template <int dim>
  double vertical_transport(const DoFHandler<dim> &velocity_dofs, const TrilinosWrappers::MPI::Vector &u,
                            const DoFHandler<dim> &temperature_dofs, const TrilinosWrappers::MPI::Vector &T);
} // namespace dlmfd
