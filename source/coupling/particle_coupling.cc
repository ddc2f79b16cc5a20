#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/coupling/particle_coupling.h>

#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace dlmfd
{

  ParticleCoupling::ParticleCoupling(const Parameters &parameters, const FluidMesh<2> &mesh, FlowDiscretisation<2> &flow,
                                     TemperatureDiscretisation<2> &temperature)
    : parameters(parameters)
    , mesh(mesh)
    , motion(parameters, mesh.cell_size())
    , state(motion.particles())
    , locator(mesh)
    , collisions(parameters, mesh.cell_size(), mesh.communicator())
    , comm(mesh.communicator())
  {
    const auto &pp = parameters.particles;
    const MultiplierSupport *rigid_support = nullptr;
    if (pp.rigidity_multiplier == ParticleParameters::RigidityMultiplier::disk_mesh)
      {
        disk          = std::make_unique<LagrangianMesh<2, 2>>(state, pp, mesh.cell_size(), 2);
        rigid_support = disk.get();
      }
    else
      {
        collocation   = std::make_unique<CollocationElements>(state, pp, mesh.cell_size());
        rigid_support = collocation.get();
      }
    rigid = std::make_unique<MultiplierConstraint>("rigidity", *rigid_support, flow.multiplier_field(), locator, pp,
                                                   comm);
    if (pp.thermal == ParticleParameters::ThermalCondition::fixed_surface_temperature)
      {
        surface = std::make_unique<LagrangianMesh<1, 2>>(state, pp, mesh.cell_size(), 1);
        thermal = std::make_unique<MultiplierConstraint>("surface temperature", *surface,
                                                         temperature.multiplier_field(), locator, pp, comm);
      }
    if (pp.thermal == ParticleParameters::ThermalCondition::solid_temperature)
      solid = std::make_unique<SolidTemperature>(state, parameters, mesh.cell_size(), temperature, locator, comm);
    const auto tfield       = temperature.multiplier_field();
    temperature_dofs        = tfield.dof_handler;
    temperature_constraints = tfield.constraints;
    // the buoyancy integral of (52) from the fluid temperature, unless the solid carries its own
    // (a quadrature of the fluid temperature over the disk, not a constraint:
    // always the Gauss rule, which integrates over pi a^2 on the curved mesh;
    // the vertex rule would miss 1.7 % of the area at 48 cells)
    if (free_motion() && parameters.physics.grashof != 0. && !solid)
      {
        ParticleParameters sampling = pp;
        sampling.quadrature         = ParticleParameters::MultiplierQuadrature::gauss;
        temperature_disk = std::make_unique<LagrangianMesh<2, 2>>(state, sampling, mesh.cell_size(), 1);
      }

    // collisions act between free particles only
    if (free_motion())
      collisions.check_particles(state);
    update_geometry();
  }

  void ParticleCoupling::update_geometry()
  {
    const ProfileScope scope("particles: rigid targets, motions and blocks");
    const auto &C = rigid->coupling();
    {
      const ProfileScope targets_scope("particles: rigid targets and torque weights");
      // (53): u = U + omega x r, sampled like the fluid velocity
      rigid_target = C.project([this](const Point<2> &x, const unsigned int c, const unsigned int p) {
        return state[p].rigid_velocity(x)[c];
      });
      // torque = -int r x lambda = -sum_j lambda_j int psi_j (e_z x r)_c
      torque_weights = C.project([this](const Point<2> &x, const unsigned int c, const unsigned int p) {
        const Tensor<1, 2> r = x - state[p].center;
        return c == 0 ? -r[1] : r[0];
      });
    }
    if (free_motion())
      {
        // the rigid motions R of the free particles, and the particles' own
        // blocks of the multiplier's Schur complement
        {
          const ProfileScope motions_scope("particles: rigid motions R");
          rigid_motions.reinit(rigid->support(), C.lumped_mass(), torque_weights, state.size(), rigid->schur());
        }
        const ProfileScope blocks_scope("particles: factorise the particle blocks of A");
        rigid_blocks.update(rigid->schur(), rigid->support());
      }
    if (thermal)
      // (62): int_dP T_b zeta
      temperature_target =
        thermal->coupling().project([this](const Point<2> &, unsigned int, const unsigned int p) {
          return state[p].surface_temperature;
        });
    if (temperature_disk)
      temperature_sampling = std::make_unique<CouplingOperator>(*temperature_disk, *temperature_dofs,
                                                                *temperature_constraints, locator, comm);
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

  void ParticleCoupling::enforce_rigidity(const unsigned int step, const double dt, const double time, const FieldLevels<2> &temperature)
  {
    if (!free_motion())
      {
        rigid->enforce(rigid_target, dt, time);
        // the short-range forces the given motion meets (diagnostics only)
        collisions.evaluate(state);
        return;
      }
    // (52) for every free particle: K (V^{n+1} - V^n)/dt = F - R^T lambda^{n+1}
    const auto  &pp    = parameters.particles;
    const auto  &phys  = parameters.physics;
    const Tensor<1, 2> g_hat = to_dim<2>(phys.gravity_direction);
    const double beta  = (pp.density_ratio * pp.thermal_expansion_ratio - 1.) * phys.buoyancy_coefficient();

    // int_P T and int_P T g.(e_z x r) at 3/2 T^n - 1/2 T^{n-1}, from the scalar disk mesh
    std::vector<double> T_integral(state.size(), 0.), T_moment(state.size(), 0.);
    if (solid && beta != 0.)
      {
        T_integral = solid->extrapolated_integral([](const Point<2> &, unsigned int) { return 1.; });
        T_moment   = solid->extrapolated_integral([&](const Point<2> &x, const unsigned int p) {
          const Tensor<1, 2> r = x - state[p].center;
          return -g_hat[0] * r[1] + g_hat[1] * r[0];
        });
      }
    else if (temperature_sampling && beta != 0.)
      {
        Vector<double> s_now, s_old;
        temperature_sampling->sample(*temperature.current, s_now);
        temperature_sampling->sample(*temperature.previous, s_old);
        const auto moment = temperature_sampling->project([&](const Point<2> &x, unsigned int, const unsigned int p) {
          const Tensor<1, 2> r = x - state[p].center;
          return -g_hat[0] * r[1] + g_hat[1] * r[0];
        });
        const auto &m = temperature_sampling->lumped_mass();
        for (unsigned int j = 0; j < s_now.size(); ++j)
          {
            const unsigned int p = temperature_disk->particle_of_dof(j);
            const double       T = 1.5 * s_now(j) - 0.5 * s_old(j); // int T psi_j
            T_integral[p] += T;
            T_moment[p] += T * moment(j) / m(j); // nodal value of g.(e_z x r)
          }
      }

    FreeParticles  bodies;
    Vector<double> R_lambda;
    bodies.motions = &rigid_motions;
    bodies.blocks  = &rigid_blocks;
    rigid_motions.apply_transpose(rigid->multiplier(), R_lambda);
    motion.particle_equations(step, dt, R_lambda, T_integral, T_moment, bodies.mass_over_dt, bodies.rhs);
    // soft contact: the last step's contact force (none before the first step)
    if (const auto *contact = collisions.fluid_step_force(); contact && contact->size() == state.size())
      for (unsigned int p = 0; p < state.size(); ++p)
        for (unsigned int k = 0; k < 3; ++k)
          bodies.rhs(3 * p + k) += (*contact)[p][k];
    rigid->enforce(Vector<double>(rigid_target.size()), dt, time, &bodies);
    motion.set_velocities(bodies.velocity, dt);
    // (72): U^{n+1} from U* with the lubrication and repulsive forces
    const ProfileScope scope("particles: collision sub-step (72)");
    collisions.step(state, motion.old_velocities(), motion.old_angular_velocities(), dt);
  }

  void ParticleCoupling::move_particles(const double dt, const double time)
  {
    if (parameters.particles.motion == ParticleParameters::Motion::fixed)
      return;
    {
      const ProfileScope scope("particles: move, overlap check");
      // free particles move as the collision sub-steps integrated them (soft contact), else by (52)
      if (free_motion())
        motion.move(dt, time, collisions.displacement(), collisions.rotation());
      else
        motion.move(dt, time);
      collisions.check_overlap(state, time, free_motion());
    }
    update_positions();
  }

  void ParticleCoupling::shift_up(const double distance)
  {
    motion.shift_up(distance);
    shifted += distance;
    update_positions();
  }

  void ParticleCoupling::update_positions()
  {
    {
      const ProfileScope scope("particles: move the Lagrangian meshes");
      if (disk)
        disk->move(state);
      if (collocation)
        collocation->move(state);
    }
    rigid->update_geometry();
    if (surface)
      {
        surface->move(state);
        thermal->update_geometry();
      }
    if (temperature_disk)
      temperature_disk->move(state);
    if (solid)
      solid->move(state);
    update_geometry();
  }

  namespace
  {
    void save_series(StateWriter &out, const std::string &name, const std::vector<std::pair<double, std::string>> &series)
    {
      std::vector<double>      times;
      std::vector<std::string> files;
      for (const auto &[t, f] : series)
        {
          times.push_back(t);
          files.push_back(f);
        }
      out.write(name + "_times", times);
      out.write(name + "_files", files);
    }

    std::vector<std::pair<double, std::string>> load_series(StateReader &in, const std::string &name)
    {
      const auto times = in.doubles(name + "_times");
      const auto files = in.strings(name + "_files");
      if (times.size() != files.size())
        throw RunError(in.file_name() + ": the output series <" + name + "> has " + std::to_string(times.size()) +
                       " times but " + std::to_string(files.size()) + " files");
      std::vector<std::pair<double, std::string>> series;
      for (unsigned int i = 0; i < times.size(); ++i)
        series.emplace_back(times[i], files[i]);
      return series;
    }
  } // namespace

  void ParticleCoupling::save(StateWriter &out) const
  {
    motion.save(out);
    collisions.save(out);
    rigid->save(out);
    if (thermal)
      thermal->save(out);
    if (solid)
      solid->save(out);
    out.write("channel_shift", shifted);
    save_series(out, "disk_series", disk_series);
    save_series(out, "surface_series", surface_series);
    save_series(out, "solid_series", solid_series);
  }

  void ParticleCoupling::load(StateReader &in)
  {
    motion.load(in);
    collisions.load(in);
    rigid->load(in);
    if (thermal)
      thermal->load(in);
    if (solid)
      solid->load(in);
    shifted        = in.scalar("channel_shift");
    disk_series    = load_series(in, "disk_series");
    surface_series = load_series(in, "surface_series");
    solid_series   = load_series(in, "solid_series");
    update_positions();
  }

  std::vector<ParticleCoupling::Diagnostics> ParticleCoupling::diagnostics() const
  {
    return particle_diagnostics(motion, *rigid, torque_weights, collisions, thermal.get(), solid.get(),
                                parameters.physics.peclet);
  }

  namespace
  {
    /// DataOut that writes each cell of a Lagrangian mesh into the periodic
    /// box: a particle that straddles x = L is drawn in two pieces, one at
    /// each end (cells whose centre is beyond L go to the start).
    template <int dim>
    class PeriodicDataOut : public DataOut<dim, 2>
    {
    public:
      void wrap_into_period(const double length)
      {
        for (auto &patch : this->patches)
          {
            double centre = 0.;
            for (const auto &v : patch.vertices)
              centre += v[0] / GeometryInfo<dim>::vertices_per_cell;
            const double shift = length * std::floor(centre / length);
            if (shift == 0.)
              continue;
            for (auto &v : patch.vertices)
              v[0] -= shift;
            if (patch.points_are_available) // the coordinates are the last rows of data
              for (unsigned int i = 0; i < patch.data.n_cols(); ++i)
                patch.data(patch.data.n_rows() - 2, i) -= shift;
          }
      }
    };

    /// Adds the particle index per cell to @p out, writes it as @p name in
    /// @p directory and rewrites the PVD series @p pvd_name. With a
    /// @p mapping, each cell is drawn through it in @p subdivisions pieces
    /// per direction (a curved Q2 solid mesh); else its vertices only.
    template <int dim>
    void write_lagrangian_vtu(PeriodicDataOut<dim> &out, const Triangulation<dim, 2> &tria,
                              const GeometryParameters &geometry, const std::string &directory,
                              const std::string &name, const std::string &pvd_name, const double time,
                              std::vector<std::pair<double, std::string>> &series,
                              const Mapping<dim, 2> *mapping = nullptr, const unsigned int subdivisions = 1)
    {
      Vector<float> id(tria.n_active_cells());
      for (const auto &cell : tria.active_cell_iterators())
        id[cell->active_cell_index()] = cell->material_id();
      out.add_data_vector(id, "particle");
      if (mapping)
        out.build_patches(*mapping, subdivisions, DataOut<dim, 2>::curved_inner_cells);
      else
        out.build_patches();
      if (geometry.periodic_in_x)
        out.wrap_into_period(geometry.length);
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
    if (disk)
    {
      PeriodicDataOut<2> out;
      out.attach_dof_handler(disk->dof_handler());
      const std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
        2, DataComponentInterpretation::component_is_part_of_vector);
      out.add_data_vector(rigid->multiplier(), std::vector<std::string>(2, "lambda"),
                          DataOut<2>::type_dof_data, kind);
      write_lagrangian_vtu(out, disk->triangulation(), parameters.geometry, directory, std::string("particle_disks_") + number + ".vtu",
                           "particle_disks.pvd", time, disk_series);
    }
    if (surface)
      {
        PeriodicDataOut<1> out;
        out.attach_dof_handler(surface->dof_handler());
        out.add_data_vector(thermal->multiplier(), "lambda_T");
        write_lagrangian_vtu(out, surface->triangulation(), parameters.geometry, directory,
                             std::string("particle_surfaces_") + number + ".vtu", "particle_surfaces.pvd", time,
                             surface_series);
      }
    if (solid)
      {
        PeriodicDataOut<2> out;
        out.attach_dof_handler(solid->mesh().dof_handler());
        out.add_data_vector(solid->temperature(), "T_s");
        out.add_data_vector(solid->multiplier(), "lambda_T");
        const auto &mesh = solid->mesh();
        const bool  q2   = mesh.fe().degree > 1;
        write_lagrangian_vtu(out, mesh.triangulation(), parameters.geometry, directory,
                             std::string("particle_solids_") + number + ".vtu", "particle_solids.pvd", time,
                             solid_series, q2 ? &mesh.mapping() : nullptr, mesh.fe().degree);
      }
  }
} // namespace dlmfd
