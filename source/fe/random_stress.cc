#include <dlmfd/fe/random_stress.h>
#include <dlmfd/particles/brownian_force.h>

#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace dlmfd
{
  template <int dim>
  RandomStress<dim>::RandomStress(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                  const FullMatrix<double> &local_stiffness, const double viscosity,
                                  const double thermal_energy, const std::uint32_t seed)
    : dofs(dofs)
    , constraints(constraints)
    , scale(2. * thermal_energy * viscosity)
    , seed(seed)
  {
    // K_c = Q diag(l) Q^T, K_c^{1/2} = Q diag(sqrt(l)) Q^T (l >= 0 up to round-off: the constants)
    const unsigned int      n = local_stiffness.m();
    LAPACKFullMatrix<double> K(n, n);
    K = local_stiffness;
    Vector<double>     eigenvalues;
    FullMatrix<double> Q;
    K.compute_eigenvalues_symmetric(-1e300, 1e300, 0., eigenvalues, Q);
    root.reinit(n, n);
    for (unsigned int k = 0; k < eigenvalues.size(); ++k)
      {
        const double s = std::sqrt(std::max(eigenvalues(k), 0.));
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            root(i, j) += Q(i, k) * s * Q(j, k);
      }
  }

  template <int dim>
  void RandomStress<dim>::add(const std::uint64_t step, const double dt, TrilinosWrappers::MPI::Vector &rhs) const
  {
    const unsigned int                   n = root.m();
    const double                         a = std::sqrt(scale / dt);
    Vector<double>                       xi(n), f(n);
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          // n Gaussians of the cell from n/2 pairs keyed on (step, cell, pair)
          const std::uint64_t id = cell->global_active_cell_index();
          for (unsigned int k = 0; 2 * k < n; ++k)
            {
              const Tensor<1, 2> g = counter_gaussian_pair(seed, fluctuation_stream, step, (id << 8) | k);
              xi(2 * k)            = g[0];
              if (2 * k + 1 < n)
                xi(2 * k + 1) = g[1];
            }
          root.vmult(f, xi);
          f *= a;
          cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(f, indices, rhs);
        }
    rhs.compress(VectorOperation::add);
  }

  template class RandomStress<2>;
  template class RandomStress<3>;
} // namespace dlmfd
