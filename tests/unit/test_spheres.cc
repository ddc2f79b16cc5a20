// The rigid bodies in 3D: the sphere's Lagrangian meshes against the exact
// sphere (volume, surface, moment of inertia, to the order of the element),
// the quaternion orientation (a steady spin turns the body by |omega| t about
// omega, and the orientation stays a unit quaternion), the rigid motion
// U + omega x r, the neighbour bins in a box periodic in every direction,
// and the random placement of spheres.
#include <dlmfd/particles/lagrangian_mesh.h>
#include <dlmfd/particles/neighbour_list.h>
#include <dlmfd/particles/particle.h>
#include <dlmfd/particles/random_configuration.h>

#include <deal.II/fe/fe_values.h>

#include <gtest/gtest.h>

#include "test_particle.h"

#include <cmath>
#include <random>

using namespace dlmfd;

namespace
{
  Particle<3> sphere(const Point<3> &centre, const double a)
  {
    Particle<3> P;
    P.center = centre;
    P.radius = a;
    return P;
  }

  /// sum_q w_q f(x_q - centre) over the coupling points of @p mesh.
  template <int dim, typename F>
  double integral(const LagrangianMesh<dim, 3> &mesh, const Point<3> &centre, const F &f)
  {
    double s = 0.;
    for (unsigned int q = 0; q < mesh.points().size(); ++q)
      s += mesh.points().weight[q] * f(mesh.points().location[q] - centre);
    return s;
  }
} // namespace

TEST(SphereMeshes, VolumeSurfaceAndInertiaConvergeToTheSphere)
{
  // the Gauss rule on the curved (MappingQ(2)) ball and sphere meshes of a
  // sphere a = 0.5 for h = a/4, a/8, a/16 (cells of about 2 h): the Q2
  // mapping of the surface is third-order accurate or better
  const Point<3>     centre(0.3, -0.2, 0.7);
  const double       a = 0.5;
  ParticleParameters p;
  p.quadrature = ParticleParameters::MultiplierQuadrature::gauss;
  std::vector<double> volume_error, surface_error, inertia_error;
  for (const double h : {a / 4, a / 8, a / 16})
    {
      const std::vector<Particle<3>> particles = {sphere(centre, a)};
      const LagrangianMesh<3, 3>     ball(particles, p, h, 3);
      const LagrangianMesh<2, 3>     surface(particles, p, h, 1);
      const double                   V = 4. / 3. * M_PI * a * a * a, S = 4. * M_PI * a * a;
      volume_error.push_back(std::abs(integral(ball, centre, [](const Tensor<1, 3> &) { return 1.; }) / V - 1.));
      surface_error.push_back(std::abs(integral(surface, centre, [](const Tensor<1, 3> &) { return 1.; }) / S - 1.));
      // I_zz per unit density = int (x^2 + y^2) = 2/5 V a^2 (particle.h)
      const double I = integral(ball, centre, [](const Tensor<1, 3> &r) { return r[0] * r[0] + r[1] * r[1]; });
      inertia_error.push_back(std::abs(I / particles[0].moment_of_inertia() - 1.));
    }
  // measured: volume 2.2e-3, 1.6e-4, 1.1e-5; surface 1.4e-6, 2.2e-8, 3.6e-10;
  // inertia 4.0e-3, 2.2e-4, 1.1e-5
  EXPECT_LT(volume_error.back(), 2e-5);
  EXPECT_LT(surface_error.back(), 1e-9);
  EXPECT_LT(inertia_error.back(), 2e-5);
  for (unsigned int k = 1; k < volume_error.size(); ++k)
    {
      // each halving of h divides the error by at least 8 (third order or
      // better: measured 13.5 - 19 for the ball, 61 - 64 for the sphere)
      EXPECT_LT(volume_error[k], volume_error[k - 1] / 8.) << k;
      EXPECT_LT(surface_error[k], surface_error[k - 1] / 8.) << k;
      EXPECT_LT(inertia_error[k], inertia_error[k - 1] / 8.) << k;
    }
}

