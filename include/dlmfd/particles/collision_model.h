// The short-range forces of Section 3.3 between free particles and between a
// particle and a wall, and the sub-step (72) that applies them:
//
//   M (U^{n+1} - U*)/dt = F^sH + F^sP,                               (72)
//
// after the multiplier step has given U* (M: the particle's mass rho_r |P|
// and moment of inertia, the paper's (70), regular at rho_r = 1).
//
// - lubrication: F^sH = -[R(gap) - R(r_0)] U (73), the part of the
//   lubrication resistance the mesh does not resolve, cut off at the gap
//   r_0 so that it vanishes there. The 2D cylinder forms of thin-gap
//   (Reynolds) theory (../shared/reference/lubrication_2d.md): the squeeze
//   term 3 sqrt(2) pi mu (R/gap)^{3/2} and the shear terms of order
//   (R/gap)^{1/2}, derived in doc/method.md for two cylinders of any radii
//   and a moving wall, with rotation. Plus the short-range repulsive force
//   of the ASD code, F^sP = F_0 tau exp(-tau e)/(1 - exp(-tau e)), e = gap/a.
// - repulsive force: Glowinski et al. (2001), F = (rho - gap)^2 / epsilon_p
//   below the gap rho (walls: the mirror particle, epsilon_p / 2).
// - soft contact: a spring-dashpot contact with Coulomb friction and the
//   lubrication the mesh misses, integrated in sub-steps of the particle
//   equations that also give the move of the step (soft_contact.h); the
//   rest of this class serves the two models above.
//
// The resistance is taken at U^{n+1} (implicit), the repulsive forces at the
// gap of t^{n+1} linearised about t^n (gap^{n+1} = gap^n + dt (v^n +
// v^{n+1})/2, the position update of the particles), so that neither
// forces the fluid time step down: (72) is one sparse SPD system in the 3N
// velocities, solved directly. Every pair force acts on both particles with
// opposite signs, and its torques balance its moment: momentum and angular
// momentum are conserved.
//
// Overlapping surfaces: the forces use the gap overlap_gap * a while the
// positions stay (the paper, after the ASD code); an overlap beyond
// overlap_limit * a stops the run with a message naming the pair.
//
// CollisionModel<dim> serves disks and spheres; the paper's two models
// (lubrication, repulsive force) are the cylinder forms of 2D
// (PaperCollisionForces), the soft contact is written for both dimensions.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/core/state_archive.h>
#include <dlmfd/particles/box_walls.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/particle.h>
#include <dlmfd/particles/thin_gap_resistance.h>

