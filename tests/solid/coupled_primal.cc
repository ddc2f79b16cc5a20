// The coupled scheme in its primal form (`solid temperature scheme =
// coupled primal`, issue 17): T_s and lambda_T eliminated, MINRES on the
// fluid temperature. prm/catalyst_particle.prm at h = 1/8 to t = 0.4.
// - (1.1, 5, 1), where the Uzawa form runs: both forms solve the same
//   discrete system (63)-(65), so U_y and the mean T_s agree to 1e-6
//   relative (measured: U_y 3e-10, T_s 2e-8, both tolerances at 1e-8).
// - (rho_r, k_r, c_pr) = (2, 0.2, 1) and (0.5, 5, 1), where (rho_r c_pr -
//   1)(k_r - 1) < 0 and the Uzawa form is refused: the primal form at dt =
//   0.01 against the simple scheme at dt = 0.0025 (the simple scheme lags
//   the multiplier one step; it is unstable at (2, 0.2, 1) with dt = 0.005
//   from t = 6.7, bench runs). U_y and the mean T_s within 1 % (measured:
//   T_s 0.33 % and 0.63 %, U_y 0.09 % and 0.22 %; halving the simple scheme's
//   dt halves its gap in T_s, the primal form at dt = 0.0025 moves by 3e-5).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

namespace
{
  struct Result
  {
    double U_y, T_s;
  };

  Result run(const MPI_Comm comm, const std::string &set, const std::string &scheme, const std::string &dt)
  {
    std::istringstream   in(set);
    std::string          rho, k, c;
    std::getline(in, rho, ':');
    std::getline(in, k, ':');
    std::getline(in, c, ':');
    // the Froude number from rho_r by (75), |rho_r - 1| for a light particle
    const double     froude = 1. / (M_PI * 0.5 * std::abs(std::stod(rho) - 1.));
    const Parameters p      = dlmfd_tests::case_parameters(
      dlmfd_tests::repository_file("prm/catalyst_particle.prm"),
      {"geometry/cells per unit length=8", "time/end time=0.4", "time/time step=" + dt,
       "time/output interval=1000", "particles/density ratio=" + rho, "particles/conductivity ratio=" + k,
       "particles/heat capacity ratio=" + c, "physics/Froude number=" + dlmfd_tests::digits(froude, 12),
       "particles/solid temperature scheme=" + scheme, "output/output directory=run", "output/verbose=false"});
    Simulation<2> simulation(p, comm);
    simulation.run();
    return {simulation.particle_coupling()->particles()[0].velocity[1],
            simulation.particle_coupling()->solid_temperature()->mean_temperature()[0]};
  }

  double relative(const double a, const double b) { return std::abs(a - b) / std::abs(b); }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  {
    const Result uzawa = run(comm, "1.1:5:1", "coupled", "0.01");
    const Result primal = run(comm, "1.1:5:1", "coupled primal", "0.01");
    out << "(1.1, 5, 1): U_y = " << dlmfd_tests::digits(primal.U_y, 5) << ", mean T_s = "
        << dlmfd_tests::digits(primal.T_s, 5) << "; as the Uzawa form to 1e-6: "
        << dlmfd_tests::yes_no(relative(primal.U_y, uzawa.U_y) < 1e-6 && relative(primal.T_s, uzawa.T_s) < 1e-6)
        << std::endl;
  }
  for (const std::string set : {"2:0.2:1", "0.5:5:1"})
    {
      const Result primal = run(comm, set, "coupled primal", "0.01");
      const Result simple = run(comm, set, "simple", "0.0025");
      out << "(" << set << "): coupled primal U_y = " << dlmfd_tests::digits(primal.U_y, 3)
          << ", mean T_s = " << dlmfd_tests::digits(primal.T_s, 3) << "; simple (dt / 4) within 1 %: "
          << dlmfd_tests::yes_no(relative(primal.U_y, simple.U_y) < 0.01 && relative(primal.T_s, simple.T_s) < 0.01)
          << std::endl;
    }
}
