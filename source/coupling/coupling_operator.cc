#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>


#include <algorithm>

namespace dlmfd
{
  namespace
  {
    /// The entries sorted by (fluid DoF, multiplier DoF), the values of equal
    /// pairs summed in the order of the points (a stable sort: the sums do
    /// not depend on how the points were found). A counting sort by fluid
    /// DoF (stable, linear in the entries; a comparison sort of the millions
    /// of entries of 800 particles took 0.23 s per coupling), then each fluid
    /// DoF's few entries by multiplier DoF.
    std::vector<CouplingMatrix::Entry> merge_duplicates(const std::vector<CouplingMatrix::Entry> &entries)
    {
      if (entries.empty())
        return {};
      types::global_dof_index lowest = entries[0].fluid_dof, highest = lowest;
      for (const auto &e : entries)
        {
          lowest  = std::min(lowest, e.fluid_dof);
          highest = std::max(highest, e.fluid_dof);
        }
      std::vector<std::size_t> start(highest - lowest + 2, 0);
      for (const auto &e : entries)
        ++start[e.fluid_dof - lowest + 1];
      for (std::size_t k = 1; k < start.size(); ++k)
        start[k] += start[k - 1];
      std::vector<CouplingMatrix::Entry> sorted(entries.size());
      {
        std::vector<std::size_t> next(start.begin(), start.end() - 1);
        for (const auto &e : entries)
          sorted[next[e.fluid_dof - lowest]++] = e;
      }
      std::vector<CouplingMatrix::Entry> merged;
      merged.reserve(entries.size() / 2);
      for (std::size_t row = 0; row + 1 < start.size(); ++row)
        {
          const auto first = sorted.begin() + start[row], last = sorted.begin() + start[row + 1];
          std::stable_sort(first, last, [](const auto &a, const auto &b) { return a.multiplier_dof < b.multiplier_dof; });
          for (auto e = first; e != last; ++e)
            if (e != first && (e - 1)->multiplier_dof == e->multiplier_dof)
              merged.back().value += e->value;
            else
              merged.push_back(*e);
        }
      return merged;
    }
  } // namespace

  template <int dim>
  CouplingOperator<dim>::CouplingOperator(const MultiplierSupport<dim> &multiplier, const DoFHandler<dim> &fluid_dofs,
                                          const AffineConstraints<double> &fluid_constraints,
                                          const UniformCellLocator<dim> &locator, MPI_Comm comm)
    : CouplingMatrix(comm)
    , multiplier(multiplier)
  {
    const auto &points = multiplier.points();
    const auto &fe     = fluid_dofs.get_fe();
    const unsigned int n_fluid = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> fluid_dof_indices(n_fluid);
    std::vector<Entry> condensed_per_point;
    // the fluid element is FE_Q(1) or FE_Q(1)^2: its shape values at a point
    // are the base element's, evaluated once per point, not per component
    AssertThrow(fe.n_base_elements() == 1, ExcMessage("coupling: the fluid element must have one base element"));
    const auto               &base = fe.base_element(0);
    std::vector<unsigned int> component_of(n_fluid), base_dof_of(n_fluid);
    for (unsigned int i = 0; i < n_fluid; ++i)
      {
        component_of[i] = fe.system_to_component_index(i).first;
        base_dof_of[i]  = fe.system_to_base_index(i).second;
      }
    std::vector<double> base_values(base.n_dofs_per_cell());

    multiplier_mass.reinit(multiplier.n_dofs());
    unsigned int n_local_points = 0;
    unsigned int n_particles    = 0;
    for (const unsigned int p : points.particle)
      n_particles = std::max(n_particles, p + 1);
    local_points.assign(n_particles, 0);
    auto locate_scope = std::make_unique<ProfileScope>("coupling: locate the points, entries per point");
    // at most one entry per multiplier shape and fluid base shape of a point
    // (without the periodic copies): reserved, not grown by doubling
    const std::size_t most_entries = points.shapes.size() * base.n_dofs_per_cell();
    per_point.reserve(most_entries);
    condensed_per_point.reserve(most_entries);
    for (unsigned int q = 0; q < points.size(); ++q)
      {
        const double w = points.weight[q];
        for (unsigned int k = points.first_shape[q]; k < points.first_shape[q + 1]; ++k)
          multiplier_mass(points.shapes[k].dof) += points.shapes[k].value * w;

        const auto location = locator.locate(points.location[q]);
        if (!location)
          continue;
        ++n_local_points;
        ++local_points[points.particle[q]];
        typename DoFHandler<dim>::active_cell_iterator fluid_cell(&fluid_dofs.get_triangulation(),
                                                               location->cell->level(), location->cell->index(),
                                                               &fluid_dofs);
        fluid_cell->get_dof_indices(fluid_dof_indices);
        for (unsigned int b = 0; b < base_values.size(); ++b)
          base_values[b] = base.shape_value(b, location->reference);
        for (unsigned int i = 0; i < n_fluid; ++i)
          {
            const unsigned int c_i = component_of[i];
            const double       phi = base_values[base_dof_of[i]];
            if (phi == 0.)
              continue;
            for (unsigned int k = points.first_shape[q]; k < points.first_shape[q + 1]; ++k)
              {
                const auto &psi = points.shapes[k];
                if (psi.component != c_i)
                  continue;
                const double v = phi * psi.value * w;
                const auto   row = fluid_dof_indices[i];
                per_point.push_back({row, psi.dof, v});
                if (!fluid_constraints.is_constrained(row))
                  condensed_per_point.push_back({row, psi.dof, v});
                else if (const auto *entries = fluid_constraints.get_constraint_entries(row))
                  for (const auto &[master, a] : *entries) // periodic: to the master
                    condensed_per_point.push_back({master, psi.dof, a * v});
              }
          }
      }
    locate_scope.reset();
    const ProfileScope merge_scope("coupling: sort and merge the entries");
    plain     = merge_duplicates(per_point);
    condensed = merge_duplicates(condensed_per_point);
    for (const auto &e : condensed)
      spread_rows.push_back(e.fluid_dof);
    spread_values.resize(condensed.size());

    n_total_points = Utilities::MPI::sum(n_local_points, comm);
    if (n_total_points != points.size())
      throw RunError("coupling: " + std::to_string(points.size() - n_total_points) + " of " +
                     std::to_string(points.size()) + " multiplier points were not found in the fluid mesh");
  }

