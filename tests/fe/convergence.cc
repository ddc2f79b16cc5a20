// Convergence against an exact solution: the steady manufactured solution of
// prm/manufactured_solution.prm (Navier-Stokes with buoyancy and the heat
// equation with convection) on h = 1/16, 1/32, 1/64, in the genuine FE mode
// (Gauss, consistent mass) and in the FD-equivalent mode (trapezoidal,
// lumped). Asserts an observed L2 order >= 1.8 for velocity and temperature.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const std::vector<std::pair<std::string, std::string>> modes = {{"gauss", "consistent"},
                                                                  {"trapezoidal", "lumped"}};
  for (const auto &[quadrature, mass] : modes)
    {
      out << "quadrature = " << quadrature << ", mass matrix = " << mass << std::endl;
      std::vector<double> e_u, e_T;
      for (const unsigned int n : {16u, 32u, 64u})
        {
          const Parameters p = dlmfd_tests::case_parameters(
            dlmfd_tests::repository_file("prm/manufactured_solution.prm"),
            {"geometry/cells per unit length=" + std::to_string(n),
             "finite element/quadrature=" + quadrature, "finite element/mass matrix=" + mass,
             "output/output directory=run_" + std::to_string(n), "output/write vtu=false",
             "output/verbose=false"});
          Simulation<2>    simulation(p, comm);
          const RunSummary s = simulation.run();
          e_u.push_back(s.last.at("L2_error_velocity"));
          e_T.push_back(s.last.at("L2_error_temperature"));
          out << "  h = 1/" << n << ": steady " << dlmfd_tests::yes_no(s.steady)
              << ", |u - u_exact|_L2 = " << dlmfd_tests::digits(e_u.back(), 4)
              << ", |T - T_exact|_L2 = " << dlmfd_tests::digits(e_T.back(), 4)
              << ", wall flux check: mean dT/dn on the left wall = "
              << dlmfd_tests::digits(s.last.at("Nu_left"), 4) << " (exact -2)" << std::endl;
        }
      for (unsigned int k = 1; k < e_u.size(); ++k)
        {
          const double order_u = std::log2(e_u[k - 1] / e_u[k]);
          const double order_T = std::log2(e_T[k - 1] / e_T[k]);
          out << "  observed order velocity " << dlmfd_tests::digits(order_u, 3) << ", temperature "
              << dlmfd_tests::digits(order_T, 3)
              << "; both >= 1.8: " << dlmfd_tests::yes_no(order_u >= 1.8 && order_T >= 1.8) << std::endl;
        }
    }
}
