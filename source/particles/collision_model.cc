#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/overlap_check.h>
#include <dlmfd/particles/soft_contact.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <cstdio>

namespace dlmfd
{
  namespace
  {
    /// The thin-gap coefficients of two cylinders with reduced radius R
    /// (R = a for a wall) at gap g: squeeze 3 sqrt(2) pi mu (R/g)^{3/2},
    /// shear pi mu sqrt(2R/g) (doc/method.md, "Lubrication").
    double squeeze(const double R, const double g, const double mu)
    {
      return 3. * std::sqrt(2.) * M_PI * mu * std::pow(R / g, 1.5);
    }
    double shear(const double R, const double g, const double mu) { return M_PI * mu * std::sqrt(2. * R / g); }
  } // namespace

  PaperCollisionForces::PaperCollisionForces(const Parameters &p, const double h)
    : parameters(p.particles.collisions)
    , walls(p)
    , mu(1. / p.physics.reynolds)
    , h(h)
    , density_ratio(p.particles.density_ratio)
    , neighbours(p.geometry)
  {}

  FullMatrix<double> PaperCollisionForces::pair_resistance(const double a_p, const double a_q, const Tensor<1, 2> &n,
                                                     const double gap, const double r_0, const double mu)
  {
    if (!(gap < r_0))
      return FullMatrix<double>(6, 6);
    const double Rr  = a_p * a_q / (a_p + a_q);
    const double c_n = squeeze(Rr, gap, mu) - squeeze(Rr, r_0, mu);
    const double c_s = shear(Rr, gap, mu) - shear(Rr, r_0, mu);
    // the contact point divides the centre distance a_p + a_q + gap as the radii
    const double stretch = 1. + gap / (a_p + a_q);
    return thin_gap_resistance<2>(stretch * a_p, stretch * a_q, n, c_n, c_s);
  }

  FullMatrix<double> PaperCollisionForces::wall_resistance(const double a, const Tensor<1, 2> &n, const double gap,
                                                     const double r_0, const double mu)
  {
    if (!(gap < r_0))
      return FullMatrix<double>(3, 3);
    const double c_n = squeeze(a, gap, mu) - squeeze(a, r_0, mu);
    const double c_s = shear(a, gap, mu) - shear(a, r_0, mu);
    return thin_gap_resistance<2>(std::numeric_limits<double>::infinity(), a, n, c_n, c_s);
  }

  std::pair<double, double> PaperCollisionForces::repulsive_force(const double gap, const double a, const double F_0,
                                                            const double range)
  {
    const double tau = 1. / range, e = gap / a;
    const double x   = tau * e;
    if (x > 40.)
      return {0., 0.};
    const double one_minus = -std::expm1(-x); // 1 - exp(-x), accurate at small x
    const double E         = std::exp(-x);
    return {F_0 * tau * E / one_minus, -F_0 * tau * tau * E / (one_minus * one_minus) / a};
  }

  std::pair<double, double> PaperCollisionForces::artificial_force(const double gap, const double rho, const double epsilon)
  {
    if (!(gap < rho))
      return {0., 0.};
    return {(rho - gap) * (rho - gap) / epsilon, -2. * (rho - gap) / epsilon};
  }

  std::pair<double, double> PaperCollisionForces::normal_force(const double gap, const double a, const bool wall) const
  {
    using Model = CollisionParameters::Model;
    if (parameters.model == Model::lubrication)
      return repulsive_force(gap, a, parameters.repulsive_force_scale * mu, parameters.repulsive_range);
    if (parameters.model == Model::repulsive_force)
      {
        // the wall acts through the mirror particle: centre distance 2 (a + gap)
        const double rho = parameters.glowinski_range * h;
        if (wall)
          {
            const auto [F, dF] = artificial_force(2. * gap, rho, 0.5 * parameters.glowinski_stiffness);
            return {F, 2. * dF};
          }
        return artificial_force(gap, rho, parameters.glowinski_stiffness);
      }
    return {0., 0.};
  }

