// A neutrally buoyant particle (rho_r = 1, so K = 0 in (52) and the particle
// problem is a pure saddle point) in fluid at rest, under gravity, with the
// free-particle Uzawa elimination: nothing may move. After 50 steps the
// particle velocity, the multiplier force and the fluid velocity vanish to
// round-off (no spurious force from the multiplier), and the particle has not
// moved.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const std::string multiplier : {"disk mesh", "collocation elements"})
    {
      ParameterHandler prm;
      Parameters::declare_parameters(prm);
      prm.parse_input_from_string(R"(
        subsection geometry
          set length = 2
          set height = 2
          set cells per unit length = 16
        end
        subsection physics
          set Reynolds number = 10
          set Froude number   = 5
        end
        subsection particles
          set particles = 0.9, 1.1, 0.4, 0, 0, 0
          set motion = free
          set density ratio = 1
          set uzawa tolerance = 1e-10
        end
        subsection time
          set time step = 0.01
          set end time = 0.5
          set output interval = 50
        end
        subsection output
          set output directory = run
          set write vtu = false
          set verbose = false
        end)");
      prm.enter_subsection("particles");
      prm.set("rigidity multiplier", multiplier);
      prm.leave_subsection();
      Parameters p;
      p.parse_parameters(prm);

      Simulation<2> simulation(p, comm);
      const RunSummary s = simulation.run();
      const auto      &P = simulation.particle_coupling()->particles()[0];
      const auto       d = simulation.particle_coupling()->diagnostics()[0];
      out << multiplier << ": " << s.steps << " steps; |U| + |omega| < 1e-13: "
          << dlmfd_tests::yes_no(P.velocity.norm() + std::abs(P.angular_velocity) < 1e-13)
          << ", |F| < 1e-12: " << dlmfd_tests::yes_no(d.force.norm() + std::abs(d.torque) < 1e-12)
          << ", kinetic energy < 1e-24: " << dlmfd_tests::yes_no(s.last.at("kinetic_energy") < 1e-24)
          << ", centre moved < 1e-14: "
          << dlmfd_tests::yes_no((P.center - Point<2>(0.9, 1.1)).norm() < 1e-14) << std::endl;
    }
}
