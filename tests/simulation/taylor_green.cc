// The Taylor-Green vortex in a fully periodic box (prm/taylor_green.prm,
// periodic in x and in y), to t = 0.25 at h = 1/16 and 1/32 with dt = h/16
// (the time error of the fractional step then shrinks with the space error):
// the L2 velocity error against the exact decaying vortex falls with an
// observed order close to 2, and the kinetic energy follows the exact
// E_k = (1/4) exp(-16 pi^2 t / Re).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>
#include <iomanip>
#include <sstream>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::vector<double> errors;
  for (const unsigned int n : {16u, 32u})
    {
      std::ostringstream time_step; // dt = h/16 in full (to_string keeps 6 decimals)
      time_step << std::setprecision(17) << 1. / (16. * n);
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/taylor_green.prm"),
        {"geometry/cells per unit length=" + std::to_string(n), "time/time step=" + time_step.str(),
         "time/end time=0.25", "time/output interval=1000000", "output/output directory=run" + std::to_string(n),
         "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s     = simulation.run();
      const double     exact = 0.25 * std::exp(-16. * M_PI * M_PI * s.time / 100.);
      errors.push_back(s.last.at("L2_error_velocity"));
      out << "h = 1/" << n << ", t = " << dlmfd_tests::digits(s.time, 4) << ": |u - u_exact|_L2 = "
          << dlmfd_tests::digits(errors.back(), 3) << ", E_k = " << dlmfd_tests::digits(s.last.at("kinetic_energy"), 5)
          << " (exact " << dlmfd_tests::digits(exact, 5) << "), max |div u| < 1e-8: "
          << dlmfd_tests::yes_no(s.last.at("max_div_u") < 1e-8) << std::endl;
    }
  const double order = std::log2(errors[0] / errors[1]);
  out << "observed order " << dlmfd_tests::digits(order, 3) << ", within 1.8 .. 2.2: " << dlmfd_tests::yes_no(order > 1.8 && order < 2.2)
      << std::endl;
}