TEST(SphereMeshes, CouplingPointsTurnWithTheSphere)
{
  // after a turn and a move the points are where an FEValues pass over the
  // moved mesh puts them (the vertices in the particle frame, the manifold
  // re-attached about the new centre)
  ParticleParameters       p;
  std::vector<Particle<3>> particles = {sphere(Point<3>(1., 1., 1.), 0.5), sphere(Point<3>(2.5, 1., 1.), 0.4)};
  LagrangianMesh<3, 3>     ball(particles, p, 0.5 / 8, 3);
  LagrangianMesh<2, 3>     surface(particles, p, 0.5 / 8, 1);
  const auto               points_before = ball.points().location;
  rotate(particles[0].orientation, Tensor<1, 3>({0.3, -0.5, 0.8}));
  particles[0].center += Tensor<1, 3>({0.05, 0.02, -0.03});
  rotate(particles[1].orientation, Tensor<1, 3>({0., 1.2, 0.}));
  ball.move(particles);
  surface.move(particles);
  for (const auto *mesh_points : {&ball.points(), &surface.points()})
    for (unsigned int q = 0; q < mesh_points->size(); ++q)
      {
        // the distance to the centre is kept
        const auto &P = particles[mesh_points->particle[q]];
        EXPECT_LT(mesh_points->location[q].distance(P.center), P.radius * (1. + 1e-12));
      }
  const auto check = [](const auto &mesh) {
    using Mesh              = std::decay_t<decltype(mesh)>;
    constexpr int mesh_dim  = std::decay_t<decltype(mesh.triangulation())>::dimension;
    FEValues<mesh_dim, 3> values(mesh.mapping(), mesh.fe(), mesh.quadrature(),
                                 update_quadrature_points | update_JxW_values);
    double       worst_x = 0., worst_w = 0.;
    unsigned int k       = 0;
    for (const auto &cell : mesh.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        for (unsigned int q = 0; q < values.n_quadrature_points; ++q, ++k)
          {
            worst_x = std::max(worst_x, mesh.points().location[k].distance(values.quadrature_point(q)));
            worst_w = std::max(worst_w, std::abs(mesh.points().weight[k] - values.JxW(q)));
          }
      }
    EXPECT_LT(worst_x, 1e-12);
    EXPECT_LT(worst_w, 1e-12);
  };
  check(ball);
  check(surface);
  // the first sphere's points did move
  EXPECT_GT(ball.points().location[0].distance(points_before[0]), 1e-3);
}

TEST(Quaternion, SteadySpinTurnsByOmegaTAndStaysUnit)
{
  // 10^4 steps of a constant angular velocity: the composed rotation is the
  // rotation by omega T (exact for a steady spin, up to round-off), and the
  // rotated frame keeps lengths and angles
  const Tensor<1, 3> omega({1.3, -0.4, 2.1});
  const double       dt = 1e-3;
  Quaternion         q;
  for (unsigned int n = 0; n < 10000; ++n)
    rotate(q, dt * omega);
  const Quaternion exact = Quaternion::from_rotation_vector(10. * omega);
  EXPECT_NEAR(q.norm(), 1., 1e-14);
  const Tensor<1, 3> x({0.2, 0.7, -0.5});
  EXPECT_LT((q.rotate(x) - exact.rotate(x)).norm(), 1e-10);
  // Rodrigues' formula for the rotation by theta about n
  const double       theta = 10. * omega.norm();
  const Tensor<1, 3> n     = omega / omega.norm();
  const Tensor<1, 3> rodrigues =
    std::cos(theta) * x + std::sin(theta) * cross_product_3d(n, x) + (1. - std::cos(theta)) * (n * x) * n;
  EXPECT_LT((exact.rotate(x) - rodrigues).norm(), 1e-12);
  EXPECT_LT((q.rotate_back(q.rotate(x)) - x).norm(), 1e-14);
  // the axis itself does not turn
  EXPECT_LT((q.rotate(omega) - omega).norm(), 1e-10);
}

