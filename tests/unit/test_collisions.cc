// The short-range forces of Section 3.3 against the thin-gap formulas of
// ../shared/reference/lubrication_2d.md, their conservation properties, the
// linearised repulsive forces against finite differences, the implicit
// sub-step (72), the neighbour list against all pairs, and the random
// suspension generator.
#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/random_configuration.h>

#include <gtest/gtest.h>

#include "test_particle.h"

#include <cmath>
#include <random>

using namespace dlmfd;

namespace
{
  std::vector<double> times(const FullMatrix<double> &R, const std::vector<double> &V)
  {
    std::vector<double> F(R.m(), 0.);
    for (unsigned int i = 0; i < R.m(); ++i)
      for (unsigned int j = 0; j < R.n(); ++j)
        F[i] -= R(i, j) * V[j]; // F = -R V
    return F;
  }
  Tensor<1, 2> unit(const double angle) { return Tensor<1, 2>({std::cos(angle), std::sin(angle)}); }
} // namespace

TEST(Lubrication, SqueezeOfTwoEqualCylinders)
{
  // F_n = (3 pi / 2) mu V (a/h)^{3/2}, minus its value at the cut-off
  const double a = 0.5, mu = 0.01, r_0 = 0.0625, V = 0.3;
  for (const double gap : {1e-4, 1e-3, 0.01, 0.05})
    {
      const auto   R = PaperCollisionForces::pair_resistance(a, a, unit(0.), gap, r_0, mu);
      const auto   F = times(R, {V, 0., 0., 0., 0., 0.}); // p moves towards q along n = e_x
      const double expected = 1.5 * M_PI * mu * V * (std::pow(a / gap, 1.5) - std::pow(a / r_0, 1.5));
      EXPECT_NEAR(F[3], expected, 1e-12 * expected) << "gap " << gap; // q is pushed on along +n
      EXPECT_NEAR(F[0], -expected, 1e-12 * expected);
      EXPECT_NEAR(F[4], 0., 1e-12 * expected); // no tangential force from a normal approach
      EXPECT_NEAR(F[2], 0., 1e-12 * expected);
    }
}

TEST(Lubrication, CylinderNextToAWall)
{
  // squeeze 3 sqrt(2) pi mu V (a/h)^{3/2}; translation along the wall
  // -2 sqrt(2) pi mu U (a/h)^{1/2} and no torque; rotation -2 sqrt(2) pi mu
  // a^2 Omega (a/h)^{1/2} and no force (all minus their cut-off values)
  const double a = 0.25, mu = 0.02, r_0 = 0.05, gap = 2e-3;
  const Tensor<1, 2> n({0., 1.}); // a bottom wall
  const auto         R = PaperCollisionForces::wall_resistance(a, n, gap, r_0, mu);
  auto               cut = [&](const double e) { return std::pow(a / gap, e) - std::pow(a / r_0, e); };
  const auto         Fn  = times(R, {0., -0.1, 0.});
  EXPECT_NEAR(Fn[1], 3 * std::sqrt(2.) * M_PI * mu * 0.1 * cut(1.5), 1e-12 * std::abs(Fn[1]));
  const auto Ft = times(R, {0.2, 0., 0.});
  EXPECT_NEAR(Ft[0], -2 * std::sqrt(2.) * M_PI * mu * 0.2 * cut(0.5), 1e-12 * std::abs(Ft[0]));
  EXPECT_NEAR(Ft[2], 0., 1e-14);
  const auto Fr = times(R, {0., 0., 0.7});
  EXPECT_NEAR(Fr[2], -2 * std::sqrt(2.) * M_PI * mu * a * a * 0.7 * cut(0.5), 1e-12 * std::abs(Fr[2]));
  EXPECT_NEAR(Fr[0], 0., 1e-14);
  // a wall to the right, n = -e_x: the same squeeze along x
  const auto Rr = PaperCollisionForces::wall_resistance(a, Tensor<1, 2>({-1., 0.}), gap, r_0, mu);
  EXPECT_NEAR(times(Rr, {0.1, 0., 0.})[0], -3 * std::sqrt(2.) * M_PI * mu * 0.1 * cut(1.5), 1e-10);
}

