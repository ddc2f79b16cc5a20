// The central-difference stencils of the half-staggered scheme (Section
// 3.1.1) on the arrays of a StructuredGrid. Nodal fields use the ends of
// their FieldLayout: a wall node's outer neighbour is its reflection, a
// periodic line wraps. These are the operators the FE discretisation
// reduces to with the trapezoidal rule and a lumped mass (DESIGN.md 2):
// tests/fd/operator_identity checks them entry by entry against it.
#pragma once

#include <dlmfd/fd/structured_grid.h>

#include <vector>

namespace dlmfd::fd
{
  /// delta_xx f, delta_yy f at every node (reflected stencils on walls).
  void second_difference_x(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                           std::vector<double> &result);
  void second_difference_y(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                           std::vector<double> &result);

  /// (delta_xx + delta_yy) f at every node (reflected stencils on walls).
  void laplacian(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &f,
                 std::vector<double> &result);

  /// -(u_x d/dx + u_y d/dy) f at every node, central differences (zero
  /// normal derivative on a wall, where the wall velocity has no normal part).
  void convection(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &ux,
                  const std::vector<double> &uy, const std::vector<double> &f, std::vector<double> &result);

  /// -div(u f) at every node, central differences of the fluxes; on a
  /// reflecting wall the normal flux is odd (it vanishes on the wall), so
  /// that the sum over the nodes, weighted with the nodal areas, is zero.
  void conservative_convection(const StructuredGrid &grid, const FieldLayout &layout, const std::vector<double> &ux,
                               const std::vector<double> &uy, const std::vector<double> &f,
                               std::vector<double> &result);

  /// The nodal gradient of a cell field, d/dx p = ((p_{i,j} + p_{i,j-1}) -
  /// (p_{i-1,j} + p_{i-1,j-1})) / 2h and alike in y, at the free nodes of
  /// @p velocity_layout (zero elsewhere: the Neumann condition of (55)).
  void cell_gradient(const StructuredGrid &grid, const FieldLayout &velocity_layout, const std::vector<double> &p,
                     std::vector<double> &gx, std::vector<double> &gy);

  /// The cell divergence of a nodal vector field, the mean of the x
  /// differences of the cell's two horizontal edges plus the y alike.
  void cell_divergence(const StructuredGrid &grid, const std::vector<double> &ux, const std::vector<double> &uy,
                       std::vector<double> &div);
} // namespace dlmfd::fd
