// collision model = soft contact: the contact law against its formulas (in
// 2D and 3D), dry collisions of the sub-stepped particle equations against
// the set restitution coefficient and contact duration and against the
// rigid-body impulse theory of an oblique impact with friction, momentum and
// angular momentum to round-off, and the lubrication correction continuous
// at the activation gap and bounded at the roughness gap.
#include <dlmfd/core/input_error.h>
#include <dlmfd/coupling/local_direct_solver.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/contact_law.h>
#include <dlmfd/particles/lubrication_correction.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <gtest/gtest.h>

#include "test_particle.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace dlmfd;

TEST(ContactLaw, SpringAndDashpotFollowFromRestitutionAndDuration)
{
  const double e = 0.8, T_c = 0.02, m = 3.;
  const ContactLaw<2> law(e, T_c, 0.3);
  EXPECT_NEAR(law.normal_stiffness(m), m * (M_PI * M_PI + std::log(e) * std::log(e)) / (T_c * T_c), 1e-9);
  EXPECT_NEAR(law.normal_damping(m), -2. * m * std::log(e) / T_c, 1e-12);
  // a linear oscillator with these: damped half period T_c and e = exp(-eta T_c / 2m)
  const double k = law.normal_stiffness(m), eta = law.normal_damping(m);
  EXPECT_NEAR(M_PI / std::sqrt(k / m - eta * eta / (4 * m * m)), T_c, 1e-12);
  EXPECT_NEAR(std::exp(-eta * T_c / (2 * m)), e, 1e-12);

  // the force on q: normal spring-dashpot, tangential spring-dashpot, Coulomb's limit
  const Tensor<1, 2> n({0., 1.}), v({0.01, -0.5}), spring({-1e-4, 0.});
  const double       m_t = 1.;
  const auto         f   = law.force(1e-3, n, v, m, m_t, spring);
  EXPECT_NEAR(f.normal[1], k * 1e-3 + eta * 0.5, 1e-9);
  EXPECT_NEAR(f.normal[0], 0., 1e-15);
  const double F_t = -law.normal_stiffness(m_t) * -1e-4 - law.normal_damping(m_t) * 0.01;
  EXPECT_FALSE(f.sliding);
  EXPECT_NEAR(f.tangential[0], F_t, 1e-9);
  // a larger slip slides: |F_t| = mu |F_n| along the trial force
  const auto g = law.force(1e-3, n, Tensor<1, 2>({-3., -0.5}), m, m_t, Tensor<1, 2>());
  EXPECT_TRUE(g.sliding);
  EXPECT_NEAR(g.tangential[0], 0.3 * g.normal[1], 1e-9 * g.normal[1]);
  // then the spring carries the Coulomb force with the dashpot: -k_t xi - eta_t v_t = F_t
  const auto xi = law.advance_spring(Tensor<1, 2>(), g, n, Tensor<1, 2>({-3., -0.5}), m_t, 1e-4);
  EXPECT_NEAR(-law.normal_stiffness(m_t) * xi[0] - law.normal_damping(m_t) * -3., g.tangential[0], 1e-9);
  // the spring turns with the contact, its length kept
  const auto turned = ContactLaw<2>::turn_into_tangent_plane(Tensor<1, 2>({1., 1.}), n);
  EXPECT_NEAR(turned[0], std::sqrt(2.), 1e-14);
  EXPECT_NEAR(turned[1], 0., 1e-14);

  // the same law in 3D: the tangent plane is a plane
  const ContactLaw<3> law3(e, T_c, 0.3);
  const auto          f3 = law3.force(1e-3, Tensor<1, 3>({0., 0., 1.}), Tensor<1, 3>({1e-3, 2e-3, -0.5}), m, m_t,
                             Tensor<1, 3>());
  EXPECT_NEAR(f3.normal[2], k * 1e-3 + eta * 0.5, 1e-9);
  EXPECT_NEAR(f3.tangential[1] / f3.tangential[0], 2., 1e-12);
  EXPECT_NEAR(f3.tangential[2], 0., 1e-15);
}

