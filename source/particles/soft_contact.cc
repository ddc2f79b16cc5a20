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
  SoftContact::SoftContact(const Parameters &p, const double h, const MPI_Comm comm)
    : parameters(p.particles.collisions)
    , comm(comm)
    , walls(p)
    , h(h)
    , mu(1. / p.physics.reynolds)
    , density_ratio(p.particles.density_ratio)
    , time_step(p.time.time_step)
    , law(parameters.restitution_coefficient, parameters.contact_duration * p.time.time_step,
          parameters.friction_coefficient)
    , lubrication(parameters, h, mu, p.time.time_step, ResolvedResistance::of(parameters))
    , neighbours(p.geometry)
  {}

  unsigned int SoftContact::substeps(const double dt) const
  {
    // T_c = contact duration x the run's time step, resolved by sub-steps per contact
    const double T_c = parameters.contact_duration * time_step;
    return std::max(1u, static_cast<unsigned int>(std::ceil(parameters.substeps_per_contact * dt / T_c - 1e-12)));
  }

  SoftContact::Geometry SoftContact::geometry(const Candidate &c, const Tensor<1, 2> &shift_p,
                                              const Tensor<1, 2> &shift_q, const double a_p, const double a_q)
  {
    if (c.key.second >= wall_key)
      {
        const Tensor<1, 2> n = BoxWalls<2>::normal(c.key.second - wall_key);
        return {n, c.separation * n + shift_q * n - a_q, std::numeric_limits<double>::infinity(), a_q};
      }
    const Tensor<1, 2> s       = c.separation + shift_q - shift_p;
    const double       gap     = s.norm() - a_p - a_q;
    const double       stretch = 1. + gap / (a_p + a_q); // the arms add up to the centre distance
    return {s / s.norm(), gap, stretch * a_p, stretch * a_q};
  }

  LubricationCorrection::Motion SoftContact::relative_motion(const Geometry &g, const bool wall,
                                                            const Tensor<1, 2> &U_p, const double omega_p,
                                                            const Tensor<1, 2> &U_q, const double omega_q)
  {
    const Tensor<1, 2> v_p = wall ? U_p : U_p + cross(omega_p, g.l_p * g.n);
    const Tensor<1, 2> v   = U_q + cross(omega_q, -g.l_q * g.n) - v_p;
    const double       v_n = v * g.n;
    return {-v_n, (v - v_n * g.n).norm()};
  }

  std::vector<SoftContact::Candidate> SoftContact::candidates(const std::vector<Particle<2>> &particles,
                                                              const double reach)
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
            found.push_back({{p, wall_key + s}, d * BoxWalls<2>::normal(s)});
        }
    return found;
  }

  void SoftContact::step(std::vector<Particle<2>> &particles, const std::vector<Tensor<1, 2>> &old_velocity,
                         const std::vector<double> &old_angular_velocity, const double dt,
                         std::vector<std::array<double, 3>> &force)
  {
    const unsigned int N = particles.size();
    force.assign(N, {{0., 0., 0.}});
    moved.resize(N);
    turned.resize(N);
    for (unsigned int p = 0; p < N; ++p) // the move of (52), unless a contact changes it
      {
        moved[p]  = 0.5 * dt * (old_velocity[p] + particles[p].velocity);
        turned[p] = 0.5 * dt * (old_angular_velocity[p] + particles[p].angular_velocity);
      }
    n_contacts = 0;
    // the contact force the fluid step's particle equations carried (U* has it), and this step's
    std::vector<std::array<double, 3>> in_fluid_step(N, {{0., 0., 0.}});
    if (contact_force.size() == N)
      in_fluid_step.swap(contact_force);
    contact_force.assign(N, {{0., 0., 0.}});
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
      springs[{k.p, k.q}] = Tensor<1, 2>({k.xi[0], k.xi[1]});
    for (const auto &r : results)
      {
        auto              &P = particles[r.particle];
        const auto        &F = in_fluid_step[r.particle];
        const double       M = density_ratio * P.volume(), I = density_ratio * P.moment_of_inertia();
        const Tensor<1, 2> U({r.U[0], r.U[1]});
        force[r.particle] = {{F[0] + M * (U[0] - P.velocity[0]) / dt, F[1] + M * (U[1] - P.velocity[1]) / dt,
                              F[2] + I * (r.omega - P.angular_velocity) / dt}};
        contact_force[r.particle] = {{r.contact[0], r.contact[1], r.contact[2]}};
        P.velocity                = U;
        P.angular_velocity        = r.omega;
        moved[r.particle]         = Tensor<1, 2>({r.moved[0], r.moved[1]});
        turned[r.particle]        = r.turned;
      }
  }

  std::vector<SoftContact::Cluster> SoftContact::find_clusters(const std::vector<Candidate>              &found,
                                                               const std::vector<std::array<double, 3>> &carried) const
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
      member[p] = member[p] || carried[p][0] != 0. || carried[p][1] != 0. || carried[p][2] != 0.;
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

  std::vector<unsigned int> SoftContact::share_out(const std::vector<Cluster> &clusters) const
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

  template <typename T>
  std::vector<T> SoftContact::gather(const std::vector<T> &mine) const
  {
    std::vector<T> all;
    for (const auto &part : Utilities::MPI::all_gather(comm, mine))
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }

  unsigned int SoftContact::integrate(const std::vector<Particle<2>> &particles, const std::vector<Candidate> &all_found,
                                      const Cluster &cluster, const std::vector<Tensor<1, 2>> &old_velocity,
                                      const std::vector<double>                &old_angular_velocity,
                                      const std::vector<std::array<double, 3>> &in_fluid_step, const double dt,
                                      std::vector<BodyResult> &results, std::vector<Spring> &kept) const
  {
    const std::vector<unsigned int>     &global = cluster.members;
    std::map<unsigned int, unsigned int> local;
    for (unsigned int b = 0; b < global.size(); ++b)
      local[global[b]] = b;
    std::vector<Candidate> found;
    for (const unsigned int i : cluster.links)
      found.push_back(all_found[i]);
    // the cluster's contact memory
    std::map<Key, Tensor<1, 2>> state;
    for (const auto &c : found)
      if (const auto s = springs.find(c.key); s != springs.end())
        state.insert(*s);
    unsigned int                       cluster_acting = 0;
    std::vector<std::array<double, 3>> contact(global.size(), {{0., 0., 0.}});
    const unsigned int        n = global.size();
    std::vector<Body>         body(n);
    std::vector<Tensor<1, 2>> a_h(n), dX(n), half(n);
    std::vector<double>       alpha_h(n), dtheta(n, 0.);
    for (unsigned int b = 0; b < n; ++b)
      {
        const auto &P = particles[global[b]];
        const auto &F = in_fluid_step[global[b]];
        body[b]       = {density_ratio * P.volume(), density_ratio * P.moment_of_inertia(), P.radius,
                         old_velocity[global[b]], old_angular_velocity[global[b]]};
        a_h[b]        = (P.velocity - body[b].U) / dt - Tensor<1, 2>({F[0], F[1]}) / body[b].mass;
        alpha_h[b]    = (P.angular_velocity - body[b].omega) / dt - F[2] / body[b].inertia;
      }

    // each candidate's bodies, numbered locally (q = p for a wall)
    std::vector<std::pair<unsigned int, unsigned int>> ends(found.size());
    for (unsigned int i = 0; i < found.size(); ++i)
      {
        const unsigned int p = local.at(found[i].key.first);
        ends[i]              = {p, found[i].key.second >= wall_key ? p : local.at(found[i].key.second)};
      }
    // the sparsity of the sub-step system: each candidate couples its bodies' 3 + 3 velocities
    DynamicSparsityPattern dsp(3 * n, 3 * n);
    for (unsigned int i = 0; i < 3 * n; ++i)
      dsp.add(i, i);
    for (const auto &[p, q] : ends)
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          {
            dsp.add(3 * p + i, 3 * q + j);
            dsp.add(3 * q + i, 3 * p + j);
            dsp.add(3 * p + i, 3 * p + j);
            dsp.add(3 * q + i, 3 * q + j);
          }
    SparsityPattern pattern;
    pattern.copy_from(dsp);
    SparseMatrix<double> system(pattern);
    Vector<double>       rhs(3 * n), V(3 * n);

    const unsigned int n_sub = substeps(dt);
    const double       dt_s  = dt / n_sub;
    std::map<Key, Tensor<1, 2>> touching; // the springs of the contacts that last
    struct Touch
    {
      Key          key;
      unsigned int p, q;
      bool         wall;
      Tensor<1, 2> n;
      double       l_p, l_q;
      Tensor<1, 2> F_explicit; // on q
      double       eta;        // the normal dashpot, half of it implicit
    };
    std::vector<Touch> arms; // the contacts of the sub-step
    LocalDirectSolver  solver; // the sub-steps' systems share their sparsity pattern
    for (unsigned int k = 0; k < n_sub; ++k)
      {
        for (unsigned int b = 0; b < n; ++b)
          half[b] = dX[b] + 0.5 * dt_s * body[b].U;
        system = 0.;
        for (unsigned int b = 0; b < n; ++b)
          {
            const double m[3] = {body[b].mass, body[b].mass, body[b].inertia};
            const double v[3] = {body[b].U[0], body[b].U[1], body[b].omega};
            const double a[3] = {a_h[b][0], a_h[b][1], alpha_h[b]};
            for (unsigned int i = 0; i < 3; ++i)
              {
                system.add(3 * b + i, 3 * b + i, m[i] / dt_s);
                rhs(3 * b + i) = m[i] * (v[i] / dt_s + a[i]);
              }
          }
        touching.clear();
        arms.clear();
        unsigned int acting = 0;
        for (unsigned int i_c = 0; i_c < found.size(); ++i_c)
          {
            const auto        &c    = found[i_c];
            const bool         wall = c.key.second >= wall_key;
            const auto [p, q]       = ends[i_c];
            // the body p's forces go to its rows; for a wall the particle is q, the wall p
            const Body &Q                  = body[q];
            const auto [n, gap, l_p, l_q] = geometry(c, half[p], half[q], body[p].radius, Q.radius);
            const Tensor<1, 2> V_wall = wall ? walls.velocity[c.key.second - wall_key] : Tensor<1, 2>();

            // the lubrication correction, implicit: F = -R (V - V_wall), at the Pi of the
            // bodies' motion at the start of the step (what the fluid step resolved)
            const auto motion = relative_motion({n, gap, l_p, l_q}, wall,
                                                wall ? V_wall : old_velocity[global[p]],
                                                wall ? 0. : old_angular_velocity[global[p]],
                                                old_velocity[global[q]], old_angular_velocity[global[q]]);
            const auto coefficients = wall ? lubrication.wall(Q.radius, gap, motion) :
                                             lubrication.pair(body[p].radius, Q.radius, gap, motion);
            if (coefficients.squeeze > 0. || coefficients.shear > 0.)
              {
                ++acting;
                const auto R = CollisionModel::thin_gap_resistance(l_p, l_q, n, coefficients.squeeze,
                                                                   coefficients.shear);
                const unsigned int dofs[6] = {3 * p, 3 * p + 1, 3 * p + 2, 3 * q, 3 * q + 1, 3 * q + 2};
                const unsigned int *rows = wall ? dofs + 3 : dofs;
                for (unsigned int i = 0; i < R.m(); ++i)
                  {
                    for (unsigned int j = 0; j < R.n(); ++j)
                      system.add(rows[i], rows[j], R(i, j));
                    if (wall)
                      rhs(rows[i]) += R(i, 0) * V_wall[0] + R(i, 1) * V_wall[1];
                  }
              }

            // the soft contact, explicit at the mid-point
            if (gap < 0.)
              {
                ++acting;
                const Tensor<1, 2> v_q = Q.U + cross(Q.omega, -l_q * n);
                const Tensor<1, 2> v_p = wall ? V_wall : body[p].U + cross(body[p].omega, l_p * n);
                const double m_n = wall ? Q.mass : 1. / (1. / body[p].mass + 1. / Q.mass);
                const double m_t = wall ? 1. / (1. / Q.mass + l_q * l_q / Q.inertia) :
                                          1. / (1. / body[p].mass + l_p * l_p / body[p].inertia + 1. / Q.mass +
                                                l_q * l_q / Q.inertia);
                // the tangential spring at the mid-point, like the positions (with the slip of
                // U_k now and of U_{k+1} after the solve): a forward-Euler spring gains energy
                // over a sticking contact (doc/verification.md section 11)
                const Tensor<1, 2> v      = v_q - v_p;
                const auto         old    = state.find(c.key);
                Tensor<1, 2>       spring = old == state.end() ? Tensor<1, 2>() :
                                                                   ContactLaw<2>::turn_into_tangent_plane(old->second, n);
                spring += 0.5 * dt_s * (v - (v * n) * n);
                const auto F = law.force(-gap, n, v, m_n, m_t, spring);
                // the normal dashpot by the trapezoidal rule, -eta_n (v_n^k + v_n^{k+1})/2: half of
                // it explicit here, half implicit below (explicit alone damps small e too much)
                const double       eta = law.normal_damping(m_n);
                const Tensor<1, 2> Fq  = F.total() + 0.5 * eta * (v * n) * n;
                const unsigned int dofs[4] = {3 * p, 3 * p + 1, 3 * q, 3 * q + 1};
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int j = 0; j < 2; ++j)
                    {
                      const double nn = 0.5 * eta * n[i] * n[j];
                      system.add(dofs[2 + i], dofs[2 + j], nn);
                      if (wall)
                        rhs(dofs[2 + i]) += nn * V_wall[j];
                      else
                        {
                          system.add(dofs[i], dofs[j], nn);
                          system.add(dofs[i], dofs[2 + j], -nn);
                          system.add(dofs[2 + i], dofs[j], -nn);
                        }
                    }
                rhs(3 * q) += Fq[0];
                rhs(3 * q + 1) += Fq[1];
                rhs(3 * q + 2) += moment(-l_q * n, Fq);
                if (!wall)
                  {
                    rhs(3 * p) -= Fq[0];
                    rhs(3 * p + 1) -= Fq[1];
                    rhs(3 * p + 2) -= moment(l_p * n, Fq);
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
            const Tensor<1, 2> U_new({V(3 * b), V(3 * b + 1)});
            dX[b] = half[b] + 0.5 * dt_s * U_new;
            dtheta[b] += 0.5 * dt_s * (body[b].omega + V(3 * b + 2));
            body[b].U     = U_new;
            body[b].omega = V(3 * b + 2);
          }
        for (const auto &t : arms) // the second half of the springs' stretch; the contact force of the sub-step
          {
            const Tensor<1, 2> v = body[t.q].U + cross(body[t.q].omega, -t.l_q * t.n) -
                                   (t.wall ? walls.velocity[t.key.second - wall_key] :
                                             body[t.p].U + cross(body[t.p].omega, t.l_p * t.n));
            state[t.key] += 0.5 * dt_s * (v - (v * t.n) * t.n);
            const Tensor<1, 2> F = t.F_explicit - 0.5 * t.eta * (v * t.n) * t.n; // the dashpot's implicit half
            const double       w = dt_s / dt;
            auto              &Fq = contact[t.q];
            Fq[0] += w * F[0];
            Fq[1] += w * F[1];
            Fq[2] += w * moment(-t.l_q * t.n, F);
            if (!t.wall)
              {
                auto &Fp = contact[t.p];
                Fp[0] -= w * F[0];
                Fp[1] -= w * F[1];
                Fp[2] -= w * moment(t.l_p * t.n, F);
              }
          }
      }

    for (unsigned int b = 0; b < n; ++b)
      results.push_back({global[b], {body[b].U[0], body[b].U[1]}, body[b].omega, {dX[b][0], dX[b][1]}, dtheta[b],
                         {contact[b][0], contact[b][1], contact[b][2]}});
    for (const auto &[key, xi] : state)
      kept.push_back({key.first, key.second, {xi[0], xi[1]}});
    return cluster_acting;
  }

  void SoftContact::check_particles(const std::vector<Particle<2>> &particles) const
  {
    // a pair's calibration radius lies between its two radii, so each radius alone decides
    for (const auto &P : particles)
      lubrication.check_radius(P.radius);
  }

  void SoftContact::evaluate(const std::vector<Particle<2>> &particles, std::vector<std::array<double, 3>> &force)
  {
    const unsigned int N = particles.size();
    force.assign(N, {{0., 0., 0.}});
    n_contacts = 0;
    double a_max = 0.;
    for (const auto &P : particles)
      a_max = std::max(a_max, P.radius);
    for (const auto &c : candidates(particles, lubrication.reach(a_max)))
      {
        const bool         wall = c.key.second >= wall_key;
        const unsigned int p = c.key.first, q = wall ? p : c.key.second;
        const Particle<2> &Q = particles[q];
        const auto [n, gap, l_p, l_q] = geometry(c, Tensor<1, 2>(), Tensor<1, 2>(), particles[p].radius, Q.radius);
        const Tensor<1, 2> V_wall = wall ? walls.velocity[c.key.second - wall_key] : Tensor<1, 2>();
        const auto motion       = relative_motion({n, gap, l_p, l_q}, wall, wall ? V_wall : particles[p].velocity,
                                                wall ? 0. : particles[p].angular_velocity, Q.velocity,
                                                Q.angular_velocity);
        const auto coefficients = wall ? lubrication.wall(Q.radius, gap, motion) :
                                         lubrication.pair(particles[p].radius, Q.radius, gap, motion);
        const auto R = CollisionModel::thin_gap_resistance(l_p, l_q, n, coefficients.squeeze, coefficients.shear);
        std::array<double, 6> V{};
        if (wall)
          V = {{Q.velocity[0] - V_wall[0], Q.velocity[1] - V_wall[1], Q.angular_velocity, 0., 0., 0.}};
        else
          V = {{particles[p].velocity[0], particles[p].velocity[1], particles[p].angular_velocity, Q.velocity[0],
                Q.velocity[1], Q.angular_velocity}};
        std::array<double, 6> F{};
        for (unsigned int i = 0; i < R.m(); ++i)
          for (unsigned int j = 0; j < R.n(); ++j)
            F[i] -= R(i, j) * V[j];
        if (gap < 0.) // the normal contact (no tangential memory for a given motion)
          {
            const double m_n = wall ? density_ratio * Q.volume() :
                                      1. / (1. / (density_ratio * particles[p].volume()) + 1. / (density_ratio * Q.volume()));
            const Tensor<1, 2> v = wall ? Q.velocity - V_wall : Q.velocity - particles[p].velocity;
            const double       F_n = law.normal_stiffness(m_n) * -gap - law.normal_damping(m_n) * (v * n);
            const unsigned int first = wall ? 0 : 3;
            F[first] += F_n * n[0];
            F[first + 1] += F_n * n[1];
            if (!wall)
              {
                F[0] -= F_n * n[0];
                F[1] -= F_n * n[1];
              }
          }
        if (coefficients.squeeze > 0. || coefficients.shear > 0. || gap < 0.)
          ++n_contacts;
        if (wall)
          for (unsigned int i = 0; i < 3; ++i)
            force[q][i] += F[i];
        else
          for (unsigned int i = 0; i < 3; ++i)
            {
              force[p][i] += F[i];
              force[q][i] += F[3 + i];
            }
      }
  }

  void SoftContact::save(StateWriter &out) const
  {
    std::vector<double>       keys;
    std::vector<Tensor<1, 2>> values;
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

  void SoftContact::load(StateReader &in)
  {
    const auto keys   = in.doubles("contact_spring_keys");
    const auto values = in.tensors("contact_springs", keys.size() / 2);
    springs.clear();
    for (unsigned int i = 0; i < values.size(); ++i)
      springs[{static_cast<unsigned int>(keys[2 * i]), static_cast<unsigned int>(keys[2 * i + 1])}] = values[i];
    const auto carried = in.doubles("contact_force");
    contact_force.assign(carried.size() / 3, {{0., 0., 0.}});
    for (unsigned int p = 0; p < contact_force.size(); ++p)
      contact_force[p] = {{carried[3 * p], carried[3 * p + 1], carried[3 * p + 2]}};
  }
} // namespace dlmfd
