// Effective conductivity without flow (paper Section 4.3.2), coarse: one
// particle in an 8d x 8d plate cell (phi = 0.0123), h = a/4, backward Euler
// to the steady state. Checks:
// - the conductivity coefficient c of (81)/(84) against the dilute limit
//   2(k_r - 1)/(k_r + 1) within 10 % (the error is first order in h: at
//   h = a/8 in the 16d x 16d cell it is -0.8 % for k_r = 5);
// - k_e of (83), from the heat flux through the top plate, equals
//   k_d = 1 + c phi, from the particle's boundary integral, to 1e-6 at the
//   steady state (the paper: "typically differs in the fourth digit");
// k_r = 5 by the coupled scheme, k_r = 0.1 by the simple scheme (where the
// coupled one cannot converge).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const auto &[kr, scheme, density] : std::vector<std::tuple<double, std::string, double>>{
         {5., "coupled", 1.1}, {0.1, "simple", 1.}})
    {
      ParameterHandler prm;
      Parameters::declare_parameters(prm);
      prm.parse_input_from_string(R"(
        subsection geometry
          set length = 8
          set height = 8
          set cells per unit length = 8
          set periodic in x = true
        end
        subsection physics
          set Reynolds number = 1
          set Peclet number   = 1
          set Grashof number  = 0
        end
        subsection finite element
          set temperature theta = 1
        end
        subsection boundary conditions
          subsection bottom
            set temperature = dirichlet
            set wall temperature = 0
          end
          subsection top
            set temperature = dirichlet
            set wall temperature = 8
          end
        end
        subsection initial conditions
          set temperature = y
        end
        subsection particles
          set particles = 4, 4, 0.5
          set motion = fixed
          set temperature condition = solid temperature
        end
        subsection time
          set time step = 1
          set end time = 200
          set output interval = 1000
          set steady state tolerance = 1e-9
        end
        subsection output
          set output directory = run
          set write vtu = false
          set verbose = false
        end)");
      prm.enter_subsection("particles");
      prm.set("conductivity ratio", kr);
      prm.set("density ratio", density);
      prm.set("solid temperature scheme", scheme);
      prm.leave_subsection();
      Parameters p;
      p.parse_parameters(prm);

      Simulation<2>    simulation(p, comm);
      const RunSummary s     = simulation.run();
      const double     c     = s.last.at("c");
      const double     limit = 2 * (kr - 1) / (kr + 1);
      out << "k_r = " << kr << " (" << scheme << "): c = " << dlmfd_tests::digits(c, 3) << ", dilute limit "
          << dlmfd_tests::digits(limit, 4) << ", within 10 %: " << dlmfd_tests::yes_no(std::abs(c - limit) < 0.1 * std::abs(limit))
          << "; |k_e - k_d| < 1e-6: " << dlmfd_tests::yes_no(std::abs(s.last.at("k_e") - s.last.at("k_d")) < 1e-6)
          << ", k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 5) << std::endl;
    }
}
