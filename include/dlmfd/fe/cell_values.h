// A finite element field at the quadrature points of one cell, from the
// cell's DoF values read once (DoFCellAccessor::get_dof_values into a
// vector the caller keeps).
//
// Why not FEValuesBase::get_function_values. In deal.II 9.4 each call
// allocates an aligned Vector for the cell's DoF values and reads them again
// from the (ghosted Trilinos) vector: with six such calls per cell in the
// fluid right-hand side, malloc and free took a large share of the step
// (doc/benchmarks.md, the profile of issue 18). The sums here run over the
// shape functions in the same order as deal.II's, so the results are the
// same to the last bit.
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// The shape functions' components of a primitive element (FE_Q^dim:
  /// each shape function has one nonzero component), looked up once.
  /// The shape values, gradients and JxW of one FEValues (one cell of the
  /// uniform mesh, which all cells are translates of) as plain tables: the
  /// same doubles as FEValues::shape_value/shape_grad/JxW, read without
  /// FEValues' per-call lookups for a system (the right-hand-side loops
  /// read them some 100 times per cell). Gradients only if @p fe_values has them.
  template <int dim>
  class ShapeTable
  {
  public:
    ShapeTable() = default; // a rank without cells
    explicit ShapeTable(const FEValues<dim> &fe_values)
      : n_q(fe_values.n_quadrature_points)
      , values(fe_values.dofs_per_cell * n_q)
      , JxW_values(n_q)
    {
      const bool gradients = (fe_values.get_update_flags() & update_gradients) != 0;
      if (gradients)
        grads.resize(values.size());
      for (unsigned int i = 0; i < fe_values.dofs_per_cell; ++i)
        for (unsigned int q = 0; q < n_q; ++q)
          {
            values[i * n_q + q] = fe_values.shape_value(i, q);
            if (gradients)
              grads[i * n_q + q] = fe_values.shape_grad(i, q);
          }
      if (fe_values.get_update_flags() & update_JxW_values)
        for (unsigned int q = 0; q < n_q; ++q)
          JxW_values[q] = fe_values.JxW(q);
    }
    double                shape_value(const unsigned int i, const unsigned int q) const { return values[i * n_q + q]; }
    const Tensor<1, dim> &shape_grad(const unsigned int i, const unsigned int q) const { return grads[i * n_q + q]; }
    double                JxW(const unsigned int q) const { return JxW_values[q]; }

  private:
    unsigned int                n_q = 0;
    std::vector<double>         values;
    std::vector<Tensor<1, dim>> grads;
    std::vector<double>         JxW_values;
  };

  template <int dim>
  std::vector<unsigned int> shape_components(const FiniteElement<dim> &fe)
  {
    std::vector<unsigned int> component(fe.n_dofs_per_cell());
    for (unsigned int i = 0; i < component.size(); ++i)
      component[i] = fe.system_to_component_index(i).first;
    return component;
  }

  /// values[q] = sum_i u_i phi_i(x_q) for a vector field of a primitive
  /// element, @p component from shape_components().
  template <typename Shapes, int dim>
  void vector_values(const Shapes &fe_values, const std::vector<unsigned int> &component,
                     const Vector<double> &dof_values, std::vector<Tensor<1, dim>> &values)
  {
    for (auto &v : values)
      v = Tensor<1, dim>();
    for (unsigned int i = 0; i < dof_values.size(); ++i)
      if (dof_values(i) != 0.)
        for (unsigned int q = 0; q < values.size(); ++q)
          values[q][component[i]] += dof_values(i) * fe_values.shape_value(i, q);
  }

  /// gradients[q] = sum_i u_i grad phi_i(x_q) (row c: the gradient of component c).
  template <typename Shapes, int dim>
  void vector_gradients(const Shapes &fe_values, const std::vector<unsigned int> &component,
                        const Vector<double> &dof_values, std::vector<Tensor<2, dim>> &gradients)
  {
    for (auto &g : gradients)
      g = Tensor<2, dim>();
    for (unsigned int i = 0; i < dof_values.size(); ++i)
      if (dof_values(i) != 0.)
        for (unsigned int q = 0; q < gradients.size(); ++q)
          gradients[q][component[i]] += dof_values(i) * fe_values.shape_grad(i, q);
  }

  /// values[q] = sum_i T_i phi_i(x_q) for a scalar field.
  template <typename Shapes>
  void scalar_values(const Shapes &fe_values, const Vector<double> &dof_values, std::vector<double> &values)
  {
    std::fill(values.begin(), values.end(), 0.);
    for (unsigned int i = 0; i < dof_values.size(); ++i)
      if (dof_values(i) != 0.)
        for (unsigned int q = 0; q < values.size(); ++q)
          values[q] += dof_values(i) * fe_values.shape_value(i, q);
  }

  /// gradients[q] = sum_i T_i grad phi_i(x_q) for a scalar field.
  template <typename Shapes, int dim>
  void scalar_gradients(const Shapes &fe_values, const Vector<double> &dof_values,
                        std::vector<Tensor<1, dim>> &gradients)
  {
    for (auto &g : gradients)
      g = Tensor<1, dim>();
    for (unsigned int i = 0; i < dof_values.size(); ++i)
      if (dof_values(i) != 0.)
        for (unsigned int q = 0; q < gradients.size(); ++q)
          gradients[q] += dof_values(i) * fe_values.shape_grad(i, q);
  }
} // namespace dlmfd