namespace
{
  using dlmfd_unit::dry_box;
  using dlmfd_unit::dry_density_ratio;
  using dlmfd_unit::particle;

  /// Runs the collision step and the move until no contact is left (and at
  /// least @p min_steps steps); returns the steps in contact.
  unsigned int collide(CollisionModel<2> &model, std::vector<Particle<2>> &particles, const double dt,
                       const unsigned int max_steps = 2000)
  {
    unsigned int in_contact = 0, steps = 0;
    bool         touched    = false;
    for (; steps < max_steps; ++steps)
      {
        std::vector<Tensor<1, 2>> U;
        std::vector<double>       w;
        for (const auto &P : particles)
          {
            U.push_back(P.velocity);
            w.push_back(P.angular_velocity);
          }
        const auto &carried = *model.fluid_step_force();
        for (unsigned int p = 0; p < carried.size(); ++p)
          {
            const double M = dry_density_ratio * particles[p].volume(), I = dry_density_ratio * particles[p].moment_of_inertia();
            particles[p].velocity += dt / M * Tensor<1, 2>({carried[p][0], carried[p][1]});
            particles[p].angular_velocity += dt / I * carried[p][2];
          }
        model.step(particles, U, w, dt);
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            particles[p].center += (*model.displacement())[p];
            particles[p].orientation += (*model.rotation())[p];
          }
        const bool contact = model.last_contacts() > 0;
        in_contact += contact;
        touched = touched || contact;
        if (touched && !contact)
          break;
      }
    EXPECT_LT(steps, max_steps);
    return in_contact;
  }
} // namespace

TEST(SoftContact, DryBinaryCollisionGivesTheRestitutionCoefficientAndDuration)
{
  for (const double e : {0.97, 0.5, 0.1})
    {
      const Parameters p = dry_box(e, 0.);
      CollisionModel<2> model(p, 1. / 8);
      // unequal disks, head on along a tilted line of centres
      const Tensor<1, 2>    n({0.6, 0.8});
      std::vector<Particle<2>> particles = {particle(3., 3., 0.5, 0., 0.), particle(0., 0., 0.3, 0., 0.)};
      particles[1].center   = particles[0].center + (0.8 + 0.004) * n;
      particles[0].velocity = 0.7 * n;
      particles[1].velocity = -0.5 * n;
      const double m0 = particles[0].volume(), m1 = particles[1].volume();
      const Tensor<1, 2> momentum = m0 * particles[0].velocity + m1 * particles[1].velocity;
      const double       approach = (particles[0].velocity - particles[1].velocity) * n;
      const unsigned int steps    = collide(model, particles, p.time.time_step);
      const double       separation = (particles[1].velocity - particles[0].velocity) * n;
      std::cout << "e_dry " << e << ": measured " << separation / approach << " in " << steps << " steps"
                << std::endl;
      EXPECT_NEAR(separation / approach, e, 0.01 * e) << "e_dry " << e;
      // the contact lasts T_c = 10 time steps (to a step: the contact starts and ends inside one)
      EXPECT_NEAR(steps, p.particles.collisions.contact_duration, 1.) << "e_dry " << e;
      const Tensor<1, 2> after = m0 * particles[0].velocity + m1 * particles[1].velocity;
      EXPECT_NEAR((after - momentum).norm(), 0., 1e-13 * momentum.norm());
      EXPECT_NEAR(particles[0].angular_velocity, 0., 1e-13); // head on: no spin
    }
}

