#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/mesh/cell_shift.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/mapping_q1.h>

#include <array>
#include <cmath>
#include <map>

namespace dlmfd
{
  template <int dim>
  CellShift<dim>::CellShift(const DoFHandler<dim> &dof_handler, const double h)
    : owned(dof_handler.locally_owned_dofs())
  {
    const unsigned int n_components = dof_handler.get_fe().n_components();
    const MappingQ1<dim> mapping;
    for (unsigned int c = 0; c < n_components; ++c)
      {
        ComponentMask mask(n_components, false);
        mask.set(c, true);
        std::map<types::global_dof_index, Point<dim>> points;
        DoFTools::map_dofs_to_support_points(mapping, dof_handler, points, mask);
        // nodes and cell centres lie on a grid of spacing h/2
        auto key = [h](const Point<dim> &x) {
          std::array<long, dim> k;
          for (unsigned int d = 0; d < dim; ++d)
            k[d] = std::lround(2 * x[d] / h);
          return k;
        };
        std::map<std::array<long, dim>, types::global_dof_index> by_key;
        for (const auto &[dof, x] : points)
          by_key[key(x)] = dof;
        for (const auto &[dof, x] : points)
          {
            if (!owned.is_element(dof))
              continue;
            auto k = key(x);
            k[dim - 1] -= 2;
            const auto below = by_key.find(k);
            if (below == by_key.end() && x[dim - 1] > 0.5 * h)
              throw RunError("channel shift: the node below (" + std::to_string(x[0]) + ", " +
                             std::to_string(x[dim - 1]) + ") is not available on this rank");
            moves.push_back({dof, below == by_key.end() ? numbers::invalid_dof_index : below->second, x, c});
          }
      }
  }

  template <int dim>
  void CellShift<dim>::apply(TrilinosWrappers::MPI::Vector &v,
                             const std::function<double(const Point<dim> &, unsigned int)> &far_field) const
  {
    TrilinosWrappers::MPI::Vector shifted(owned, v.get_mpi_communicator());
    for (const auto &m : moves)
      shifted(m.target) = m.source != numbers::invalid_dof_index ? v(m.source) :
                          far_field                         ? far_field(m.location, m.component) :
                                                              v(m.target);
    shifted.compress(VectorOperation::insert);
    v = shifted;
  }

  template class CellShift<2>;
  template class CellShift<3>;

  template <int dim>
  void shift_levels_up(const CellShift<dim> &shift, const std::vector<TrilinosWrappers::MPI::Vector *> &levels,
                       const std::string &far_field, const unsigned int n_components, const std::string &entry,
                       const AffineConstraints<double> &constraints, TrilinosWrappers::MPI::Vector &scratch)
  {
    auto f = make_function<dim>(far_field, n_components, entry);
    for (auto *v : levels)
      {
        shift.apply(*v, [&](const Point<dim> &x, const unsigned int c) { return f->value(x, c); });
        scratch = *v;
        constraints.distribute(scratch);
        *v = scratch;
      }
  }

  template void shift_levels_up(const CellShift<2> &, const std::vector<TrilinosWrappers::MPI::Vector *> &,
                                const std::string &, unsigned int, const std::string &,
                                const AffineConstraints<double> &, TrilinosWrappers::MPI::Vector &);
  template void shift_levels_up(const CellShift<3> &, const std::vector<TrilinosWrappers::MPI::Vector *> &,
                                const std::string &, unsigned int, const std::string &,
                                const AffineConstraints<double> &, TrilinosWrappers::MPI::Vector &);
} // namespace dlmfd
