// The time loop of Section 3: per step the temperature sub-problem (60),
// then the fluid sub-problem (49)-(50) by projection, then output. It owns
// the solvers and wires them; nothing below it knows the time loop.
//
// A run starts from the initial conditions or resumes from the newest
// checkpoint of its output directory (simulation/checkpoint.h); either way
// the loop is the same, and a resumed run continues the tables and the PVD
// series where the checkpoint was written.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/coupling/particle_coupling.h>
#include <dlmfd/core/discretisation.h>
#include <dlmfd/simulation/checkpoint.h>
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
    std::string                   stopped_by; // the signal that stopped the run, "" if none
    std::map<std::string, double> last;
  };

  template <int dim>
  class Simulation
  {
  public:
    /// With @p resume, run() continues from the newest checkpoint of the
    /// output directory instead of the initial conditions.
    Simulation(const Parameters &parameters, MPI_Comm comm, bool resume = false);

    /// Runs to the end time or the steady state, or until a stop signal
    /// (then with a checkpoint); throws RunError on failure (after the
    /// output written so far has been closed validly).
    RunSummary run();

    const FlowDiscretisation<dim>        &flow() const { return *flow_solver; }
    const TemperatureDiscretisation<dim> &temperature() const { return *temperature_solver; }
    const FluidMesh<dim>         &mesh() const { return fluid_mesh; }
    const ParticleCoupling<dim>  *particle_coupling() const { return coupling.get(); }

    /// Builds the mesh, DoFs and operators and sets the initial state,
    /// without stepping (run() calls it; tests may call it alone).
    void setup();

  private:
    // the steps of run(), in order
    /// The output directory, the state (initial or from the checkpoint), the tables.
    void start();
    void print_banner() const;
    void open_output();
    /// (60), or (63)-(67) with a solid temperature, and the surface multiplier (61)-(62).
    void temperature_step(double time);
    /// (54)-(57) and the rigidity multiplier (51)-(53) of step @p step, ending at @p time.
    void fluid_step(unsigned int step, double time);
    /// max relative change per unit time of u, T (and lambda_T); throws on NaN.
    double steady_residual(unsigned int step, double time);
    /// Once per run: a warning when max|u| dt / h of the new velocity exceeds 1.
    void warn_on_courant_number(double time);
    /// The new levels become current; the particles move (and the channel shifts).
    void advance(double time);
    void write_output(unsigned int step, double time, double steady_residual, bool last, RunSummary &summary);
    void write_checkpoint(unsigned int step, double time);
    /// The wall Nusselt profile and the timing table.
    void finish();

    std::vector<std::string> statistics_columns() const;
    CsvRow                   statistics_row(unsigned int step, double time, double steady_residual) const;
    void                     write_particle_rows(unsigned int step, double time);
    void                     write_wall_nusselt() const;
    void                     write_timing() const;
    /// Calls and seconds per timer section, resumed segments included.
    std::map<std::string, std::pair<double, double>> timer_totals() const;
    void                     shift_channel_if_needed();
    void                     print_progress(unsigned int step, double time) const;
    /// The field vectors a checkpoint holds: the flow's, then the temperature's.
    std::vector<StateVector<dim>> field_state();
    /// Wall time of the whole run, resumed segments included.
    double wall_time() const { return wall_time_before + wall_timer.wall_time(); }
    /// The Uzawa result of the temperature multiplier (surface or solid), if any.
    const UzawaResult *temperature_uzawa() const;
    /// Dirichlet bottom and top plates at different temperatures (Fig. 12).
    bool plate_system() const;
    /// Periodic in every direction (statistics.csv then has the mean velocity).
    bool fully_periodic() const;
    /// The plate system's imposed gradient (T_top - T_bottom) / H.
    double plate_gradient() const;
    /// Pe <u_y T>: the convected part of the mean vertical heat flux over
    /// the cell (in the units of (83), positive upwards).
    double convected_heat_flux() const;

    Parameters        parameters;
    MPI_Comm          comm;
    ConditionalOStream pcout;
    bool              resume;

    FluidMesh<dim>         fluid_mesh;
    // the discretisation chosen in the prm (fe/ or fd/)
    std::unique_ptr<FlowDiscretisation<dim>>        flow_solver;
    std::unique_ptr<TemperatureDiscretisation<dim>> temperature_solver;

    std::unique_ptr<ParticleCoupling<dim>> coupling; // null without particles
    TrilinosWrappers::MPI::Vector     force_u, force_T;
    std::vector<int> owned_velocity, owned_temperature; // owned_entries() of the fields, for the steady residual

    Checkpoint<dim>                   checkpoints;
    CheckpointHeader                  resumed_from; // step 0: a fresh start
    std::unique_ptr<CsvTable>         statistics;
    std::unique_ptr<CsvTable>         particle_table;
    std::unique_ptr<FieldOutput<dim>> field_output;
    Timer                             wall_timer;
    double                            wall_time_before = 0.; // of the segments before a resume
    double                            last_checkpoint_wall = 0.;
    std::ostringstream                timer_sink;
    TimerOutput                       timers; // per sub-step wall times, written to timing.csv
    // the timers of the segments before a resume: section -> (calls, seconds)
    std::map<std::string, std::pair<double, double>> timers_before;
    bool                              is_set_up = false;
    bool                              courant_warned = false; // the Courant warning, once per run
  };
} // namespace dlmfd
