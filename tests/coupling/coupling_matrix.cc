// The coupling matrices of the Lagrangian meshes, assembled through their
// quadrature points (DESIGN.md section 2):
// - with the trapezoidal rule, C_ij = m_j phi_i(x_j): the bilinear weights of
//   the vertex x_j in its fluid cell times the vertex's lumped mass m_j
//   (computed here independently of the assembly);
// - sum_ij C_ij = the measure of the Lagrangian mesh under its coupling rule
//   and curved mapping (sum of JxW, computed here with FEValues), per
//   velocity component, for both rules. With the Gauss rule that is pi a^2
//   and 2 pi a to 1e-4: the cells on the surface are curved, not the
//   inscribed 16-gon (-2.6 %) of straight cells. The vertex (trapezoidal)
//   rule misses part of the curved boundary cells' area.
#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/particles/lagrangian_mesh.h>
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/temperature_solver.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include "../tests.h"

using namespace dealii;
using namespace dlmfd;

namespace
{
  /// bilinear hat function of the fluid node at xi, at x
  double hat(const Point<2> &xi, const Point<2> &x, const double h)
  {
    return std::max(0., 1 - std::abs(x[0] - xi[0]) / h) * std::max(0., 1 - std::abs(x[1] - xi[1]) / h);
  }

  /// sum of JxW of the mesh's coupling rule under its own mapping
  template <int lagdim>
  double discrete_measure(const LagrangianMesh<lagdim, 2> &lag)
  {
    FEValues<lagdim, 2> values(lag.mapping(), lag.fe(), lag.quadrature(), update_JxW_values);
    double              measure = 0.;
    for (const auto &cell : lag.dof_handler().active_cell_iterators())
      {
        values.reinit(cell);
        for (unsigned int q = 0; q < lag.quadrature().size(); ++q)
          measure += values.JxW(q);
      }
    return measure;
  }

  template <int lagdim>
  void check(dlmfd_tests::Output &out, const std::string &what, const LagrangianMesh<lagdim, 2> &lag,
             const DoFHandler<2> &fluid, const AffineConstraints<double> &constraints,
             const UniformCellLocator<2> &locator, const double h, const double exact, const bool trapezoidal,
             MPI_Comm comm)
  {
    const double             discrete = discrete_measure(lag);
    CouplingOperator<2>      C(lag, fluid, constraints, locator, comm);
    const unsigned int       n_components = lag.fe().n_components();
    const double             sum          = C.sum_of_entries() / n_components;
    out << what << ": " << C.n_points() << " points, sum C_ij / components = discrete measure to 1e-12: "
        << dlmfd_tests::yes_no(std::abs(sum - discrete) < 1e-12) << "; relative to the exact one "
        << dlmfd_tests::digits((sum - exact) / exact, 2) << std::endl;
    if (!trapezoidal)
      {
        // the curved surface cells: the Gauss rule sees the disk and the circle
        out << "  gauss: within 1e-4 of the exact measure: " << dlmfd_tests::yes_no(std::abs(sum - exact) < 1e-4 * exact)
            << std::endl;
        return;
      }

    // the vertices and the trapezoidal lumped masses, independently
    std::map<types::global_dof_index, Point<2>> fluid_points;
    DoFTools::map_dofs_to_support_points(MappingQ1<2>(), fluid, fluid_points);
    std::map<types::global_dof_index, Point<2>> lag_points;
    DoFTools::map_dofs_to_support_points(MappingQ1<lagdim, 2>(), lag.dof_handler(), lag_points);
    double max_dev = 0;
    for (const auto &e : C.plain_entries())
      {
        const double expected = C.lumped_mass()(e.multiplier_dof) *
                                hat(fluid_points.at(e.fluid_dof), lag_points.at(e.multiplier_dof), h);
        max_dev = std::max(max_dev, std::abs(e.value - expected));
      }
    max_dev = Utilities::MPI::max(max_dev, comm);
    // lumped masses: they sum to the discrete measure per component
    const double m_sum = C.lumped_mass().l1_norm() / n_components;
    out << "  trapezoidal: C_ij = m_j phi_i(x_j) to 1e-14: " << dlmfd_tests::yes_no(max_dev < 1e-14)
        << ", sum m_j / components = discrete measure: " << dlmfd_tests::yes_no(std::abs(m_sum - discrete) < 1e-12)
        << std::endl;
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);

  for (const std::string rule : {"trapezoidal", "gauss"})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/eccentric_cylinder.prm"),
        {"geometry/cells per unit length=32", "particles/particles=0.43, 0.52, 0.2",
         "particles/multiplier quadrature=" + rule});
      FluidMesh<2>         mesh(p.geometry, comm);
      FlowSolver<2>        flow(mesh, p);
      TemperatureSolver<2> temperature(mesh, p);
      flow.setup();
      temperature.setup();
      UniformCellLocator<2>       locator(mesh);
      const std::vector<Particle<2>> particles = {Particle<2>(p.particles.particles[0])};
      const double                a = particles[0].radius, h = mesh.cell_size();

      out << "multiplier quadrature = " << rule << std::endl;
      LagrangianMesh<2, 2> disk(particles, p.particles, h, 2);
      check(out, "  disk (" + std::to_string(disk.triangulation().n_active_cells()) + " cells), velocity", disk,
            flow.velocity_dof_handler(), flow.velocity_constraints(), locator, h, M_PI * a * a,
            rule == "trapezoidal", comm);
      LagrangianMesh<1, 2> surface(particles, p.particles, h, 1);
      const unsigned int   N = surface.triangulation().n_active_cells();
      check(out, "  surface (" + std::to_string(N) + " elements), temperature", surface,
            temperature.dof_handler(), temperature.constraints(), locator, h, 2 * M_PI * a,
            rule == "trapezoidal", comm);
    }
}
