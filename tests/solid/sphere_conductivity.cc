// The solid temperature in 3D: prm/effective_conductivity_sphere.prm (a simple cubic array of
// spheres, phi = 0.0654, between two plates) at h = a/8, to the steady state, against
// Maxwell-Garnett's k_e = 1 + 3 beta phi / (1 - beta phi), beta = (k_r - 1)/(k_r + 2), exact for a
// cubic array up to O(phi^{10/3}). k_r = 5 by the coupled scheme with the default solid element
// (polygon Q1: the inscribed polyhedron, k_e - 1 about 14 % low at a/8, first order in h:
// bench/sphere_conductivity) and with curved Q2 (about 4 % high); k_r = 0.5 by the simple scheme
// (about 7 % of |k_e - 1| high). In each: k_e of (83) from the top plate's flux equals k_d = 1 + c
// phi from the spheres' boundary integrals (the volume fraction) to 1e-6.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>
#include <tuple>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double phi = 4. / 3. * M_PI * 0.125 / 8.;
  for (const auto &[kr, scheme, density, element, tolerance] :
       std::vector<std::tuple<double, std::string, double, std::string, double>>{
         {5., "coupled", 1.1, "polygon Q1", 0.16}, {5., "coupled", 1.1, "curved Q2", 0.06}, {0.5, "simple", 1., "polygon Q1", 0.1}})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/effective_conductivity_sphere.prm"),
        {"particles/conductivity ratio=" + dlmfd_tests::digits(kr, 6),
         "particles/density ratio=" + dlmfd_tests::digits(density, 6), "particles/solid temperature scheme=" + scheme,
         "particles/solid element=" + element, "time/output interval=1000", "output/output directory=run",
         "output/verbose=false"});
      Simulation<3>    simulation(p, comm);
      const RunSummary s         = simulation.run();
      const double     beta      = (kr - 1) / (kr + 2);
      const double     reference = 1 + 3 * beta * phi / (1 - beta * phi);
      const double     k_e       = s.last.at("k_e");
      const double     error     = (k_e - reference) / std::abs(reference - 1);
      out << "k_r = " << kr << " (" << scheme << ", " << element << "): k_e = " << dlmfd_tests::digits(k_e, 5)
          << ", Maxwell-Garnett " << dlmfd_tests::digits(reference, 5) << ", k_e - 1 off by "
          << dlmfd_tests::digits(100 * error, 2) << " % (within " << 100 * tolerance
          << " %: " << dlmfd_tests::yes_no(std::abs(error) < tolerance)
          << "); |k_e - k_d| < 1e-6: " << dlmfd_tests::yes_no(std::abs(k_e - s.last.at("k_d")) < 1e-6) << std::endl;
    }
}