TEST(Lubrication, ResistanceIsSymmetricPositiveAndConservesMomentum)
{
  std::mt19937 random(7);
  auto         u = [&]() { return std::uniform_real_distribution<double>(-1., 1.)(random); };
  for (unsigned int trial = 0; trial < 20; ++trial)
    {
      const double a_p = 0.2 + 0.3 * (u() + 1), a_q = 0.2 + 0.3 * (u() + 1), gap = 1e-3 * (2 + u());
      const auto   n = unit(M_PI * u());
      const auto   R = PaperCollisionForces::pair_resistance(a_p, a_q, n, gap, 0.05, 0.1);
      double       scale = 0;
      for (unsigned int i = 0; i < 6; ++i)
        scale = std::max(scale, std::abs(R(i, i)));
      for (unsigned int i = 0; i < 6; ++i)
        for (unsigned int j = 0; j < 6; ++j)
          EXPECT_NEAR(R(i, j), R(j, i), 1e-12 * scale) << i << ", " << j;
      std::vector<double> V(6);
      for (auto &v : V)
        v = u();
      const auto F = times(R, V);
      // dissipation -F.V >= 0
      double power = 0;
      for (unsigned int i = 0; i < 6; ++i)
        power += F[i] * V[i];
      EXPECT_LE(power, 1e-12 * scale);
      // the pair forces sum to zero, and the torques balance their moment about p's centre
      EXPECT_NEAR(F[0] + F[3], 0., 1e-12 * scale);
      EXPECT_NEAR(F[1] + F[4], 0., 1e-12 * scale);
      const Tensor<1, 2> d = (a_p + a_q + gap) * n; // X_q - X_p
      EXPECT_NEAR(F[2] + F[5] + d[0] * F[4] - d[1] * F[3], 0., 1e-10 * scale);
      // a common translation gives no force
      const auto F0 = times(R, {0.3, -0.2, 0., 0.3, -0.2, 0.});
      for (const double f : F0)
        EXPECT_NEAR(f, 0., 1e-12 * scale);
    }
}

TEST(Lubrication, VanishesAtTheCutOff)
{
  const double r_0 = 0.0625;
  const auto   at   = PaperCollisionForces::pair_resistance(0.5, 0.5, unit(0.3), r_0, r_0, 0.1);
  const auto   near = PaperCollisionForces::pair_resistance(0.5, 0.5, unit(0.3), r_0 * (1 - 1e-9), r_0, 0.1);
  const auto   wall = PaperCollisionForces::wall_resistance(0.5, unit(M_PI / 2), r_0 * (1 + 1e-9), r_0, 0.1);
  for (unsigned int i = 0; i < 6; ++i)
    for (unsigned int j = 0; j < 6; ++j)
      {
        EXPECT_EQ(at(i, j), 0.);
        EXPECT_NEAR(near(i, j), 0., 1e-8 * 1.5 * M_PI * 0.1 * std::pow(0.5 / r_0, 1.5));
      }
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      EXPECT_EQ(wall(i, j), 0.);
}

