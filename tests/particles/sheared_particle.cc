// prm/sheared_particle.prm (paper Section 4.3.2, Fig. 14) at h = a/4 for 50
// steps (t = 0.5): a free particle at the centre of a sheared, heat-conducting
// Couette cell keeps its symmetric position (centre and translation
// velocity zero to round-off) and feels no lift, while it spins up to
// nearly the -gamma_dot/2 of a free cylinder in unbounded shear (the plates
// 8d away slow it slightly). Also the plate-system diagnostics k_e (83), c
// (81)/(84) and k_d of the statistics. The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sheared_particle.prm"),
    {"geometry/cells per unit length=8", "time/time step=0.01", "time/end time=0.5", "time/output interval=50",
     "output/output directory=run", "output/verbose=false"});
  Simulation<2>    simulation(p, comm);
  const RunSummary s = simulation.run();
  const auto      &P = simulation.particle_coupling()->particles()[0];
  const auto       d = simulation.particle_coupling()->diagnostics()[0];

  out << s.steps << " steps to t = " << s.time << std::endl;
  out << "centre within 1e-8 of (8, 8): " << dlmfd_tests::yes_no((P.center - Point<2>(8, 8)).norm() < 1e-8)
      << ", |U| < 1e-8: " << dlmfd_tests::yes_no(P.velocity.norm() < 1e-8)
      << ", |F^H| < 1e-6 (no lift, no drag): " << dlmfd_tests::yes_no(d.force.norm() < 1e-6) << std::endl;
  out << "omega = " << dlmfd_tests::digits(P.angular_velocity, 4)
      << ", within 1 % of -gamma_dot/2: " << dlmfd_tests::yes_no(std::abs(P.angular_velocity + 0.5) < 0.005)
      << std::endl;
  out << "k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 4) << ", c = " << dlmfd_tests::digits(s.last.at("c"), 4)
      << ", k_d = " << dlmfd_tests::digits(s.last.at("k_d"), 4) << std::endl;
}
