// Steady heat balance of a hot cylinder held fixed in a closed box
// (prm/eccentric_cylinder.prm at Gr = 1e3, h = 1/32, run to its steady
// state, residual 2e-3): the heat the cylinder gives to the fluid, Pe int lambda_T, equals
// the heat leaving through the cold side walls to 1 % (with the conservative
// convection form of the case file to much better than that).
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
    {"geometry/cells per unit length=32", "physics/Grashof number=1e3", "time/time step=1e-4",
     "time/steady state tolerance=2e-3", "time/output interval=500", "output/output directory=run",
     "output/write vtu=false", "output/verbose=false"});
  Simulation<2>    simulation(p, comm);
  const RunSummary s        = simulation.run();
  const double     cylinder = simulation.particle_coupling()->diagnostics()[0].heat;
  const double     walls    = -(s.last.at("Nu_left") + s.last.at("Nu_right")); // side walls of length 1
  out << "steady: " << dlmfd_tests::yes_no(s.steady) << std::endl;
  out << "heat from the cylinder " << dlmfd_tests::digits(cylinder, 4) << ", through the cold walls "
      << dlmfd_tests::digits(walls, 4) << ", balance within 1 %: "
      << dlmfd_tests::yes_no(std::abs(cylinder - walls) < 0.01 * walls)
      << ", within 0.1 %: " << dlmfd_tests::yes_no(std::abs(cylinder - walls) < 1e-3 * walls) << std::endl;
  out << "mean Nusselt number of the cylinder " << dlmfd_tests::digits(cylinder / (M_PI * 0.4), 4)
      << ", adiabatic walls |Nu| < 1e-6: "
      << dlmfd_tests::yes_no(std::abs(s.last.at("Nu_bottom")) < 1e-6 && std::abs(s.last.at("Nu_top")) < 1e-6)
      << std::endl;
}