TEST(Lubrication, RepulsiveForcesAndTheirDerivatives)
{
  // F^sP = F_0 tau e^{-tau e}/(1 - e^{-tau e}) and Glowinski's (rho - gap)^2/eps, against central differences
  const double a = 0.5, F0 = 0.02, range = 1e-3;
  for (const double gap : {1e-7, 1e-5, 2e-4, 1e-3})
    {
      const auto [F, dF] = PaperCollisionForces::repulsive_force(gap, a, F0, range);
      const double tau = 1 / range, e = gap / a;
      EXPECT_NEAR(F, F0 * tau * std::exp(-tau * e) / (1 - std::exp(-tau * e)), 1e-8 * F);
      const double d  = 1e-4 * gap;
      const double fd = (PaperCollisionForces::repulsive_force(gap + d, a, F0, range).first -
                         PaperCollisionForces::repulsive_force(gap - d, a, F0, range).first) /
                        (2 * d);
      EXPECT_NEAR(dF, fd, 1e-6 * std::abs(dF)) << "gap " << gap;
      EXPECT_LT(dF, 0.);
    }
  EXPECT_EQ(PaperCollisionForces::repulsive_force(0.1, a, F0, range).first, 0.); // beyond 40 ranges
  const double rho = 0.05, eps = 1e-4;
  const auto [G, dG] = PaperCollisionForces::artificial_force(0.02, rho, eps);
  EXPECT_NEAR(G, 0.03 * 0.03 / eps, 1e-12);
  EXPECT_NEAR(dG, (PaperCollisionForces::artificial_force(0.02 + 1e-7, rho, eps).first -
                   PaperCollisionForces::artificial_force(0.02 - 1e-7, rho, eps).first) / 2e-7,
              1e-6 * std::abs(dG));
  EXPECT_EQ(PaperCollisionForces::artificial_force(rho, rho, eps).first, 0.);
}

namespace
{
  Parameters periodic_box(const double length, const double height)
  {
    Parameters p;
    p.geometry.length                = length;
    p.geometry.height                = height;
    p.geometry.periodic_in_x         = true;
    p.geometry.cells_per_unit_length = 16;
    p.physics.reynolds               = 10.;
    p.particles.density_ratio        = 1.01;
    p.particles.motion               = ParticleParameters::Motion::free;
    p.particles.collisions.model     = CollisionParameters::Model::lubrication; // the paper's (72)-(73)
    return p;
  }
  using dlmfd_unit::particle;
} // namespace

TEST(CollisionStep, ConservesMomentumAcrossThePeriodicBoundaryAndSlowsTheApproach)
{
  // two particles closing across x = 0 = L at the gap 0.015 < h, plus a third far away; no wall within reach
  const Parameters      p = periodic_box(8., 4.);
  CollisionModel<2>     model(p, 1. / 16);
  std::vector<Particle<2>> particles = {particle(0.49, 2., 0.5, -1., 0.2, 0.3), particle(7.475, 2., 0.5, 1., 0., -1.),
                                     particle(4., 2., 0.5, 0.5, 0.5)};
  std::vector<Tensor<1, 2>> old_velocity;
  for (const auto &P : particles)
    old_velocity.push_back(P.velocity);
  auto momentum = [&](unsigned int k) {
    double m = 0;
    for (const auto &P : particles)
      m += P.volume() * P.velocity[k];
    return m;
  };
  const double mx = momentum(0), my = momentum(1);
  const double closing_before = particles[1].velocity[0] - particles[0].velocity[0];
  model.step(particles, old_velocity, std::vector<double>{0.3, -1., 0.}, 1e-3);
  EXPECT_EQ(model.last_contacts(), 1u);
  // to the round-off of the direct solve (the resistance is 1e3 times the mass per dt)
  EXPECT_NEAR(momentum(0), mx, 1e-9);
  EXPECT_NEAR(momentum(1), my, 1e-9);
  const double closing_after = particles[1].velocity[0] - particles[0].velocity[0];
  // the normal part of (72) alone: (M/dt) dV = -c_n V on each of the two, c_n the squeeze coefficient minus its cut-off value
  const double c_n = 1.5 * M_PI * 0.1 * (std::pow(0.5 / 0.015, 1.5) - std::pow(0.5 * 16, 1.5));
  const double M   = 1.01 * particles[0].volume();
  EXPECT_NEAR(closing_after, closing_before / (1 + 2 * c_n * 1e-3 / M), 1e-6 * closing_before);
  EXPECT_NEAR(model.last_force()[0][0] + model.last_force()[1][0], 0., 1e-9 * std::abs(model.last_force()[0][0]));
  EXPECT_GT(std::abs(model.last_force()[0][0]), 100.);
  EXPECT_EQ(particles[2].velocity[0], 0.5); // untouched
}