  void CouplingMatrix::spread(const Vector<double> &lambda, TrilinosWrappers::MPI::Vector &f) const
  {
    // called once per Uzawa iteration: the row indices are fixed, only the
    // values change
    for (unsigned int k = 0; k < condensed.size(); ++k)
      spread_values[k] = condensed[k].value * lambda(condensed[k].multiplier_dof);
    f.add(spread_rows, spread_values);
    f.compress(VectorOperation::add);
  }

  void CouplingMatrix::spread_on_dirichlet_rows(const Vector<double> &lambda,
                                                  const AffineConstraints<double> &fluid_constraints,
                                                  TrilinosWrappers::MPI::Vector &f) const
  {
    std::vector<types::global_dof_index> rows;
    std::vector<double>                  values;
    for (const auto &e : plain)
      if (fluid_constraints.is_constrained(e.fluid_dof))
        {
          // a periodic copy is moved to its master by spread(), not dropped
          const auto *entries = fluid_constraints.get_constraint_entries(e.fluid_dof);
          if (entries == nullptr || entries->empty())
            {
              rows.push_back(e.fluid_dof);
              values.push_back(e.value * lambda(e.multiplier_dof));
            }
        }
    f.add(rows, values);
    f.compress(VectorOperation::add);
  }

  void CouplingMatrix::sample(const TrilinosWrappers::MPI::Vector &u, Vector<double> &s) const
  {
    sample_on_this_rank(u, s);
    Utilities::MPI::sum(s, comm, s);
  }

  void CouplingMatrix::sample_on_this_rank(const TrilinosWrappers::MPI::Vector &u, Vector<double> &s) const
  {
    // called once per Uzawa iteration: the local index of each entry's
    // fluid DoF in u's (ghosted) map is looked up once per map and kept
    const Epetra_BlockMap &map = u.trilinos_vector().Map();
    const std::vector<int> *lids = nullptr;
    for (const auto &[m, l] : local_indices)
      if (m == &map)
        lids = &l;
    if (!lids)
      {
        std::vector<int> l(plain.size());
        for (unsigned int k = 0; k < plain.size(); ++k)
          {
            l[k] = map.LID(static_cast<TrilinosWrappers::types::int_type>(plain[k].fluid_dof));
            AssertThrow(l[k] >= 0, ExcMessage("coupling: a fluid DoF of a coupling point is not in the vector's ghosted map"));
          }
        local_indices.emplace_back(&map, std::move(l));
        lids = &local_indices.back().second;
      }
    const double *values = u.trilinos_vector()[0];
    s.reinit(multiplier_mass.size());
    for (unsigned int k = 0; k < plain.size(); ++k)
      s(plain[k].multiplier_dof) += plain[k].value * values[(*lids)[k]];
  }

  template <int dim>
  Vector<double> CouplingOperator<dim>::project(
    const std::function<double(const Point<dim> &, unsigned int, unsigned int)> &f) const
  {
    const auto    &points = multiplier.points();
    Vector<double> g(multiplier_mass.size());
    for (unsigned int q = 0; q < points.size(); ++q)
      for (unsigned int k = points.first_shape[q]; k < points.first_shape[q + 1]; ++k)
        {
          const auto &psi = points.shapes[k];
          g(psi.dof) += psi.value * points.weight[q] * f(points.location[q], psi.component, points.particle[q]);
        }
    return g;
  }

  Vector<double> CouplingMatrix::schur_diagonal(const TrilinosWrappers::MPI::Vector &inverse_mass) const
  {
    Vector<double> d(multiplier_mass.size());
    for (const auto &e : per_point)
      d(e.multiplier_dof) += e.value * e.value * inverse_mass(e.fluid_dof);
    Utilities::MPI::sum(d, comm, d);
    return d;
  }

  double CouplingMatrix::sum_of_entries() const
  {
    double s = 0;
    for (const auto &e : plain)
      s += e.value;
    return Utilities::MPI::sum(s, comm);
  }

  template class CouplingOperator<2>;
  template class CouplingOperator<3>;
} // namespace dlmfd
