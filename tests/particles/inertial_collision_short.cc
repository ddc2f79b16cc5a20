// An inertial kiss with collision model = soft contact: prm/drafting_kissing_tumbling.prm
// with heavy disks (rho_r = 1.5, dt = 2e-4) at h = 1/40 (a = 4 h), the upper disk started
// a radius above the lower one (and 1e-3 to the left) so that the pair kisses at t = 0.13,
// falls as a doublet and tumbles apart by t = 0.3. The surfaces touch (the soft contact
// acts: the smallest gap is an overlap), the overlap stays far below the contact limit
// (0.1 a), the pair separates again after the kiss by more than a radius (no locked
// pair), and the run ends without a stop. The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <cmath>
#include <map>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/drafting_kissing_tumbling.prm"),
    {"geometry/cells per unit length=40", "particles/density ratio=1.5", "particles/particles=0.999, 7.1, 0.1; 1, 6.8, 0.1",
     "particles/collisions/collision model=soft contact", "time/time step=2e-4", "time/end time=0.3",
     "output/output directory=run", "output/verbose=false", "time/output interval=5"});
  Simulation<2> simulation(p, comm);
  simulation.run();

  // the gap history from particles.csv (every 5 steps)
  std::map<double, std::map<int, std::map<std::string, double>>> at;
  for (const auto &row : dlmfd_tests::read_table("run/particles.csv"))
    at[row.at("time")][int(row.at("particle"))] = row;
  double smallest = 1e300, t_smallest = 0., after = -1e300, contact_force = 0.;
  for (const auto &[t, pair] : at)
    {
      const double gap = std::hypot(pair.at(0).at("x") - pair.at(1).at("x"), pair.at(0).at("y") - pair.at(1).at("y")) -
                         0.2;
      if (gap < smallest)
        {
          smallest   = gap;
          t_smallest = t;
        }
      contact_force = std::max(contact_force, std::abs(pair.at(0).at("Fy_contact")));
    }
  for (const auto &[t, pair] : at)
    if (t > t_smallest)
      after = std::max(after, std::hypot(pair.at(0).at("x") - pair.at(1).at("x"), pair.at(0).at("y") - pair.at(1).at("y")) -
                                0.2);
  const auto &particles = simulation.particle_coupling()->particles();
  out << "smallest gap " << dlmfd_tests::digits(smallest / 0.1, 3) << " a at t = " << dlmfd_tests::digits(t_smallest, 4)
      << ", the largest gap after it " << dlmfd_tests::digits(after / 0.1, 3) << " a" << std::endl;
  out << "the surfaces touched (gap < 0): " << dlmfd_tests::yes_no(smallest < 0.)
      << ", overlap below 0.05 a: " << dlmfd_tests::yes_no(smallest > -0.005)
      << ", the pair separated by more than a radius after the kiss: " << dlmfd_tests::yes_no(after > 0.1)
      << std::endl;
  out << "largest contact force on the upper disk " << dlmfd_tests::digits(contact_force, 3) << std::endl;
  for (unsigned int i = 0; i < particles.size(); ++i)
    out << "  " << i << ": x = " << dlmfd_tests::digits(particles[i].center[0], 6) << ", "
        << dlmfd_tests::digits(particles[i].center[1], 6) << "  U = " << dlmfd_tests::digits(particles[i].velocity[0], 4)
        << ", " << dlmfd_tests::digits(particles[i].velocity[1], 4)
        << "  omega = " << dlmfd_tests::digits(particles[i].angular_velocity, 4) << std::endl;
}
