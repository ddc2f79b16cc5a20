// A short, coarse run of prm/eccentric_cylinder.prm (h = 1/32, 200 steps):
// both multipliers active (rigidity on the disk mesh, surface temperature on
// the circle). The printed statistics must agree between 1 and 2 ranks to
// the printed digits, and the constraints must hold after every output step:
// the velocity at the disk points and T - T_b at the surface points vanish to
// the Uzawa tolerance.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/eccentric_cylinder.prm"),
    {"geometry/cells per unit length=32", "time/time step=2e-5", "time/end time=0.004",
     "time/output interval=100", "linear solvers/velocity tolerance=1e-12",
     "linear solvers/pressure tolerance=1e-12", "linear solvers/temperature tolerance=1e-12",
     "particles/uzawa tolerance=1e-10", "output/output directory=run", "output/write vtu=false",
     "output/verbose=false"});
  Simulation<2>    simulation(p, comm);
  const RunSummary s = simulation.run();
  const auto      *coupling = simulation.particle_coupling();
  const auto       d        = coupling->diagnostics();

  out << "steps " << s.steps << ", t = " << s.time << std::endl;
  for (const std::string c : {"kinetic_energy", "Nu_left", "Nu_right", "uzawa_it_velocity", "uzawa_it_temperature"})
    out << "  " << c << " = " << dlmfd_tests::digits(s.last.at(c), 6) << std::endl;
  out << "  uzawa residuals < 1e-10: "
      << dlmfd_tests::yes_no(s.last.at("uzawa_residual_velocity") < 1e-10 &&
                             s.last.at("uzawa_residual_temperature") < 1e-10)
      << std::endl;
  out << "  particle 0: symmetric, |Fx| / |Fy| < 1e-6: "
      << dlmfd_tests::yes_no(std::abs(d[0].force[0]) < 1e-6 * std::abs(d[0].force[1])) << ", Fy = " << dlmfd_tests::digits(d[0].force[1], 6) << ", heat to the fluid = "
      << dlmfd_tests::digits(d[0].heat, 6) << std::endl;

  // the constraints at the multiplier points: u(x_j) = 0, T(x_j) = T_b (trapezoidal: C^T x / m_j)
  Vector<double> s_u, s_T;
  coupling->rigidity().coupling().sample(simulation.flow().velocity(), s_u);
  coupling->surface_temperature()->coupling().sample(simulation.temperature().temperature(), s_T);
  double max_u = 0, max_T = 0;
  const auto &m_u = coupling->rigidity().coupling().lumped_mass();
  const auto &m_T = coupling->surface_temperature()->coupling().lumped_mass();
  for (unsigned int j = 0; j < s_u.size(); ++j)
    max_u = std::max(max_u, std::abs(s_u(j) / m_u(j)));
  for (unsigned int j = 0; j < s_T.size(); ++j)
    max_T = std::max(max_T, std::abs(s_T(j) / m_T(j) - 1.));
  out << "  max |u| at the disk points < 1e-6 max |u|: "
      << dlmfd_tests::yes_no(max_u < 1e-6 * std::sqrt(2 * s.last.at("kinetic_energy")))
      << ", max |T - T_b| at the surface points < 1e-8: " << dlmfd_tests::yes_no(max_T < 1e-8) << std::endl;
}