TEST(SoftContact, ObliqueImpactOnAWallFollowsTheImpulseTheory)
{
  // a disk hits the bottom wall at the speed v_n with the tangential speed v_t of its contact point;
  // rigid-body impact theory with Coulomb friction (e.g. Maw, Barber & Fawcett 1976; Joseph & Hunt
  // 2004), for the impact parameter psi = v_t / v_n, K^2 = I/(m a^2) = 1/2 for a disk:
  // - gross sliding (psi > psi_c = mu (1 + e)(1 + 1/K^2)): the tangential impulse is mu (1 + e) m v_n,
  //   the contact point leaves at psi_out = psi - mu (1 + e)(1 + 1/K^2);
  // - sticking (psi << psi_c): the tangential spring reverses the slip, psi_out = -e psi.
  const double e = 0.9, mu_c = 0.2, v_n = 0.5, a = 0.5;
  const double psi_c = mu_c * (1 + e) * 3.;
  for (const double psi : {0.1 * psi_c, 2. * psi_c, 4. * psi_c})
    {
      const Parameters      p = dry_box(e, mu_c);
      CollisionModel<2>     model(p, 1. / 8);
      std::vector<Particle<2>> particles = {particle(4., a + 0.002, a, psi * v_n, -v_n)};
      collide(model, particles, p.time.time_step);
      const auto  &P       = particles[0];
      const double out_n   = P.velocity[1];
      const double out_psi = (P.velocity[0] + P.angular_velocity * a) / v_n; // the contact point's slip (omega x (-a e_y))
      std::cout << "psi " << psi / psi_c << " psi_c: e_n " << out_n / v_n << ", psi_out " << out_psi << std::endl;
      EXPECT_NEAR(out_n, e * v_n, 0.01 * e * v_n) << "psi " << psi;
      if (psi > psi_c)
        {
          // the tangential impulse is mu times the normal one (that of the measured restitution),
          // to the dashpot's pull at the end of the contact, where the friction takes mu |F_n|
          const double J_n = v_n + out_n;
          EXPECT_NEAR(psi * v_n - P.velocity[0], mu_c * J_n, 5e-3 * mu_c * J_n) << "psi " << psi;
          EXPECT_NEAR(out_psi, psi - mu_c * J_n / v_n * 3., 5e-3 * psi_c) << "psi " << psi;
        }
      else
        EXPECT_NEAR(out_psi, -e * psi, 0.05 * psi) << "psi " << psi;
      // the angular momentum about the contact point is conserved by a wall force through it
      const double I = 0.5 * P.volume() * a * a;
      EXPECT_NEAR(I * P.angular_velocity - P.volume() * a * P.velocity[0], -P.volume() * a * psi * v_n,
                  1e-12 * P.volume() * a * psi * v_n)
        << "psi " << psi;
    }
}

TEST(SoftContact, FrictionalPairCollisionConservesMomentumAndAngularMomentum)
{
  const Parameters      p = dry_box(0.7, 0.3);
  CollisionModel<2>     model(p, 1. / 8);
  std::vector<Particle<2>> particles = {particle(3., 3., 0.4, 0.3, 0.1, 2.), particle(3.79, 3.3, 0.45, -0.4, -0.2, -1.)};
  auto totals = [&]() {
    Tensor<1, 2> P;
    double       L = 0.;
    for (const auto &b : particles)
      {
        P += b.volume() * b.velocity;
        L += 0.5 * b.volume() * b.radius * b.radius * b.angular_velocity +
             b.volume() * (b.center[0] * b.velocity[1] - b.center[1] * b.velocity[0]);
      }
    return std::make_pair(P, L);
  };
  // the angular momentum about the origin needs the positions of the same instant: compare
  // at step ends, where the sub-steps give both
  const auto [P0, L0] = totals();
  collide(model, particles, p.time.time_step);
  const auto [P1, L1] = totals();
  EXPECT_NEAR((P1 - P0).norm(), 0., 1e-13);
  EXPECT_NEAR(L1, L0, 1e-12);
  EXPECT_GT(std::abs(particles[0].angular_velocity - 2.), 0.1); // friction acted
}

