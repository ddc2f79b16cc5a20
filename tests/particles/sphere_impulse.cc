// A free sphere (rho_r = 2) in a box periodic in x, y and z
// (prm/sphere_array_stokes.prm without its body force, 16^3 cells, the
// sphere off the centre) set moving by an impulse P along (1, 2, -1.5) at
// t = 0: the six rigid-body unknowns of the sphere in the multiplier
// sub-problem (51)-(53). Nothing acts from outside, so the momentum of the
// whole cell, int u + (rho_r - 1) V U (the fictitious fluid inside the
// sphere moves with it), stays P: after the first step to round-off (1e-10), and to
// 1e-5 of P over 20 steps (the convective form of u . grad u is not
// conservative; its defect, 2e-6 of P here, scales with |P|). The sphere
// slows down along P and barely turns.
// The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Tensor<1, 3> P({1e-3, 2e-3, -1.5e-3});
  const Parameters   p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_array_stokes.prm"),
    {"geometry/cells per unit length=16", "time/time step=5e-3", "time/end time=0.1", "time/output interval=1",
       "particles/motion=free", "particles/density ratio=2", "sources/momentum source=0; 0; 0",
       "particles/impulse=1e-3, 2e-3, -1.5e-3", "particles/particles=0.45, 0.52, 0.56, 0.24814",
       "output/output directory=run", "output/verbose=false"});
  Simulation<3> simulation(p, comm);
  simulation.run();
  const auto   statistics = dlmfd_tests::read_table("run/statistics.csv");
  const auto   particles  = dlmfd_tests::read_table("run/particles.csv");
  const double a          = 0.24814;
  const double V          = 4. / 3. * M_PI * a * a * a;
  double       first = 0., worst = 0., spin = 0.;
  for (unsigned int n = 0; n < statistics.size(); ++n)
    {
      Tensor<1, 3> momentum;
      for (unsigned int d = 0; d < 3; ++d)
        {
          const std::string c = std::string(1, "xyz"[d]);
          momentum[d] = statistics[n].at("mean_u" + c) + (p.particles.density_ratio - 1.) * V * particles[n].at("u" + c);
          spin        = std::max(spin, std::abs(particles[n].at("omega_" + c)));
        }
      const double defect = (momentum - P).norm() / P.norm();
      if (n == 0)
        first = defect;
      worst = std::max(worst, defect);
    }
  Tensor<1, 3> U_first, U_last;
  for (unsigned int d = 0; d < 3; ++d)
    {
      const std::string c = std::string(1, "xyz"[d]);
      U_first[d]          = particles.front().at("u" + c);
      U_last[d]           = particles.back().at("u" + c);
    }
  out << statistics.size() << " steps: momentum of the cell = P after the first step to 1e-10: "
      << dlmfd_tests::yes_no(first < 1e-10) << ", over all steps to 1e-5: " << dlmfd_tests::yes_no(worst < 1e-5)
      << std::endl;
  out << "  |U| after 1 step " << dlmfd_tests::digits(U_first.norm(), 4) << ", after 20 "
      << dlmfd_tests::digits(U_last.norm(), 4) << "; U along P to 1e-2: "
      << dlmfd_tests::yes_no((U_last / U_last.norm() - P / P.norm()).norm() < 1e-2)
      << "; max |omega| < 0.1 |U_first| / a: " << dlmfd_tests::yes_no(spin < 0.1 * U_first.norm() / a) << std::endl;
}
