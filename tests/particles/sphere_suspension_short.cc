// A short 3D suspension: prm/sphere_sedimentation.prm shrunk to a closed box 2 x 2 x 2 with 20
// random spheres (a = 1/4, h = a/3, volume fraction 0.16) placed a twentieth of a radius apart at
// least, so that pairs are in reach of the lubrication correction from the first step and the
// soft contact's sub-steps integrate clusters of spheres (which the ranks share out), 20 steps
// of settling. The same digits on 1 and 2 ranks (the .output files are identical): the random
// placement, the particle step and the collision sub-steps do not depend on the partition. No
// overlap stops the run; the rigidity constraint holds after every step.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_sedimentation.prm"),
    {"geometry/length=2", "geometry/height=2", "geometry/depth=2",
     "particles/random suspension/number of particles=20", "particles/random suspension/minimum gap=0.05",
     "particles/random suspension/seed=2", "time/end time=0.2", "time/output interval=1",
     "output/output directory=run", "output/verbose=false"});
  Simulation<3> simulation(p, comm);
  simulation.run();
  const auto &particles = simulation.particle_coupling()->particles();

  double worst = 0, most = 0;
  for (const auto &row : dlmfd_tests::read_table("run/statistics.csv"))
    {
      worst = std::max(worst, row.at("uzawa_residual_velocity"));
      most  = std::max(most, row.at("uzawa_it_velocity"));
    }
  double gap = 1e300;
  for (unsigned int i = 0; i < particles.size(); ++i)
    for (unsigned int j = 0; j < i; ++j)
      gap = std::min(gap, (particles[i].center - particles[j].center).norm() - particles[i].radius -
                            particles[j].radius);
  // the contact force of the last step (lubrication and contact), as particles.csv writes it
  unsigned int acted = 0;
  for (const auto &row : dlmfd_tests::read_table("run/particles.csv"))
    if (row.at("time") > 0.2 - 1e-9 && (row.at("Fx_contact") != 0. || row.at("Fy_contact") != 0. || row.at("Fz_contact") != 0.))
      ++acted;
  out << particles.size() << " spheres, smallest gap " << dlmfd_tests::digits(gap, 4) << ", " << acted
      << " with a short-range force in the last step" << std::endl;
  for (unsigned int i = 0; i < particles.size(); ++i)
    {
      const auto &P = particles[i];
      out << "  " << i << ": x = " << dlmfd_tests::digits(P.center[0], 7) << ", " << dlmfd_tests::digits(P.center[1], 7)
          << ", " << dlmfd_tests::digits(P.center[2], 7) << "  U = " << dlmfd_tests::digits(P.velocity[0], 5) << ", "
          << dlmfd_tests::digits(P.velocity[1], 5) << ", " << dlmfd_tests::digits(P.velocity[2], 5)
          << "  omega = " << dlmfd_tests::digits(P.angular_velocity[0], 4) << ", "
          << dlmfd_tests::digits(P.angular_velocity[1], 4) << ", " << dlmfd_tests::digits(P.angular_velocity[2], 4)
          << std::endl;
    }
  out << "rigidity residual after every step < 1e-7: " << dlmfd_tests::yes_no(worst < 1e-7)
      << ", Uzawa iterations per step at most 400: " << dlmfd_tests::yes_no(most <= 400) << std::endl;
}
