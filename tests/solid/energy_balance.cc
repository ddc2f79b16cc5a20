// Energy balance of the solid-temperature schemes (paper Section 3.2.2): a
// particle held fixed in a closed box with adiabatic walls, no gravity,
// heat generated in the particle at Q_s = 1. The heat content
// H(t) = int_Omega T_f + (rho_r c_pr - 1) int_P T_s must grow at Q_s |P|
// (|P| the disk mesh's area):
// - coupled (63)-(65): to 1e-6 relative, for both coupling rules, and in
//   its primal form with the excess conduction on the fluid's gradient at
//   k_r = 0.2 (`solid conduction = fluid gradient`: G's rows sum to zero
//   through the periodic and wall constraints, so it moves heat, makes none);
// - simple (66)-(67): the fluid takes lambda_T^n and the solid gives
//   lambda_T^{n+1}, so H lags by exactly dt int_P (lambda_T^N - lambda_T^0);
//   the test checks that identity (1e-9 relative) and bounds the drift
//   |H - Q_s |P| t| / (Q_s |P| t) by 3 % (it is dt |int lambda_T^N| / (Q_s |P| t)).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const std::vector<std::array<std::string, 3>> cases = {{"coupled", "trapezoidal", "5"},
                                                          {"coupled", "gauss", "5"},
                                                          {"simple", "trapezoidal", "5"},
                                                          {"simple", "gauss", "5"},
                                                          {"coupled primal", "gauss", "0.2"}};
  for (const auto &[scheme, rule, kr] : cases)
      {
        const bool       primal = scheme == "coupled primal";
        const Parameters p      = dlmfd_tests::case_parameters(
          std::string(SOURCE_DIR) + "/prm/energy_balance.prm",
          {"particles/solid temperature scheme=" + scheme, "particles/solid multiplier quadrature=" + rule,
           "particles/conductivity ratio=" + kr,
           std::string("particles/solid conduction=") + (primal ? "fluid gradient" : "solid mesh")});

        Simulation<2>    simulation(p, comm);
        const RunSummary s     = simulation.run();
        const auto      &solid = *simulation.particle_coupling()->solid_temperature();
        const double     generated = p.particles.solid_heat_source * solid.areas()[0] * s.time;
        const double     H         = s.last.at("heat_content");
        out << scheme << (primal ? " (fluid gradient, k_r = 0.2)" : "") << ", " << rule << ": " << s.steps << " steps, |P| = " << dlmfd_tests::digits(solid.areas()[0], 6)
            << " (pi a^2 = " << dlmfd_tests::digits(M_PI * 0.25, 6) << ")" << std::endl;
        if (scheme != "simple")
          out << "  |H / (Q_s |P| t) - 1| < 1e-6: " << dlmfd_tests::yes_no(std::abs(H / generated - 1.) < 1e-6)
              << std::endl;
        else
          {
            double lambda_integral = 0.;
            const auto &m = solid.coupling().lumped_mass();
            for (unsigned int j = 0; j < m.size(); ++j)
              lambda_integral += m(j) * solid.multiplier()(j);
            const double lag   = p.time.time_step * lambda_integral;
            const double drift = std::abs(H - generated) / generated;
            out << "  H = Q_s |P| t - dt int lambda_T^N to 1e-9: "
                << dlmfd_tests::yes_no(std::abs(H - (generated - lag)) < 1e-9 * generated)
                << ", drift " << dlmfd_tests::digits(100 * drift, 2) << " % < 3 %: " << dlmfd_tests::yes_no(drift < 0.03)
                << std::endl;
          }
      }
}
