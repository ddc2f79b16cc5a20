// prm/sheared_suspension.prm shrunk to 20 random particles (phi = 0.314) in
// a Couette cell 10d x 5d at h = a/4, 200 steps of 0.005: particles in
// lubricated contact, each with its own temperature (k_r = 5, the coupled
// scheme). The run ends without an overlap beyond 0.05 a (the collision
// model's limit, which would stop it), the smallest gap at the output steps
// is printed, and the same digits come out on 1 and 2 ranks: positions,
// the plate-system diagnostics k_e, c, k_d and the heat content.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <fstream>
#include <map>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sheared_suspension.prm"),
    {"geometry/length=10", "geometry/height=5", "geometry/cells per unit length=8",
     "particles/random suspension/number of particles=20", "boundary conditions/bottom/wall velocity=-2.5, 0",
     "boundary conditions/top/wall velocity=2.5, 0", "boundary conditions/top/wall temperature=5",
     "initial conditions/velocity=y - 2.5; 0", "time/time step=0.005", "time/end time=1", "time/output interval=10",
     "output/output directory=run", "output/verbose=false"});
  Simulation<2>    simulation(p, comm);
  const RunSummary s         = simulation.run();
  const auto      &particles = simulation.particle_coupling()->particles();

  // the smallest gap between two particles and to a plate at the output steps, in radii
  std::map<double, std::vector<std::pair<Point<2>, double>>> rows;
  for (const auto &r : dlmfd_tests::read_table("run/particles.csv"))
    rows[r.at("step")].emplace_back(Point<2>(r.at("x"), r.at("y")), r.at("radius"));
  double gap = 1e300, wall = 1e300;
  for (const auto &[step, ps] : rows)
    for (unsigned int i = 0; i < ps.size(); ++i)
      {
        wall = std::min(wall, std::min(ps[i].first[1], p.geometry.height - ps[i].first[1]) / ps[i].second - 1);
        for (unsigned int j = 0; j < i; ++j)
          gap = std::min(gap, (p.geometry.separation(ps[i].first, ps[j].first).norm() - ps[i].second - ps[j].second) /
                                std::min(ps[i].second, ps[j].second));
      }
  out << s.steps << " steps, " << particles.size() << " particles, " << rows.size() << " output steps" << std::endl;
  out << "smallest gap " << dlmfd_tests::digits(gap, 3) << " a, to a plate " << dlmfd_tests::digits(wall, 3)
      << " a; no overlap beyond 0.05 a: " << dlmfd_tests::yes_no(gap > -0.05) << std::endl;
  for (unsigned int i = 0; i < particles.size(); i += 4)
    out << "  " << i << ": x = " << dlmfd_tests::digits(particles[i].center[0], 6) << ", "
        << dlmfd_tests::digits(particles[i].center[1], 6) << std::endl;
  out << "k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 4) << ", c = " << dlmfd_tests::digits(s.last.at("c"), 4)
      << ", k_d = " << dlmfd_tests::digits(s.last.at("k_d"), 4)
      << ", heat content = " << dlmfd_tests::digits(s.last.at("heat_content"), 6) << std::endl;
}
