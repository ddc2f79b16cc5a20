// A short, coarse version of prm/settling_stokes.prm (h = a/4, t = 0.5) with
// both rigidity-multiplier discretisations: the particle velocity and
// position after 50 steps, and the rigidity constraint (53) after every
// particle step: C^T u^{n+1} equals the projected rigid velocity
// U^{n+1} + omega^{n+1} x r to 1e-9 of its scale (statistics.csv).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <fstream>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const std::string multiplier : {"disk mesh", "collocation elements"})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/settling_stokes.prm"),
        {"geometry/cells per unit length=8", "time/end time=0.5", "particles/rigidity multiplier=" + multiplier,
         "particles/uzawa tolerance=1e-10", "time/output interval=1", "output/output directory=run", "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s        = simulation.run();
      const auto      *coupling = simulation.particle_coupling();
      const auto      &P        = coupling->particles()[0];

      // (53) after every particle step: the constraint residual
      // |C^T u^{n+1} - C^T (U + omega x r)^{n+1}| / scale of each row
      double     worst = 0;
      const auto table = dlmfd_tests::read_table("run/statistics.csv");
      for (const auto &row : table)
        worst = std::max(worst, row.at("uzawa_residual_velocity"));
      const unsigned int rows = table.size();
      out << multiplier << ": " << s.steps << " steps, " << coupling->rigidity().coupling().n_dofs()
          << " multiplier DoFs" << std::endl;
      out << "  U_y = " << dlmfd_tests::digits(P.velocity[1], 5)
          << ", |U_x| / |U| < 1e-8: " << dlmfd_tests::yes_no(std::abs(P.velocity[0]) < 1e-8 * P.velocity.norm())
          << ", |omega| / |U| < 1e-8: "
          << dlmfd_tests::yes_no(std::abs(P.angular_velocity) < 1e-8 * P.velocity.norm())
          << ", y = " << dlmfd_tests::digits(P.center[1], 8) << std::endl;
      out << "  rigidity residual after each of the " << rows << " steps < 1e-9: " << dlmfd_tests::yes_no(worst < 1e-9)
          << std::endl;
    }
}
