// Collisions of spheres: the thin-film resistance against the logarithmic
// terms of Goldman, Cox & Brenner (1967) for a sphere and a wall and of
// Jeffrey & Onishi (1984) for two spheres, the sphere squeeze forms, and the
// dry collisions of the 3D soft contact against the set restitution
// coefficient and duration and the impulse theory of an oblique impact,
// with momentum and angular momentum to round-off.
#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/collision_model.h>
#include <dlmfd/particles/lubrication_correction.h>
#include <dlmfd/particles/thin_gap_resistance.h>

#include <gtest/gtest.h>

#include "test_particle.h"

#include <cmath>
#include <iostream>
#include <limits>

using namespace dlmfd;

namespace
{
  const double infinity = std::numeric_limits<double>::infinity();

  Particle<3> sphere(const Tensor<1, 3> &x, const double a, const Tensor<1, 3> &U, const Tensor<1, 3> &omega = {})
  {
    Particle<3> P;
    P.center           = Point<3>(x);
    P.radius           = a;
    P.velocity         = U;
    P.angular_velocity = omega;
    return P;
  }
  Tensor<1, 3> e(const unsigned int k)
  {
    Tensor<1, 3> v;
    v[k] = 1.;
    return v;
  }
  /// V^T R W of a 12 x 12 (or 6 x 6) resistance
  double form(const FullMatrix<double> &R, const std::vector<double> &V, const std::vector<double> &W)
  {
    double s = 0.;
    for (unsigned int i = 0; i < R.m(); ++i)
      for (unsigned int j = 0; j < R.n(); ++j)
        s += V[i] * R(i, j) * W[j];
    return s;
  }
} // namespace

TEST(ThinGapResistance, SphereAndWallHaveTheLogarithmsOfGoldmanCoxAndBrenner)
{
  // a sphere above a wall, n = e_z from the wall: with c_s = pi R (the factor of ln(1/g)), the
  // translation along x meets 6 pi a (8/15), the spin about y 8 pi a^3 (2/5), and the coupling
  // of the two (force of the spin, torque of the translation) 8 pi a^2 (1/10) = 6 pi a^2 (2/15)
  const double a = 0.7, c_s = M_PI * a;
  const auto   R = thin_gap_resistance<3>(infinity, a, e(2), 0., c_s);
  ASSERT_EQ(R.m(), 6u);
  EXPECT_NEAR(R(0, 0), 6 * M_PI * a * 8. / 15., 1e-12);
  EXPECT_NEAR(R(1, 1), 6 * M_PI * a * 8. / 15., 1e-12);
  EXPECT_NEAR(R(4, 4), 8 * M_PI * a * a * a * 2. / 5., 1e-12);
  EXPECT_NEAR(R(3, 3), 8 * M_PI * a * a * a * 2. / 5., 1e-12);
  EXPECT_NEAR(std::abs(R(0, 4)), 8 * M_PI * a * a / 10., 1e-12);
  EXPECT_NEAR(R(0, 4), R(4, 0), 1e-12);
  // the sign: the film sheared by a sphere sliding past the wall pulls its near side back, so a
  // torque-free sphere turns in the sense of rolling (omega_y = U_x / a rolls: the contact point
  // is at rest), at a quarter of it (Goldman et al.: (1/10) / (2/5))
  EXPECT_NEAR(-R(4, 0) / R(4, 4) * a, 0.25, 1e-12);
  EXPECT_NEAR(form(R, {1, 0, 0, 0, 1 / a, 0}, {1, 0, 0, 0, 1 / a, 0}), 1.5 * R(0, 0), 1e-12);
  EXPECT_EQ(R(2, 2), 0.); // no squeeze: c_n = 0
  EXPECT_NEAR(R(5, 5), 0., 1e-14); // the spin about the normal: no log term
  const auto squeeze = thin_gap_resistance<3>(infinity, a, e(2), 3.5, 0.);
  EXPECT_EQ(squeeze(2, 2), 3.5);
}

