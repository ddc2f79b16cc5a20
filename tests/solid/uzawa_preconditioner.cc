// The coupled solid-temperature scheme's Uzawa CG (63)-(65) with the
// particle preconditioner (solid_temperature.h: the Schur complement of the
// particle alone, factorised once) on prm/catalyst_particle.prm at
// h = 1/8, 1/16 and 1/32, 5 steps each (the solid mesh refined with the
// fluid mesh: 12, 48, 192 cells). The iterations per step stay below 8 on
// every mesh and grow less than 1.5-fold from h = 1/8 to 1/32 (measured
// over 50 steps: 4.2, 4.8 and 6.0 per step, where the Jacobi
// preconditioner needs 12.4, 30 and 53). At h = 1/16 the Jacobi run is
// repeated: it needs more than twice the iterations and reaches the same
// U_y and mean T_s to 1e-7 relative (both solve to the Uzawa tolerance 1e-8).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>

using namespace dlmfd;

namespace
{
  struct UzawaRun
  {
    double       mean_iterations;
    unsigned int max_iterations;
    double       velocity, temperature; // U_y and the mean T_s at the end
  };

  UzawaRun run(const unsigned int cells, const std::string &preconditioner, const MPI_Comm comm)
  {
    const std::string directory = "run_n" + std::to_string(cells) + "_" + preconditioner;
    UzawaRun          r{};
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/catalyst_particle.prm"),
        {"geometry/cells per unit length=" + std::to_string(cells), "time/end time=0.05",
         "time/output interval=1", "particles/solid multiplier preconditioner=" + preconditioner,
         "output/output directory=" + directory, "output/verbose=false"});
      Simulation<2> simulation(p, comm);
      simulation.run();
      r.velocity    = simulation.particle_coupling()->particles()[0].velocity[1];
      r.temperature = simulation.particle_coupling()->solid_temperature()->mean_temperature()[0];
    }
    unsigned int steps = 0, sum = 0;
    for (const auto &row : dlmfd_tests::read_table(directory + "/statistics.csv"))
      if (row.at("step") > 0)
        {
          const auto it    = static_cast<unsigned int>(row.at("uzawa_it_temperature"));
          r.max_iterations = std::max(r.max_iterations, it);
          sum += it;
          ++steps;
        }
    r.mean_iterations = static_cast<double>(sum) / steps;
    return r;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::vector<UzawaRun> particle;
  for (const unsigned int cells : {8u, 16u, 32u})
    {
      particle.push_back(run(cells, "particle", comm));
      out << "h = 1/" << cells << ", particle preconditioner: at most " << particle.back().max_iterations
          << " Uzawa iterations per step, below 8: " << dlmfd_tests::yes_no(particle.back().max_iterations < 8)
          << std::endl;
    }
  const double growth = particle[2].mean_iterations / particle[0].mean_iterations;
  out << "iterations grow less than 1.5-fold from h = 1/8 to 1/32: " << dlmfd_tests::yes_no(growth < 1.5)
      << std::endl;

  const UzawaRun jacobi = run(16, "jacobi", comm);
  const auto    &p      = particle[1];
  out << "h = 1/16, jacobi: more than twice the iterations: "
      << dlmfd_tests::yes_no(jacobi.mean_iterations > 2 * p.mean_iterations)
      << ", U_y and T_s to 1e-7 of the particle preconditioner's: "
      << dlmfd_tests::yes_no(std::abs(jacobi.velocity - p.velocity) < 1e-7 * std::abs(p.velocity) &&
                             std::abs(jacobi.temperature - p.temperature) < 1e-7 * std::abs(p.temperature))
      << std::endl;
}