  std::vector<PaperCollisionForces::Contact> PaperCollisionForces::find_contacts(const std::vector<Particle<2>> &particles)
  {
    using Model = CollisionParameters::Model;
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    const double reach = parameters.model == Model::lubrication ?
                           std::max(parameters.lubrication_cutoff * h, 40. * parameters.repulsive_range * a_max) :
                           parameters.glowinski_range * h;
    std::vector<Contact> contacts;
    neighbours.update(particles, reach);
    for (const auto &pair : neighbours.pairs())
      {
        const double a = std::min(particles[pair.p].radius, particles[pair.q].radius);
        contacts.push_back({pair.p, pair.q, pair.separation / pair.separation.norm(),
                            std::max(pair.gap, parameters.overlap_gap * a), 0});
      }
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const auto &P = particles[p];
        for (const unsigned int s : walls.sides)
          {
            const double gap = walls.distance(P.center, s) - P.radius;
            if (gap >= reach)
              continue;
            contacts.push_back({p, numbers::invalid_unsigned_int, BoxWalls<2>::normal(s),
                                std::max(gap, parameters.overlap_gap * P.radius), s});
          }
      }
    return contacts;
  }

  std::vector<PaperCollisionForces::ContactTerms>
  PaperCollisionForces::contact_terms(const std::vector<Particle<2>> &particles, const std::vector<Tensor<1, 2>> &old_velocity,
                                const double dt)
  {
    using Model        = CollisionParameters::Model;
    const double r_0   = parameters.model == Model::lubrication ? parameters.lubrication_cutoff * h : 0.;
    const auto contacts = find_contacts(particles);
    std::vector<ContactTerms> terms;
    for (const auto &c : contacts)
      {
        const bool   wall = c.q == numbers::invalid_unsigned_int;
        ContactTerms t;
        t.n_dofs = wall ? 3 : 6;
        for (unsigned int k = 0; k < 3; ++k)
          {
            t.dofs[k]     = 3 * c.p + k;
            t.dofs[3 + k] = wall ? t.dofs[k] : 3 * c.q + k;
          }
        const double a_p = particles[c.p].radius;
        t.R = parameters.model != Model::lubrication ? FullMatrix<double>(t.n_dofs, t.n_dofs) :
              wall ? wall_resistance(a_p, c.n, c.gap, r_0, mu) :
                     pair_resistance(a_p, particles[c.q].radius, c.n, c.gap, r_0, mu);
        // the repulsive force along n at the gap of t^{n+1}, linearised
        // about t^n: F + dF dt/2 (v^n + v^{n+1}).n, v the opening velocity
        const double a_scale = wall ? a_p : 2. * a_p * particles[c.q].radius / (a_p + particles[c.q].radius);
        const auto [F, dF]   = normal_force(c.gap, a_scale, wall);
        const double       k = -dF * 0.5 * dt; // >= 0: the implicit part, like a squeeze term
        const Tensor<1, 2> v_old =
          wall ? old_velocity[c.p] - walls.velocity[c.side] : old_velocity[c.q] - old_velocity[c.p];
        const double f = std::max(0., F + dF * 0.5 * dt * (v_old * c.n)); // never attractive
        for (unsigned int x = 0; x < 2; ++x)
          for (unsigned int y = 0; y < 2; ++y)
            {
              const double nn = k * c.n[x] * c.n[y];
              t.R(x, y) += nn;
              if (!wall)
                {
                  t.R(3 + x, 3 + y) += nn;
                  t.R(x, 3 + y) -= nn;
                  t.R(3 + x, y) -= nn;
                }
            }
        t.f.fill(0.);
        if (wall)
          {
            // F = -R (V - V_wall) + f n: the wall's own motion goes to f
            const Tensor<1, 2> Vw = walls.velocity[c.side];
            for (unsigned int r = 0; r < 3; ++r)
              t.f[r] = t.R(r, 0) * Vw[0] + t.R(r, 1) * Vw[1];
            for (unsigned int x = 0; x < 2; ++x)
              t.f[x] += f * c.n[x];
          }
        else
          for (unsigned int x = 0; x < 2; ++x)
            {
              t.f[x]     = -f * c.n[x];
              t.f[3 + x] = f * c.n[x];
            }
        terms.push_back(t);
      }
    return terms;
  }

  unsigned int PaperCollisionForces::evaluate(const std::vector<Particle<2>> &particles, std::vector<ModeForce> &force)
  {
    std::vector<Tensor<1, 2>> velocity;
    for (const auto &P : particles)
      velocity.push_back(P.velocity);
    const auto terms = contact_terms(particles, velocity, 0.);
    for (const auto &t : terms)
      for (unsigned int r = 0; r < t.n_dofs; ++r)
        {
          double F = t.f[r];
          for (unsigned int s = 0; s < t.n_dofs; ++s)
            {
              const auto  &P = particles[t.dofs[s] / 3];
              const double V = t.dofs[s] % 3 == 2 ? P.angular_velocity : P.velocity[t.dofs[s] % 3];
              F -= t.R(r, s) * V;
            }
          force[t.dofs[r] / 3][t.dofs[r] % 3] += F;
        }
    return terms.size();
  }

  unsigned int PaperCollisionForces::step(std::vector<Particle<2>> &particles,
                                          const std::vector<Tensor<1, 2>> &old_velocity, const double dt,
                                          std::vector<ModeForce> &force)
  {
    const unsigned int N = particles.size();
    const auto terms = contact_terms(particles, old_velocity, dt);
    if (terms.empty())
      return 0;

    // (M/dt + sum R) U^{n+1} = M U*/dt + sum f
    DynamicSparsityPattern dsp(3 * N, 3 * N);
    for (unsigned int i = 0; i < 3 * N; ++i)
      dsp.add(i, i);
    for (const auto &t : terms)
      for (unsigned int r = 0; r < t.n_dofs; ++r)
        for (unsigned int s = 0; s < t.n_dofs; ++s)
          dsp.add(t.dofs[r], t.dofs[s]);
    SparsityPattern pattern;
    pattern.copy_from(dsp);
    SparseMatrix<double> system(pattern);
    Vector<double>       rhs(3 * N), U(3 * N);
    std::vector<double>  mass(3 * N);
    for (unsigned int p = 0; p < N; ++p)
      {
        const auto  &P    = particles[p];
        const double m[3] = {density_ratio * P.volume(), density_ratio * P.volume(), density_ratio * P.moment_of_inertia()};
        const double V[3] = {P.velocity[0], P.velocity[1], P.angular_velocity};
        for (unsigned int k = 0; k < 3; ++k)
          {
            mass[3 * p + k] = m[k];
            system.add(3 * p + k, 3 * p + k, m[k] / dt);
            rhs(3 * p + k) = m[k] * V[k] / dt;
          }
      }
    for (const auto &t : terms)
      for (unsigned int r = 0; r < t.n_dofs; ++r)
        {
          rhs(t.dofs[r]) += t.f[r];
          for (unsigned int s = 0; s < t.n_dofs; ++s)
            system.add(t.dofs[r], t.dofs[s], t.R(r, s));
        }
    SparseDirectUMFPACK solver;
    solver.initialize(system);
    solver.vmult(U, rhs);
    for (unsigned int p = 0; p < N; ++p)
      {
        auto              &P = particles[p];
        const Tensor<1, 2> U_new({U(3 * p), U(3 * p + 1)});
        force[p] = {{mass[3 * p] * (U_new[0] - P.velocity[0]) / dt, mass[3 * p + 1] * (U_new[1] - P.velocity[1]) / dt,
                     mass[3 * p + 2] * (U(3 * p + 2) - P.angular_velocity) / dt}};
        P.velocity         = U_new;
        P.angular_velocity = U(3 * p + 2);
      }
    return terms.size();
  }

  template <int dim>
  CollisionModel<dim>::CollisionModel(const Parameters &p, const double h, const MPI_Comm comm)
    : parameters(p.particles.collisions)
    , walls(p)
    , neighbours(p.geometry)
  {
    using Model = CollisionParameters::Model;
    if (parameters.model == Model::soft_contact)
      soft = std::make_unique<SoftContact<dim>>(p, h, comm);
    else if (parameters.model != Model::none)
      {
        if constexpr (dim == 2)
          paper = std::make_unique<PaperCollisionForces>(p, h);
        AssertThrow(paper, ExcMessage("the paper's collision models are 2D")); // (Parameters::check)
      }
  }

  template <int dim>
  CollisionModel<dim>::~CollisionModel() = default;

  template <int dim>
  void CollisionModel<dim>::check_particles(const std::vector<Particle<dim>> &particles) const
  {
    if (soft)
      soft->check_particles(particles);
  }

  template <int dim>
  const std::vector<Tensor<1, dim>> *CollisionModel<dim>::displacement() const
  {
    return soft ? &soft->displacement() : nullptr;
  }

  template <int dim>
  const std::vector<AngularVector<dim>> *CollisionModel<dim>::rotation() const
  {
    return soft ? &soft->rotation() : nullptr;
  }

  template <int dim>
  const std::vector<typename CollisionModel<dim>::ModeForce> *CollisionModel<dim>::fluid_step_force() const
  {
    return soft ? &soft->fluid_step_force() : nullptr;
  }

  template <int dim>
  void CollisionModel<dim>::save(StateWriter &out) const
  {
    if (soft)
      soft->save(out);
  }

  template <int dim>
  void CollisionModel<dim>::load(StateReader &in)
  {
    if (soft)
      soft->load(in);
  }

  template <int dim>
  void CollisionModel<dim>::evaluate(const std::vector<Particle<dim>> &particles)
  {
    const unsigned int N = particles.size();
    force.assign(N, ModeForce{});
    n_contacts = 0;
    if (!enabled() || N == 0)
      return;
    if (soft)
      {
        soft->evaluate(particles, force);
        n_contacts = soft->last_contacts();
      }
    else if constexpr (dim == 2)
      n_contacts = paper->evaluate(particles, force);
  }

  template <int dim>
  void CollisionModel<dim>::step(std::vector<Particle<dim>> &particles, const std::vector<Tensor<1, dim>> &old_velocity,
                                 const std::vector<AngularVector<dim>> &old_angular_velocity, const double dt)
  {
    const unsigned int N = particles.size();
    force.assign(N, ModeForce{});
    n_contacts = 0;
    if (!enabled() || N == 0)
      return;
    if (soft)
      {
        soft->step(particles, old_velocity, old_angular_velocity, dt, force);
        n_contacts = soft->last_contacts();
      }
    else if constexpr (dim == 2)
      n_contacts = paper->step(particles, old_velocity, dt, force);
  }

  template <int dim>
  void CollisionModel<dim>::check_overlap(const std::vector<Particle<dim>> &particles, const double time,
                                          const bool forces_act)
  {
    const bool   acting = enabled() && forces_act;
    const double limit  = !acting ? 0. : soft ? parameters.contact_overlap_limit : parameters.overlap_limit;
    // the remedy that works: a stiffer contact, or a collision model that resolves contacts
    const char *why = !acting    ? (enabled() ? "the collision forces act on free particles only" : "collision model = none") :
                      soft       ? "beyond the contact overlap limit: a shorter contact duration makes the contact stiffer" :
                                   "beyond the overlap limit: collision model = soft contact resolves such contacts";
    check_overlaps(particles, neighbours, walls, limit, why, time);
  }

  template class CollisionModel<2>;
  template class CollisionModel<3>;
} // namespace dlmfd
