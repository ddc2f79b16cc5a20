#include <dlmfd/mesh/constraint_tools.h>
#include <dlmfd/core/expression.h>
#include <dlmfd/mesh/field_layout.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <map>

namespace dlmfd
{
  namespace
  {
    /// Empty constraints on the locally relevant DoFs, plus the periodic
    /// sides of a periodic mesh: what every field starts from.
    template <int dim>
    void start_with_periodicity(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                AffineConstraints<double> &constraints)
    {
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      constraints.clear();
      constraints.reinit(relevant);
      // all directions at once: the corners of a fully periodic box are
      // then copies of one master, not a chain of copies
      std::vector<GridTools::PeriodicFacePair<typename DoFHandler<dim>::cell_iterator>> pairs;
      for (unsigned int d = 0; d < dim; ++d)
        if (mesh.periodic(d))
          GridTools::collect_periodic_faces(dofs, static_cast<types::boundary_id>(2 * d),
                                            static_cast<types::boundary_id>(2 * d + 1), d, pairs);
      if (!pairs.empty())
        DoFTools::make_periodicity_constraints<dim, dim>(pairs, constraints);
    }
  } // namespace

  template <int dim>
  void make_velocity_constraints(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                 const BoundaryParameters &boundary, AffineConstraints<double> &constraints)
  {
    start_with_periodicity(dofs, mesh, constraints);
    // Walls at rest first, then moving walls: a corner shared by a wall at
    // rest and a moving one stays at rest (interpolate_boundary_values does
    // not overwrite an existing constraint).
    for (const bool moving : {false, true})
      for (unsigned int s = 0; s < sides_of(dim); ++s)
        {
          if (mesh.periodic_side(s))
            continue;
          const SideCondition &c = boundary.sides[s];
          if ((c.velocity == SideCondition::Velocity::moving_wall) != moving)
            continue;
          const Tensor<1, dim> w = to_dim<dim>(c.wall_velocity);
          std::vector<double>  values(w.begin_raw(), w.end_raw());
          VectorTools::interpolate_boundary_values(dofs, static_cast<types::boundary_id>(s),
                                                   Functions::ConstantFunction<dim>(values), constraints);
        }
    constraints.close();
  }

