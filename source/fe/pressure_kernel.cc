#include <dlmfd/fe/pressure_kernel.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace dlmfd
{
  namespace
  {
    /// The pairs of directions (d1, d2) and the third one: 2D (0, 1); 3D (1, 2 | 0), (0, 2 | 1), (0, 1 | 2).
    template <int dim>
    constexpr unsigned int n_families = dim == 2 ? 1 : 3;
  } // namespace

  template <int dim>
  PressureKernel<dim>::PressureKernel(const DoFHandler<dim> &dof_p, const FluidMesh<dim> &mesh,
                                      const TrilinosWrappers::SparseMatrix &gradient, const IndexSet &owned_u)
    : comm(mesh.communicator())
  {
    const double h = mesh.cell_size();
    // the candidates: 0 the constant, then family f's generators m < n_e (2D: one)
    std::array<unsigned int, n_families<dim>> first{};
    n_candidates = 1;
    for (unsigned int f = 0; f < n_families<dim>; ++f)
      {
        first[f] = n_candidates;
        n_candidates += dim == 2 ? 1 : mesh.n_cells(f); // 3D: family f runs along direction e = f
      }
    const IndexSet                      &owned = dof_p.locally_owned_dofs();
    std::vector<types::global_dof_index> dof(1);
    for (const auto &cell : dof_p.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dof);
          std::array<long, dim> i;
          for (unsigned int d = 0; d < dim; ++d)
            i[d] = static_cast<long>(std::floor(cell->center()[d] / h));
          Cell c;
          c.local = owned.index_within_set(dof[0]);
          for (unsigned int f = 0; f < n_families<dim>; ++f)
            {
              // the checkerboard of the two directions other than e = f (2D: both)
              long parity = 0;
              for (unsigned int d = 0; d < dim; ++d)
                if (dim == 2 || d != f)
                  parity += i[d];
              c.sign[f]   = parity % 2 == 0 ? 1. : -1.;
              c.column[f] = first[f] + (dim == 2 ? 0 : static_cast<unsigned int>(i[f]));
            }
          cells.push_back(c);
        }

    // which candidates B^T maps to zero (all of them in a closed box)
    in_kernel.assign(n_candidates, false);
    TrilinosWrappers::MPI::Vector z(owned, comm), image(owned_u, comm);
    for (unsigned int k = 0; k < n_candidates; ++k)
      {
        candidate(k, z);
        gradient.vmult(image, z);
        in_kernel[k] = image.linfty_norm() <= 1e-10 * h;
      }

    // G = K^T K over the kernel's candidates, and its pseudo-inverse (the
    // families share the full checkerboard; an odd periodic box shares more)
    LAPACKFullMatrix<double> G(n_candidates, n_candidates);
    for (unsigned int k = 0; k < n_candidates; ++k)
      if (in_kernel[k])
        {
          candidate(k, z);
          const auto column = inner_products(z);
          for (unsigned int l = 0; l < n_candidates; ++l)
            G(l, k) = in_kernel[l] ? column[l] : 0.;
        }
    LAPACKFullMatrix<double> G_copy(G);
    G_copy.compute_svd();
    double largest = 0.;
    for (unsigned int k = 0; k < n_candidates; ++k)
      largest = std::max(largest, G_copy.singular_value(k));
    rank = 0;
    for (unsigned int k = 0; k < n_candidates; ++k)
      rank += G_copy.singular_value(k) > 1e-10 * largest;
    gram_pseudo_inverse.reinit(n_candidates, n_candidates);
    if (largest > 0.)
      {
        // the inverse lives in the SVD factors (vmult), not in the entries: G^+ column by column
        G.compute_inverse_svd(1e-10 * largest);
        Vector<double> e(n_candidates), column(n_candidates);
        for (unsigned int k = 0; k < n_candidates; ++k)
          {
            e    = 0.;
            e(k) = 1.;
            G.vmult(column, e);
            for (unsigned int l = 0; l < n_candidates; ++l)
              gram_pseudo_inverse(l, k) = column(l);
          }
      }
  }

  template <int dim>
  std::vector<double> PressureKernel<dim>::inner_products(const TrilinosWrappers::MPI::Vector &v) const
  {
    std::vector<double> a(n_candidates, 0.);
    const double       *x = v.trilinos_vector()[0];
    for (const auto &c : cells)
      {
        a[0] += x[c.local];
        for (unsigned int f = 0; f < n_families<dim>; ++f)
          a[c.column[f]] += c.sign[f] * x[c.local];
      }
    Utilities::MPI::sum(a, comm, a);
    for (unsigned int k = 0; k < n_candidates; ++k)
      if (!in_kernel[k])
        a[k] = 0.;
    return a;
  }

  template <int dim>
  void PressureKernel<dim>::add_combination(const std::vector<double> &c, TrilinosWrappers::MPI::Vector &v) const
  {
    double *x = v.trilinos_vector()[0];
    for (const auto &cell : cells)
      {
        double s = c[0];
        for (unsigned int f = 0; f < n_families<dim>; ++f)
          s += cell.sign[f] * c[cell.column[f]];
        x[cell.local] += s;
      }
  }

  template <int dim>
  void PressureKernel<dim>::candidate(const unsigned int k, TrilinosWrappers::MPI::Vector &z) const
  {
    z = 0.;
    std::vector<double> c(n_candidates, 0.);
    c[k] = 1.;
    add_combination(c, z);
  }

  template <int dim>
  void PressureKernel<dim>::remove_from(TrilinosWrappers::MPI::Vector &v) const
  {
    if (rank == 0)
      return;
    const auto          a = inner_products(v);
    std::vector<double> c(n_candidates, 0.);
    for (unsigned int k = 0; k < n_candidates; ++k)
      for (unsigned int l = 0; l < n_candidates; ++l)
        c[k] -= gram_pseudo_inverse(k, l) * a[l];
    add_combination(c, v);
  }

  template class PressureKernel<2>;
  template class PressureKernel<3>;
} // namespace dlmfd