TEST(SoftContact, RestingDiskCarriesItsWeightOutOfTheFluidStep)
{
  // A disk dropped, sliding, onto the bottom wall under a steady
  // acceleration g (the fluid step's gravity): once it rests on the wall, the contact force the next fluid
  // step carries balances the weight, so that step's U* stays U^n (no weight
  // is put into the fluid) and the sub-steps keep it at rest.
  const Parameters      p = dry_box(0.5, 0.2);
  CollisionModel<2>     model(p, 1. / 8);
  const double          g = 0.5;
  std::vector<Particle<2>> particles = {particle(3., 0.5 + 0.01, 0.5, 0.02, -0.2)};
  const double          dt = p.time.time_step, M = dry_density_ratio * particles[0].volume();
  double                fluid_step_change = 0.;
  for (unsigned int step = 0; step < 3000; ++step)
    {
      const std::vector<Tensor<1, 2>> U = {particles[0].velocity};
      const std::vector<double>       w = {particles[0].angular_velocity};
      const auto                     &carried = *model.fluid_step_force();
      Tensor<1, 2>                    F({0., -M * g});
      if (!carried.empty())
        F += Tensor<1, 2>({carried[0][0], carried[0][1]});
      particles[0].velocity += dt / M * F; // the fluid step: U* = U^n + dt (weight + carried)/M
      if (!carried.empty())
        particles[0].angular_velocity += dt / (dry_density_ratio * particles[0].moment_of_inertia()) * carried[0][2];
      fluid_step_change = (particles[0].velocity - U[0]).norm();
      model.step(particles, U, w, dt);
      particles[0].center += (*model.displacement())[0];
    }
  const auto &carried = *model.fluid_step_force();
  EXPECT_NEAR(carried[0][1] / (M * g), 1., 1e-8); // the weight
  EXPECT_LT(fluid_step_change, 1e-10 * g * dt);
  EXPECT_LT(std::abs(particles[0].velocity[1]), 1e-10);
  // friction turned the slide into rolling: U = U_0 / (1 + I/(M a^2)) = 2/3 U_0, omega a = -U, no tangential force
  EXPECT_NEAR(carried[0][0], 0., 1e-10);
  EXPECT_NEAR(particles[0].velocity[0], 2. / 3. * 0.02, 1e-8);
  EXPECT_NEAR(particles[0].angular_velocity * 0.5, -particles[0].velocity[0], 1e-8);
  EXPECT_NEAR(model.last_force()[0][1] / (M * g), 1., 1e-8); // the short-range force reported: the whole of it
  EXPECT_LT(particles[0].center[1] - 0.5, 0.);                 // resting on its overlap
}

TEST(LocalDirectSolver, RefactorisationKeepsThePatternWithItsZeros)
{
  // the sub-steps' systems: one sparsity pattern, values that change (an entry
  // 0 at the first factorisation, a contact that starts later, included)
  DynamicSparsityPattern dsp(4, 4);
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (i == j || i + 1 == j || j + 1 == i)
        dsp.add(i, j);
  SparsityPattern pattern;
  pattern.copy_from(dsp);
  SparseMatrix<double> A(pattern);
  for (unsigned int i = 0; i < 4; ++i)
    A.set(i, i, 2. + i);
  A.set(0, 1, 0.5);
  A.set(1, 0, 0.5); // (1, 2) and (2, 1) stored, 0
  LocalDirectSolver solver;
  solver.factorise(A, true);
  const double b[4] = {1., 2., 3., 4.};
  double       x[4];
  solver.solve(b, x);
  EXPECT_NEAR(x[3], 4. / 5., 1e-15);
  A.set(1, 2, -1.);
  A.set(2, 1, -1.);
  A.set(3, 3, 7.);
  solver.refactorise(A);
  solver.solve(b, x);
  Vector<double> r(4), xv(x, x + 4);
  A.vmult(r, xv);
  for (unsigned int i = 0; i < 4; ++i)
    EXPECT_NEAR(r(i), b[i], 1e-14);
  SparsityPattern      smaller;
  DynamicSparsityPattern d2(4, 4);
  for (unsigned int i = 0; i < 4; ++i)
    d2.add(i, i);
  smaller.copy_from(d2);
  SparseMatrix<double> diagonal(smaller);
  EXPECT_THROW(solver.refactorise(diagonal), std::runtime_error); // another pattern
}

