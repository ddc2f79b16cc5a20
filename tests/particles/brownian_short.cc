// prm/nanofluid.prm shrunk to 4 Brownian particles (phi = 0.049) in an 8d x
// 8d plate cell at h = a/4, 200 steps of 0.001: the paper's random force (88)
// (K = 6, Re = 0.1) moves the particles; without it they stay at rest. The
// random numbers are keyed on (seed, step, particle), so the same digits
// come out on 1 and 2 ranks: positions, the rms particle velocity u_B* over
// the second half of the run (a regression number: 80 samples of a short
// run; the statistics against the paper's u_B* of about 2.0 are in
// bench/nanofluid), and the plate-system diagnostics.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const std::vector<std::string> small = {"geometry/length=8", "geometry/height=8", "geometry/cells per unit length=8",
                                          "particles/random suspension/number of particles=4",
                                          "boundary conditions/top/wall temperature=8", "time/time step=0.001",
                                          "time/end time=0.2", "time/output interval=5", "output/verbose=false"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), small.begin(), small.end());
    return dlmfd_tests::case_parameters(dlmfd_tests::repository_file("prm/nanofluid.prm"), extra);
  };

  {
    Simulation<2>    simulation(with({"output/output directory=run"}), comm);
    const RunSummary s         = simulation.run();
    const auto      &particles = simulation.particle_coupling()->particles();
    double           sum = 0;
    unsigned int     n   = 0;
    for (const auto &r : dlmfd_tests::read_table("run/particles.csv"))
      if (r.at("time") > 0.1 + 1e-9)
        {
          sum += r.at("ux") * r.at("ux") + r.at("uy") * r.at("uy");
          ++n;
        }
    out << s.steps << " steps, " << particles.size() << " Brownian particles" << std::endl;
    out << "u_B* = " << dlmfd_tests::digits(std::sqrt(sum / n), 4) << " (rms over " << n
        << " samples, t > 0.1)" << std::endl;
    for (unsigned int i = 0; i < particles.size(); ++i)
      out << "  " << i << ": x = " << dlmfd_tests::digits(particles[i].center[0], 6) << ", "
          << dlmfd_tests::digits(particles[i].center[1], 6) << ", U = " << dlmfd_tests::digits(particles[i].velocity[0], 5)
          << ", " << dlmfd_tests::digits(particles[i].velocity[1], 5) << std::endl;
    out << "k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 4) << ", k_d = " << dlmfd_tests::digits(s.last.at("k_d"), 4)
        << std::endl;
  }
  {
    Simulation<2> simulation(with({"output/output directory=run_still", "particles/brownian motion/brownian model=none"}),
                             comm);
    simulation.run();
    double speed = 0;
    for (const auto &P : simulation.particle_coupling()->particles())
      speed = std::max(speed, P.velocity.norm());
    out << "without the random force the particles stay at rest (|U| < 1e-10): " << dlmfd_tests::yes_no(speed < 1e-10)
        << std::endl;
  }
}