TEST(CollisionStep, OverlapBeyondTheLimitNamesThePair)
{
  const Parameters      p = periodic_box(8., 4.);
  CollisionModel<2>     model(p, 1. / 16);
  std::vector<Particle<2>> particles = {particle(2., 2., 0.5, 0., 0.), particle(2.99, 2., 0.5, 0., 0.)};
  EXPECT_NO_THROW(model.check_overlap(particles, 1., true)); // 0.02 a < 0.05 a
  particles[1].center[0] = 2.97;                              // 0.06 a
  try
    {
      model.check_overlap(particles, 1., true);
      FAIL() << "no error";
    }
  catch (const RunError &e)
    {
      EXPECT_NE(std::string(e.what()).find("particles 0 and 1 overlap by 0.06 radii"), std::string::npos) << e.what();
    }
  particles[1].center[0] = 3.02;
  particles[0].center[1] = 0.49; // into the bottom wall by 0.02 a
  EXPECT_NO_THROW(model.check_overlap(particles, 1., true));
  EXPECT_THROW(model.check_overlap(particles, 1., false), RunError); // no forces act: no overlap allowed
}

TEST(NeighbourList, FindsTheSamePairsAsAllPairs)
{
  for (const bool periodic : {false, true})
    {
      GeometryParameters g;
      g.length        = 10.;
      g.height        = 6.;
      g.periodic_in_x = periodic;
      std::mt19937              random(3);
      std::vector<Particle<2>>     particles;
      std::uniform_real_distribution<double> x(0.3, 9.7), y(0.3, 5.7), a(0.1, 0.3);
      for (unsigned int k = 0; k < 300; ++k)
        particles.push_back(particle(x(random), y(random), a(random), 0., 0.));
      const auto [found, expected] = dlmfd_unit::neighbour_and_all_pairs(g, particles, 0.1);
      EXPECT_EQ(found, expected) << (periodic ? "periodic" : "walls");
      EXPECT_GT(expected.size(), 50u);
    }
}

TEST(RandomSuspension, PlacesTheParticlesApartAndIsReproducible)
{
  GeometryParameters g;
  g.length        = 16.;
  g.height        = 8.;
  g.periodic_in_x = true;
  RandomSuspensionParameters r;
  r.area_fraction = 0.3;
  r.radius        = 0.5;
  r.minimum_gap   = 0.1;
  r.wall_gap      = 0.2;
  r.seed          = 5;
  std::vector<ParticleDescription> a, b;
  add_random_particles(g, r, a);
  add_random_particles(g, r, b);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(std::lround(0.3 * 128 / (M_PI * 0.25)))); // 49
  for (unsigned int i = 0; i < a.size(); ++i)
    {
      EXPECT_EQ(a[i].center, b[i].center);
      EXPECT_GE(a[i].center[1] - 0.5, 0.2 * 0.5 - 1e-12);
      EXPECT_LE(a[i].center[1] + 0.5, 8. - 0.2 * 0.5 + 1e-12);
      for (unsigned int j = 0; j < i; ++j)
        EXPECT_GE(g.separation(a[i].center, a[j].center).norm(), 1. + 0.1 * 0.5 - 1e-12);
    }
  r.seed = 6;
  std::vector<ParticleDescription> c;
  add_random_particles(g, r, c);
  EXPECT_NE(a[0].center, c[0].center);
  r.area_fraction = 0.65;
  std::vector<ParticleDescription> d;
  try
    {
      add_random_particles(g, r, d);
      FAIL() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("random suspension/area fraction"), std::string::npos) << e.what();
    }
}
