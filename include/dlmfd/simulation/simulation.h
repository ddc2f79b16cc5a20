// The time loop of Section 3: per step the temperature sub-problem (60),
// then the fluid sub-problem (49)-(50) by projection, then output. It owns
// the solvers and wires them; nothing below it knows the time loop.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/coupling/particle_coupling.h>
#include <dlmfd/core/discretisation.h>
#include <dlmfd/simulation/discretisation_factory.h>
#include <dlmfd/mesh/fluid_mesh.h>
#include <dlmfd/postprocess/csv_table.h>
#include <dlmfd/postprocess/field_output.h>

#include <deal.II/base/timer.h>

#include <sstream>

#include <map>
#include <memory>
#include <string>

namespace dlmfd
{
  /// What a finished run reports: the last statistics row by column name.
  struct RunSummary
  {
    unsigned int                  steps  = 0;
    double                        time   = 0.;
    bool                          steady = false;
    std::map<std::string, double> last;
  };

  template <int dim>
  class Simulation
  {
  public:
    Simulation(const Parameters &parameters, MPI_Comm comm);

    /// Runs to the end time or the steady state; throws RunError on
    /// failure (after the output written so far has been closed validly).
    RunSummary run();

    const FlowDiscretisation<dim>        &flow() const { return *flow_solver; }
    const TemperatureDiscretisation<dim> &temperature() const { return *temperature_solver; }
    const FluidMesh<dim>         &mesh() const { return fluid_mesh; }
    const ParticleCoupling       *particle_coupling() const { return coupling.get(); }

    /// Builds the mesh, DoFs and operators and sets the initial state,
    /// without stepping (run() calls it; tests may call it alone).
    void setup();

  private:
    std::vector<double> statistics_row(unsigned int step, double time, double steady_residual) const;
    void                write_particle_rows(unsigned int step, double time);
    void                write_wall_nusselt() const;
    void                shift_channel_if_needed();
    void                print_progress(unsigned int step, double time) const;
    /// The Uzawa result of the temperature multiplier (surface or solid), if any.
    const UzawaResult *temperature_uzawa() const;
    /// Dirichlet bottom and top plates at different temperatures (Fig. 12).
    bool plate_system() const;

    Parameters        parameters;
    MPI_Comm          comm;
    ConditionalOStream pcout;

    FluidMesh<dim>         fluid_mesh;
    // the discretisation chosen in the prm (fe/ or fd/)
    std::unique_ptr<FlowDiscretisation<dim>>        flow_solver;
    std::unique_ptr<TemperatureDiscretisation<dim>> temperature_solver;

    std::unique_ptr<ParticleCoupling> coupling; // null without particles
    TrilinosWrappers::MPI::Vector     force_u, force_T;

    std::unique_ptr<CsvTable>         statistics;
    std::unique_ptr<CsvTable>         particle_table;
    std::unique_ptr<FieldOutput<dim>> field_output;
    Timer                             wall_timer;
    std::ostringstream                timer_sink;
    TimerOutput                       timers; // per sub-step wall times, written to timing.csv
    bool                              is_set_up = false;
  };
} // namespace dlmfd
