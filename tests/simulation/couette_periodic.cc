// Periodic plane Couette flow with conduction (prm/couette_conduction_periodic.prm):
// the linear velocity must be reproduced to solver tolerance (with the
// kinetic energy L H / 6), the temperature with its x-periodic mode to
// discretisation error (halving h must divide it by about 4; without
// periodicity the mode would be wrong by O(1)), and the mean wall heat fluxes
// are those of a conducting layer.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const std::string quadrature : {"gauss", "trapezoidal"})
    for (const unsigned int n : {16u, 32u})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/couette_conduction_periodic.prm"),
        {"finite element/quadrature=" + quadrature, "output/output directory=run_" + quadrature + std::to_string(n),
         "geometry/cells per unit length=" + std::to_string(n), "output/write vtu=false", "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s = simulation.run();
      const double     H = p.geometry.height, L = p.geometry.length;
      out << quadrature << ", h = 1/" << n << ": steady " << dlmfd_tests::yes_no(s.steady) << std::endl;
      out << "  |u - y/H|_L2 < 1e-6: " << dlmfd_tests::yes_no(s.last.at("L2_error_velocity") < 1e-6)
          << ", |T - T_exact|_L2 = " << dlmfd_tests::digits(s.last.at("L2_error_temperature"), 3) << std::endl;
      out << "  kinetic energy = " << dlmfd_tests::digits(s.last.at("kinetic_energy"), 6) << " (exact L H / 6 = "
          << dlmfd_tests::digits(L * H / 6, 6) << ")" << std::endl;
      out << "  Nu_bottom = " << dlmfd_tests::digits(s.last.at("Nu_bottom"), 4)
          << ", Nu_top = " << dlmfd_tests::digits(s.last.at("Nu_top"), 4) << " (exact +-1/H = +-2)"
          << ", periodic sides carry no wall flux: "
          << dlmfd_tests::yes_no(s.last.at("Nu_left") == 0 && s.last.at("Nu_right") == 0) << std::endl;
    }
}