TEST(ThinGapResistance, TwoSpheresHaveTheLogarithmsOfJeffreyAndOnishi)
{
  // two equal spheres, n = e_x: Y^A_11 = 1/6, Y^B_11 = -1/4 (magnitude), Y^C_11 = 1/5, Y^C_12 = 1/20
  // of ln(1/xi) in the units 6 pi a, 4 pi a^2, 8 pi a^3; with R = a/2, c_s = pi a/2
  const double a = 0.5, gap = 0.01, stretch = 1. + gap / (2 * a);
  const auto   R = thin_gap_resistance<3>(stretch * a, stretch * a, e(0), 0., M_PI * a / 2);
  ASSERT_EQ(R.m(), 12u);
  // F_p = -6 pi a Y^A (U_p - U_q): the relative translation along y
  EXPECT_NEAR(R(1, 1), 6 * M_PI * a / 6., 1e-12);
  EXPECT_NEAR(R(1, 7), -6 * M_PI * a / 6., 1e-12);
  EXPECT_NEAR(std::abs(R(1, 5)), 4 * M_PI * a * a / 4. * stretch, 1e-12 * a); // the arm stretched to the gap
  // (the torques with the arms stretched to the contact point, c_s with the radii)
  EXPECT_NEAR(R(5, 5), 8 * M_PI * a * std::pow(stretch * a, 2) / 5., 1e-12);
  EXPECT_NEAR(std::abs(R(5, 11)), 8 * M_PI * a * std::pow(stretch * a, 2) / 20., 1e-12);
  // unequal spheres, beta = a_q/a_p = 2: Y^A_11 = 4 beta (2 + beta + 2 beta^2) / (15 (1 + beta)^3)
  const double a_p = 0.3, beta = 2., a_q = beta * a_p, Rr = a_p * a_q / (a_p + a_q);
  const auto   U = thin_gap_resistance<3>(a_p, a_q, e(0), 0., M_PI * Rr);
  EXPECT_NEAR(U(2, 2), 6 * M_PI * a_p * 4 * beta * (2 + beta + 2 * beta * beta) / (15 * std::pow(1 + beta, 3)), 1e-12);
}

TEST(ThinGapResistance, SymmetricPositiveAndBlindToTheRigidMotionsOfThePair)
{
  const double       a_p = 0.4, a_q = 0.55, L = a_p + a_q + 0.02;
  const Tensor<1, 3> n({0.48, 0.6, 0.64}); // unit
  const Point<3>     X_p(0.1, 0.2, 0.3), X_q = X_p + L * n;
  const auto         R = thin_gap_resistance<3>(a_p * L / (a_p + a_q), a_q * L / (a_p + a_q), n, 2.3, 0.9);
  for (unsigned int i = 0; i < 12; ++i)
    for (unsigned int j = 0; j < 12; ++j)
      EXPECT_NEAR(R(i, j), R(j, i), 1e-12);
  // the rigid motions of the pair: a common translation, a rotation of both about a point
  const Tensor<1, 3> U({0.3, -0.2, 0.7}), W({-0.5, 0.4, 0.9});
  const Point<3>     O(1., -2., 0.5);
  std::vector<double> translation(12, 0.), rotation(12, 0.);
  for (unsigned int k = 0; k < 3; ++k)
    {
      translation[k] = translation[6 + k] = U[k];
      rotation[k]                         = cross(W, X_p - O)[k];
      rotation[6 + k]                     = cross(W, X_q - O)[k];
      rotation[3 + k] = rotation[9 + k] = W[k];
    }
  for (unsigned int i = 0; i < 12; ++i)
    {
      double Ft = 0., Fr = 0.;
      for (unsigned int j = 0; j < 12; ++j)
        {
          Ft += R(i, j) * translation[j];
          Fr += R(i, j) * rotation[j];
        }
      EXPECT_NEAR(Ft, 0., 1e-12);
      EXPECT_NEAR(Fr, 0., 1e-12);
    }
  // positive on the relative motions (random ones)
  for (unsigned int trial = 0; trial < 20; ++trial)
    {
      std::vector<double> V(12);
      for (unsigned int k = 0; k < 12; ++k)
        V[k] = std::sin(1.7 * k + 3.1 * trial);
      EXPECT_GE(form(R, V, V), -1e-12);
    }
}

