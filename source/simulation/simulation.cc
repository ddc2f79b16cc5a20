#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>
#include <dlmfd/mesh/field_exchange.h>
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/simulation/simulation.h>
#include <dlmfd/simulation/stop_signals.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dlmfd
{
  namespace
  {
    /// The local sums of a_i^2 and (a_i - b_i)^2 over the owned entries
    /// @p owned of two vectors of one layout (ghosted or not; both made by
    /// reinit() from the same index sets, so that a local index means the
    /// same DoF in both: only the sizes are checked, Epetra's map
    /// comparison would reduce over all ranks).
    std::array<double, 2> local_change_sums(const TrilinosWrappers::MPI::Vector &a,
                                            const TrilinosWrappers::MPI::Vector &b, const std::vector<int> &owned)
    {
      AssertThrow(a.trilinos_vector().MyLength() == b.trilinos_vector().MyLength() &&
                    static_cast<std::size_t>(a.locally_owned_size()) == owned.size(),
                  ExcMessage("steady residual: the old and the new field have different layouts"));
      const double *x = a.trilinos_vector()[0];
      const double *y = b.trilinos_vector()[0];
      std::array<double, 2> sums{{0., 0.}};
      for (const int i : owned)
        {
          sums[0] += x[i] * x[i];
          sums[1] += (x[i] - y[i]) * (x[i] - y[i]);
        }
      return sums;
    }

    /// |a - b|_2 / |a|_2 from the global sums (0 if a = 0; NaN if not finite).
    double relative_change(const double sum_a, const double sum_difference)
    {
      const double norm = std::sqrt(sum_a), diff = std::sqrt(sum_difference);
      if (!std::isfinite(norm) || !std::isfinite(diff))
        return std::numeric_limits<double>::quiet_NaN();
      return norm > 0 ? diff / norm : diff;
    }
  } // namespace

  template <int dim>
  Simulation<dim>::Simulation(const Parameters &parameters, MPI_Comm comm, const bool resume)
    : parameters(parameters)
    , comm(comm)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0 && parameters.output.verbose)
    , resume(resume)
    , fluid_mesh(parameters.geometry, comm)
    , flow_solver(make_flow_discretisation(fluid_mesh, this->parameters))
    , temperature_solver(make_temperature_discretisation(fluid_mesh, this->parameters))
    , checkpoints(parameters.output.directory, comm)
    , timers(comm, timer_sink, TimerOutput::never, TimerOutput::wall_times)
  {}

  template <int dim>
  void Simulation<dim>::setup()
  {
    if (is_set_up)
      return;
    {
      TimerOutput::Scope t(timers, "setup: fluid DoFs, matrices, AMG");
      flow_solver->setup();
      temperature_solver->setup();
    }

    const auto &ic = parameters.initial.fields;
    auto u0 = make_function<dim>(ic.velocity, dim, "initial conditions/velocity");
    auto p0 = make_function<dim>(ic.pressure, 1, "initial conditions/pressure");
    auto T0 = make_function<dim>(ic.temperature, 1, "initial conditions/temperature");
    u0->set_time(0.);
    p0->set_time(0.);
    T0->set_time(0.);
    flow_solver->set_initial_conditions(*u0, *p0);
    temperature_solver->set_initial_conditions(*T0);
    if (!parameters.particles.particles.empty())
      {
        TimerOutput::Scope t(timers, "setup: Lagrangian meshes, point location, coupling");
        coupling = std::make_unique<ParticleCoupling<dim>>(parameters, fluid_mesh, *flow_solver, *temperature_solver);
        force_u  = flow_solver->make_force_vector();
        force_T  = temperature_solver->make_force_vector();
      }
    is_set_up = true;
  }

  template <int dim>
  std::vector<StateVector<dim>> Simulation<dim>::field_state()
  {
    auto fields = flow_solver->state();
    for (const auto &f : temperature_solver->state())
      fields.push_back(f);
    return fields;
  }

  template <int dim>
  std::vector<std::string> Simulation<dim>::statistics_columns() const
  {
    std::vector<std::string> columns = {"time",           "step",           "kinetic_energy",
                                        "max_div_u",      "it_velocity",    "it_pressure",
                                        "it_temperature", "uzawa_it_velocity", "uzawa_residual_velocity",
                                        "uzawa_it_temperature", "uzawa_residual_temperature", "Nu_left", "Nu_right",
                                        "Nu_bottom",      "Nu_top"};
    if (dim == 3)
      for (const char *c : {"Nu_front", "Nu_back"})
        columns.push_back(c);
    if (fully_periodic())
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("mean_u") + "xyz"[d]);
    columns.push_back("steady_residual");
    if (parameters.exact.enabled)
      {
        columns.push_back("L2_error_velocity");
        columns.push_back("L2_error_temperature");
      }
    if (coupling && coupling->has_solid_temperature())
      {
        columns.push_back("heat_content");
        if (plate_system())
          for (const char *c : {"k_e", "k_e_contact", "c", "k_d", "k_e_bulk"})
            columns.push_back(c);
      }
    else if (!coupling && plate_system()) // the fluid alone: the reference a suspension's k_e is read against
      for (const char *c : {"k_e", "k_e_bulk"})
        columns.push_back(c);
    columns.push_back("wall_time");
    return columns;
  }

  template <int dim>
  CsvRow Simulation<dim>::statistics_row(const unsigned int step, const double time, const double steady_residual) const
  {
    const auto nusselt = temperature_solver->wall_nusselt_numbers();
    const auto *uzawa_T = temperature_uzawa();
    CsvRow row = {{"time", time},
                  {"step", static_cast<double>(step)},
                  {"kinetic_energy", flow_solver->kinetic_energy()},
                  {"max_div_u", flow_solver->max_divergence()},
                  {"it_velocity", static_cast<double>(flow_solver->last_velocity_iterations())},
                  {"it_pressure", static_cast<double>(flow_solver->last_pressure_iterations())},
                  {"it_temperature", static_cast<double>(temperature_solver->last_iterations())},
                  {"uzawa_it_velocity", coupling ? static_cast<double>(coupling->rigidity().last().iterations) : 0.},
                  {"uzawa_residual_velocity", coupling ? coupling->rigidity().last().residual : 0.},
                  {"uzawa_it_temperature", uzawa_T ? static_cast<double>(uzawa_T->iterations) : 0.},
                  {"uzawa_residual_temperature", uzawa_T ? uzawa_T->residual : 0.},
                  {"Nu_left", nusselt[0]},
                  {"Nu_right", nusselt[1]},
                  {"Nu_bottom", nusselt[2]},
                  {"Nu_top", nusselt[3]},
                  {"steady_residual", steady_residual},
                  {"wall_time", wall_time()}};
    if (dim == 3)
      {
        row["Nu_front"] = nusselt[4];
        row["Nu_back"]  = nusselt[5];
      }
    if (fully_periodic())
      {
        // the mean velocity over the box: the superficial velocity of a
        // periodic array (fictitious fluid inside the particles included,
        // where it moves with them)
        double box = 1.;
        for (unsigned int d = 0; d < dim; ++d)
          box *= fluid_mesh.extent_along(d);
        const Tensor<1, dim> mean =
          velocity_integral(flow_solver->velocity_dof_handler(), flow_solver->velocity()) / box;
        for (unsigned int d = 0; d < dim; ++d)
          row[std::string("mean_u") + "xyz"[d]] = mean[d];
      }
    if (parameters.exact.enabled)
      {
        const auto &ex = parameters.exact.fields;
        auto        u  = make_function<dim>(ex.velocity, dim, "exact solution/velocity");
        auto        T  = make_function<dim>(ex.temperature, 1, "exact solution/temperature");
        u->set_time(time);
        T->set_time(time);
        const QGauss<dim> quadrature(3);
        Vector<float>     cellwise(fluid_mesh.triangulation().n_active_cells());
        VectorTools::integrate_difference(flow_solver->velocity_dof_handler(), flow_solver->velocity(), *u,
                                          cellwise, quadrature, VectorTools::L2_norm);
        row["L2_error_velocity"] =
          VectorTools::compute_global_error(fluid_mesh.triangulation(), cellwise, VectorTools::L2_norm);
        VectorTools::integrate_difference(temperature_solver->dof_handler(), temperature_solver->temperature(),
                                          *T, cellwise, quadrature, VectorTools::L2_norm);
        row["L2_error_temperature"] =
          VectorTools::compute_global_error(fluid_mesh.triangulation(), cellwise, VectorTools::L2_norm);
      }
    if (coupling && coupling->has_solid_temperature())
      {
        const auto  &solid = *coupling->solid_temperature();
        const double Tf    = temperature_solver->integral();
        row["heat_content"] = Tf + solid.excess_heat_content();
        if (plate_system())
          {
            // Section 4.3.2: k_e/k_f from the heat flux through the top plate
            // (83), c from the particles' boundary integrals (81)/(84) with
            // S_p the disk mesh's area (the ball mesh's volume in 3D) (so that c is (k_r - 1) times the mean
            // dT_s/dy over the bulk gradient), k_d/k_f = 1 + c phi
            const double gradient = plate_gradient();
            const auto   moment   = solid.boundary_flux_moment();
            const auto   area     = solid.conduction_areas();
            double       c = 0., particle_area = 0.;
            for (unsigned int p = 0; p < moment.size(); ++p)
              {
                c += moment[p] / area[p];
                particle_area += area[p];
              }
            c *= parameters.particles.excess_conductivity() / (moment.size() * gradient);
            const double phi = particle_area / (parameters.geometry.length * parameters.geometry.height *
                                                (dim == 3 ? parameters.geometry.depth : 1.)); // the volume fraction in 3D
            // k_e: the paper's (83), the fluid's k_f dT/dy at the top plate; k_e_contact
            // adds the heat the solid conducts where a particle touches the plate
            row["k_e"]         = nusselt[3] / gradient;
            row["k_e_contact"] = (nusselt[3] - solid.multiplier_wall_nusselt_numbers()[3]) / gradient;
            row["c"]   = c;
            row["k_d"] = 1. + c * phi;
            // k_e_bulk: the heat flux across the plates as the mean over the
            // whole cell of conduction (k_d of (81): the mean of k dT/dy is
            // k_d times the gradient) minus convection, Pe <u_y T>, both in
            // the units of (83). With no heat stored (a steady or
            // statistically steady state) it equals the plate's k_e, with
            // far less noise (each plate sees the fluctuations at one
            // height). Left out: the solid's ((rho c)_r - 1) part of the
            // convection, ((rho c)_r - 1) int_P u_y T_s, zero at rest or
            // with rho_r c_pr = 1.
            row["k_e_bulk"] = row["k_d"] - convected_heat_flux() / gradient;
          }
      }
    else if (!coupling && plate_system())
      {
        // no particles: k_d = k_f, and what convection adds (with
        // fluctuating hydrodynamics, the fluid's own thermal motion) shows
        // in k_e_bulk
        const double gradient = plate_gradient();
        row["k_e"]            = nusselt[3] / gradient;
        row["k_e_bulk"]       = 1. - convected_heat_flux() / gradient;
      }
    return row;
  }

  template <int dim>
  double Simulation<dim>::plate_gradient() const
  {
    const auto &sides = parameters.boundary.sides;
    return (sides[3].wall_temperature - sides[2].wall_temperature) / parameters.geometry.height;
  }

  template <int dim>
  double Simulation<dim>::convected_heat_flux() const
  {
    const double cell_area = parameters.geometry.length * parameters.geometry.height;
    return parameters.physics.peclet *
           vertical_transport(flow_solver->velocity_dof_handler(), flow_solver->velocity(),
                              temperature_solver->dof_handler(), temperature_solver->temperature()) /
           cell_area;
  }

  template <int dim>
  const UzawaResult *Simulation<dim>::temperature_uzawa() const
  {
    if (!coupling)
      return nullptr;
    if (coupling->has_solid_temperature())
      return &coupling->solid_temperature()->last();
    return coupling->surface_temperature() ? &coupling->surface_temperature()->last() : nullptr;
  }

  template <int dim>
  bool Simulation<dim>::fully_periodic() const
  {
    for (unsigned int d = 0; d < dim; ++d)
      if (!parameters.geometry.periodic(d))
        return false;
    return true;
  }

  template <int dim>
  bool Simulation<dim>::plate_system() const
  {
    // heated through the top plate Gamma_2, the bottom plate at y = 0 (Fig. 12)
    const auto &sides = parameters.boundary.sides;
    return !parameters.geometry.periodic_in_y && sides[2].temperature == SideCondition::Temperature::dirichlet &&
           sides[3].temperature == SideCondition::Temperature::dirichlet && sides[2].constant_wall_temperature() &&
           sides[3].constant_wall_temperature() && sides[3].wall_temperature != sides[2].wall_temperature;
  }

  template <int dim>
  void Simulation<dim>::print_progress(const unsigned int step, const double time) const
  {
    const double wall = wall_timer.wall_time();
    const double done = time - resumed_from.time;
    const double eta  = done > 0 ? wall * (parameters.time.end_time - time) / done : 0.;
    std::ostringstream s;
    s << "step " << std::setw(7) << step << "  t = " << std::setw(10) << std::setprecision(6) << time
      << "  dt = " << parameters.time.time_step << "  it (u, p, T) = "
      << flow_solver->last_velocity_iterations() << ", " << flow_solver->last_pressure_iterations()
      << ", " << temperature_solver->last_iterations() << "  wall " << std::fixed
      << std::setprecision(1) << wall_time() << " s  end in <= " << eta << " s";
    pcout << s.str() << std::endl;
  }

  template <int dim>
  void Simulation<dim>::start()
  {
    if (Utilities::MPI::this_mpi_process(comm) == 0 && !resume)
      {
        std::error_code error;
        std::filesystem::create_directories(parameters.output.directory, error);
        if (error)
          throw RunError("output directory <" + parameters.output.directory + ">: " + error.message());
      }
    MPI_Barrier(comm);

    if (!resume)
      {
        setup();
        return;
      }
    // the same mesh and operators, then the state of the checkpoint
    resumed_from = checkpoints.find(parameters.entries);
    Checkpoint<dim>::load_mesh(resumed_from, fluid_mesh);
    setup();
    Checkpoint<dim>::load_fields(resumed_from, field_state());
    flow_solver->state_loaded();
    temperature_solver->state_loaded();
    StateReader state = Checkpoint<dim>::open_state(resumed_from);
    const auto  sections = state.strings("timer_sections");
    const auto  calls    = state.doubles("timer_calls", sections.size());
    const auto  seconds  = state.doubles("timer_seconds", sections.size());
    for (unsigned int i = 0; i < sections.size(); ++i)
      timers_before[sections[i]] = {calls[i], seconds[i]};
    const auto series_times = state.doubles("fluid_series_times");
    const auto series_files = state.strings("fluid_series_files");
    if (series_times.size() != series_files.size())
      throw RunError(state.file_name() + ": the fluid output series has " + std::to_string(series_times.size()) +
                     " times but " + std::to_string(series_files.size()) + " files");
    if (coupling)
      coupling->load(state);
    state.finish();
    if (parameters.output.write_vtu)
      {
        field_output = std::make_unique<FieldOutput<dim>>(parameters.output.directory, "fluid", comm);
        std::vector<std::pair<double, std::string>> series;
        for (unsigned int i = 0; i < series_times.size(); ++i)
          series.emplace_back(series_times[i], series_files[i]);
        field_output->continue_series(series);
      }
    wall_time_before = resumed_from.wall_time;
    pcout << "dlmfd: resuming from " << resumed_from.directory << " (step " << resumed_from.step
          << ", t = " << resumed_from.time << ", written on " << resumed_from.ranks << " rank(s))" << std::endl;
  }

  template <int dim>
  void Simulation<dim>::print_banner() const
  {
    pcout << "dlmfd: " << fluid_mesh.triangulation().n_global_active_cells() << " cells (h = "
          << fluid_mesh.cell_size() << "), " << flow_solver->velocity_dof_handler().n_dofs()
          << " velocity + " << flow_solver->pressure_dof_handler().n_dofs() << " pressure + "
          << temperature_solver->dof_handler().n_dofs() << " temperature DoFs on "
          << Utilities::MPI::n_mpi_processes(comm) << " rank(s); "
          << flow_solver->n_pressure_null_vectors() << " pressure null vector(s) filtered"
          << std::endl;
    if (coupling)
      {
        const auto *disk = coupling->disk_mesh();
        pcout << "dlmfd: " << coupling->particles().size() << " particle(s): rigidity multiplier on "
              << (disk ? std::to_string(disk->triangulation().n_active_cells()) + (dim == 2 ? " disk cells" : " ball cells") :
                         std::to_string(coupling->rigidity().coupling().n_dofs() / 2) + " collocation elements")
              << " (" << coupling->rigidity().coupling().n_dofs() << " DoFs, "
              << coupling->rigidity().coupling().n_points() << " points)";
        if (const auto *thermal = coupling->surface_temperature())
          pcout << ", temperature multiplier on " << thermal->coupling().n_dofs() << " surface nodes";
        if (const auto *solid = coupling->solid_temperature())
          {
            pcout << ", solid temperature on " << solid->mesh().triangulation().n_active_cells() << " cells ("
                  << solid->mesh().n_dofs() << " nodes)";
            if (solid->simple_scheme_amplification() > 0)
              pcout << ", simple scheme amplification factor " << solid->simple_scheme_amplification();
          }
        pcout << std::endl;
      }
  }

  namespace
  {
    /// The columns of particles.csv: 2D (as the paper's cases have always
    /// written them) and 3D, each vector and rotation by component.
    std::vector<std::string> particle_columns(const int dim)
    {
      if (dim == 2)
        return {"time",  "step", "particle", "x",      "y",           "orientation", "radius",  "ux",
                "uy",    "omega", "Fx",      "Fy",     "torque",      "temperature", "heat",    "Nu_mean",
                "uzawa_it", "shifted", "Fx_contact", "Fy_contact", "torque_contact", "Fx_applied", "Fy_applied"};
      return {"time",     "step",     "particle", "x",        "y",          "z",          "q_w",         "q_x",
              "q_y",      "q_z",      "radius",   "ux",       "uy",         "uz",         "omega_x",     "omega_y",
              "omega_z",  "Fx",       "Fy",       "Fz",       "torque_x",   "torque_y",   "torque_z",    "temperature",
              "heat",     "Nu_mean",  "uzawa_it", "shifted",  "Fx_contact", "Fy_contact", "Fz_contact",
              "torque_contact_x", "torque_contact_y", "torque_contact_z", "Fx_applied", "Fy_applied", "Fz_applied"};
    }

    /// The columns name_x, name_y (, name_z) of a vector, or name + x, y,
    /// z + suffix (@p prefix_style: Fx, Fy, Fz; x, y, z for the centre).
    template <int dim>
    void add_vector(CsvRow &row, const std::string &name, const Tensor<1, dim> &v, const bool prefix_style = false,
                    const std::string &suffix = "")
    {
      static const char *axis[3] = {"x", "y", "z"};
      for (unsigned int d = 0; d < dim; ++d)
        row[prefix_style ? name + axis[d] + suffix : name + "_" + axis[d] + suffix] = v[d];
    }
    /// A rotation (angular velocity, torque): one column in 2D, name_x, _y, _z in 3D.
    void add_rotation(CsvRow &row, const std::string &name, const double w) { row[name] = w; }
    void add_rotation(CsvRow &row, const std::string &name, const Tensor<1, 3> &w) { add_vector(row, name, w); }
    /// The orientation: the angle (2D) or the unit quaternion q_w, q_x, q_y, q_z (3D).
    void add_orientation(CsvRow &row, const double angle) { row["orientation"] = angle; }
    void add_orientation(CsvRow &row, const Quaternion &q)
    {
      row["q_w"] = q.w;
      add_vector(row, "q", q.v);
    }
  } // namespace

  template <int dim>
  void Simulation<dim>::open_output()
  {
    const auto       &out   = parameters.output;
    const std::string stats = out.directory + "/statistics.csv";
    const std::string parts = out.directory + "/particles.csv";
    if (resume)
      {
        statistics = std::make_unique<CsvTable>(stats, statistics_columns(), comm, resumed_from.step);
        if (coupling)
          particle_table = std::make_unique<CsvTable>(parts, particle_columns(dim), comm, resumed_from.step);
        if (out.write_vtu && !field_output)
          field_output = std::make_unique<FieldOutput<dim>>(out.directory, "fluid", comm);
        return;
      }
    statistics = std::make_unique<CsvTable>(stats, statistics_columns(), comm);
    if (coupling)
      particle_table = std::make_unique<CsvTable>(parts, particle_columns(dim), comm);
    if (out.write_vtu)
      {
        field_output = std::make_unique<FieldOutput<dim>>(out.directory, "fluid", comm);
        field_output->write(0, 0., *flow_solver, *temperature_solver);
        if (coupling)
          coupling->write_meshes(out.directory, 0, 0.);
      }
  }

  template <int dim>
  void Simulation<dim>::temperature_step(const double time)
  {
    const double dt = parameters.time.time_step;
    if (coupling && coupling->has_solid_temperature())
      {
        TimerOutput::Scope t(timers, parameters.particles.coupled_solid_scheme() ?
                                       "fluid and solid temperature, coupled (63)-(65)" :
                                       "fluid and solid temperature, simple (66)-(67)");
        temperature_solver->assemble_step(flow_solver->velocity_levels(), time);
        coupling->solid_temperature_step(time);
        return;
      }
    {
      TimerOutput::Scope t(timers, "temperature step (60)");
      if (coupling)
        {
          force_T = 0.;
          coupling->add_temperature_force(force_T); // lambda_T^n of (60)
        }
      temperature_solver->solve_step(flow_solver->velocity_levels(), time, coupling ? &force_T : nullptr);
    }
    if (coupling)
      {
        TimerOutput::Scope t(timers, "temperature multiplier (61)-(62)");
        coupling->enforce_surface_temperature(dt, time);
      }
  }

  template <int dim>
  void Simulation<dim>::fluid_step(const unsigned int step, const double time)
  {
    {
      TimerOutput::Scope t(timers, "fluid step (54)-(57)");
      if (coupling)
        {
          force_u = 0.;
          coupling->add_velocity_force(force_u); // lambda^n of (49)
        }
      flow_solver->solve_step(temperature_solver->levels(), time, coupling ? &force_u : nullptr);
    }
    if (coupling)
      {
        TimerOutput::Scope t(timers, "rigidity multiplier (51), (53)");
        coupling->enforce_rigidity(step, parameters.time.time_step, time, temperature_solver->levels());
      }
  }

  template <int dim>
  double Simulation<dim>::steady_residual(const unsigned int step, const double time)
  {
    // the owned entries read in place and one reduction for both fields:
    // an assignment into owned vectors and two norms would build an
    // Epetra_Import per vector and reduce four times, every step
    const auto &u_new = flow_solver->new_velocity(), &u = flow_solver->velocity();
    const auto &T_new = temperature_solver->new_temperature(), &T = temperature_solver->temperature();
    if (owned_velocity.empty() && owned_temperature.empty())
      {
        owned_velocity    = owned_entries(u_new);
        owned_temperature = owned_entries(T_new);
      }
    const auto sums_u = local_change_sums(u_new, u, owned_velocity);
    const auto sums_T = local_change_sums(T_new, T, owned_temperature);
    std::array<double, 4> sums{{sums_u[0], sums_u[1], sums_T[0], sums_T[1]}};
    Utilities::MPI::sum(ArrayView<const double>(sums.data(), 4), comm, ArrayView<double>(sums.data(), 4));
    const double change_u = relative_change(sums[0], sums[1]);
    const double change_T = relative_change(sums[2], sums[3]);
    const double change_multiplier =
      coupling && coupling->has_solid_temperature() ? coupling->solid_temperature()->multiplier_change() : 0.;
    const double residual = std::max({change_u, change_T, change_multiplier}) / parameters.time.time_step;
    if (!std::isfinite(residual))
      throw RunError("the solution is not finite (NaN or Inf) at step " + std::to_string(step) +
                     ", t = " + std::to_string(time) + "; the run is unstable (reduce the time step?)");
    return residual;
  }

  template <int dim>
  void Simulation<dim>::warn_on_courant_number(const double time)
  {
    // the convection of (49) and (60) is explicit (Adams-Bashforth, whose
    // stability region barely touches the imaginary axis): a
    // convection-dominated field grows without bound while staying finite
    // for many steps, already at Courant numbers below 1 (doc/method.md,
    // "Explicit convection and the time step"); the limit rises as the
    // diffusion damps more. Said once per run.
    constexpr double courant_warning = 0.5;
    if (courant_warned)
      return;
    const double courant =
      flow_solver->new_velocity().linfty_norm() * parameters.time.time_step / fluid_mesh.cell_size();
    if (courant > courant_warning)
      {
        courant_warned = true;
        if (Utilities::MPI::this_mpi_process(comm) == 0) // stdout, as the other warnings: stderr is for errors
          std::cout << "dlmfd: warning: Courant number max|u| dt / h = " << courant << " > " << courant_warning
                    << " at t = " << time
                    << ": the explicit convection may be unstable where convection dominates (reduce the time step)"
                    << std::endl;
      }
  }

  template <int dim>
  void Simulation<dim>::advance(const double time)
  {
    flow_solver->advance();
    temperature_solver->advance();
    if (coupling && coupling->has_solid_temperature())
      coupling->advance_solid_temperature();
    if (coupling)
      {
        TimerOutput::Scope t(timers, "particle motion and point location");
        coupling->move_particles(parameters.time.time_step, time);
        shift_channel_if_needed();
      }
  }

  template <int dim>
  void Simulation<dim>::write_output(const unsigned int step, const double time, const double steady_residual,
                                     const bool last, RunSummary &summary)
  {
    TimerOutput::Scope t(timers, "output and diagnostics");
    const auto row = statistics_row(step, time, steady_residual);
    statistics->add_row(row);
    summary.last = row;
    const bool fields = last || step % (parameters.time.output_interval * parameters.output.vtu_interval) == 0;
    if (field_output && fields)
      field_output->write(step, time, *flow_solver, *temperature_solver);
    if (coupling)
      {
        write_particle_rows(step, time);
        if (parameters.output.write_vtu && fields)
          coupling->write_meshes(parameters.output.directory, step, time);
      }
    print_progress(step, time);
  }

  template <int dim>
  void Simulation<dim>::write_checkpoint(const unsigned int step, const double time)
  {
    TimerOutput::Scope t(timers, "checkpoint");
    CheckpointHeader   header;
    header.step      = step;
    header.time      = time;
    header.wall_time = wall_time();
    const auto sums = timer_totals();
    checkpoints.write(header, parameters.entries, fluid_mesh, field_state(), [&](StateWriter &out) {
      std::vector<std::string> sections;
      std::vector<double>      calls, seconds, times;
      for (const auto &[name, value] : sums)
        {
          sections.push_back(name);
          calls.push_back(value.first);
          seconds.push_back(value.second);
        }
      out.write("timer_sections", sections);
      out.write("timer_calls", calls);
      out.write("timer_seconds", seconds);
      std::vector<std::string> files;
      if (field_output)
        for (const auto &[t, f] : field_output->written())
          {
            times.push_back(t);
            files.push_back(f);
          }
      out.write("fluid_series_times", times);
      out.write("fluid_series_files", files);
      if (coupling)
        coupling->save(out);
    });
    last_checkpoint_wall = wall_timer.wall_time();
  }

  template <int dim>
  RunSummary Simulation<dim>::run()
  {
    wall_timer.restart();
    start();
    print_banner();
    open_output();

    const double dt      = parameters.time.time_step;
    const auto   n_steps = static_cast<unsigned int>(std::ceil(parameters.time.end_time / dt - 1e-9));
    const auto  &time_parameters = parameters.time;
    RunSummary   summary;
    summary.steps = resumed_from.step;
    summary.time  = resumed_from.time;
    if (resume && resumed_from.step >= n_steps)
      pcout << "dlmfd: the checkpoint at step " << resumed_from.step << " is at or beyond the end time "
            << time_parameters.end_time << "; nothing to do" << std::endl;

    StopSignals signals;
    for (unsigned int step = resumed_from.step + 1; step <= n_steps; ++step)
      {
        const double time = step * dt;
        temperature_step(time);
        fluid_step(step, time);
        const double residual = steady_residual(step, time);
        warn_on_courant_number(time);
        advance(time);

        const bool steady = time_parameters.steady_state_tolerance > 0 && residual < time_parameters.steady_state_tolerance;
        const bool last   = steady || step == n_steps;
        if (step % time_parameters.output_interval == 0 || last)
          write_output(step, time, residual, last, summary);
        summary.steps  = step;
        summary.time   = time;
        summary.steady = steady;

        // all ranks agree on a signal and on rank 0's wall clock
        bool       wall_due = time_parameters.checkpoint_wall_interval > 0 &&
                        wall_timer.wall_time() - last_checkpoint_wall >= 60. * time_parameters.checkpoint_wall_interval;
        const int  signal   = signals.received(comm, wall_due);
        const bool interval = time_parameters.checkpoint_interval > 0 && step % time_parameters.checkpoint_interval == 0;
        if (last || signal || interval || wall_due)
          write_checkpoint(step, time);
        if (signal)
          {
            summary.stopped_by = StopSignals::name(signal);
            pcout << "dlmfd: stopped by " << summary.stopped_by << " at step " << step << ", t = " << time
                  << "; checkpoint written to " << parameters.output.directory << "/checkpoint-" << step
                  << " (continue with dlmfd --resume)" << std::endl;
            break;
          }
        if (steady)
          {
            pcout << "dlmfd: steady state at t = " << time << " (residual " << residual
                  << " < " << time_parameters.steady_state_tolerance << ")" << std::endl;
            break;
          }
      }
    finish();
    if (time_parameters.steady_state_tolerance > 0 && !summary.steady && summary.stopped_by.empty())
      pcout << "dlmfd: warning: end time reached before the steady state (tolerance "
            << time_parameters.steady_state_tolerance << ")" << std::endl;
    return summary;
  }

  template <int dim>
  void Simulation<dim>::finish()
  {
    write_wall_nusselt();
    write_timing();
    Profile::process().write(parameters.output.directory + "/profile.csv", comm);
  }

  template <int dim>
  std::map<std::string, std::pair<double, double>> Simulation<dim>::timer_totals() const
  {
    const auto totals = timers.get_summary_data(TimerOutput::total_wall_time);
    const auto counts = timers.get_summary_data(TimerOutput::n_calls);
    auto       sums   = timers_before;
    for (const auto &[name, seconds] : totals)
      {
        sums[name].first += counts.at(name);
        sums[name].second += seconds;
      }
    return sums;
  }

  template <int dim>
  void Simulation<dim>::write_timing() const
  {
    // wall time per sub-step, for the benchmarks (resumed segments included)
    const auto sums = timer_totals();
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::ofstream f(parameters.output.directory + "/timing.csv");
    f << "section,calls,total_seconds,seconds_per_call\n";
    for (const auto &[name, value] : sums)
      f << '"' << name << "\"," << value.first << ',' << value.second << ','
        << value.second / std::max(1., value.first) << '\n';
  }

  template <int dim>
  void Simulation<dim>::write_particle_rows(const unsigned int step, const double time)
  {
    const auto d = coupling->diagnostics();
    for (unsigned int p = 0; p < d.size(); ++p)
      {
        const auto          &P       = coupling->particles()[p];
        const Tensor<1, dim> applied = coupling->applied_force(step, p);
        CsvRow               row     = {{"time", time},
                                        {"step", static_cast<double>(step)},
                                        {"particle", static_cast<double>(p)},
                                        {"radius", P.radius},
                                        {"temperature", d[p].temperature},
                                        {"heat", d[p].heat},
                                        {"Nu_mean", d[p].heat / P.surface()},
                                        {"uzawa_it", static_cast<double>(coupling->rigidity().last().iterations)},
                                        {"shifted", coupling->shifted_distance()}};
        add_vector(row, "", P.center, true);
        add_orientation(row, P.orientation);
        add_vector(row, "u", P.velocity, true);
        add_rotation(row, "omega", P.angular_velocity);
        add_vector(row, "F", d[p].force, true);
        add_rotation(row, "torque", d[p].torque);
        add_vector(row, "F", d[p].contact_force, true, "_contact");
        add_rotation(row, "torque_contact", d[p].contact_torque);
        add_vector(row, "F", applied, true, "_applied");
        particle_table->add_row(row);
      }
  }

  template <int dim>
  void Simulation<dim>::shift_channel_if_needed()
  {
    // Section 4.2: the channel moves with the particle. One cell per step at
    // most: move_particles() has made sure no particle moved more than that.
    const double height = parameters.particles.channel_shift_height;
    if (height <= 0.)
      return;
    double lowest = std::numeric_limits<double>::max();
    for (const auto &P : coupling->particles())
      lowest = std::min(lowest, P.center[1]);
    if (lowest >= height)
      return;
    const double h = fluid_mesh.cell_size();
    flow_solver->shift_up_one_cell();
    temperature_solver->shift_up_one_cell();
    coupling->shift_up(h);
  }

  template <int dim>
  void Simulation<dim>::write_wall_nusselt() const
  {
    // local Nusselt numbers along the left and right walls (same nodes in y);
    // in 3D the side means of statistics.csv only
    if (dim != 2)
      return;
    const auto left  = temperature_solver->local_wall_nusselt(static_cast<unsigned int>(Side::left));
    const auto right = temperature_solver->local_wall_nusselt(static_cast<unsigned int>(Side::right));
    if (Utilities::MPI::this_mpi_process(comm) != 0 || left.empty() || left.size() != right.size())
      return;
    CsvTable table(parameters.output.directory + "/wall_nusselt.csv", {"y", "Nu_left", "Nu_right"}, comm);
    for (unsigned int i = 0; i < left.size(); ++i)
      table.add_row({{"y", left[i].first}, {"Nu_left", left[i].second}, {"Nu_right", right[i].second}});
  }

  template class Simulation<2>;
  template class Simulation<3>;
} // namespace dlmfd
