// The paper's random force (86)-(88): the Gaussian numbers keyed on (seed,
// step, particle) against the moments of a standard normal pair, their
// independence across components, steps and particles, and the scale of (88).
#include <dlmfd/particles/brownian_force.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace dlmfd;

TEST(BrownianForce, SameKeySameNumbersOtherKeyOthers)
{
  const Tensor<1, 2> a = BrownianForce::gaussian(7, 1234, 5);
  EXPECT_EQ(a, BrownianForce::gaussian(7, 1234, 5)); // a function of the key, not of a stream
  EXPECT_NE(a, BrownianForce::gaussian(8, 1234, 5));
  EXPECT_NE(a, BrownianForce::gaussian(7, 1235, 5));
  EXPECT_NE(a, BrownianForce::gaussian(7, 1234, 6));
  // the high words of step and particle count too
  EXPECT_NE(a, BrownianForce::gaussian(7, 1234 + (std::uint64_t(1) << 32), 5));
  EXPECT_NE(a, BrownianForce::gaussian(7, 1234, 5 + (std::uint64_t(1) << 32)));
}

TEST(BrownianForce, MomentsOfAStandardNormalPair)
{
  // 400 particles x 500 steps = 2e5 pairs; tolerances 4 standard errors of each estimate
  const unsigned int n_particles = 400, n_steps = 500;
  const double       n           = n_particles * n_steps;
  double             m1[2] = {0, 0}, m2[2] = {0, 0}, m4[2] = {0, 0}, xy = 0, lag_step = 0, lag_particle = 0;
  for (unsigned int s = 1; s <= n_steps; ++s)
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        const Tensor<1, 2> g = BrownianForce::gaussian(1, s, p);
        for (unsigned int c = 0; c < 2; ++c)
          {
            m1[c] += g[c];
            m2[c] += g[c] * g[c];
            m4[c] += std::pow(g[c], 4);
          }
        xy += g[0] * g[1];
        lag_step += g[0] * BrownianForce::gaussian(1, s + 1, p)[0];
        lag_particle += g[1] * BrownianForce::gaussian(1, s, p + 1)[1];
      }
  for (unsigned int c = 0; c < 2; ++c)
    {
      EXPECT_NEAR(m1[c] / n, 0., 4. / std::sqrt(n)) << "component " << c;
      EXPECT_NEAR(m2[c] / n, 1., 4. * std::sqrt(2. / n)) << "component " << c;
      EXPECT_NEAR(m4[c] / n, 3., 4. * std::sqrt(96. / n)) << "component " << c; // var(x^4) = 105 - 9
    }
  EXPECT_NEAR(xy / n, 0., 4. / std::sqrt(n));
  EXPECT_NEAR(lag_step / n, 0., 4. / std::sqrt(n));
  EXPECT_NEAR(lag_particle / n, 0., 4. / std::sqrt(n));
}

TEST(BrownianForce, ScaleOfEquation88)
{
  BrownianParameters parameters;
  parameters.model             = BrownianParameters::Model::particle_force;
  parameters.friction_constant = 6.;
  parameters.seed              = 3;
  const double       Re = 0.2, rho_r = 1.01, area = M_PI / 4., dt = 5e-4;
  const BrownianForce brownian(parameters, Re, rho_r);
  const double        expected = std::sqrt(2. * rho_r * area * 6. / (Re * dt));
  const Tensor<1, 2>  psi      = BrownianForce::gaussian(3, 17, 2);
  const Tensor<1, 2>  F        = brownian.force(17, 2, area, dt);
  for (unsigned int c = 0; c < 2; ++c)
    EXPECT_NEAR(F[c], expected * psi[c], 1e-14 * expected);
}

// A thermal energy given in the prm replaces rho_r S_p of (87): F^B =
// sqrt(2 k_B T xi / dt) Psi (86), xi = K / Re (the single-particle
// comparison with fluctuating hydrodynamics at the same k_B T).
TEST(BrownianForce, GivenThermalEnergyOfEquation86)
{
  BrownianParameters parameters;
  parameters.model             = BrownianParameters::Model::particle_force;
  parameters.friction_constant = 6.;
  parameters.seed              = 3;
  parameters.thermal_energy    = 1e-6;
  const double        Re = 1., rho_r = 1., area = M_PI / 4., dt = 0.01;
  const BrownianForce brownian(parameters, Re, rho_r);
  const double        expected = std::sqrt(2. * 1e-6 * (6. / Re) / dt);
  const Tensor<1, 2>  psi      = BrownianForce::gaussian(3, 17, 2);
  const Tensor<1, 2>  F        = brownian.force(17, 2, area, dt);
  for (unsigned int c = 0; c < 2; ++c)
    EXPECT_NEAR(F[c], expected * psi[c], 1e-14 * expected);
}

// In 3D: the first two components are the 2D pair of the same key (a 2D and
// a 3D run draw the same x and y), the third comes from its own stream and
// is a standard normal independent of them; the scale of (88) takes the
// sphere's volume as S_p.
TEST(BrownianForce, ThirdComponentIn3D)
{
  const unsigned int n_particles = 400, n_steps = 500;
  const double       n           = n_particles * n_steps;
  double             m1 = 0, m2 = 0, m4 = 0, xz = 0, yz = 0, lag_step = 0;
  for (unsigned int s = 1; s <= n_steps; ++s)
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        const Tensor<1, 3> g    = BrownianForce::gaussian<3>(1, s, p);
        const Tensor<1, 2> pair = BrownianForce::gaussian<2>(1, s, p);
        ASSERT_EQ(g[0], pair[0]);
        ASSERT_EQ(g[1], pair[1]);
        m1 += g[2];
        m2 += g[2] * g[2];
        m4 += std::pow(g[2], 4);
        xz += g[0] * g[2];
        yz += g[1] * g[2];
        lag_step += g[2] * BrownianForce::gaussian<3>(1, s + 1, p)[2];
      }
  EXPECT_NEAR(m1 / n, 0., 4. / std::sqrt(n));
  EXPECT_NEAR(m2 / n, 1., 4. * std::sqrt(2. / n));
  EXPECT_NEAR(m4 / n, 3., 4. * std::sqrt(96. / n));
  EXPECT_NEAR(xz / n, 0., 4. / std::sqrt(n));
  EXPECT_NEAR(yz / n, 0., 4. / std::sqrt(n));
  EXPECT_NEAR(lag_step / n, 0., 4. / std::sqrt(n));

  BrownianParameters parameters;
  parameters.model             = BrownianParameters::Model::particle_force;
  parameters.friction_constant = 6.;
  parameters.seed              = 3;
  const double        Re = 0.2, rho_r = 1.01, volume = M_PI / 6., dt = 5e-4; // a sphere d = 1
  const BrownianForce brownian(parameters, Re, rho_r);
  const double        expected = std::sqrt(2. * rho_r * volume * 6. / (Re * dt));
  const Tensor<1, 3>  F        = brownian.force<3>(17, 2, volume, dt);
  const Tensor<1, 3>  psi      = BrownianForce::gaussian<3>(3, 17, 2);
  for (unsigned int c = 0; c < 3; ++c)
    EXPECT_NEAR(F[c], expected * psi[c], 1e-14 * expected);
}