TEST(LubricationCorrection, SphereSqueezeFormsOfJeffreyAndOnishi)
{
  // the leading term 6 pi R^2/g, the same seen from either sphere, the wall as the limit of a large partner
  const double g = 1e-6, a = 0.5;
  EXPECT_NEAR(LubricationCorrection::sphere_squeeze_form(a / 2, 1., g) * g / (6 * M_PI * a * a / 4), 1., 1e-4);
  const double a_p = 0.3, a_q = 0.7, R = a_p * a_q / (a_p + a_q);
  EXPECT_NEAR(LubricationCorrection::sphere_squeeze_form(R, a_q / a_p, 0.01),
              LubricationCorrection::sphere_squeeze_form(R, a_p / a_q, 0.01), 1e-10);
  // equal spheres: 6 pi a [1/(4 xi) + 9/40 ln(1/xi) + 3/112 xi ln(1/xi)], xi = g/a
  const double xi = 0.05;
  EXPECT_NEAR(LubricationCorrection::sphere_squeeze_form(a / 2, 1., xi * a),
              6 * M_PI * a * (0.25 / xi + 0.225 * std::log(1 / xi) + 3. / 112 * xi * std::log(1 / xi)), 1e-10);
  // a sphere 1e4 times larger than its partner is a wall to it: the change between two gaps agrees
  auto change = [](const double R, const double beta) {
    return LubricationCorrection::sphere_squeeze_form(R, beta, 0.01) -
           LubricationCorrection::sphere_squeeze_form(R, beta, 0.1);
  };
  EXPECT_NEAR(change(a * 1e4 / (1e4 + 1), 1e4) / change(a, infinity), 1., 2e-3);
  // the shear's film constant: pi R ln(R/g)
  EXPECT_NEAR(LubricationCorrection::sphere_shear_form(a, a * std::exp(-2.)), 2 * M_PI * a, 1e-12);
}

namespace
{
  using dlmfd_unit::dry_density_ratio;
  Parameters dry_box_3d(const double e, const double mu_c) { return dlmfd_unit::dry_box(e, mu_c, 3); }

  /// The collision step and the move until no contact is left; returns the steps in contact.
  unsigned int collide(CollisionModel<3> &model, std::vector<Particle<3>> &particles, const double dt)
  {
    unsigned int in_contact = 0, steps = 0;
    bool         touched    = false;
    for (; steps < 2000; ++steps)
      {
        std::vector<Tensor<1, 3>> U, w;
        for (const auto &P : particles)
          {
            U.push_back(P.velocity);
            w.push_back(P.angular_velocity);
          }
        const auto &carried = *model.fluid_step_force();
        for (unsigned int p = 0; p < carried.size(); ++p)
          {
            const double M = dry_density_ratio * particles[p].volume(),
                         I = dry_density_ratio * particles[p].moment_of_inertia();
            for (unsigned int k = 0; k < 3; ++k)
              {
                particles[p].velocity[k] += dt / M * carried[p][k];
                particles[p].angular_velocity[k] += dt / I * carried[p][3 + k];
              }
          }
        model.step(particles, U, w, dt);
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            particles[p].center += (*model.displacement())[p];
            rotate(particles[p].orientation, (*model.rotation())[p]);
          }
        const bool contact = model.last_contacts() > 0;
        in_contact += contact;
        touched = touched || contact;
        if (touched && !contact)
          break;
      }
    EXPECT_LT(steps, 2000u);
    return in_contact;
  }
} // namespace

TEST(SoftContact, DryCollisionOfSpheresGivesTheRestitutionCoefficientAndDuration)
{
  for (const double e_set : {0.97, 0.5, 0.1})
    {
      const Parameters  p = dry_box_3d(e_set, 0.);
      CollisionModel<3> model(p, 1. / 8);
      const Tensor<1, 3> n({0.48, 0.6, 0.64});
      std::vector<Particle<3>> particles = {sphere(Tensor<1, 3>({3., 3., 3.}), 0.5, 0.7 * n),
                                            sphere(Tensor<1, 3>({3., 3., 3.}) + (0.8 + 0.004) * n, 0.3, -0.5 * n)};
      const double       m0 = particles[0].volume(), m1 = particles[1].volume();
      const Tensor<1, 3> momentum = m0 * particles[0].velocity + m1 * particles[1].velocity;
      const double       approach = (particles[0].velocity - particles[1].velocity) * n;
      const unsigned int steps    = collide(model, particles, p.time.time_step);
      const double       separation = (particles[1].velocity - particles[0].velocity) * n;
      std::cout << "spheres, e_dry " << e_set << ": measured " << separation / approach << " in " << steps
                << " steps" << std::endl;
      EXPECT_NEAR(separation / approach, e_set, 0.01 * e_set);
      EXPECT_NEAR(steps, p.particles.collisions.contact_duration, 1.);
      const Tensor<1, 3> after = m0 * particles[0].velocity + m1 * particles[1].velocity;
      EXPECT_NEAR((after - momentum).norm(), 0., 1e-13 * momentum.norm());
      EXPECT_NEAR(particles[0].angular_velocity.norm(), 0., 1e-13); // head on: no spin
    }
}

