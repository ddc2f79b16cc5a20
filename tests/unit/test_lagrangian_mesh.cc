// LagrangianMesh::move() carries the coupling points along rigidly instead of
// recomputing them. Checked against what it replaces: an FEValues pass over
// the moved mesh (its vertices, its re-attached SphericalManifold, MappingQ(2)),
// for the curved disk and surface meshes of two particles, after a
// translation and rotation of each.
#include <dlmfd/particles/lagrangian_mesh.h>

#include <deal.II/fe/fe_values.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dlmfd;

namespace
{
  constexpr double h = 1. / 16; // a = 0.5: the paper's h = a/8

  std::vector<Particle<2>> two_particles()
  {
    std::vector<Particle<2>> particles;
    for (const double x : {1., 3.})
      {
        ParticleDescription d;
        d.center = Point<3>(x, 2., 0.);
        d.radius = 0.5;
        particles.emplace_back(d);
      }
    return particles;
  }

  /// The largest distance between points() and the quadrature points of an
  /// FEValues pass over the mesh as it is now, and the largest difference of
  /// the weights and the shape values.
  template <int dim>
  std::array<double, 3> difference_from_fevalues(const LagrangianMesh<dim, 2> &mesh)
  {
    FEValues<dim, 2> values(mesh.mapping(), mesh.fe(), mesh.quadrature(),
                            update_values | update_quadrature_points | update_JxW_values);
    const auto                          &points = mesh.points();
    std::vector<types::global_dof_index> local(mesh.fe().n_dofs_per_cell());
    std::array<double, 3>                worst{{0., 0., 0.}};
    unsigned int                         q_global = 0;
    for (const auto &cell : mesh.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        cell->get_dof_indices(local);
        for (unsigned int q = 0; q < values.n_quadrature_points; ++q, ++q_global)
          {
            worst[0] = std::max(worst[0], points.location[q_global].distance(values.quadrature_point(q)));
            worst[1] = std::max(worst[1], std::abs(points.weight[q_global] - values.JxW(q)));
            for (unsigned int s = points.first_shape[q_global]; s < points.first_shape[q_global + 1]; ++s)
              {
                const auto j = std::find(local.begin(), local.end(), points.shapes[s].dof) - local.begin();
                // the shapes of one point are those of the DoFs of its cell
                EXPECT_LT(j, static_cast<long>(local.size()));
                worst[2] = std::max(worst[2], std::abs(points.shapes[s].value - values.shape_value(j, q)));
              }
          }
      }
    EXPECT_EQ(q_global, points.size());
    return worst;
  }

  template <int dim>
  void check_move(const unsigned int n_components)
  {
    ParticleParameters parameters;
    parameters.quadrature = ParticleParameters::MultiplierQuadrature::gauss;
    auto                   particles = two_particles();
    LagrangianMesh<dim, 2> mesh(particles, parameters, h, n_components);
    particles[0].center += Tensor<1, 2>({0.013, -0.71});
    particles[0].orientation = 0.37;
    particles[1].center += Tensor<1, 2>({-0.2, 0.05});
    particles[1].orientation = -2.1;
    mesh.move(particles);
    const auto worst = difference_from_fevalues(mesh);
    EXPECT_LT(worst[0], 1e-13) << "points";
    EXPECT_LT(worst[1], 1e-14) << "weights";
    EXPECT_LT(worst[2], 1e-12) << "shape values";
    // and the points did move: particle 0's centre went down by 0.71
    EXPECT_GT(particles[0].center.distance(two_particles()[0].center), 0.7);
  }
} // namespace

TEST(LagrangianMesh, DiskMoveMatchesAnFEValuesPass)
{
  check_move<2>(2);
}

TEST(LagrangianMesh, SurfaceMoveMatchesAnFEValuesPass)
{
  check_move<1>(1);
}
