// A Q1 field at the quadrature points of one cell of the uniform fluid mesh,
// from the cell's DoF values, and the explicit half of a Crank-Nicolson
// step on them: the inner loops of the right-hand-side assemblies (the
// fluid's (49) and the temperature's (60)).
//
// Why fixed sizes. Every cell of the mesh is a translate of one square with
// a Q1 element (dim components for the velocity, one for the temperature)
// and a rule of 2 points per direction (Gauss or trapezoidal), so the trip
// counts of these loops are known when they are compiled: the compiler
// unrolls them and keeps the sums in registers, where sizes read at run
// time (FEValues, Vector<double>, one out-of-line call per field) kept it
// from doing so (doc/benchmarks.md, issue 18, fourth pass).
//
// The sums run over the shape functions in the same order as deal.II's
// FEValues::get_function_values and FullMatrix::vmult over the nonzero
// entries, so the results are the same to the last bit.
#pragma once

#include <deal.II/base/exceptions.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <array>

namespace dlmfd
{
  using namespace dealii;

  /// The shape values, gradients and JxW of the first cell of a uniform Q1
  /// mesh (an FE_Q(1) or an FESystem of @p n_components FE_Q(1)) at a rule
  /// of 2 points per direction, as fixed-size tables.
  template <int dim, int n_components>
  class Q1CellShapes
  {
  public:
    static constexpr unsigned int n_vertices = 1u << dim; // DoFs per component
    static constexpr unsigned int n_dofs     = n_components * n_vertices;
    static constexpr unsigned int n_q        = 1u << dim;

    Q1CellShapes() = default; // a rank without cells
    /// @p fe_values on the first cell, with update_values (and
    /// update_gradients, update_JxW_values where these are used).
    explicit Q1CellShapes(const FEValues<dim> &fe_values)
    {
      const auto &fe = fe_values.get_fe();
      AssertThrow(fe.n_dofs_per_cell() == n_dofs && fe.n_components() == n_components &&
                    fe.degree == 1 && fe_values.n_quadrature_points == n_q,
                  ExcMessage("Q1CellShapes: the element is not Q1 with " + std::to_string(n_components) +
                             " components, or the rule has not 2 points per direction"));
      const UpdateFlags flags = fe_values.get_update_flags();
      std::array<unsigned int, n_components> count{};
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          component[i]                           = fe.system_to_component_index(i).first;
          dof_of[component[i]][count[component[i]]++] = i;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              value[i][q] = fe_values.shape_value(i, q);
              if (flags & update_gradients)
                for (unsigned int d = 0; d < dim; ++d)
                  grad[i][q][d] = fe_values.shape_grad(i, q)[d];
            }
        }
      if (flags & update_JxW_values)
        for (unsigned int q = 0; q < n_q; ++q)
          JxW[q] = fe_values.JxW(q);
    }

    /// out[q][c] = sum_i u_i phi_i(x_q), over the shape functions i of component c.
    void values(const double (&u)[n_dofs], double (&out)[n_q][n_components]) const
    {
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int c = 0; c < n_components; ++c)
          {
            double s = 0;
            for (unsigned int v = 0; v < n_vertices; ++v)
              s += u[dof_of[c][v]] * value[dof_of[c][v]][q];
            out[q][c] = s;
          }
    }

    /// out[q][c][d] = sum_i u_i d phi_i/dx_d (x_q), over the shape functions i of component c.
    void gradients(const double (&u)[n_dofs], double (&out)[n_q][n_components][dim]) const
    {
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int c = 0; c < n_components; ++c)
          for (unsigned int d = 0; d < dim; ++d)
            {
              double s = 0;
              for (unsigned int v = 0; v < n_vertices; ++v)
                s += u[dof_of[c][v]] * grad[dof_of[c][v]][q][d];
              out[q][c][d] = s;
            }
    }

    std::array<std::array<double, n_q>, n_dofs>                       value{};
    std::array<std::array<std::array<double, dim>, n_q>, n_dofs>      grad{};
    std::array<double, n_q>                                           JxW{};
    std::array<unsigned int, n_dofs>                                  component{};
    std::array<std::array<unsigned int, n_vertices>, n_components>    dof_of{}; // ascending
  };

  /// The local matrix M/dt + b K of the explicit half of a Crank-Nicolson
  /// step, formed once for all cells (the same doubles as M_ij/dt + b K_ij
  /// formed per cell), applied to a cell's values over the couplings of
  /// equal components only (M and K of a system have no others).
  template <int dim, int n_components>
  class ExplicitCellMatrix
  {
  public:
    using Shapes                         = Q1CellShapes<dim, n_components>;
    static constexpr unsigned int n_dofs = Shapes::n_dofs;

    ExplicitCellMatrix() = default;
    ExplicitCellMatrix(const Shapes &shapes, const FullMatrix<double> &M, const FullMatrix<double> &K, const double dt,
                       const double b)
      : shapes(&shapes)
    {
      AssertThrow(M.m() == n_dofs && K.m() == n_dofs, ExcMessage("ExplicitCellMatrix: not a Q1 cell matrix"));
      for (unsigned int i = 0; i < n_dofs; ++i)
        for (unsigned int j = 0; j < n_dofs; ++j)
          {
            a[i][j] = M(i, j) / dt + b * K(i, j);
            AssertThrow(shapes.component[i] == shapes.component[j] || a[i][j] == 0.,
                        ExcMessage("ExplicitCellMatrix: the local matrix couples two components"));
          }
    }

    /// out_i = sum_j a_ij u_j, j ascending.
    void vmult(const double (&u)[n_dofs], double (&out)[n_dofs]) const
    {
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const auto &js = shapes->dof_of[shapes->component[i]];
          double      s  = 0;
          for (unsigned int v = 0; v < Shapes::n_vertices; ++v)
            s += a[i][js[v]] * u[js[v]];
          out[i] = s;
        }
    }

  private:
    const Shapes                                            *shapes = nullptr;
    std::array<std::array<double, n_dofs>, n_dofs>           a{};
  };
} // namespace dlmfd