TEST(SoftContact, OverlapBeyondTheContactLimitNamesThePairAndTheRemedy)
{
  const Parameters      p = dry_box(0.9, 0.1);
  CollisionModel<2>     model(p, 1. / 8);
  std::vector<Particle<2>> particles = {particle(2., 2., 0.5, 0., 0.), particle(2.96, 2., 0.5, 0., 0.)};
  EXPECT_NO_THROW(model.check_overlap(particles, 1., true)); // 0.08 a < 0.1 a
  particles[1].center[0] = 2.94;                              // 0.12 a
  try
    {
      model.check_overlap(particles, 1., true);
      FAIL() << "no error";
    }
  catch (const RunError &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("particles 0 and 1 overlap by 0.12 radii"), std::string::npos) << m;
      EXPECT_NE(m.find("contact duration"), std::string::npos) << m;
    }
}

namespace
{
  /// A resolved resistance that follows a/h-independent curves: C(g) = 10 h/(g + h) (normal) and 2 (flat)
  /// at Pi = 0.01, and (if @p two_columns) twice that at Pi = 1.
  std::string synthetic_table(const bool two_columns = false)
  {
    std::string csv = "geometry,a_over_h,pi,gap_over_h,resistance\n";
    for (const std::string g : {"pair_normal", "wall_normal", "wall_tangential"})
      for (const int m : {4, 16})
        for (const double pi : two_columns ? std::vector<double>{0.01, 1.} : std::vector<double>{0.01})
          for (int i = 0; i <= 60; ++i)
            {
              const double s = 0.05 + 0.1 * i;
              csv += g + "," + std::to_string(m) + "," + std::to_string(pi) + "," + std::to_string(s) + "," +
                     std::to_string((pi > 0.1 ? 2. : 1.) * (g == "wall_tangential" ? 2. : 10. / (s + 1.))) + "\n";
            }
    return csv;
  }
} // namespace