TEST(RigidMotion, SphereVelocityIsUPlusOmegaCrossR)
{
  Particle<3> P = sphere(Point<3>(1., 2., 3.), 0.5);
  P.velocity         = Tensor<1, 3>({0.1, -0.2, 0.3});
  P.angular_velocity = Tensor<1, 3>({0., 0., 2.});
  // about z at r = (0.5, 0, 0): omega x r = (0, 1, 0)
  const Tensor<1, 3> v = P.rigid_velocity(Point<3>(1.5, 2., 3.));
  EXPECT_NEAR(v[0], 0.1, 1e-15);
  EXPECT_NEAR(v[1], 0.8, 1e-15);
  EXPECT_NEAR(v[2], 0.3, 1e-15);
  // the six modes: U_x, U_y, U_z, omega_x, omega_y, omega_z
  EXPECT_EQ(n_rigid_modes(3), 6u);
  EXPECT_EQ(n_rigid_modes(2), 3u);
  for (unsigned int k = 0; k < 6; ++k)
    P.set_mode_velocity(k, k + 1.);
  EXPECT_EQ((P.velocity - Tensor<1, 3>({1., 2., 3.})).norm(), 0.);
  EXPECT_EQ((P.angular_velocity - Tensor<1, 3>({4., 5., 6.})).norm(), 0.);
  // the sphere's inertia: 2/5 M a^2 per unit density
  EXPECT_NEAR(P.moment_of_inertia(), 0.4 * 4. / 3. * M_PI * std::pow(0.5, 5), 1e-15);
}

TEST(NeighbourList, FindsTheSamePairsAsAllPairsIn3D)
{
  for (const bool periodic : {false, true})
    {
      GeometryParameters g;
      g.length        = 6.;
      g.height        = 5.;
      g.depth         = 4.;
      g.periodic_in_x = periodic;
      g.periodic_in_y = periodic;
      g.periodic_in_z = periodic;
      std::mt19937                           random(5);
      std::uniform_real_distribution<double> x(0.3, 5.7), y(0.3, 4.7), z(0.3, 3.7), a(0.1, 0.3);
      std::vector<Particle<3>>               particles;
      for (unsigned int k = 0; k < 400; ++k)
        {
          const double X = x(random), Y = y(random), Z = z(random);
          particles.push_back(sphere(Point<3>(X, Y, Z), a(random)));
        }
      const auto [found, expected] = dlmfd_unit::neighbour_and_all_pairs(g, particles, 0.1);
      EXPECT_EQ(found, expected) << (periodic ? "periodic" : "walls");
      EXPECT_GT(expected.size(), 20u);
    }
}

TEST(RandomSuspension, PlacesSpheresApartIn3D)
{
  // a volume fraction 0.2 of spheres a = 0.5 in a 6 x 5 x 4 box, periodic in
  // x and z, walls at y = 0 and 5: apart by the minimum gap, clear of the
  // walls by the wall gap, reproducible, and inside the box in z too
  GeometryParameters g;
  g.length        = 6.;
  g.height        = 5.;
  g.depth         = 4.;
  g.periodic_in_x = true;
  g.periodic_in_z = true;
  RandomSuspensionParameters r;
  r.area_fraction = 0.2;
  r.radius        = 0.5;
  r.minimum_gap   = 0.1;
  r.wall_gap      = 0.2;
  r.seed          = 7;
  std::vector<ParticleDescription> a, b;
  add_random_particles(g, r, a, 3);
  add_random_particles(g, r, b, 3);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(std::lround(0.2 * 120 / (4. / 3. * M_PI * 0.125)))); // 46
  double z_min = 4., z_max = 0.;
  for (unsigned int i = 0; i < a.size(); ++i)
    {
      EXPECT_EQ(a[i].center, b[i].center);
      EXPECT_GE(a[i].center[1] - 0.5, 0.2 * 0.5 - 1e-12);
      EXPECT_LE(a[i].center[1] + 0.5, 5. - 0.2 * 0.5 + 1e-12);
      EXPECT_GE(a[i].center[2], 0.);
      EXPECT_LT(a[i].center[2], 4.);
      z_min = std::min(z_min, a[i].center[2]);
      z_max = std::max(z_max, a[i].center[2]);
      for (unsigned int j = 0; j < i; ++j)
        EXPECT_GE(g.separation(a[i].center, a[j].center).norm(), 1. + 0.1 * 0.5 - 1e-12);
    }
  EXPECT_GT(z_max - z_min, 3.); // spread over the depth, not in a plane
}
