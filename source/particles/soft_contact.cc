#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/local_direct_solver.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/soft_contact.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace dlmfd
{
  namespace
  {
    /// Velocity unknown k of a body: U_k, then the rotations.
    template <int dim>
    double mode_of(const Tensor<1, dim> &U, const AngularVector<dim> &omega, const unsigned int k)
    {
      return k < dim ? U[k] : rotation_component(omega, k - dim);
    }
    /// The body's n_rigid_modes(dim) numbers (force, then torque) added to @p out with the weight @p w.
    template <int dim, typename Array>
    void add_modes(Array &out, const double w, const Tensor<1, dim> &F, const AngularVector<dim> &T)
    {
      for (unsigned int k = 0; k < dim; ++k)
        out[k] += w * F[k];
      for (unsigned int k = 0; k < n_rotations(dim); ++k)
        out[dim + k] += w * rotation_component(T, k);
    }
  } // namespace

  template <int dim>
  SoftContact<dim>::SoftContact(const Parameters &p, const double h, const MPI_Comm comm)
    : parameters(p.particles.collisions)
    , comm(comm)
    , walls(p)
    , h(h)
    , mu(1. / p.physics.reynolds)
    , density_ratio(p.particles.density_ratio)
    , time_step(p.time.time_step)
    , law(parameters.restitution_coefficient, parameters.contact_duration * p.time.time_step,
          parameters.friction_coefficient)
    , lubrication(parameters, h, mu, p.time.time_step, ResolvedResistance::of(parameters), dim)
    , neighbours(p.geometry)
  {}

  template <int dim>
  unsigned int SoftContact<dim>::substeps(const double dt) const
  {
    // T_c = contact duration x the run's time step, resolved by sub-steps per contact
    const double T_c = parameters.contact_duration * time_step;
    return std::max(1u, static_cast<unsigned int>(std::ceil(parameters.substeps_per_contact * dt / T_c - 1e-12)));
  }

  template <int dim>
  typename SoftContact<dim>::Geometry SoftContact<dim>::geometry(const Candidate &c, const Tensor<1, dim> &shift_p,
                                                                 const Tensor<1, dim> &shift_q, const double a_p,
                                                                 const double a_q)
  {
    if (c.key.second >= wall_key)
      {
        const Tensor<1, dim> n = BoxWalls<dim>::normal(c.key.second - wall_key);
        return {n, c.separation * n + shift_q * n - a_q, std::numeric_limits<double>::infinity(), a_q};
      }
    const Tensor<1, dim> s     = c.separation + shift_q - shift_p;
    const double       gap     = s.norm() - a_p - a_q;
    const double       stretch = 1. + gap / (a_p + a_q); // the arms add up to the centre distance
    return {s / s.norm(), gap, stretch * a_p, stretch * a_q};
  }

  template <int dim>
  LubricationCorrection::Motion SoftContact<dim>::relative_motion(const Geometry &g, const bool wall,
                                                                 const Tensor<1, dim>     &U_p,
                                                                 const AngularVector<dim> &omega_p,
                                                                 const Tensor<1, dim>     &U_q,
                                                                 const AngularVector<dim> &omega_q)
  {
    const Tensor<1, dim> v_p = wall ? U_p : U_p + cross(omega_p, g.l_p * g.n);
    const Tensor<1, dim> v   = U_q + cross(omega_q, -g.l_q * g.n) - v_p;
    const double       v_n = v * g.n;
    return {-v_n, (v - v_n * g.n).norm()};
  }

  template <int dim>
  std::vector<typename SoftContact<dim>::Candidate>
  SoftContact<dim>::candidates(const std::vector<Particle<dim>> &particles, const double reach)
  {
    std::vector<Candidate> found;
    neighbours.update(particles, reach);
    for (const auto &pair : neighbours.pairs())
      found.push_back({{pair.p, pair.q}, pair.separation});
    for (unsigned int p = 0; p < particles.size(); ++p)
      for (const unsigned int s : walls.sides)
        {
          const double d = walls.distance(particles[p].center, s);
          if (d - particles[p].radius < reach)
            found.push_back({{p, wall_key + s}, d * BoxWalls<dim>::normal(s)});
        }
    return found;
  }

  template <int dim>
  void SoftContact<dim>::step(std::vector<Particle<dim>> &particles, const std::vector<Tensor<1, dim>> &old_velocity,
                              const std::vector<AngularVector<dim>> &old_angular_velocity, const double dt,
                              std::vector<ModeForce> &force)
  {
    const unsigned int N = particles.size();
    force.assign(N, ModeForce{});
    moved.resize(N);
    turned.resize(N);
    for (unsigned int p = 0; p < N; ++p) // the move of (52), unless a contact changes it
      {
        moved[p]  = 0.5 * dt * (old_velocity[p] + particles[p].velocity);
        turned[p] = 0.5 * dt * (old_angular_velocity[p] + particles[p].angular_velocity);
      }
    n_contacts = 0;
    // the contact force the fluid step's particle equations carried (U* has it), and this step's
    std::vector<ModeForce> in_fluid_step(N, ModeForce{});
    if (contact_force.size() == N)
      in_fluid_step.swap(contact_force);
    contact_force.assign(N, ModeForce{});
    // a particle moves less than a cell per step (ParticleMotion::move): two cells more
    // than the activation gap find every pair that can touch or be lubricated in the step
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    const auto found = candidates(particles, lubrication.reach(a_max) + 2. * h);

    // the clusters: the bodies that candidates link (and those alone whose U* carries a contact
    // force), each integrated as a system of its own, whatever rank does it
    const auto clusters = find_clusters(found, in_fluid_step);
    if (clusters.empty())
      {
        springs.clear();
        return;
      }
    const auto              owner = share_out(clusters);
    const unsigned int      rank  = Utilities::MPI::this_mpi_process(comm);
    std::vector<BodyResult> results;
    std::vector<Spring>     kept;
    unsigned int            acting = 0;
    for (unsigned int c = 0; c < clusters.size(); ++c)
      if (owner[c] == rank)
        acting += integrate(particles, found, clusters[c], old_velocity, old_angular_velocity, in_fluid_step, dt,
                            results, kept);
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      {
        results = gather(results);
        kept    = gather(kept);
        acting  = Utilities::MPI::sum(acting, comm);
      }
    n_contacts = acting;
    springs.clear();
    for (const auto &k : kept)
      {
        Tensor<1, dim> xi;
        for (unsigned int d = 0; d < dim; ++d)
          xi[d] = k.xi[d];
        springs[{k.p, k.q}] = xi;
      }
    for (const auto &r : results)
      {
        auto        &P = particles[r.particle];
        const auto  &F = in_fluid_step[r.particle];
        const double M = density_ratio * P.volume(), I = density_ratio * P.moment_of_inertia();
        for (unsigned int k = 0; k < n_modes; ++k)
          {
            force[r.particle][k]         = F[k] + (k < dim ? M : I) * (r.V[k] - P.mode_velocity(k)) / dt;
            contact_force[r.particle][k] = r.contact[k];
          }
        for (unsigned int k = 0; k < n_modes; ++k)
          P.set_mode_velocity(k, r.V[k]);
        for (unsigned int k = 0; k < dim; ++k)
          moved[r.particle][k] = r.moved[k];
        for (unsigned int k = 0; k < n_rotations(dim); ++k)
          rotation_component_of(turned[r.particle], k) = r.moved[dim + k];
      }
  }

  template <int dim>
  std::vector<typename SoftContact<dim>::Cluster>
  SoftContact<dim>::find_clusters(const std::vector<Candidate> &found, const std::vector<ModeForce> &carried) const
  {
    // union-find on the particles, the smaller index the root
    std::vector<unsigned int> root(carried.size());
    std::iota(root.begin(), root.end(), 0u);
    std::function<unsigned int(unsigned int)> find = [&](const unsigned int p) {
      return root[p] == p ? p : root[p] = find(root[p]);
    };
    std::vector<bool> member(carried.size(), false);
    for (const auto &c : found)
      {
        member[c.key.first] = true;
        if (c.key.second < wall_key)
          {
            member[c.key.second] = true;
            const unsigned int a = find(c.key.first), b = find(c.key.second);
            root[std::max(a, b)] = std::min(a, b);
          }
      }
    for (unsigned int p = 0; p < carried.size(); ++p)
      member[p] = member[p] || std::any_of(carried[p].begin(), carried[p].end(), [](double F) { return F != 0.; });
    std::map<unsigned int, unsigned int> of_root;
    std::vector<Cluster>                 clusters;
    for (unsigned int p = 0; p < carried.size(); ++p) // members in ascending order
      if (member[p])
        {
          const auto [it, added] = of_root.emplace(find(p), clusters.size());
          if (added)
            clusters.emplace_back();
          clusters[it->second].members.push_back(p);
        }
    for (unsigned int i = 0; i < found.size(); ++i)
      clusters[of_root.at(find(found[i].key.first))].links.push_back(i);
    return clusters;
  }

  template <int dim>
  std::vector<unsigned int> SoftContact<dim>::share_out(const std::vector<Cluster> &clusters) const
  {
    // the largest first, each to the rank with the least work so far (the lowest on a tie): the
    // same on every rank; a cluster's work about its bodies and links
    const unsigned int        n_ranks = Utilities::MPI::n_mpi_processes(comm);
    std::vector<unsigned int> order(clusters.size()), owner(clusters.size(), 0);
    std::iota(order.begin(), order.end(), 0u);
    auto work = [&](const unsigned int c) { return clusters[c].members.size() + clusters[c].links.size(); };
    std::stable_sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) { return work(a) > work(b); });
    std::vector<std::size_t> load(n_ranks, 0);
    for (const unsigned int c : order)
      {
        const unsigned int r = std::min_element(load.begin(), load.end()) - load.begin();
        owner[c]             = r;
        load[r] += work(c);
      }
    return owner;
  }

  template <int dim>
  template <typename T>
  std::vector<T> SoftContact<dim>::gather(const std::vector<T> &mine) const
  {
    std::vector<T> all;
    for (const auto &part : Utilities::MPI::all_gather(comm, mine))
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }

  template <int dim>
  unsigned int SoftContact<dim>::integrate(const std::vector<Particle<dim>> &particles,
                                           const std::vector<Candidate> &all_found, const Cluster &cluster,
                                           const std::vector<Tensor<1, dim>>     &old_velocity,
                                           const std::vector<AngularVector<dim>> &old_angular_velocity,
                                           const std::vector<ModeForce> &in_fluid_step, const double dt,
                                           std::vector<BodyResult> &results, std::vector<Spring> &kept) const
  {
    constexpr unsigned int               nm     = n_modes;
    const std::vector<unsigned int>     &global = cluster.members;
    std::map<unsigned int, unsigned int> local;
    for (unsigned int b = 0; b < global.size(); ++b)
      local[global[b]] = b;
    std::vector<Candidate> found;
    for (const unsigned int i : cluster.links)
      found.push_back(all_found[i]);
    // the cluster's contact memory
    std::map<Key, Tensor<1, dim>> state;
    for (const auto &c : found)
      if (const auto s = springs.find(c.key); s != springs.end())
        state.insert(*s);
    unsigned int                    cluster_acting = 0;
    std::vector<ModeForce>          contact(global.size(), ModeForce{});
    const unsigned int              n = global.size();
    std::vector<Body>               body(n);
    std::vector<Tensor<1, dim>>     a_h(n), dX(n), half(n);
    std::vector<AngularVector<dim>> alpha_h(n), dtheta(n, AngularVector<dim>());
    for (unsigned int b = 0; b < n; ++b)
      {
        const auto &P = particles[global[b]];
        const auto &F = in_fluid_step[global[b]];
        body[b]       = {density_ratio * P.volume(), density_ratio * P.moment_of_inertia(), P.radius,
                         old_velocity[global[b]], old_angular_velocity[global[b]]};
        a_h[b]        = (P.velocity - body[b].U) / dt;
        for (unsigned int k = 0; k < dim; ++k)
          a_h[b][k] -= F[k] / body[b].mass;
        alpha_h[b] = (P.angular_velocity - body[b].omega) / dt;
        for (unsigned int k = 0; k < n_rotations(dim); ++k)
          rotation_component_of(alpha_h[b], k) -= F[dim + k] / body[b].inertia;
      }

    // each candidate's bodies, numbered locally (q = p for a wall)
    std::vector<std::pair<unsigned int, unsigned int>> ends(found.size());
    for (unsigned int i = 0; i < found.size(); ++i)
      {
        const unsigned int p = local.at(found[i].key.first);
        ends[i]              = {p, found[i].key.second >= wall_key ? p : local.at(found[i].key.second)};
      }
    // the sparsity of the sub-step system: each candidate couples its bodies' nm + nm velocities
    DynamicSparsityPattern dsp(nm * n, nm * n);
    for (unsigned int i = 0; i < nm * n; ++i)
      dsp.add(i, i);
    for (const auto &[p, q] : ends)
      for (unsigned int i = 0; i < nm; ++i)
        for (unsigned int j = 0; j < nm; ++j)
          {
            dsp.add(nm * p + i, nm * q + j);
            dsp.add(nm * q + i, nm * p + j);
            dsp.add(nm * p + i, nm * p + j);
            dsp.add(nm * q + i, nm * q + j);
          }
    SparsityPattern pattern;
    pattern.copy_from(dsp);
    SparseMatrix<double> system(pattern);
    Vector<double>       rhs(nm * n), V(nm * n);

    const unsigned int n_sub = substeps(dt);
    const double       dt_s  = dt / n_sub;
    std::map<Key, Tensor<1, dim>> touching; // the springs of the contacts that last
    struct Touch
    {
      Key            key;
      unsigned int   p, q;
      bool           wall;
      Tensor<1, dim> n;
      double         l_p, l_q;
      Tensor<1, dim> F_explicit; // on q
      double         eta;        // the normal dashpot, half of it implicit
    };
    std::vector<Touch> arms;   // the contacts of the sub-step
    LocalDirectSolver  solver; // the sub-steps' systems share their sparsity pattern
    for (unsigned int k = 0; k < n_sub; ++k)
      {
        for (unsigned int b = 0; b < n; ++b)
          half[b] = dX[b] + 0.5 * dt_s * body[b].U;
        system = 0.;
        for (unsigned int b = 0; b < n; ++b)
          for (unsigned int i = 0; i < nm; ++i)
            {
              const double m = i < dim ? body[b].mass : body[b].inertia;
              const double a = mode_of<dim>(a_h[b], alpha_h[b], i);
              system.add(nm * b + i, nm * b + i, m / dt_s);
              rhs(nm * b + i) = m * (mode_of<dim>(body[b].U, body[b].omega, i) / dt_s + a);
            }
        touching.clear();
        arms.clear();
        unsigned int acting = 0;
        for (unsigned int i_c = 0; i_c < found.size(); ++i_c)
          {
            const auto &c    = found[i_c];
            const bool  wall = c.key.second >= wall_key;
            const auto [p, q] = ends[i_c];
            // the body p's forces go to its rows; for a wall the particle is q, the wall p
            const Body &Q                 = body[q];
            const auto [n, gap, l_p, l_q] = geometry(c, half[p], half[q], body[p].radius, Q.radius);
            const Tensor<1, dim> V_wall   = wall ? walls.velocity[c.key.second - wall_key] : Tensor<1, dim>();

            // the lubrication correction, implicit: F = -R (V - V_wall), at the Pi of the
            // bodies' motion at the start of the step (what the fluid step resolved)
            const auto motion       = relative_motion({n, gap, l_p, l_q}, wall,
                                                wall ? V_wall : old_velocity[global[p]],
                                                wall ? AngularVector<dim>() : old_angular_velocity[global[p]],
                                                old_velocity[global[q]], old_angular_velocity[global[q]]);
            const auto coefficients = wall ? lubrication.wall(Q.radius, gap, motion) :
                                             lubrication.pair(body[p].radius, Q.radius, gap, motion);
            if (coefficients.squeeze > 0. || coefficients.shear > 0.)
              {
                ++acting;
                const auto R = thin_gap_resistance<dim>(l_p, l_q, n, coefficients.squeeze, coefficients.shear);
                std::array<unsigned int, 2 * nm> dofs;
                for (unsigned int i = 0; i < nm; ++i)
                  {
                    dofs[i]      = nm * p + i;
                    dofs[nm + i] = nm * q + i;
                  }
                const unsigned int *rows = wall ? dofs.data() + nm : dofs.data();
                for (unsigned int i = 0; i < R.m(); ++i)
                  {
                    for (unsigned int j = 0; j < R.n(); ++j)
                      system.add(rows[i], rows[j], R(i, j));
                    if (wall)
                      {
                        double R_V_wall = 0.; // R (V_wall, 0), summed before it is added
                        for (unsigned int j = 0; j < dim; ++j)
                          R_V_wall += R(i, j) * V_wall[j];
                        rhs(rows[i]) += R_V_wall;
                      }
                  }
              }

            // the soft contact, explicit at the mid-point
            if (gap < 0.)
              {
                ++acting;
                const Tensor<1, dim> v_q = Q.U + cross(Q.omega, -l_q * n);
                const Tensor<1, dim> v_p = wall ? V_wall : body[p].U + cross(body[p].omega, l_p * n);
                const double         m_n = wall ? Q.mass : 1. / (1. / body[p].mass + 1. / Q.mass);
                const double         m_t = wall ? 1. / (1. / Q.mass + l_q * l_q / Q.inertia) :
                                                  1. / (1. / body[p].mass + l_p * l_p / body[p].inertia + 1. / Q.mass +
                                                l_q * l_q / Q.inertia);
                // the tangential spring at the mid-point, like the positions (with the slip of
                // U_k now and of U_{k+1} after the solve): a forward-Euler spring gains energy
                // over a sticking contact (doc/verification.md section 11)
                const Tensor<1, dim> v      = v_q - v_p;
                const auto           old    = state.find(c.key);
                Tensor<1, dim>       spring = old == state.end() ?
                                                Tensor<1, dim>() :
                                                ContactLaw<dim>::turn_into_tangent_plane(old->second, n);
                spring += 0.5 * dt_s * (v - (v * n) * n);
                const auto F = law.force(-gap, n, v, m_n, m_t, spring);
                // the normal dashpot by the trapezoidal rule, -eta_n (v_n^k + v_n^{k+1})/2: half of
                // it explicit here, half implicit below (explicit alone damps small e too much)
                const double         eta = law.normal_damping(m_n);
                const Tensor<1, dim> Fq  = F.total() + 0.5 * eta * (v * n) * n;
                for (unsigned int i = 0; i < dim; ++i)
                  for (unsigned int j = 0; j < dim; ++j)
                    {
                      const double nn = 0.5 * eta * n[i] * n[j];
                      system.add(nm * q + i, nm * q + j, nn);
                      if (wall)
                        rhs(nm * q + i) += nn * V_wall[j];
                      else
                        {
                          system.add(nm * p + i, nm * p + j, nn);
                          system.add(nm * p + i, nm * q + j, -nn);
                          system.add(nm * q + i, nm * p + j, -nn);
                        }
                    }
                const auto T_q = moment(-l_q * n, Fq);
                for (unsigned int i = 0; i < dim; ++i)
                  rhs(nm * q + i) += Fq[i];
                for (unsigned int i = 0; i < n_rotations(dim); ++i)
                  rhs(nm * q + dim + i) += rotation_component(T_q, i);
                if (!wall)
                  {
                    const auto T_p = moment(l_p * n, Fq);
                    for (unsigned int i = 0; i < dim; ++i)
                      rhs(nm * p + i) -= Fq[i];
                    for (unsigned int i = 0; i < n_rotations(dim); ++i)
                      rhs(nm * p + dim + i) -= rotation_component(T_p, i);
                  }
                touching[c.key] = law.advance_spring(spring, F, n, v, m_t, 0.);
                arms.push_back({c.key, p, q, wall, n, l_p, l_q, Fq, eta});
              }
          }
        cluster_acting = acting;
        state.swap(touching);

        if (k == 0)
          solver.factorise(system, true);
        else
          solver.refactorise(system);
        solver.solve(rhs.begin(), V.begin());
        for (unsigned int b = 0; b < n; ++b)
          {
            Tensor<1, dim>     U_new;
            AngularVector<dim> omega_new{};
            for (unsigned int i = 0; i < dim; ++i)
              U_new[i] = V(nm * b + i);
            for (unsigned int i = 0; i < n_rotations(dim); ++i)
              rotation_component_of(omega_new, i) = V(nm * b + dim + i);
            dX[b] = half[b] + 0.5 * dt_s * U_new;
            dtheta[b] += 0.5 * dt_s * (body[b].omega + omega_new);
            body[b].U     = U_new;
            body[b].omega = omega_new;
          }
        for (const auto &t : arms) // the second half of the springs' stretch; the contact force of the sub-step
          {
            const Tensor<1, dim> v = body[t.q].U + cross(body[t.q].omega, -t.l_q * t.n) -
                                     (t.wall ? walls.velocity[t.key.second - wall_key] :
                                               body[t.p].U + cross(body[t.p].omega, t.l_p * t.n));
            state[t.key] += 0.5 * dt_s * (v - (v * t.n) * t.n);
            const Tensor<1, dim> F = t.F_explicit - 0.5 * t.eta * (v * t.n) * t.n; // the dashpot's implicit half
            const double         w = dt_s / dt;
            add_modes<dim>(contact[t.q], w, F, moment(-t.l_q * t.n, F));
            if (!t.wall)
              add_modes<dim>(contact[t.p], -w, F, moment(t.l_p * t.n, F));
          }
      }

    for (unsigned int b = 0; b < n; ++b)
      {
        BodyResult r;
        r.particle = global[b];
        for (unsigned int i = 0; i < nm; ++i)
          {
            r.V[i]       = mode_of<dim>(body[b].U, body[b].omega, i);
            r.moved[i]   = mode_of<dim>(dX[b], dtheta[b], i);
            r.contact[i] = contact[b][i];
          }
        results.push_back(r);
      }
    for (const auto &[key, xi] : state)
      {
        Spring spring{key.first, key.second, {}};
        for (unsigned int d = 0; d < dim; ++d)
          spring.xi[d] = xi[d];
        kept.push_back(spring);
      }
    return cluster_acting;
  }

  template <int dim>
  void SoftContact<dim>::check_particles(const std::vector<Particle<dim>> &particles) const
  {
    // a pair's calibration radius lies between its two radii, so each radius alone decides
    for (const auto &P : particles)
      lubrication.check_radius(P.radius);
  }

  template <int dim>
  void SoftContact<dim>::evaluate(const std::vector<Particle<dim>> &particles, std::vector<ModeForce> &force)
  {
    constexpr unsigned int nm = n_modes;
    const unsigned int     N  = particles.size();
    force.assign(N, ModeForce{});
    n_contacts   = 0;
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    for (const auto &c : candidates(particles, lubrication.reach(a_max)))
      {
        const bool           wall = c.key.second >= wall_key;
        const unsigned int   p = c.key.first, q = wall ? p : c.key.second;
        const Particle<dim> &Q = particles[q];
        const auto [n, gap, l_p, l_q] =
          geometry(c, Tensor<1, dim>(), Tensor<1, dim>(), particles[p].radius, Q.radius);
        const Tensor<1, dim> V_wall = wall ? walls.velocity[c.key.second - wall_key] : Tensor<1, dim>();
        const auto motion       = relative_motion({n, gap, l_p, l_q}, wall, wall ? V_wall : particles[p].velocity,
                                                wall ? AngularVector<dim>() : particles[p].angular_velocity,
                                                Q.velocity, Q.angular_velocity);
        const auto coefficients = wall ? lubrication.wall(Q.radius, gap, motion) :
                                         lubrication.pair(particles[p].radius, Q.radius, gap, motion);
        const auto R = thin_gap_resistance<dim>(l_p, l_q, n, coefficients.squeeze, coefficients.shear);
        std::array<double, 2 * nm> V{};
        for (unsigned int k = 0; k < nm; ++k)
          if (wall)
            V[k] = Q.mode_velocity(k) - (k < dim ? V_wall[k] : 0.);
          else
            {
              V[k]      = particles[p].mode_velocity(k);
              V[nm + k] = Q.mode_velocity(k);
            }
        std::array<double, 2 * nm> F{};
        for (unsigned int i = 0; i < R.m(); ++i)
          for (unsigned int j = 0; j < R.n(); ++j)
            F[i] -= R(i, j) * V[j];
        if (gap < 0.) // the normal contact (no tangential memory for a given motion)
          {
            const double m_n = wall ? density_ratio * Q.volume() :
                                      1. / (1. / (density_ratio * particles[p].volume()) +
                                            1. / (density_ratio * Q.volume()));
            const Tensor<1, dim> v     = wall ? Q.velocity - V_wall : Q.velocity - particles[p].velocity;
            const double         F_n   = law.normal_stiffness(m_n) * -gap - law.normal_damping(m_n) * (v * n);
            const unsigned int   first = wall ? 0 : nm;
            for (unsigned int k = 0; k < dim; ++k)
              {
                F[first + k] += F_n * n[k];
                if (!wall)
                  F[k] -= F_n * n[k];
              }
          }
        if (coefficients.squeeze > 0. || coefficients.shear > 0. || gap < 0.)
          ++n_contacts;
        if (wall)
          for (unsigned int i = 0; i < nm; ++i)
            force[q][i] += F[i];
        else
          for (unsigned int i = 0; i < nm; ++i)
            {
              force[p][i] += F[i];
              force[q][i] += F[nm + i];
            }
      }
  }

  template <int dim>
  void SoftContact<dim>::save(StateWriter &out) const
  {
    std::vector<double>         keys;
    std::vector<Tensor<1, dim>> values;
    for (const auto &[key, spring] : springs)
      {
        keys.push_back(key.first);
        keys.push_back(key.second);
        values.push_back(spring);
      }
    out.write("contact_spring_keys", keys);
    out.write("contact_springs", values);
    std::vector<double> carried;
    for (const auto &F : contact_force)
      carried.insert(carried.end(), F.begin(), F.end());
    out.write("contact_force", carried);
  }

  template <int dim>
  void SoftContact<dim>::load(StateReader &in)
  {
    const auto keys   = in.doubles("contact_spring_keys");
    const auto values = in.tensors<dim>("contact_springs", keys.size() / 2);
    springs.clear();
    for (unsigned int i = 0; i < values.size(); ++i)
      springs[{static_cast<unsigned int>(keys[2 * i]), static_cast<unsigned int>(keys[2 * i + 1])}] = values[i];
    const auto carried = in.doubles("contact_force");
    contact_force.assign(carried.size() / n_modes, ModeForce{});
    for (unsigned int p = 0; p < contact_force.size(); ++p)
      for (unsigned int k = 0; k < n_modes; ++k)
        contact_force[p][k] = carried[n_modes * p + k];
  }

  template class SoftContact<2>;
  template class SoftContact<3>;
} // namespace dlmfd
