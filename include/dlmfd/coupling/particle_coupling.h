// The particles in the fluid (either discretisation), along the data flow
// of a step:
// - their state and motion (particles/particle_motion.h);
// - the rigidity multiplier on the disk mesh or the paper's collocation
//   elements, and the particle sub-problem (51)-(53) for particles that are
//   held fixed, move as prescribed or move freely (multiplier_constraint.h);
// - the short-range forces (72) of the collision model, with its neighbour
//   list (particles/collision_model.h);
// - for a fixed surface temperature, the temperature multiplier on the
//   surface mesh, (60)-(62); for a solid temperature, solid_temperature.h;
// - the diagnostics per particle (particle_diagnostics.h) and the VTU of
//   the Lagrangian meshes.
// This class wires them together: the multiplier points follow the
// particles and are re-located after every move.
//
// In 3D (spheres) so far: the rigidity multiplier on the ball mesh, fixed,
// prescribed and free motion, the fixed surface temperature on the sphere
// mesh, the buoyancy of the fluid temperature, and the overlap check
// (collision model = none); the collocation elements, the solid
// temperature, the collision forces and the Brownian force are 2D
// (Parameters::check says so at the start).
#pragma once

#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/coupling/particle_diagnostics.h>
#include <dlmfd/coupling/solid_temperature.h>
#include <dlmfd/mesh/field_levels.h>
#include <dlmfd/core/discretisation.h>
#include <dlmfd/mesh/fluid_mesh.h>
#include <dlmfd/mesh/uniform_cell_locator.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/collocation_elements.h>
#include <dlmfd/particles/lagrangian_mesh.h>
#include <dlmfd/particles/particle.h>
#include <dlmfd/particles/particle_motion.h>

#include <memory>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class ParticleCoupling
  {
  public:
    ParticleCoupling(const Parameters &parameters, const FluidMesh<dim> &mesh, FlowDiscretisation<dim> &flow,
                     TemperatureDiscretisation<dim> &temperature);
    bool has_thermal_multiplier() const { return thermal != nullptr; }
    /// int lambda_T^n Y on the temperature right-hand side of (60).
    void add_temperature_force(TrilinosWrappers::MPI::Vector &f) const;
    /// (61)-(62): T^{n+1} from T* with T = T_b on the particle surfaces.
    void enforce_surface_temperature(double dt, double time);
    /// With a solid temperature (temperature condition = solid temperature):
    /// the temperature step (63)-(65) or (66)-(67) after the fluid's
    /// right-hand side has been assembled, and the advance of T_s.
    bool has_solid_temperature() const { return solid != nullptr; }
    void solid_temperature_step(double time) { solid->step(time); }
    void advance_solid_temperature() { solid->advance(); }
    const SolidTemperature<dim> *solid_temperature() const { return solid.get(); }
    /// int_P lambda^n . v on the viscous right-hand side of (49).
    void add_velocity_force(TrilinosWrappers::MPI::Vector &f) const;
    /// (51)-(53): u^{n+1} from u* with u = U + omega x r in the particles,
    /// and U*, omega* of the free particles (52), whose buoyancy uses the
    /// temperature levels n and n-1; then the short-range forces (72) give
    /// U^{n+1}, omega^{n+1}. @p step keys the random force (88) if any.
    void enforce_rigidity(unsigned int step, double dt, double time, const FieldLevels<dim> &temperature);
    /// X^{n+1} = X^n + dt (U^n + U^{n+1})/2 (and the orientation alike);
    /// re-locates the multiplier points. Throws RunError if a particle
    /// moved more than one cell, left the box or overlaps another one
    /// beyond the collision model's limit.
    void move_particles(double dt, double time);
    /// Moves every particle up by @p distance (the channel shift of Section 4.2).
    void shift_up(double distance);
    using Diagnostics = ParticleDiagnostics<dim>;
    std::vector<Diagnostics> diagnostics() const;
    const std::vector<Particle<dim>> &particles() const { return state; }
    /// The random force and impulse on particle @p p in step @p step (ParticleMotion::applied_force).
    Tensor<1, dim> applied_force(unsigned int step, unsigned int p) const
    {
      return motion.applied_force(step, p, parameters.time.time_step);
    }
    const MultiplierConstraint<dim> &rigidity() const { return *rigid; }
    const MultiplierConstraint<dim> *surface_temperature() const { return thermal.get(); }
    const LagrangianMesh<dim, dim>  *disk_mesh() const { return disk.get(); }
    /// Total distance the particles and fields were shifted up so far.
    double shifted_distance() const { return shifted; }
    /// VTU of the ball meshes (lambda) and surface meshes (lambda_T), rank 0.
    void write_meshes(const std::string &directory, unsigned int step, double time);
    /// The checkpoint: the particles' motion, the multipliers, the solid
    /// temperatures, the channel shift and the Lagrangian meshes' output
    /// series. load() re-places the multiplier points where the loaded
    /// particles are.
    void save(StateWriter &out) const;
    void load(StateReader &in);

  private:
    /// Moves the multiplier points with the particles and re-locates them.
    void update_positions();
    /// The targets and rigid-body modes of the current positions.
    void update_geometry();
    bool free_motion() const { return motion.free(); }

    const Parameters                                 &parameters;
    const FluidMesh<dim>                             &mesh;
    ParticleMotion<dim>                               motion;
    std::vector<Particle<dim>>                       &state; // motion's particles
    UniformCellLocator<dim>                           locator;
    std::unique_ptr<LagrangianMesh<dim, dim>>         disk;        // rigidity multiplier on the ball mesh, or
    std::unique_ptr<CollocationElements>              collocation; // on the collocation elements (2D)
    std::unique_ptr<MultiplierConstraint<dim>>        rigid;
    std::unique_ptr<LagrangianMesh<dim - 1, dim>>     surface;
    std::unique_ptr<MultiplierConstraint<dim>>        thermal;
    std::unique_ptr<SolidTemperature<dim>>            solid;
    // the buoyancy of a free particle, (52): int_P T over a scalar ball mesh
    std::unique_ptr<LagrangianMesh<dim, dim>>         temperature_disk;
    std::unique_ptr<CouplingOperator<dim>>            temperature_sampling;
    const DoFHandler<dim>                            *temperature_dofs;
    const AffineConstraints<double>                  *temperature_constraints;
    Vector<double>                                    rigid_target, temperature_target;
    std::vector<Vector<double>>                       torque_weights; // per rotation
    RigidMotions                                      rigid_motions;  // R of (51)-(53)
    ParticleBlocks                                    rigid_blocks;   // A_pp of the rigidity multiplier
    std::unique_ptr<CollisionModel<dim>>              collisions;
    double                                            shifted = 0.;
    std::vector<std::pair<double, std::string>>       disk_series, surface_series, solid_series;
    MPI_Comm                                          comm;
  };
} // namespace dlmfd
