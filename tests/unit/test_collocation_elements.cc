// The geometry of the collocation elements (paper Fig. 2) for both readings of
// where the outer ring lies: the weights cover the disk area exactly, the
// points reach the surface (inside) or one element radius beyond it (on
// surface), and a rotation moves the points rigidly.
#include <dlmfd/particles/collocation_elements.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dlmfd;

namespace
{
  constexpr double a = 0.5, h = 1. / 16; // the paper's h = a/8

  std::vector<Particle<2>> one_particle(double orientation = 0.)
  {
    ParticleDescription d;
    d.center = Point<3>(2., 3., 0.);
    d.radius = a;
    Particle<2> p(d);
    p.orientation = orientation;
    return {p};
  }

  double farthest(const CouplingPoints<2> &points, const Point<2> &centre)
  {
    double r = 0.;
    for (const auto &x : points.location)
      r = std::max(r, x.distance(centre));
    return r;
  }

  double total_weight(const CouplingPoints<2> &points)
  {
    double w = 0.;
    for (const double wq : points.weight)
      w += wq;
    return w;
  }
} // namespace

TEST(CollocationElements, OuterRingInsideReachesTheSurface)
{
  ParticleParameters parameters; // radius 1.1 h, rings 2 h, N = 4, outer ring inside
  const auto         particles = one_particle();
  CollocationElements elements(particles, parameters, h);
  EXPECT_NEAR(total_weight(elements.points()), M_PI * a * a, 1e-13);
  EXPECT_NEAR(farthest(elements.points(), particles[0].center), a, 1e-13);
  // centre and 4 rings of 2 round(pi k) elements: 1 + 6 + 12 + 18 + 26
  EXPECT_EQ(elements.n_dofs(), 2u * 63u);
  EXPECT_EQ(elements.points().size(), 63u * 5u);
}

TEST(CollocationElements, OuterRingOnSurfaceReachesOneRadiusBeyond)
{
  ParticleParameters parameters;
  parameters.collocation_outer_ring = ParticleParameters::CollocationOuterRing::on_surface;
  const auto         particles = one_particle();
  CollocationElements elements(particles, parameters, h);
  EXPECT_NEAR(total_weight(elements.points()), M_PI * a * a, 1e-13);
  EXPECT_NEAR(farthest(elements.points(), particles[0].center), a + 1.1 * h, 1e-13);
}

TEST(CollocationElements, RotationMovesThePointsRigidly)
{
  ParticleParameters  parameters;
  auto                particles = one_particle();
  CollocationElements elements(particles, parameters, h);
  const auto          before = elements.points().location;
  const double        angle  = 0.3;
  particles[0].orientation   = angle;
  elements.move(particles);
  const auto &after = elements.points().location;
  ASSERT_EQ(after.size(), before.size());
  const Point<2> c = particles[0].center;
  double         worst = 0.;
  for (unsigned int q = 0; q < before.size(); ++q)
    {
      const Tensor<1, 2> r = before[q] - c;
      const Point<2>     rotated(c[0] + std::cos(angle) * r[0] - std::sin(angle) * r[1],
                             c[1] + std::sin(angle) * r[0] + std::cos(angle) * r[1]);
      worst = std::max(worst, after[q].distance(rotated));
    }
  EXPECT_LT(worst, 1e-14);
}
