// A short sheared suspension: prm/particle_scaling.prm shrunk to a periodic
// Couette cell 8 x 4 at h = a/4 with 10 random free particles (area fraction
// 0.25) and the lubrication collision model, 20 steps; then with soft
// contact (12 x 4, 8 particles), whose sub-steps integrate each of the 3
// clusters of particles on one rank. The same digits on 1 and 2 ranks (the .output files are identical):
// the random placement, the particle step (the Uzawa CG on the assembled A,
// the CG on the velocities) and the collision sub-steps do not depend on the
// partition. Also: the rigidity
// constraint after every step, and the largest Uzawa count.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <fstream>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  // the case with the lubrication model (Section 3.3), then with soft contact in a longer cell
  // with 8 particles, where the sub-steps see 3 clusters, which the ranks share out
  for (const std::string model : {"lubrication", "soft contact"})
    {
      const bool        soft = model == "soft contact";
      const std::string run  = soft ? "run_soft_contact" : "run";
      const Parameters  p   = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/particle_scaling.prm"),
        {soft ? "geometry/length=12" : "geometry/length=8", "geometry/height=4", "geometry/cells per unit length=8",
         "boundary conditions/bottom/wall velocity=-2, 0", "boundary conditions/top/wall velocity=2, 0",
         "initial conditions/velocity=y - 2; 0",
         soft ? "particles/random suspension/number of particles=8" : "particles/random suspension/number of particles=10",
         "particles/random suspension/seed=3", "time/time step=0.005", "time/end time=0.1",
         "particles/collisions/collision model=" + model, "output/output directory=" + run, "output/verbose=false"});
      Simulation<2> simulation(p, comm);
      simulation.run();
      const auto &particles = simulation.particle_coupling()->particles();

      double worst = 0, most = 0;
      for (const auto &row : dlmfd_tests::read_table(run + "/statistics.csv"))
        {
          worst = std::max(worst, row.at("uzawa_residual_velocity"));
          most  = std::max(most, row.at("uzawa_it_velocity"));
        }
      double gap = 1e300;
      for (unsigned int i = 0; i < particles.size(); ++i)
        for (unsigned int j = 0; j < i; ++j)
          gap = std::min(gap, p.geometry.separation(particles[i].center, particles[j].center).norm() -
                                particles[i].radius - particles[j].radius);
      if (model != "lubrication")
        out << "collision model = " << model << ":" << std::endl;
      out << particles.size() << " particles, smallest gap " << dlmfd_tests::digits(gap, 4) << std::endl;
      for (unsigned int i = 0; i < particles.size(); ++i)
        out << "  " << i << ": x = " << dlmfd_tests::digits(particles[i].center[0], 7) << ", "
            << dlmfd_tests::digits(particles[i].center[1], 7)
            << "  U = " << dlmfd_tests::digits(particles[i].velocity[0], 5) << ", "
            << dlmfd_tests::digits(particles[i].velocity[1], 5)
            << "  omega = " << dlmfd_tests::digits(particles[i].angular_velocity, 5) << std::endl;
      out << "rigidity residual after every step < 1e-7: " << dlmfd_tests::yes_no(worst < 1e-7)
          << ", Uzawa iterations per step at most 400: " << dlmfd_tests::yes_no(most <= 400) << std::endl;
    }
}