TEST(SoftContact, ObliqueImpactOfASphereOnAWallFollowsTheImpulseTheory)
{
  // test_soft_contact.cc's impact theory with K^2 = I/(m a^2) = 2/5 for a sphere: gross sliding above
  // psi_c = mu (1 + e)(1 + 1/K^2), where the contact point leaves at psi - mu (1 + e)(1 + 1/K^2);
  // sticking below, where the tangential spring reverses the slip, psi_out = -e psi. The sliding
  // direction is oblique in the wall's plane (x and z) and the spin follows it about the axis n x t.
  const double       e_set = 0.9, mu_c = 0.2, v_n = 0.5, a = 0.5;
  const double       psi_c = mu_c * (1 + e_set) * 3.5;
  const Tensor<1, 3> t({0.6, 0., 0.8});
  for (const double psi : {0.1 * psi_c, 2. * psi_c})
    {
      const Parameters  p = dry_box_3d(e_set, mu_c);
      CollisionModel<3> model(p, 1. / 8);
      std::vector<Particle<3>> particles = {sphere(Tensor<1, 3>({4., a + 0.002, 4.}), a, psi * v_n * t - v_n * e(1))};
      collide(model, particles, p.time.time_step);
      const auto        &P    = particles[0];
      const Tensor<1, 3> slip = P.velocity + cross(P.angular_velocity, -a * e(1)); // the contact point's
      std::cout << "sphere, psi " << psi / psi_c << " psi_c: e_n " << P.velocity[1] / v_n << ", psi_out "
                << slip * t / v_n << std::endl;
      EXPECT_NEAR(P.velocity[1], e_set * v_n, 0.01 * e_set * v_n);
      EXPECT_NEAR((slip - (slip * t) * t - (slip * e(1)) * e(1)).norm(), 0., 1e-12); // stays along t
      if (psi > psi_c)
        EXPECT_NEAR(slip * t / v_n, psi - mu_c * (v_n + P.velocity[1]) / v_n * 3.5, 5e-3 * psi_c);
      else
        EXPECT_NEAR(slip * t / v_n, -e_set * psi, 0.05 * psi);
      // the angular momentum about the contact point is conserved by a wall force through it
      const double       I = 0.4 * P.volume() * a * a;
      const Tensor<1, 3> L = I * P.angular_velocity + P.volume() * cross(-a * e(1), -1. * P.velocity);
      const Tensor<1, 3> L0 = P.volume() * cross(-a * e(1), -psi * v_n * t);
      EXPECT_NEAR((L - L0).norm(), 0., 1e-12 * L0.norm());
    }
}

TEST(SoftContact, FrictionalCollisionOfSpheresConservesMomentumAndAngularMomentum)
{
  const Parameters  p = dry_box_3d(0.7, 0.3);
  CollisionModel<3> model(p, 1. / 8);
  std::vector<Particle<3>> particles = {
    sphere(Tensor<1, 3>({3., 3., 3.}), 0.4, Tensor<1, 3>({0.3, 0.1, 0.05}), Tensor<1, 3>({1., -2., 0.5})),
    sphere(Tensor<1, 3>({3.7, 3.3, 3.25}), 0.45, Tensor<1, 3>({-0.4, -0.2, -0.1}), Tensor<1, 3>({0., 1., -1.}))};
  auto totals = [&]() {
    Tensor<1, 3> P, L;
    for (const auto &b : particles)
      {
        P += b.volume() * b.velocity;
        L += b.moment_of_inertia() * b.angular_velocity + b.volume() * cross(b.center, b.velocity);
      }
    return std::make_pair(P, L);
  };
  const auto [P0, L0] = totals();
  collide(model, particles, p.time.time_step);
  const auto [P1, L1] = totals();
  EXPECT_NEAR((P1 - P0).norm(), 0., 1e-13);
  EXPECT_NEAR((L1 - L0).norm(), 0., 1e-12);
  EXPECT_GT((particles[0].angular_velocity - Tensor<1, 3>({1., -2., 0.5})).norm(), 0.1); // friction acted
}

