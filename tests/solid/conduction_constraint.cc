// Pure conduction through a particle with its own temperature (no flow, no
// gravity): a particle with k_r = 5 held between a cold bottom plate
// (T = 0) and a hot top plate (T = 4), periodic in x, from the linear
// profile T = y. The constraint (65) must hold: T_s equals the fluid
// temperature at the multiplier points, max_j |(C^T T_f - D T_s)_j| / m_j
// (for the trapezoidal rule: |T_f(x_j) - T_s(x_j)| at the solid nodes) below
// 1e-8 after the last step, for the coupled scheme with both rules and for
// the simple scheme (which sets T_s = T_f there, (66)-(67); its explicit
// solid conduction needs the smaller time step here, Pe = 1).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const auto &[scheme, rule] : std::vector<std::pair<std::string, std::string>>{
         {"coupled", "trapezoidal"}, {"coupled", "gauss"}, {"simple", "trapezoidal"}})
    {
      ParameterHandler prm;
      Parameters::declare_parameters(prm);
      prm.parse_input_from_string(R"(
        subsection geometry
          set length = 4
          set height = 4
          set cells per unit length = 8
          set periodic in x = true
        end
        subsection physics
          set Reynolds number = 1
          set Peclet number   = 1
          set Grashof number  = 0
        end
        subsection boundary conditions
          subsection bottom
            set temperature = dirichlet
            set wall temperature = 0
          end
          subsection top
            set temperature = dirichlet
            set wall temperature = 4
          end
        end
        subsection initial conditions
          set temperature = y
        end
        subsection particles
          set particles = 2.03, 1.98, 0.5
          set motion = fixed
          set temperature condition = solid temperature
          set density ratio = 1.1
          set conductivity ratio = 5
          set uzawa tolerance = 1e-12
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
      prm.set("solid temperature scheme", scheme);
      prm.set("solid multiplier quadrature", rule);
      prm.leave_subsection();
      if (scheme == "simple")
        {
          prm.enter_subsection("time");
          prm.set("time step", "0.001");
          prm.set("end time", "0.05");
          prm.leave_subsection();
        }
      Parameters p;
      p.parse_parameters(prm);

      Simulation<2>    simulation(p, comm);
      const RunSummary s      = simulation.run();
      const auto      &solid  = *simulation.particle_coupling()->solid_temperature();
      const double     defect = solid.constraint_defect(simulation.temperature().temperature());
      const double     mean   = solid.mean_temperature()[0];
      out << scheme << ", " << rule << ": " << s.steps << " steps; |T_f - T_s| at the multiplier points < 1e-8: "
          << dlmfd_tests::yes_no(defect < 1e-8) << ", mean T_s = " << dlmfd_tests::digits(mean, 4) << std::endl;
    }
}