TEST(LubricationCorrection, ContinuousAtActivationBoundedAtRoughness)
{
  CollisionParameters c;
  c.lubrication_activation = 0.25; // radii: 2 cells
  c.roughness_gap          = 5e-3;
  const double             h = 1. / 16, mu = 0.1, a = 0.5;
  const ResolvedResistance table(synthetic_table());
  const LubricationCorrection lubrication(c, h, mu, 0.01, table);
  const LubricationCorrection::Motion still;
  const double g_a = 2. * h;
  const double kappa = LubricationCorrection::pair_next_order;
  EXPECT_EQ(lubrication.pair(a, a, g_a, still).squeeze, 0.);
  EXPECT_EQ(lubrication.wall(a, g_a * 1.01, still).shear, 0.);
  // just below g_a: small (continuous)
  const auto just = lubrication.pair(a, a, g_a * (1 - 1e-8), still);
  EXPECT_LT(just.squeeze, 1e-5);
  // below: [S(g) - S(g_a)] - [C(g) - C(g_a)], S the thin-gap form at R = a/2 with its next order
  const double g = 0.3 * h;
  const double S = LubricationCorrection::squeeze_form(a / 2, g, kappa) -
                   LubricationCorrection::squeeze_form(a / 2, g_a, kappa);
  // the table is linear between its gaps 0.05 + 0.1 i (to 6 digits)
  auto         tabulated = [](const double s) { return std::stod(std::to_string(10. / (s + 1.))); };
  const double C = 0.5 * (tabulated(0.25) + tabulated(0.35)) - 0.5 * (tabulated(1.95) + tabulated(2.05));
  EXPECT_NEAR(lubrication.pair(a, a, g, still).squeeze, mu * (S - C), 1e-9 * mu * S);
  EXPECT_NEAR(lubrication.pair(a, a, g, still).shear,
              mu * (LubricationCorrection::shear_form(a / 2, g) - LubricationCorrection::shear_form(a / 2, g_a)),
              1e-9);
  // bounded: below epsilon_r a the value at epsilon_r a; in contact (g <= 0) none, the
  // contact law acts alone
  const auto frozen = lubrication.pair(a, a, 5e-3 * a, still);
  EXPECT_EQ(lubrication.pair(a, a, 1e-6, still).squeeze, frozen.squeeze);
  EXPECT_GT(frozen.squeeze, lubrication.pair(a, a, 0.01, still).squeeze);
  EXPECT_EQ(lubrication.pair(a, a, 0., still).squeeze, 0.);
  EXPECT_EQ(lubrication.pair(a, a, -0.01, still).squeeze, 0.);
  EXPECT_EQ(lubrication.wall(a, -0.01, still).squeeze, 0.);
  EXPECT_GT(lubrication.wall(a, 1e-6, still).squeeze, 0.);
  // the thin-gap forms of the reference, and the next-order terms: two equal cylinders 3 pi
  // (a/g)^{3/2} + 16.1 (a/g)^{1/2} per unit mu U at +-U (closing speed 2U), the wall 21/20 g/a
  EXPECT_NEAR(LubricationCorrection::squeeze_form(a, 1e-3), 3 * std::sqrt(2.) * M_PI * std::pow(a / 1e-3, 1.5), 1e-6);
  EXPECT_NEAR(2. * LubricationCorrection::squeeze_form(a / 2, 0.01, kappa),
              3 * M_PI * std::pow(a / 0.01, 1.5) + 16.1 * std::pow(a / 0.01, 0.5), 1e-9);
  // at the start: a radius outside the table (1.6 cells) stops, one inside does not
  EXPECT_THROW(lubrication.check_radius(0.1), InputError);
  EXPECT_NO_THROW(lubrication.check_radius(a));
  // a radius or a gap outside the table names the remedy
  for (const auto &[radius, activation] : {std::make_pair(0.1, 0.25), std::make_pair(0.5, 1.)})
    {
      c.lubrication_activation = activation;
      const LubricationCorrection outside(c, h, mu, 0.01, table);
      try
        {
          outside.pair(radius, radius, 0.01, still); // 1.6 cells; a gap of 8 cells
          FAIL() << "no error";
        }
      catch (const InputError &e)
        {
          EXPECT_NE(std::string(e.what()).find("bench/lubrication_calibration"), std::string::npos) << e.what();
        }
    }
}

TEST(LubricationCorrection, ShearActsFromItsOwnActivationGap)
{
  // activation 1.5 radii (the squeeze), shear 0.75: between them only the squeeze acts
  CollisionParameters c;
  c.lubrication_activation = 1.5;
  c.shear_activation       = 0.75;
  const double             h = 1. / 8, mu = 0.1, a = 0.5;
  const ResolvedResistance table(synthetic_table());
  const LubricationCorrection lubrication(c, h, mu, 0.01, table);
  const LubricationCorrection::Motion still;
  const auto between = lubrication.wall(a, 0.76 * a, still);
  EXPECT_GT(between.squeeze, 0.);
  EXPECT_EQ(between.shear, 0.);
  EXPECT_LT(lubrication.wall(a, 0.75 * a * (1. - 1e-8), still).shear, 1e-6); // continuous there
  // below it: [S(g) - S(g_s)] - [C(g) - C(g_s)] with the flat synthetic C (no resolved change)
  EXPECT_NEAR(lubrication.wall(a, 0.2 * a, still).shear,
              mu * (LubricationCorrection::shear_form(a, 0.2 * a) - LubricationCorrection::shear_form(a, 0.75 * a)),
              1e-12);
  // the shear never starts above the squeeze's activation gap
  c.shear_activation = 5.;
  const double beyond = LubricationCorrection(c, h, mu, 0.01, table).wall(a, 1.2 * a, still).shear;
  c.shear_activation  = 1.5;
  EXPECT_GT(beyond, 0.);
  EXPECT_EQ(beyond, LubricationCorrection(c, h, mu, 0.01, table).wall(a, 1.2 * a, still).shear);
  c.lubrication_activation = 0.5;
  EXPECT_EQ(LubricationCorrection(c, h, mu, 0.01, table).wall(a, 0.6 * a, still).shear, 0.);
}

