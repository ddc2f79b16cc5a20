// The paper's random force (86)-(88) on a free sphere in 3D
// (prm/sphere_array_stokes.prm without its body force, a neutrally buoyant
// sphere, brownian model = particle force, 8^3 cells, 10 steps): the force
// of each step in particles.csv is sqrt(2 k_B T xi / dt) Psi with k_B T =
// rho_r |P| (87) and Psi the (seed, step, particle) Gaussians of
// BrownianForce, in all three components (to 1e-10: the CSV's digits); the
// momentum of the cell is the sum of the impulses F dt to 1e-3 (measured
// 1.5e-4: the convective term's defect, sphere_impulse.cc, at |U| up to
// 0.7); the same digits on 1 and 2 ranks.
#include <dlmfd/particles/brownian_force.h>
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double     dt = 5e-3, Re = 1., friction = 6., a = 0.24814;
  const Parameters p  = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_array_stokes.prm"),
    {"geometry/cells per unit length=8", "time/time step=5e-3", "time/end time=0.05", "time/output interval=1",
      "particles/motion=free", "particles/density ratio=1", "sources/momentum source=0; 0; 0",
      "particles/brownian motion/brownian model=particle force", "particles/brownian motion/friction constant=6",
      "particles/brownian motion/seed=4", "output/output directory=run", "output/verbose=false"});
  Simulation<3> simulation(p, comm);
  simulation.run();
  const auto   statistics = dlmfd_tests::read_table("run/statistics.csv");
  const auto   particles  = dlmfd_tests::read_table("run/particles.csv");
  const double V          = 4. / 3. * M_PI * a * a * a;
  const double scale      = std::sqrt(2. * V * friction / Re / dt); // rho_r = 1
  double       worst_force = 0., worst_momentum = 0., smallest = 1e300;
  Tensor<1, 3> impulse;
  for (unsigned int n = 0; n < particles.size(); ++n)
    {
      const unsigned int step = static_cast<unsigned int>(particles[n].at("step"));
      const Tensor<1, 3> psi  = BrownianForce::gaussian<3>(4, step, 0);
      Tensor<1, 3>       momentum;
      for (unsigned int d = 0; d < 3; ++d)
        {
          const std::string c = std::string(1, "xyz"[d]);
          const double      F = particles[n].at("F" + c + "_applied");
          worst_force         = std::max(worst_force, std::abs(F - scale * psi[d]) / scale);
          smallest            = std::min(smallest, std::abs(F) / scale);
          impulse[d] += F * dt;
          momentum[d] = statistics[n].at("mean_u" + c); // rho_r = 1: the sphere's momentum is the fluid's
        }
      worst_momentum = std::max(worst_momentum, (momentum - impulse).norm() / impulse.norm());
    }
  out << particles.size() << " steps: the applied force is sqrt(2 rho_r |P| xi / dt) Psi(seed, step) to 1e-10: "
      << dlmfd_tests::yes_no(worst_force < 1e-10) << ", every component nonzero: "
      << dlmfd_tests::yes_no(smallest > 1e-6) << std::endl;
  out << "  momentum of the cell = sum of F dt to 1e-3: " << dlmfd_tests::yes_no(worst_momentum < 1e-3)
      << ", final sphere velocity (" << dlmfd_tests::digits(particles.back().at("ux"), 4) << ", "
      << dlmfd_tests::digits(particles.back().at("uy"), 4) << ", " << dlmfd_tests::digits(particles.back().at("uz"), 4)
      << ")" << std::endl;
}
