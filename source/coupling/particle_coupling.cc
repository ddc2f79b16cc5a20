#include <dlmfd/coupling/particle_coupling.h>

#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace dlmfd
{
  namespace
  {
    std::vector<Particle> make_particles(const ParticleParameters &p)
    {
      std::vector<Particle> v;
      for (const auto &d : p.particles)
        {
          v.emplace_back(d);
          if (p.motion == ParticleParameters::Motion::fixed)
            {
              v.back().velocity         = Tensor<1, 2>();
              v.back().angular_velocity = 0.;
            }
        }
      return v;
    }
  } // namespace

  ParticleCoupling::ParticleCoupling(const Parameters &parameters, const FluidMesh<2> &mesh, FlowSolver<2> &flow,
                                     TemperatureSolver<2> &temperature)
    : parameters(parameters)
    , state(make_particles(parameters.particles))
    , locator(mesh)
    , disk(state, parameters.particles, mesh.cell_size(), 2)
    , comm(mesh.communicator())
  {
    rigid = std::make_unique<MultiplierConstraint<2>>("rigidity", disk, flow.multiplier_field(), locator,
                                                      parameters.particles, comm);
    // (53): u = U + omega x r, sampled like the fluid velocity
    rigid_target = rigid->coupling().project([this](const Point<2> &x, const unsigned int c, const unsigned int p) {
      return state[p].rigid_velocity(x)[c];
    });
    // torque = -int r x lambda = -sum_j lambda_j int psi_j (r x e_c)
    torque_weights = rigid->coupling().project([this](const Point<2> &x, const unsigned int c, const unsigned int p) {
      const Tensor<1, 2> r = x - state[p].center;
      return c == 0 ? -r[1] : r[0];
    });

    if (parameters.particles.thermal == ParticleParameters::ThermalCondition::fixed_surface_temperature)
      {
        surface = std::make_unique<LagrangianMesh<1, 2>>(state, parameters.particles, mesh.cell_size(), 1);
        thermal = std::make_unique<MultiplierConstraint<1>>("surface temperature", *surface,
                                                            temperature.multiplier_field(), locator,
                                                            parameters.particles, comm);
        // (62): int_dP T_b zeta
        temperature_target = thermal->coupling().project(
          [this](const Point<2> &, unsigned int, const unsigned int p) { return state[p].surface_temperature; });
      }
  }

  void ParticleCoupling::add_temperature_force(TrilinosWrappers::MPI::Vector &f) const
  {
    if (thermal)
      thermal->add_old_multiplier_force(f);
  }

  void ParticleCoupling::enforce_surface_temperature(const double dt, const double time)
  {
    if (thermal)
      thermal->enforce(temperature_target, dt, time);
  }

  void ParticleCoupling::add_velocity_force(TrilinosWrappers::MPI::Vector &f) const
  {
    rigid->add_old_multiplier_force(f);
  }

  void ParticleCoupling::enforce_rigidity(const double dt, const double time)
  {
    rigid->enforce(rigid_target, dt, time);
  }

  std::vector<ParticleCoupling::Diagnostics> ParticleCoupling::diagnostics() const
  {
    std::vector<Diagnostics> d(state.size());
    const auto              &lambda = rigid->multiplier();
    const auto              &m      = rigid->coupling().lumped_mass();
    const auto              &fe     = disk.fe();
    // component of each disk DoF (Q1 system: DoFs of one support point are consecutive)
    std::vector<unsigned int>            component(disk.dof_handler().n_dofs());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : disk.dof_handler().active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int k = 0; k < dofs.size(); ++k)
          component[dofs[k]] = fe.system_to_component_index(k).first;
      }
    for (unsigned int j = 0; j < lambda.size(); ++j)
      {
        auto &dp = d[disk.particle_of_dof(j)];
        dp.force[component[j]] -= lambda(j) * m(j);
        dp.torque -= lambda(j) * torque_weights(j);
      }
    if (thermal)
      {
        const auto &lt = thermal->multiplier();
        const auto &mt = thermal->coupling().lumped_mass();
        for (unsigned int j = 0; j < lt.size(); ++j)
          d[surface->particle_of_dof(j)].heat += parameters.physics.peclet * lt(j) * mt(j);
      }
    return d;
  }

  namespace
  {
    /// Adds the particle index per cell to @p out, writes it as @p name in
    /// @p directory and rewrites the PVD series @p pvd_name.
    template <int dim>
    void write_lagrangian_vtu(DataOut<dim, 2> &out, const Triangulation<dim, 2> &tria,
                              const std::string &directory, const std::string &name, const std::string &pvd_name,
                              const double time, std::vector<std::pair<double, std::string>> &series)
    {
      Vector<float> id(tria.n_active_cells());
      for (const auto &cell : tria.active_cell_iterators())
        id[cell->active_cell_index()] = cell->material_id();
      out.add_data_vector(id, "particle");
      out.build_patches();
      std::ofstream f(directory + "/" + name);
      out.write_vtu(f);
      series.emplace_back(time, name);
      std::ofstream pvd(directory + "/" + pvd_name);
      DataOutBase::write_pvd_record(pvd, series);
    }
  } // namespace

  void ParticleCoupling::write_meshes(const std::string &directory, const unsigned int step, const double time)
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    char number[16];
    std::snprintf(number, sizeof(number), "%06u", step);
    {
      DataOut<2> out;
      out.attach_dof_handler(disk.dof_handler());
      const std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
        2, DataComponentInterpretation::component_is_part_of_vector);
      out.add_data_vector(rigid->multiplier(), std::vector<std::string>(2, "lambda"),
                          DataOut<2>::type_dof_data, kind);
      write_lagrangian_vtu(out, disk.triangulation(), directory, std::string("particle_disks_") + number + ".vtu",
                           "particle_disks.pvd", time, disk_series);
    }
    if (surface)
      {
        DataOut<1, 2> out;
        out.attach_dof_handler(surface->dof_handler());
        out.add_data_vector(thermal->multiplier(), "lambda_T");
        write_lagrangian_vtu(out, surface->triangulation(), directory,
                             std::string("particle_surfaces_") + number + ".vtu", "particle_surfaces.pvd", time,
                             surface_series);
      }
  }
} // namespace dlmfd