  template <int dim>
  void make_temperature_constraints(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                    const BoundaryParameters &boundary, AffineConstraints<double> &constraints)
  {
    start_with_periodicity(dofs, mesh, constraints);
    for (unsigned int s = 0; s < sides_of(dim); ++s)
      {
        if (mesh.periodic_side(s))
          continue;
        const SideCondition &c = boundary.sides[s];
        if (c.temperature == SideCondition::Temperature::dirichlet)
          {
            const std::unique_ptr<Function<dim>> wall_temperature =
              c.constant_wall_temperature() ?
                std::unique_ptr<Function<dim>>(std::make_unique<Functions::ConstantFunction<dim>>(c.wall_temperature)) :
                std::unique_ptr<Function<dim>>(make_function<dim>(c.wall_temperature_expression, 1,
                                                                  std::string("boundary conditions/") + side_name(s) +
                                                                    "/wall temperature"));
            VectorTools::interpolate_boundary_values(dofs, static_cast<types::boundary_id>(s), *wall_temperature,
                                                     constraints);
          }
      }
    constraints.close();
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector lumped_mass(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                            const double cell_size, const MPI_Comm comm)
  {
    TrilinosWrappers::MPI::Vector        lumped(dofs.locally_owned_dofs(), comm);
    const unsigned int                   n = dofs.get_fe().n_dofs_per_cell();
    Vector<double>                       local(n);
    std::vector<types::global_dof_index> indices(n);
    local = std::pow(cell_size, dim) / std::pow(2., dim); // the Q1 mass's row sums
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(local, indices, lumped);
        }
    lumped.compress(VectorOperation::add);
    return lumped;
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector inverse_lumped_mass(const DoFHandler<dim> &dofs, const AffineConstraints<double> &constraints,
                                                    const double cell_size, const MPI_Comm comm)
  {
    return inverse_on_unconstrained(lumped_mass(dofs, constraints, cell_size, comm), constraints);
  }

  template <int dim>
  WallDofs wall_flux_dofs(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh, const BoundaryParameters &boundary)
  {
    const IndexSet        owned = dofs.locally_owned_dofs();
    std::vector<IndexSet> on_side(sides_of(dim));
    for (unsigned int s = 0; s < sides_of(dim); ++s)
      on_side[s] = DoFTools::extract_boundary_dofs(dofs, ComponentMask(), {static_cast<types::boundary_id>(s)});
    auto is_dirichlet = [&](const unsigned int s) {
      return !(mesh.periodic_side(s)) &&
             boundary.sides[s].temperature == SideCondition::Temperature::dirichlet;
    };
    WallDofs walls;
    for (unsigned int s = 0; s < sides_of(dim); ++s)
      {
        if (mesh.periodic_side(s))
          continue;
        for (const auto i : on_side[s])
          {
            if (!owned.is_element(i))
              continue;
            unsigned int n_dirichlet = 0;
            for (unsigned int r = 0; r < sides_of(dim); ++r)
              if (is_dirichlet(r) && on_side[r].is_element(i))
                ++n_dirichlet;
            double weight;
            if (is_dirichlet(s))
              weight = 1. / n_dirichlet;
            else
              weight = n_dirichlet == 0 ? 1. : 0.; // a Dirichlet neighbour owns the corner
            if (weight > 0)
              walls[s].emplace_back(i, weight);
          }
      }
    return walls;
  }

  template <int dim>
  std::vector<std::pair<double, double>> local_wall_values(const DoFHandler<dim> &dofs, const FluidMesh<dim> &mesh,
                                                           const WallDofs &walls, const unsigned int side,
                                                           const TrilinosWrappers::MPI::Vector &nodal_flux)
  {
    AssertThrow(dim == 2, ExcMessage("local_wall_values: the profile along a side of a 2D box"));
    std::map<types::global_dof_index, Point<dim>> points;
    DoFTools::map_dofs_to_support_points(MappingQ1<dim>(), dofs, points);
    const double                           h     = mesh.cell_size();
    const unsigned int                     along = side < 2 ? 1 : 0; // left/right run along y
    std::vector<std::pair<double, double>> local;
    for (const auto &[i, weight] : walls[side])
      {
        const double s    = points.at(i)[along];
        const bool   end  = s < 0.5 * h || s > mesh.side_length(side) - 0.5 * h;
        const double mass = end ? h / 2 : h; // int_side phi_i ds
        local.emplace_back(s, weight * nodal_flux[i] / mass);
      }
    auto all = Utilities::MPI::gather(mesh.communicator(), local, 0);
    std::vector<std::pair<double, double>> result;
    for (const auto &part : all)
      result.insert(result.end(), part.begin(), part.end());
    std::sort(result.begin(), result.end());
    return result;
  }

  template <int dim>
  double kinetic_energy(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &u)
  {
    const QGauss<dim>                quadrature(2);
    FEValues<dim>                    fe_values(dofs.get_fe(), quadrature, update_values | update_JxW_values);
    const FEValuesExtractors::Vector velocities(0);
    std::vector<Tensor<1, dim>>      values(quadrature.size());
    double                           e = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[velocities].get_function_values(u, values);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            e += 0.5 * values[q].norm_square() * fe_values.JxW(q);
        }
    return Utilities::MPI::sum(e, u.get_mpi_communicator());
  }

