// A particle held fixed in a uniform flow (periodic in x, both walls moving
// with the flow, u = (1, 0) initially, Re = 10, no heat): after every
// particle step (51)+(53) the velocity at the rigidity multiplier points
// vanishes to the Uzawa tolerance, and the particle feels a drag along the
// flow and no lift or torque beyond round-off (the set-up is symmetric in y).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  ParameterHandler prm;
  Parameters::declare_parameters(prm);
  prm.parse_input_from_string(R"(
    subsection geometry
      set length = 2
      set height = 1
      set cells per unit length = 32
      set periodic in x = true
    end
    subsection physics
      set Reynolds number = 10
    end
    subsection boundary conditions
      subsection bottom
        set velocity = moving wall
        set wall velocity = 1, 0
      end
      subsection top
        set velocity = moving wall
        set wall velocity = 1, 0
      end
    end
    subsection initial conditions
      set velocity = 1; 0
    end
    subsection particles
      set particles = 1, 0.5, 0.2
      set uzawa tolerance = 1e-10
    end
    subsection time
      set time step = 2e-3
      set end time = 0.02
      set output interval = 1
    end
    subsection output
      set output directory = run
      set write vtu = false
      set verbose = false
    end)");
  Parameters p;
  p.parse_parameters(prm);

  Simulation<2> simulation(p, comm);
  simulation.setup();
  const RunSummary s        = simulation.run();
  const auto      *coupling = simulation.particle_coupling();
  Vector<double>   sampled;
  coupling->rigidity().coupling().sample(simulation.flow().velocity(), sampled);
  const auto &m     = coupling->rigidity().coupling().lumped_mass();
  double      max_u = 0;
  for (unsigned int j = 0; j < sampled.size(); ++j)
    max_u = std::max(max_u, std::abs(sampled(j) / m(j)));
  const auto d = coupling->diagnostics()[0];

  out << "steps " << s.steps << ": Uzawa iterations in the last step " << s.last.at("uzawa_it_velocity")
      << ", residual < 1e-10: " << dlmfd_tests::yes_no(s.last.at("uzawa_residual_velocity") < 1e-10) << std::endl;
  out << "max |u| at the multiplier points (U = 1) < 1e-8: " << dlmfd_tests::yes_no(max_u < 1e-8) << std::endl;
  out << "drag Fx = " << dlmfd_tests::digits(d.force[0], 4) << " > 0: " << dlmfd_tests::yes_no(d.force[0] > 0)
      << ", |Fy| / Fx < 1e-8: " << dlmfd_tests::yes_no(std::abs(d.force[1]) < 1e-8 * d.force[0])
      << ", |torque| / (a Fx) < 1e-8: " << dlmfd_tests::yes_no(std::abs(d.torque) < 1e-8 * 0.2 * d.force[0])
      << std::endl;
}
