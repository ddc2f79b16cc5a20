// The convected heat of a plate system, int u_y T over the domain
// (vertical_transport of mesh/field_layout.h, behind the k_e_bulk column of
// statistics.csv), on the Q1 velocity and temperature of the 4d x 4d sheared
// cell: u = (5, sin(2 pi x/L) sin(pi y/H)), T = y + sin(2 pi x/L), whose
// exact integral is L H / pi (the horizontal component and the linear part
// of T add nothing: a wrong component gives 5 L H^2 / 2). Interpolated on
// the nodes and integrated with the 2-point Gauss rule, the error falls as
// h^2; the same digits on 1 and 2 ranks.
#include <dlmfd/mesh/field_layout.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>

#include "../tests.h"

using namespace dealii;
using namespace dlmfd;

namespace
{
  constexpr double L = 4., H = 4.;

  class Velocity : public Function<2>
  {
  public:
    Velocity()
      : Function<2>(2)
    {}
    double value(const Point<2> &x, const unsigned int component) const override
    {
      return component == 0 ? 5. : std::sin(2 * M_PI * x[0] / L) * std::sin(M_PI * x[1] / H);
    }
  };

  double transport_on(const unsigned int cells_per_unit, MPI_Comm comm)
  {
    const Parameters p = dlmfd_tests::case_parameters(
      dlmfd_tests::repository_file("prm/sheared_particle.prm"),
      {"geometry/length=4", "geometry/height=4", "particles/particles=",
       "geometry/cells per unit length=" + std::to_string(cells_per_unit)});
    FluidMesh<2>     mesh(p.geometry, comm);
    const FESystem<2> fe_u(FE_Q<2>(1), 2);
    const FE_Q<2>     fe_T(1);
    DoFHandler<2>     dof_u(mesh.triangulation()), dof_T(mesh.triangulation());
    dof_u.distribute_dofs(fe_u);
    dof_T.distribute_dofs(fe_T);

    const auto ghosted = [&](const DoFHandler<2> &dofs, const Function<2> &f) {
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      TrilinosWrappers::MPI::Vector owned(dofs.locally_owned_dofs(), comm);
      VectorTools::interpolate(dofs, f, owned);
      TrilinosWrappers::MPI::Vector x(dofs.locally_owned_dofs(), relevant, comm);
      x = owned;
      return x;
    };
    const auto u = ghosted(dof_u, Velocity());
    const auto T = ghosted(dof_T, ScalarFunctionFromFunctionObject<2>(
                                    [](const Point<2> &x) { return x[1] + std::sin(2 * M_PI * x[0] / L); }));
    return vertical_transport(dof_u, u, dof_T, T);
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);

  const double exact = L * H / M_PI;
  double       previous = 0.;
  for (const unsigned int n : {4u, 8u, 16u})
    {
      const double error = std::abs(transport_on(n, comm) - exact) / exact;
      out << "h = 1/" << n << ": int u_y T relative error " << dlmfd_tests::digits(error, 2);
      if (previous > 0)
        out << ", observed order " << dlmfd_tests::digits(std::log2(previous / error), 3);
      out << std::endl;
      previous = error;
    }
}