#include <deal.II/lac/full_matrix.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class SoftContact;

  /// collision model = lubrication | repulsive force: the paper's forces of Section 3.3
  /// between cylinders (2D), and the implicit sub-step (72) that applies them.
  class PaperCollisionForces
  {
  public:
    using ModeForce = std::array<double, 3>;
    PaperCollisionForces(const Parameters &parameters, double h);

    /// (72): U* becomes U^{n+1}; @p force M (U^{n+1} - U*)/dt per particle; returns the contacts.
    unsigned int step(std::vector<Particle<2>> &particles, const std::vector<Tensor<1, 2>> &old_velocity, double dt,
                      std::vector<ModeForce> &force);
    /// The forces at the particles' positions and velocities; returns the contacts.
    unsigned int evaluate(const std::vector<Particle<2>> &particles, std::vector<ModeForce> &force);

    // The pieces, for the tests. Velocities are V = (U_x, U_y, omega) per
    // body; forces (F_x, F_y, torque) likewise.

    /// The lubrication resistance of two cylinders p, q at the surface gap
    /// @p gap, n the unit vector from p's centre to q's: F = -R (V_p, V_q)
    /// (6 x 6), with [R(gap) - R(r_0)] for gap < r_0 and 0 beyond.
    static FullMatrix<double> pair_resistance(double a_p, double a_q, const Tensor<1, 2> &n, double gap, double r_0,
                                              double mu);
    /// The same for a cylinder next to a plane wall, n the unit normal from
    /// the wall to the centre: F = -R (V - V_wall), V_wall = (wall velocity, 0) (3 x 3).
    static FullMatrix<double> wall_resistance(double a, const Tensor<1, 2> &n, double gap, double r_0, double mu);
    /// F^sP(gap) and dF^sP/dgap, e = gap/a, tau = 1/range.
    static std::pair<double, double> repulsive_force(double gap, double a, double F_0, double range);
    /// Glowinski's force (rho - gap)^2/epsilon below rho, and its derivative.
    static std::pair<double, double> artificial_force(double gap, double rho, double epsilon);

  private:
    struct Contact
    {
      unsigned int p, q;     // q = invalid_unsigned_int: a wall
      Tensor<1, 2> n;        // from p (or the wall) towards q (or p)
      double       gap;      // as used by the forces (overlap: overlap_gap * a)
      unsigned int side;     // the wall's side
    };
    /// One contact's part of (72): F = -R V + f on the bodies' velocities
    /// V at the global indices dofs (3 for a wall, 6 for a pair).
    struct ContactTerms
    {
      std::array<unsigned int, 6> dofs;
      unsigned int                n_dofs;
      FullMatrix<double>          R;
      std::array<double, 6>       f;
    };
    std::vector<ContactTerms> contact_terms(const std::vector<Particle<2>> &particles,
                                            const std::vector<Tensor<1, 2>> &old_velocity, double dt);
    /// Pairs and walls within reach of the forces.
    std::vector<Contact> find_contacts(const std::vector<Particle<2>> &particles);
    /// The normal force and its gap derivative at @p gap (a: the radius it is scaled by).
    std::pair<double, double> normal_force(double gap, double a, bool wall) const;

    CollisionParameters parameters;
    BoxWalls<2>         walls;
    double              mu, h, density_ratio;
    NeighbourList<2>    neighbours;
  };

  template <int dim>
  class CollisionModel
  {
  public:
    /// Per body: the force (F, then the torque) of n_rigid_modes(dim) numbers.
    using ModeForce = std::array<double, n_rigid_modes(dim)>;

    /// @p h: the fluid cell size (the unit of the cut-offs); @p comm: the
    /// ranks that share the soft contact's sub-steps.
    CollisionModel(const Parameters &parameters, double h, MPI_Comm comm = MPI_COMM_SELF);
    ~CollisionModel();

    bool enabled() const { return parameters.model != CollisionParameters::Model::none; }

    /// (72): the particles' velocities U* become U^{n+1}. @p old_velocity,
    /// @p old_angular_velocity: U^n (the repulsive forces' linearisation;
    /// the start of the soft contact's sub-steps).
    void step(std::vector<Particle<dim>> &particles, const std::vector<Tensor<1, dim>> &old_velocity,
              const std::vector<AngularVector<dim>> &old_angular_velocity, double dt);
    /// collision model = soft contact: the move of the last step (X^{n+1} -
    /// X^n and the turn) as its sub-steps integrated it; else nullptr (the
    /// move of (52)).
    const std::vector<Tensor<1, dim>>     *displacement() const;
    const std::vector<AngularVector<dim>> *rotation() const;
    /// collision model = soft contact: the contact force (F, torque)
    /// per particle that the fluid step's particle equations (52) carry, the
    /// mean of the last step (soft_contact.h says why); else nullptr.
    const std::vector<ModeForce> *fluid_step_force() const;
    /// The contact memory (the tangential springs of soft contact) in the checkpoint.
    void save(StateWriter &out) const;
    void load(StateReader &in);
    /// The forces F^s at the particles' current positions and velocities,
    /// without changing them (into last_force(): particles that do not
    /// move freely, whose velocities are given).
    void evaluate(const std::vector<Particle<dim>> &particles);

    /// F^s of the last step on each particle: (F, torque) = M (U^{n+1} - U*)/dt
    /// (after evaluate(): the forces themselves).
    const std::vector<ModeForce> &last_force() const { return force; }
    /// The number of particle pairs and particle-wall contacts that took part in the last step.
    unsigned int last_contacts() const { return n_contacts; }

    /// Throws RunError naming the pair (or the particle and the wall) if
    /// two particles, or a particle and a wall, overlap by more than the
    /// overlap limit (at all where no forces act: collision model = none,
    /// or particles that do not move freely, @p forces_act = false).
    void check_overlap(const std::vector<Particle<dim>> &particles, double time, bool forces_act);
    /// At the start: throws InputError if the model cannot serve these particles
    /// (soft contact: a radius outside the lubrication calibration), before a pair comes near.
    void check_particles(const std::vector<Particle<dim>> &particles) const;

  private:
    CollisionParameters                   parameters;
    BoxWalls<dim>                         walls;
    NeighbourList<dim>                    neighbours;
    std::unique_ptr<SoftContact<dim>>     soft;  // collision model = soft contact
    std::unique_ptr<PaperCollisionForces> paper; // collision model = lubrication | repulsive force (2D)
    std::vector<ModeForce>                force;
    unsigned int                          n_contacts = 0;
  };
} // namespace dlmfd
