#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/core/input_error.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <map>

namespace dlmfd
{
  template <int lagdim>
  CouplingOperator<lagdim>::CouplingOperator(const LagrangianMesh<lagdim, 2> &lagrangian,
                                             const DoFHandler<2>             &fluid_dofs,
                                             const AffineConstraints<double> &fluid_constraints,
                                             const UniformCellLocator<2> &locator, MPI_Comm comm)
    : lagrangian(lagrangian)
    , comm(comm)
  {
    const auto           &lag_fe = lagrangian.fe();
    const auto           &fe     = fluid_dofs.get_fe();
    MappingQ1<lagdim, 2>  mapping;
    FEValues<lagdim, 2>   lag_values(mapping, lag_fe, lagrangian.quadrature(),
                                     update_values | update_quadrature_points | update_JxW_values);
    const unsigned int    n_lag = lag_fe.n_dofs_per_cell(), n_fluid = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> lag_dofs(n_lag), fluid_dof_indices(n_fluid);
    std::map<std::pair<types::global_dof_index, types::global_dof_index>, double> plain_map, condensed_map;

    multiplier_mass.reinit(lagrangian.dof_handler().n_dofs());
    unsigned int n_local_points = 0;
    for (const auto &lag_cell : lagrangian.dof_handler().active_cell_iterators())
      {
        lag_values.reinit(lag_cell);
        lag_cell->get_dof_indices(lag_dofs);
        for (unsigned int q = 0; q < lagrangian.quadrature().size(); ++q)
          {
            const double w = lag_values.JxW(q);
            for (unsigned int j = 0; j < n_lag; ++j)
              multiplier_mass(lag_dofs[j]) += lag_values.shape_value(j, q) * w;

            const auto location = locator.locate(lag_values.quadrature_point(q));
            if (!location)
              continue;
            ++n_local_points;
            typename DoFHandler<2>::active_cell_iterator fluid_cell(&fluid_dofs.get_triangulation(),
                                                                   location->cell->level(),
                                                                   location->cell->index(), &fluid_dofs);
            fluid_cell->get_dof_indices(fluid_dof_indices);
            for (unsigned int i = 0; i < n_fluid; ++i)
              {
                const unsigned int c_i = fe.system_to_component_index(i).first;
                const double       phi = fe.shape_value(i, location->reference);
                if (phi == 0.)
                  continue;
                for (unsigned int j = 0; j < n_lag; ++j)
                  {
                    if (lag_fe.system_to_component_index(j).first != c_i)
                      continue;
                    const double v = phi * lag_values.shape_value(j, q) * w;
                    if (v == 0.)
                      continue;
                    const auto row = fluid_dof_indices[i];
                    per_point.push_back({row, lag_dofs[j], v});
                    plain_map[{row, lag_dofs[j]}] += v;
                    if (!fluid_constraints.is_constrained(row))
                      condensed_map[{row, lag_dofs[j]}] += v;
                    else if (const auto *entries = fluid_constraints.get_constraint_entries(row))
                      for (const auto &[master, a] : *entries) // periodic: to the master
                        condensed_map[{master, lag_dofs[j]}] += a * v;
                  }
              }
          }
      }
    for (const auto &[ij, v] : plain_map)
      plain.push_back({ij.first, ij.second, v});
    for (const auto &[ij, v] : condensed_map)
      {
        condensed.push_back({ij.first, ij.second, v});
        spread_rows.push_back(ij.first);
      }
    spread_values.resize(condensed.size());

    const unsigned int expected = lagrangian.dof_handler().get_triangulation().n_active_cells() *
                                  lagrangian.quadrature().size();
    n_total_points = Utilities::MPI::sum(n_local_points, comm);
    if (n_total_points != expected)
      throw RunError("coupling: " + std::to_string(expected - n_total_points) + " of " +
                     std::to_string(expected) + " Lagrangian points were not found in the fluid mesh");
  }

  template <int lagdim>
  void CouplingOperator<lagdim>::spread(const Vector<double> &lambda, TrilinosWrappers::MPI::Vector &f) const
  {
    // called once per Uzawa iteration: the row indices are fixed, only the
    // values change
    for (unsigned int k = 0; k < condensed.size(); ++k)
      spread_values[k] = condensed[k].value * lambda(condensed[k].multiplier_dof);
    f.add(spread_rows, spread_values);
    f.compress(VectorOperation::add);
  }

  template <int lagdim>
  void CouplingOperator<lagdim>::sample(const TrilinosWrappers::MPI::Vector &u, Vector<double> &s) const
  {
    s.reinit(multiplier_mass.size());
    for (const auto &e : plain)
      s(e.multiplier_dof) += e.value * u(e.fluid_dof);
    Utilities::MPI::sum(s, comm, s);
  }

  template <int lagdim>
  Vector<double> CouplingOperator<lagdim>::project(
    const std::function<double(const Point<2> &, unsigned int, unsigned int)> &f) const
  {
    Vector<double>       g(multiplier_mass.size());
    MappingQ1<lagdim, 2> mapping;
    FEValues<lagdim, 2>  lag_values(mapping, lagrangian.fe(), lagrangian.quadrature(),
                                   update_values | update_quadrature_points | update_JxW_values);
    std::vector<types::global_dof_index> lag_dofs(lagrangian.fe().n_dofs_per_cell());
    for (const auto &cell : lagrangian.dof_handler().active_cell_iterators())
      {
        lag_values.reinit(cell);
        cell->get_dof_indices(lag_dofs);
        for (unsigned int q = 0; q < lagrangian.quadrature().size(); ++q)
          for (unsigned int j = 0; j < lag_dofs.size(); ++j)
            g(lag_dofs[j]) += lag_values.shape_value(j, q) * lag_values.JxW(q) *
                              f(lag_values.quadrature_point(q), lagrangian.fe().system_to_component_index(j).first,
                                cell->material_id());
      }
    return g;
  }

  template <int lagdim>
  Vector<double> CouplingOperator<lagdim>::schur_diagonal(const TrilinosWrappers::MPI::Vector &inverse_mass) const
  {
    Vector<double> d(multiplier_mass.size());
    for (const auto &e : per_point)
      d(e.multiplier_dof) += e.value * e.value * inverse_mass(e.fluid_dof);
    Utilities::MPI::sum(d, comm, d);
    return d;
  }

  template <int lagdim>
  double CouplingOperator<lagdim>::sum_of_entries() const
  {
    double s = 0;
    for (const auto &e : plain)
      s += e.value;
    return Utilities::MPI::sum(s, comm);
  }

  template class CouplingOperator<1>;
  template class CouplingOperator<2>;
} // namespace dlmfd