TEST(LubricationCorrection, ResolvedPartIsLookedUpAtTheRunsPi)
{
  // Pi = nu V dt^2/h^3: h = 1/16, nu = 0.1, dt = 0.01 give Pi = 0.04096 V
  CollisionParameters c;
  c.lubrication_activation = 0.25;
  c.roughness_gap          = 5e-3;
  const double             h = 1. / 16, mu = 0.1, dt = 0.01, a = 0.5;
  const ResolvedResistance table(synthetic_table(true));
  // between the columns linear in log Pi: at Pi = 0.1, half-way; beyond them the nearest
  const double C_low = 10. / 1.25, C_high = 20. / 1.25; // at a quarter of a cell, by the table's linear rows
  EXPECT_NEAR(table("pair_normal", 8, 0.1, 0.25), 0.5 * (C_low + C_high), 1e-5);
  EXPECT_NEAR(table("pair_normal", 8, 1e-5, 0.25), C_low, 1e-5);
  EXPECT_NEAR(table("pair_normal", 8, 100., 0.25), C_high, 1e-5);
  EXPECT_NEAR(table("wall_tangential", 16, 0.1, 1.), 3., 1e-5);   // half-way from 2 to 4
  EXPECT_NEAR(table("wall_tangential", 16, std::sqrt(0.1), 1.), 3.5, 1e-5); // three quarters
  // the correction takes Pi from each speed: closing for the squeeze, sliding for the shear
  const LubricationCorrection lubrication(c, h, mu, dt, table);
  EXPECT_NEAR(lubrication.pi(0.1 / 0.04096), 0.1, 1e-12);
  const double g = 0.3 * h, g_a = 2. * h;
  const double S = LubricationCorrection::squeeze_form(a / 2, g, LubricationCorrection::pair_next_order) -
                   LubricationCorrection::squeeze_form(a / 2, g_a, LubricationCorrection::pair_next_order);
  auto C = [&](const double pi) {
    return table("pair_normal", 8, pi, g / h) - table("pair_normal", 8, pi, g_a / h);
  };
  for (const double V : {0., 0.01 / 0.04096, 0.1 / 0.04096, 30.})
    {
      const auto at = lubrication.pair(a, a, g, {V, 0.});
      EXPECT_NEAR(at.squeeze, mu * (S - C(lubrication.pi(V))), 1e-9 * mu * S) << V;
      // the shear of a flat resistance has no resolved change below g_a at any Pi
      EXPECT_NEAR(at.shear,
                  mu * (LubricationCorrection::shear_form(a / 2, g) - LubricationCorrection::shear_form(a / 2, g_a)),
                  1e-9);
    }
  // an opening pair uses |V|
  EXPECT_EQ(lubrication.pair(a, a, g, {-0.2, 0.}).squeeze, lubrication.pair(a, a, g, {0.2, 0.}).squeeze);
  // the resolved part grows with Pi here, so the correction falls
  EXPECT_GT(lubrication.pair(a, a, g, {0., 0.}).squeeze, lubrication.pair(a, a, g, {30., 0.}).squeeze);
  // a row without its Pi is an error that names the form
  EXPECT_THROW(ResolvedResistance("geometry,a_over_h,gap_over_h,resistance\npair_normal,4,0.05,1.0\n"),
               std::exception);
}