  template <int dim>
  Tensor<1, dim> velocity_integral(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &u)
  {
    const QGauss<dim>                quadrature(2);
    FEValues<dim>                    fe_values(dofs.get_fe(), quadrature, update_values | update_JxW_values);
    const FEValuesExtractors::Vector velocities(0);
    std::vector<Tensor<1, dim>>      values(quadrature.size());
    Tensor<1, dim>                   integral;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[velocities].get_function_values(u, values);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            integral += values[q] * fe_values.JxW(q);
        }
    return Utilities::MPI::sum(integral, u.get_mpi_communicator());
  }

  template <int dim>
  double field_integral(const DoFHandler<dim> &dofs, const TrilinosWrappers::MPI::Vector &T)
  {
    const QGauss<dim>   quadrature(2);
    FEValues<dim>       values(dofs.get_fe(), quadrature, update_values | update_JxW_values);
    std::vector<double> v(quadrature.size());
    double              sum = 0.;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(T, v);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            sum += v[q] * values.JxW(q);
        }
    return Utilities::MPI::sum(sum, T.get_mpi_communicator());
  }

  template <int dim>
  double vertical_transport(const DoFHandler<dim> &velocity_dofs, const TrilinosWrappers::MPI::Vector &u,
                            const DoFHandler<dim> &temperature_dofs, const TrilinosWrappers::MPI::Vector &T)
  {
    AssertThrow(&velocity_dofs.get_triangulation() == &temperature_dofs.get_triangulation(),
                ExcMessage("vertical_transport: the velocity and the temperature live on different meshes"));
    const QGauss<dim>                quadrature(2);
    FEValues<dim>                    u_values(velocity_dofs.get_fe(), quadrature, update_values | update_JxW_values);
    FEValues<dim>                    T_values(temperature_dofs.get_fe(), quadrature, update_values);
    const FEValuesExtractors::Scalar vertical(1); // y, in 2D and 3D
    std::vector<double>              v_q(quadrature.size()), T_q(quadrature.size());
    double                           sum = 0.;
    for (const auto &cell : velocity_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          u_values.reinit(cell);
          T_values.reinit(typename DoFHandler<dim>::active_cell_iterator(&cell->get_triangulation(), cell->level(),
                                                                         cell->index(), &temperature_dofs));
          u_values[vertical].get_function_values(u, v_q);
          T_values.get_function_values(T, T_q);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            sum += v_q[q] * T_q[q] * u_values.JxW(q);
        }
    return Utilities::MPI::sum(sum, u.get_mpi_communicator());
  }

#define DLMFD_INSTANTIATE(dim)                                                                                             \
  template void make_velocity_constraints(const DoFHandler<dim> &, const FluidMesh<dim> &, const BoundaryParameters &,     \
                                          AffineConstraints<double> &);                                                    \
  template void make_temperature_constraints(const DoFHandler<dim> &, const FluidMesh<dim> &, const BoundaryParameters &,  \
                                             AffineConstraints<double> &);                                                 \
  template TrilinosWrappers::MPI::Vector lumped_mass(const DoFHandler<dim> &, const AffineConstraints<double> &, double,   \
                                                      MPI_Comm);                                                           \
  template TrilinosWrappers::MPI::Vector inverse_lumped_mass(const DoFHandler<dim> &, const AffineConstraints<double> &,   \
                                                             double, MPI_Comm);                                            \
  template WallDofs wall_flux_dofs(const DoFHandler<dim> &, const FluidMesh<dim> &, const BoundaryParameters &);           \
  template std::vector<std::pair<double, double>> local_wall_values(const DoFHandler<dim> &, const FluidMesh<dim> &,       \
                                                                    const WallDofs &, unsigned int,                        \
                                                                    const TrilinosWrappers::MPI::Vector &);                \
  template double kinetic_energy(const DoFHandler<dim> &, const TrilinosWrappers::MPI::Vector &);                          \
  template Tensor<1, dim> velocity_integral(const DoFHandler<dim> &, const TrilinosWrappers::MPI::Vector &);               \
  template double field_integral(const DoFHandler<dim> &, const TrilinosWrappers::MPI::Vector &);                          \
  template double vertical_transport(const DoFHandler<dim> &, const TrilinosWrappers::MPI::Vector &,                       \
                                     const DoFHandler<dim> &, const TrilinosWrappers::MPI::Vector &);
  DLMFD_INSTANTIATE(2)
  DLMFD_INSTANTIATE(3)
#undef DLMFD_INSTANTIATE
} // namespace dlmfd
