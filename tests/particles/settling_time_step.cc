// Stokes settling (prm/settling_stokes.prm at h = a/8, to t = 2 where the
// velocity is terminal to 1e-4): halving the time step changes the terminal
// velocity by less than 0.5 %.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::vector<double> U;
  for (const double dt : {0.02, 0.01})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/settling_stokes.prm"),
        {"time/end time=2", "time/time step=" + std::to_string(dt), "output/output directory=run",
         "output/verbose=false"});
      Simulation<2> simulation(p, comm);
      simulation.run();
      U.push_back(-simulation.particle_coupling()->particles()[0].velocity[1]);
      out << "dt = " << dt << ": U_T = " << dlmfd_tests::digits(U.back(), 4) << std::endl;
    }
  const double change = std::abs(U[1] - U[0]) / U[1];
  out << "relative change " << dlmfd_tests::digits(change, 1) << " < 0.5 %: " << dlmfd_tests::yes_no(change < 5e-3)
      << std::endl;
}