TEST(LubricationCorrection, CarriedBeyondTheTableByTheThinGapScaling)
{
  // The shipped calibration's a/h = 8 alone, carried a factor 2 down and up (to a/h = 4
  // and 16), against the shipped columns of those radii: the squeeze correction of a pair
  // and of a wall at 0.25 to 2 cells and Pi = 0.01 to 1 (by the closing speed), its error
  // in units of the thin-gap change from the activation gap (2a) down, which the total
  // force is made of near contact (the measured figures: doc/verification.md 11, "Radii
  // beyond the table").
  std::ifstream     file(DLMFD_RESOLVED_LUBRICATION_TABLE);
  std::stringstream whole;
  whole << file.rdbuf();
  std::istringstream in(whole.str());
  std::string        line, only_8;
  std::getline(in, line);
  only_8 = line + "\n";
  while (std::getline(in, line))
    if (const auto comma = line.find(','); line.compare(comma, 3, ",8,") == 0)
      only_8 += line + "\n";
  const ResolvedResistance shipped(whole.str()), radius_8(only_8);
  ASSERT_EQ(radius_8.radii("pair_normal"), std::make_pair(8., 8.));
  CollisionParameters c; // activation 2 radii, shear from 1
  const double        a = 0.5, mu = 0.1;
  double              largest = 0., sum = 0.;
  int                 n       = 0;
  for (const double cells : {4., 16.})
    {
      const double h = a / cells, dt = 0.5 * h * h / mu; // nu dt/h^2 = 0.5
      const LubricationCorrection full(c, h, mu, dt, shipped), carried(c, h, mu, dt, radius_8);
      for (const double pi : {0.01, 0.1, 1.})
        for (const double g_cells : {0.25, 0.5, 1., 2.})
          for (const bool wall : {false, true})
            {
              const double g = g_cells * h;
              const LubricationCorrection::Motion m{pi / (0.5 * dt / h), 0.};
              EXPECT_NEAR(full.pi(m.closing), pi, 1e-12);
              const double R = wall ? a : a / 2, kappa = wall ? LubricationCorrection::wall_next_order :
                                                                LubricationCorrection::pair_next_order;
              const double S = mu * (LubricationCorrection::squeeze_form(R, g, kappa) -
                                     LubricationCorrection::squeeze_form(R, 2 * a, kappa));
              const double error = (wall ? carried.wall(a, g, m).squeeze - full.wall(a, g, m).squeeze :
                                           carried.pair(a, a, g, m).squeeze - full.pair(a, a, g, m).squeeze) / S;
              EXPECT_LT(std::abs(error), 0.2) << cells << " cells, Pi " << pi << ", gap " << g_cells << " cells";
              largest = std::max(largest, std::abs(error));
              sum += std::abs(error);
              ++n;
            }
    }
  EXPECT_LT(sum / n, 0.06) << "largest " << largest;
  // carried up, the correction starts at the tabulated radius's activation gap in cells
  // (16 cells = a here), continuous there
  const LubricationCorrection up(c, a / 16, mu, 0.01, radius_8);
  EXPECT_EQ(up.pair(a, a, a, {0.1, 0.}).squeeze, 0.);
  EXPECT_LT(up.pair(a, a, a * (1. - 1e-9), {0.1, 0.}).squeeze, 1e-6);
  EXPECT_GT(up.pair(a, a, 0.9 * a, {0.1, 0.}).squeeze, 0.);
  // the range: a factor 2 above the table's radii and down to 3 cells (or a factor 2)
  EXPECT_NO_THROW(up.check_radius(a));                // 16 cells
  EXPECT_THROW(up.check_radius(1.1 * a), InputError); // 17.6
  EXPECT_NO_THROW(up.check_radius(a / 4));            // 4 cells
  EXPECT_THROW(up.check_radius(a / 4.4), InputError); // 3.6
  for (const auto &[cells, inside] : {std::make_pair(3., true), std::make_pair(2.9, false),
                                      std::make_pair(32., true), std::make_pair(33., false)})
    {
      const LubricationCorrection at(c, a / cells, mu, 0.01, shipped);
      if (inside)
        EXPECT_NO_THROW(at.check_radius(a)) << cells;
      else
        EXPECT_THROW(at.check_radius(a), InputError) << cells;
    }
}
