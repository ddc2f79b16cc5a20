// A short coarse catalyst particle (prm/catalyst_particle.prm at h = 1/8,
// 40 steps): the particle heats up and starts to fall. Both schemes give
// the same vertical velocity and mean solid temperature to 2 % (the simple
// scheme's multiplier lags one step: while T_s still grows about linearly
// from 0 that alone would be dt / t = 2.5 % at t = 0.4; the measured
// difference, printed, is just below 2 %). The coupled scheme's Uzawa
// iteration meets its tolerance within 20 iterations per step.
// The coupled scheme again with the Uzawa tolerance 1e-3 instead of 1e-8:
// every step reports 0 to 20 iterations (0 where lambda^n already meets the
// tolerance), at most 5 on average (the paper: "typically less than 5"), and
// U_y and T_s stay within 1e-3 relative of the tight run (measured: 4e-4,
// 5e-4).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <fstream>
#include <map>
#include <sstream>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::map<std::string, std::pair<double, double>> result;
  for (const std::string scheme : {"coupled", "simple"})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/catalyst_particle.prm"),
        {"geometry/cells per unit length=8", "time/end time=0.4", "time/output interval=1",
         "particles/solid temperature scheme=" + scheme, "output/output directory=run_" + scheme,
         "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s = simulation.run();
      const auto      &P = simulation.particle_coupling()->particles()[0];
      const double     T = simulation.particle_coupling()->solid_temperature()->mean_temperature()[0];
      result[scheme]     = {P.velocity[1], T};
      out << scheme << ": " << s.steps << " steps, U_y = " << dlmfd_tests::digits(P.velocity[1], 3)
          << ", mean T_s = " << dlmfd_tests::digits(T, 3);
      if (scheme == "coupled")
        out << ", Uzawa iterations <= 20: "
            << dlmfd_tests::yes_no(s.last.at("uzawa_it_temperature") <= 20)
            << ", residual < 1e-7: " << dlmfd_tests::yes_no(s.last.at("uzawa_residual_temperature") < 1e-7);
      out << std::endl;
    }
  {
    const Parameters p = dlmfd_tests::case_parameters(
      dlmfd_tests::repository_file("prm/catalyst_particle.prm"),
      {"geometry/cells per unit length=8", "time/end time=0.4", "time/output interval=1",
       "particles/uzawa tolerance=1e-3", "output/output directory=run_loose", "output/verbose=false"});
    Simulation<2> simulation(p, comm);
    simulation.run();
    const double U = simulation.particle_coupling()->particles()[0].velocity[1];
    const double T = simulation.particle_coupling()->solid_temperature()->mean_temperature()[0];
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        // the iterations of every step, from statistics.csv (one row per step)
        std::ifstream table("run_loose/statistics.csv");
        std::string   line, name;
        std::getline(table, line);
        std::istringstream header(line);
        unsigned int       column = 0;
        while (std::getline(header, name, ',') && name != "uzawa_it_temperature")
          ++column;
        double       sum = 0., largest = 0.;
        unsigned int steps = 0;
        while (std::getline(table, line))
          {
            std::istringstream row(line);
            std::string        value;
            for (unsigned int k = 0; k <= column; ++k)
              std::getline(row, value, ',');
            const double it = std::stod(value);
            sum += it;
            largest = std::max(largest, it);
            ++steps;
          }
        const auto &c = result["coupled"];
        out << "coupled, Uzawa tolerance 1e-3: " << steps << " steps, iterations <= 20 each: "
            << dlmfd_tests::yes_no(largest <= 20) << ", mean <= 5: " << dlmfd_tests::yes_no(sum <= 5 * steps)
            << "; U_y and T_s to 1e-3 of the tight run: "
            << dlmfd_tests::yes_no(std::abs(U - c.first) < 1e-3 * std::abs(c.first) &&
                                   std::abs(T - c.second) < 1e-3 * std::abs(c.second))
            << std::endl;
      }
  }
  const auto &c = result["coupled"], &s = result["simple"];
  const double dU = std::abs(c.first - s.first) / std::abs(c.first), dT = std::abs(c.second - s.second) / c.second;
  out << "schemes agree: U_y to 2 % " << dlmfd_tests::yes_no(dU < 0.02) << " (" << dlmfd_tests::digits(100 * dU, 2)
      << " %), T_s to 2 % " << dlmfd_tests::yes_no(dT < 0.02) << " (" << dlmfd_tests::digits(100 * dT, 3) << " %)"
      << std::endl;
}
