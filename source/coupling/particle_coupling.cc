#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/coupling/particle_coupling.h>

#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace dlmfd
{

  namespace
  {
    /// The velocity field of rotation k at the offset r: e_z x r in 2D,
    /// e_k x r in 3D.
    template <int dim>
    Tensor<1, dim> rotation_mode(const unsigned int k, const Tensor<1, dim> &r)
    {
      if constexpr (dim == 2)
        return cross(1., r);
      else
        {
          Tensor<1, 3> e;
          e[k] = 1.;
          return cross(e, r);
        }
    }
  } // namespace

  template <int dim>
  ParticleCoupling<dim>::ParticleCoupling(const Parameters &parameters, const FluidMesh<dim> &mesh,
                                          FlowDiscretisation<dim> &flow, TemperatureDiscretisation<dim> &temperature)
    : parameters(parameters)
    , mesh(mesh)
    , motion(parameters, mesh.cell_size())
    , state(motion.particles())
    , locator(mesh)
    , comm(mesh.communicator())
  {
    const auto                   &pp            = parameters.particles;
    const MultiplierSupport<dim> *rigid_support = nullptr;
    collisions = std::make_unique<CollisionModel<dim>>(parameters, mesh.cell_size(), mesh.communicator());
    if (pp.rigidity_multiplier == ParticleParameters::RigidityMultiplier::disk_mesh)
      {
        disk          = std::make_unique<LagrangianMesh<dim, dim>>(state, pp, mesh.cell_size(), dim);
        rigid_support = disk.get();
      }
    else if constexpr (dim == 2)
      {
        collocation   = std::make_unique<CollocationElements>(state, pp, mesh.cell_size());
        rigid_support = collocation.get();
      }
    AssertThrow(rigid_support, ExcMessage("the collocation elements are 2D")); // (Parameters::check)
    rigid = std::make_unique<MultiplierConstraint<dim>>("rigidity", *rigid_support, flow.multiplier_field(), locator,
                                                        pp, comm);
    if (pp.thermal == ParticleParameters::ThermalCondition::fixed_surface_temperature)
      {
        surface = std::make_unique<LagrangianMesh<dim - 1, dim>>(state, pp, mesh.cell_size(), 1);
        thermal = std::make_unique<MultiplierConstraint<dim>>("surface temperature", *surface,
                                                              temperature.multiplier_field(), locator, pp, comm);
      }
    if (pp.thermal == ParticleParameters::ThermalCondition::solid_temperature)
      solid = std::make_unique<SolidTemperature<dim>>(state, parameters, mesh.cell_size(), temperature, locator, comm);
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
        temperature_disk = std::make_unique<LagrangianMesh<dim, dim>>(state, sampling, mesh.cell_size(), 1);
      }

    // collisions act between free particles only
    if (free_motion())
      collisions->check_particles(state);
    update_geometry();
  }

  template <int dim>
  void ParticleCoupling<dim>::update_geometry()
  {
    const ProfileScope scope("particles: rigid targets, motions and blocks");
    const auto &C = rigid->coupling();
    {
      const ProfileScope targets_scope("particles: rigid targets and torque weights");
      // (53): u = U + omega x r, sampled like the fluid velocity
      rigid_target = C.project([this](const Point<dim> &x, const unsigned int c, const unsigned int p) {
        return state[p].rigid_velocity(x)[c];
      });
      // torque_k = -(int r x lambda)_k = -sum_j lambda_j int psi_j (e_k x r)_c
      torque_weights.resize(n_rotations(dim));
      for (unsigned int k = 0; k < n_rotations(dim); ++k)
        torque_weights[k] = C.project([this, k](const Point<dim> &x, const unsigned int c, const unsigned int p) {
          return rotation_mode<dim>(k, x - state[p].center)[c];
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
        thermal->coupling().project([this](const Point<dim> &, unsigned int, const unsigned int p) {
          return state[p].surface_temperature;
        });
    if (temperature_disk)
      temperature_sampling = std::make_unique<CouplingOperator<dim>>(*temperature_disk, *temperature_dofs,
                                                                     *temperature_constraints, locator, comm);
  }

  template <int dim>
  void ParticleCoupling<dim>::add_temperature_force(TrilinosWrappers::MPI::Vector &f) const
  {
    if (thermal)
      thermal->add_old_multiplier_force(f);
  }

  template <int dim>
  void ParticleCoupling<dim>::enforce_surface_temperature(const double dt, const double time)
  {
    if (thermal)
      thermal->enforce(temperature_target, dt, time);
  }

  template <int dim>
  void ParticleCoupling<dim>::add_velocity_force(TrilinosWrappers::MPI::Vector &f) const
  {
    rigid->add_old_multiplier_force(f);
  }

  template <int dim>
  void ParticleCoupling<dim>::enforce_rigidity(const unsigned int step, const double dt, const double time,
                                               const FieldLevels<dim> &temperature)
  {
    if (!free_motion())
      {
        rigid->enforce(rigid_target, dt, time);
        // the short-range forces the given motion meets (diagnostics only)
        collisions->evaluate(state);
        return;
      }
    // (52) for every free particle: K (V^{n+1} - V^n)/dt = F - R^T lambda^{n+1}
    const auto          &pp    = parameters.particles;
    const auto          &phys  = parameters.physics;
    const Tensor<1, dim> g_hat = to_dim<dim>(phys.gravity_direction);
    const double beta = (pp.density_ratio * pp.thermal_expansion_ratio - 1.) * phys.buoyancy_coefficient();

    // int_P T and int_P T g.(e_k x r) at 3/2 T^n - 1/2 T^{n-1}, from the scalar ball mesh
    std::vector<double>             T_integral(state.size(), 0.);
    std::vector<AngularVector<dim>> T_moment(state.size(), AngularVector<dim>());
    if (solid && beta != 0.)
      {
        T_integral = solid->extrapolated_integral([](const Point<dim> &, unsigned int) { return 1.; });
        if constexpr (dim == 2)
          T_moment = solid->extrapolated_integral([&](const Point<2> &x, const unsigned int p) {
            const Tensor<1, 2> r = x - state[p].center;
            return -g_hat[0] * r[1] + g_hat[1] * r[0]; // (written out: the digits of the 2D cases)
          });
        else
          for (unsigned int k = 0; k < n_rotations(dim); ++k)
            {
              const auto moment_k = solid->extrapolated_integral([&](const Point<dim> &x, const unsigned int p) {
                return g_hat * rotation_mode<dim>(k, x - state[p].center);
              });
              for (unsigned int p = 0; p < state.size(); ++p)
                rotation_component_of(T_moment[p], k) = moment_k[p];
            }
      }
    if (!solid && temperature_sampling && beta != 0.)
      {
        Vector<double> s_now, s_old;
        temperature_sampling->sample(*temperature.current, s_now);
        temperature_sampling->sample(*temperature.previous, s_old);
        std::vector<Vector<double>> moment(n_rotations(dim));
        for (unsigned int k = 0; k < n_rotations(dim); ++k)
          moment[k] = temperature_sampling->project([&](const Point<dim> &x, unsigned int, const unsigned int p) {
            const Tensor<1, dim> r = x - state[p].center;
            if constexpr (dim == 2)
              return -g_hat[0] * r[1] + g_hat[1] * r[0]; // (written out: the digits of the 2D cases)
            else
              return g_hat * rotation_mode<dim>(k, r);
          });
        const auto &m = temperature_sampling->lumped_mass();
        for (unsigned int j = 0; j < s_now.size(); ++j)
          {
            const unsigned int p = temperature_disk->particle_of_dof(j);
            const double       T = 1.5 * s_now(j) - 0.5 * s_old(j); // int T psi_j
            T_integral[p] += T;
            for (unsigned int k = 0; k < n_rotations(dim); ++k)
              rotation_component_of(T_moment[p], k) += T * moment[k](j) / m(j); // nodal value of g.(e_k x r)
          }
      }

    FreeParticles  bodies;
    Vector<double> R_lambda;
    bodies.motions = &rigid_motions;
    bodies.blocks  = &rigid_blocks;
    rigid_motions.apply_transpose(rigid->multiplier(), R_lambda);
    motion.particle_equations(step, dt, R_lambda, T_integral, T_moment, bodies.mass_over_dt, bodies.rhs);
    // soft contact: the last step's contact force (none before the first step)
    if (const auto *contact = collisions->fluid_step_force(); contact && contact->size() == state.size())
      for (unsigned int p = 0; p < state.size(); ++p)
        for (unsigned int k = 0; k < n_rigid_modes(dim); ++k)
          bodies.rhs(n_rigid_modes(dim) * p + k) += (*contact)[p][k];
    rigid->enforce(Vector<double>(rigid_target.size()), dt, time, &bodies);
    motion.set_velocities(bodies.velocity, dt);
    // (72): U^{n+1} from U* with the lubrication and repulsive forces
    {
      const ProfileScope scope("particles: collision sub-step (72)");
      collisions->step(state, motion.old_velocities(), motion.old_angular_velocities(), dt);
    }
  }

  template <int dim>
  void ParticleCoupling<dim>::move_particles(const double dt, const double time)
  {
    if (parameters.particles.motion == ParticleParameters::Motion::fixed)
      return;
    {
      const ProfileScope scope("particles: move, overlap check");
      // free particles move as the collision sub-steps integrated them (soft contact), else by (52)
      if (free_motion())
        motion.move(dt, time, collisions->displacement(), collisions->rotation());
      else
        motion.move(dt, time);
      collisions->check_overlap(state, time, free_motion());
    }
    update_positions();
  }

  template <int dim>
  void ParticleCoupling<dim>::shift_up(const double distance)
  {
    motion.shift_up(distance);
    shifted += distance;
    update_positions();
  }

  template <int dim>
  void ParticleCoupling<dim>::update_positions()
  {
    {
      const ProfileScope scope("particles: move the Lagrangian meshes");
      if (disk)
        disk->move(state);
      if constexpr (dim == 2)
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

  template <int dim>
  void ParticleCoupling<dim>::save(StateWriter &out) const
  {
    motion.save(out);
    collisions->save(out);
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

  template <int dim>
  void ParticleCoupling<dim>::load(StateReader &in)
  {
    motion.load(in);
    collisions->load(in);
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

  template <int dim>
  std::vector<typename ParticleCoupling<dim>::Diagnostics> ParticleCoupling<dim>::diagnostics() const
  {
    return particle_diagnostics(motion, *rigid, torque_weights, collisions->last_force(), thermal.get(), solid.get(),
                                parameters.physics.peclet);
  }

  namespace
  {
    /// DataOut that writes each cell of a Lagrangian mesh into the periodic
    /// box: a particle that straddles x = L is drawn in two pieces, one at
    /// each end (cells whose centre is beyond L go to the start).
    template <int dim, int spacedim>
    class PeriodicDataOut : public DataOut<dim, spacedim>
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
    template <int dim, int spacedim>
    void write_lagrangian_vtu(PeriodicDataOut<dim, spacedim> &out, const Triangulation<dim, spacedim> &tria,
                              const GeometryParameters &geometry, const std::string &directory,
                              const std::string &name, const std::string &pvd_name, const double time,
                              std::vector<std::pair<double, std::string>> &series,
                              const Mapping<dim, spacedim> *mapping = nullptr, const unsigned int subdivisions = 1)
    {
      Vector<float> id(tria.n_active_cells());
      for (const auto &cell : tria.active_cell_iterators())
        id[cell->active_cell_index()] = cell->material_id();
      out.add_data_vector(id, "particle");
      if (mapping)
        out.build_patches(*mapping, subdivisions, DataOut<dim, spacedim>::curved_inner_cells);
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

  template <int dim>
  void ParticleCoupling<dim>::write_meshes(const std::string &directory, const unsigned int step, const double time)
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    char number[16];
    std::snprintf(number, sizeof(number), "%06u", step);
    if (disk)
    {
      PeriodicDataOut<dim, dim> out;
      out.attach_dof_handler(disk->dof_handler());
      const std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
        dim, DataComponentInterpretation::component_is_part_of_vector);
      out.add_data_vector(rigid->multiplier(), std::vector<std::string>(dim, "lambda"),
                          DataOut<dim>::type_dof_data, kind);
      write_lagrangian_vtu(out, disk->triangulation(), parameters.geometry, directory, std::string("particle_disks_") + number + ".vtu",
                           "particle_disks.pvd", time, disk_series);
    }
    if (surface)
      {
        PeriodicDataOut<dim - 1, dim> out;
        out.attach_dof_handler(surface->dof_handler());
        out.add_data_vector(thermal->multiplier(), "lambda_T");
        write_lagrangian_vtu(out, surface->triangulation(), parameters.geometry, directory,
                             std::string("particle_surfaces_") + number + ".vtu", "particle_surfaces.pvd", time,
                             surface_series);
      }
    if (solid)
      {
        PeriodicDataOut<dim, dim> out;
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
  template class ParticleCoupling<2>;
  template class ParticleCoupling<3>;
} // namespace dlmfd
