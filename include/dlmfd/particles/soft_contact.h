// collision model = soft contact: the particle sub-step of the fluid step,
// integrated with n_s = ceil(sub-steps per contact / contact duration)
// sub-steps of dt_s = dt/n_s, so that a contact of T_c = contact duration x
// dt is resolved by the sub-steps per contact whatever dt is:
//
//   M (U_{k+1} - U_k)/dt_s = M a_h + F_c(X_{k+1/2}, U_k) - R_l(X_{k+1/2}) U_{k+1},
//   X_{k+1/2} = X_k + dt_s/2 U_k,  X_{k+1} = X_{k+1/2} + dt_s/2 U_{k+1},
//
// from U_0 = U^n, X_0 = X^n (the orientation alike). a_h = (U* - U^n)/dt is
// the acceleration the fluid step gave the particle (gravity, buoyancy,
// hydrodynamic force, (52)), held over the step; F_c the soft contact
// (contact_law.h) between overlapping surfaces, explicit at the mid-point
// (Stoermer-Verlet: the spring's energy is kept to second order); R_l the
// lubrication correction (lubrication_correction.h), implicit, so that its
// stiffness does not limit dt_s. Without forces the sub-steps give U* and
// X^n + dt (U^n + U*)/2, the move of (52), to round-off. Each pair force acts
// on both bodies with opposite signs at the contact point, on the line of
// centres at moment arms that add up to the centre distance: momentum and
// angular momentum are conserved. The tangential springs are the contacts'
// memory between steps (and in the checkpoint).
//
// The contact force of a step also goes into the next fluid step's particle
// equations (52) (fluid_step_force()), and the sub-steps add only what the
// contact force of their step differs from it (a_h above is then (U* - U^n)/dt
// - F_c^{n-1}/M): a particle resting on others or on a wall would otherwise
// carry its weight into the fluid in every multiplier step, the coupled
// fluid and particle accelerating together under gravity before the contact
// stops the particle alone, and the fluid keeps that momentum. The
// lubrication correction stays in the sub-steps alone: its
// resistance is stiff (R dt / M >> 1 near contact), and an explicit copy of it
// in the multiplier step would throw the fluid about.
//
// One code for disks and spheres: a body has n_rigid_modes(dim) velocity
// unknowns (U, then omega: 3 in 2D, 6 in 3D), the tangential spring lies in
// the tangent plane (a line in 2D, a plane in 3D), the film's resistance is
// thin_gap_resistance<dim> with the forms of the dimension
// (lubrication_correction.h).
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/core/state_archive.h>
#include <dlmfd/particles/box_walls.h>
#include <dlmfd/particles/contact_law.h>
#include <dlmfd/particles/lubrication_correction.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/particle.h>
#include <dlmfd/particles/thin_gap_resistance.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <map>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class SoftContact
  {
  public:
    static constexpr unsigned int n_modes = n_rigid_modes(dim);
    /// Per body: the force (F, then the torque) of n_modes numbers.
    using ModeForce = std::array<double, n_modes>;

    /// @p comm: the ranks that share out the clusters of the sub-steps
    /// (every rank gets every result: the particles are known to all).
    SoftContact(const Parameters &parameters, double h, MPI_Comm comm);

    /// The sub-steps of one fluid step of @p dt: U* (the particles'
    /// velocities) becomes U^{n+1}, and displacement()/rotation() the move
    /// over the step. @p old_velocity, @p old_angular_velocity: U^n.
    /// @p force: the short-range force of the step per particle (F, torque),
    /// M (U^{n+1} - U*)/dt + the fluid_step_force() the step's U* had.
    void step(std::vector<Particle<dim>> &particles, const std::vector<Tensor<1, dim>> &old_velocity,
              const std::vector<AngularVector<dim>> &old_angular_velocity, double dt, std::vector<ModeForce> &force);
    /// The forces at the current positions and velocities (particles whose
    /// motion is given): the lubrication correction and the normal contact.
    void evaluate(const std::vector<Particle<dim>> &particles, std::vector<ModeForce> &force);
    /// Throws InputError if a radius lies outside the lubrication correction's calibration.
    void check_particles(const std::vector<Particle<dim>> &particles) const;

    /// The move of the last step, X^{n+1} - X^n and the rotation vector (2D: angle) of the turn.
    const std::vector<Tensor<1, dim>>     &displacement() const { return moved; }
    const std::vector<AngularVector<dim>> &rotation() const { return turned; }
    unsigned int                           last_contacts() const { return n_contacts; }
    unsigned int                           substeps(double dt) const;
    /// The mean contact force (F, torque) per particle over the last
    /// step, which the next fluid step's particle equations carry (empty:
    /// none yet).
    const std::vector<ModeForce> &fluid_step_force() const { return contact_force; }

    void save(StateWriter &out) const;
    void load(StateReader &in);

  private:
    /// A pair (q < N) or a particle and a wall (q = wall_key + side).
    using Key = std::pair<unsigned int, unsigned int>;
    static constexpr unsigned int wall_key = 1u << 30;
    struct Candidate
    {
      Key            key;
      Tensor<1, dim> separation; // X_q - X_p at X^n (pairs: the shortest way round); walls: distance x normal
    };
    std::vector<Candidate> candidates(const std::vector<Particle<dim>> &particles, double reach);
    /// A candidate's contact geometry with the bodies moved by @p shift_p, @p shift_q from X^n
    /// (a wall: the particle is q): n from p (or the wall) towards q, the surface gap, and the
    /// moment arms from the centres to the contact point (a wall's: infinite).
    struct Geometry
    {
      Tensor<1, dim> n;
      double         gap, l_p, l_q;
    };
    static Geometry geometry(const Candidate &c, const Tensor<1, dim> &shift_p, const Tensor<1, dim> &shift_q,
                             double a_p, double a_q);
    /// The closing and sliding speeds of the surfaces at the contact point of @p g, q's
    /// velocity relative to p's (a wall: @p U_p the wall's velocity, no spin).
    static LubricationCorrection::Motion relative_motion(const Geometry &g, bool wall, const Tensor<1, dim> &U_p,
                                                         const AngularVector<dim> &omega_p, const Tensor<1, dim> &U_q,
                                                         const AngularVector<dim> &omega_q);

    /// A cluster: particles (ascending) that candidates link, and those candidates (indices into
    /// the step's list); a particle alone whose U* carries a contact force is one too.
    struct Cluster
    {
      std::vector<unsigned int> members, links;
    };
    std::vector<Cluster> find_clusters(const std::vector<Candidate> &found, const std::vector<ModeForce> &carried) const;
    /// The rank that integrates each cluster: the largest first, to the least loaded rank.
    std::vector<unsigned int> share_out(const std::vector<Cluster> &clusters) const;
    /// What a cluster's sub-steps give one body, and a contact's tangential spring, as every rank gets them.
    struct BodyResult
    {
      unsigned int particle;
      double       V[n_modes], moved[n_modes], contact[n_modes]; // U, omega; the translation, the turn; F, torque
      template <class Archive>
      void serialize(Archive &ar, const unsigned int)
      {
        ar &particle &V &moved &contact;
      }
    };
    struct Spring
    {
      unsigned int p, q;
      double       xi[dim];
      template <class Archive>
      void serialize(Archive &ar, const unsigned int)
      {
        ar &p &q &xi;
      }
    };
    template <typename T>
    std::vector<T> gather(const std::vector<T> &mine) const;
    /// The sub-steps of one cluster, with its own system; returns the forces acting in its last sub-step.
    unsigned int integrate(const std::vector<Particle<dim>> &particles, const std::vector<Candidate> &found,
                           const Cluster &cluster, const std::vector<Tensor<1, dim>> &old_velocity,
                           const std::vector<AngularVector<dim>> &old_angular_velocity,
                           const std::vector<ModeForce> &in_fluid_step, double dt, std::vector<BodyResult> &results,
                           std::vector<Spring> &kept) const;

    /// A body of the sub-step: its inertia and its velocity of the sub-step.
    struct Body
    {
      double             mass, inertia, radius;
      Tensor<1, dim>     U;
      AngularVector<dim> omega;
    };

    CollisionParameters                         parameters;
    MPI_Comm                                    comm;
    BoxWalls<dim>                               walls;
    double                                      h, mu, density_ratio, time_step;
    ContactLaw<dim>                             law;
    LubricationCorrection                       lubrication;
    NeighbourList<dim>                          neighbours;
    std::map<Key, Tensor<1, dim>>               springs;
    std::vector<ModeForce>                      contact_force; // fluid_step_force()
    std::vector<Tensor<1, dim>>                 moved;
    std::vector<AngularVector<dim>>             turned;
    unsigned int                                n_contacts = 0;
  };
} // namespace dlmfd