TEST(LubricationCorrection, SpheresTakeTheirFormsAndTheirColumnsOfTheTable)
{
  // spheres of a = 4 h (a tabulated radius) with the compiled table: below the activation gap
  // (2 radii) the squeeze correction is [S(g) - S(g_a)] - [C(g) - C(g_a)] with Jeffrey & Onishi's S
  // and the sphere_pair_normal column, the shear the film constant's change minus (5/16) of the
  // sphere_wall_tangential column (the sliding past a wall is (16/5) c_s U), from 1 radius
  CollisionParameters c;
  const double        h = 1. / 8, mu = 0.1, a = 0.5, dt = 0.01;
  const ResolvedResistance    table;
  const LubricationCorrection lubrication(c, h, mu, dt, table, 3);
  // closing at the speed 10 (Pi = 0.05, where the mesh resolves half of the squeeze's change at a
  // quarter of a cell), not sliding (Pi = 0: the columns' smallest)
  const LubricationCorrection::Motion closing{10., 0.};
  const double                        pi_n = lubrication.pi(10.);
  const double g_a = c.lubrication_activation * a, g_s = c.shear_activation * a, g = 0.3 * h;
  EXPECT_EQ(lubrication.pair(a, a, g_a, closing).squeeze, 0.);
  auto C = [&](const std::string &geometry, const double gap) {
    return table(geometry, a / h, geometry == "sphere_wall_tangential" ? 0. : pi_n, gap / h);
  };
  const double S = LubricationCorrection::sphere_squeeze_form(a / 2, 1., g) -
                   LubricationCorrection::sphere_squeeze_form(a / 2, 1., g_a);
  EXPECT_NEAR(lubrication.pair(a, a, g, closing).squeeze,
              std::max(0., mu * (S - (C("sphere_pair_normal", g) - C("sphere_pair_normal", g_a)))), 1e-9 * mu * S);
  const double S_s = LubricationCorrection::sphere_shear_form(a / 2, g) - LubricationCorrection::sphere_shear_form(a / 2, g_s);
  EXPECT_NEAR(lubrication.pair(a, a, g, closing).shear,
              std::max(0., mu * (S_s - 5. / 16. * (C("sphere_wall_tangential", g) - C("sphere_wall_tangential", g_s)))),
              1e-9);
  const double S_w = LubricationCorrection::sphere_squeeze_form(a, std::numeric_limits<double>::infinity(), g) -
                     LubricationCorrection::sphere_squeeze_form(a, std::numeric_limits<double>::infinity(), g_a);
  EXPECT_NEAR(lubrication.wall(a, g, closing).squeeze,
              std::max(0., mu * (S_w - (C("sphere_wall_normal", g) - C("sphere_wall_normal", g_a)))), 1e-9 * mu * S_w);
  EXPECT_GT(lubrication.wall(a, g, closing).squeeze, 0.);
  // a sphere of 2 cells in radius is outside the calibration: the start stops, naming the bench
  try
    {
      lubrication.check_radius(2 * h);
      FAIL() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("sphere_pair_normal"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bench/lubrication_calibration"), std::string::npos) << e.what();
    }
  // a table of one's own without sphere columns stops a 3D run at the start, naming the bench's option
  std::string csv = "geometry,a_over_h,pi,gap_over_h,resistance\n";
  for (const char *geometry : {"pair_normal", "wall_normal", "wall_tangential"})
    csv += std::string(geometry) + ",4,0.1,0.5,10\n" + geometry + ",4,0.1,8,5\n";
  try
    {
      const LubricationCorrection cylinders_only(c, h, mu, dt, ResolvedResistance(csv), 3);
      FAIL() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("no sphere_pair_normal rows"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--dimension 3"), std::string::npos) << e.what();
    }
}
