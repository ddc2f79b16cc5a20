// Point location on the uniform fluid mesh: the cell containing x is found
// from its indices floor(x/h), in O(1) and without a search. The same rule on
// every rank gives every point exactly one owner, also on a face shared by
// two ranks' cells (an r-tree search could report the cell on either side).
#pragma once

#include <dlmfd/mesh/fluid_mesh.h>

#include <array>
#include <optional>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class UniformCellLocator
  {
  public:
    explicit UniformCellLocator(const FluidMesh<dim> &mesh);

    struct Location
    {
      typename Triangulation<dim>::active_cell_iterator cell;
      Point<dim>                                        reference; // in [0,1]^dim
    };

    /// The locally owned cell that contains @p x (x wrapped into the box in
    /// its periodic directions), or nothing if another rank owns it. A point less than
    /// one cell outside the box is moved onto its boundary; farther out,
    /// throws RunError.
    std::optional<Location> locate(const Point<dim> &x) const;

  private:
    const FluidMesh<dim>                                          &mesh;
    std::array<unsigned int, dim>                                  n; // cells per direction
    double                                                         h;
    std::vector<typename Triangulation<dim>::active_cell_iterator> owned_cells; // by I + nx (J + ny K)
    std::vector<bool>                                              is_owned;
  };
} // namespace dlmfd
