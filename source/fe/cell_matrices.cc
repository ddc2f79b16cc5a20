#include <dlmfd/fe/cell_dof_table.h>
#include <dlmfd/fe/cell_matrices.h>

#include <deal.II/fe/fe_values.h>

namespace dlmfd
{
  template <int dim>
  CellMatrices cell_matrices(const DoFHandler<dim> &dofs, const Quadrature<dim> &quadrature,
                             const Quadrature<dim> &mass_quadrature)
  {
    const FiniteElement<dim> &fe   = dofs.get_fe();
    const FiniteElement<dim> &base = fe.base_element(0);
    AssertThrow(fe.n_base_elements() == 1, ExcMessage("cell_matrices: one base element (FE_Q or FE_Q^dim)"));
    const typename Triangulation<dim>::active_cell_iterator cell = first_owned_cell(dofs);

    // the scalar blocks
    const unsigned int m = base.n_dofs_per_cell();
    FullMatrix<double> mass(m, m), stiffness(m, m);
    FEValues<dim>      values(base, quadrature, update_gradients | update_JxW_values);
    FEValues<dim>      values_mass(base, mass_quadrature, update_values | update_JxW_values);
    values.reinit(cell);
    values_mass.reinit(cell);
    for (unsigned int q = 0; q < mass_quadrature.size(); ++q)
      for (unsigned int i = 0; i < m; ++i)
        for (unsigned int j = 0; j < m; ++j)
          mass(i, j) += values_mass.shape_value(i, q) * values_mass.shape_value(j, q) * values_mass.JxW(q);
    for (unsigned int q = 0; q < quadrature.size(); ++q)
      for (unsigned int i = 0; i < m; ++i)
        for (unsigned int j = 0; j < m; ++j)
          stiffness(i, j) += values.shape_grad(i, q) * values.shape_grad(j, q) * values.JxW(q);

    // on the diagonal of the components
    const unsigned int n = fe.n_dofs_per_cell();
    CellMatrices       result{FullMatrix<double>(n, n), FullMatrix<double>(n, n)};
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          const auto [c_i, b_i] = fe.system_to_component_index(i);
          const auto [c_j, b_j] = fe.system_to_component_index(j);
          if (c_i == c_j)
            {
              result.mass(i, j)      = mass(b_i, b_j);
              result.stiffness(i, j) = stiffness(b_i, b_j);
            }
        }
    return result;
  }

  template CellMatrices cell_matrices(const DoFHandler<2> &, const Quadrature<2> &, const Quadrature<2> &);
  template CellMatrices cell_matrices(const DoFHandler<3> &, const Quadrature<3> &, const Quadrature<3> &);
} // namespace dlmfd
