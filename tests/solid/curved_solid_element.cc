// The solid elements on the paper's coarse mesh (issue 17): one particle in
// an 8d x 8d plate cell without flow, h = a/8, k_r = 5, the coupled scheme,
// backward Euler to the steady state. The cell is one period of a square
// array (the plates' images), so k_e has an exact value: Perrins et al. at
// phi = pi/256 (k_e - 1 = 1.649743e-2). Per element, k_e - 1 against it,
// with the tolerances of bench/interface_convergence (doc/verification.md):
// - polygon Q1, trapezoidal (the default): -3.54 %, here between -5 % and -2 %;
// - curved Q1, trapezoidal: -3.46 %, the same band; and the identity
//   k_e = k_d of (81)/(83) is lost (|k_e - k_d| = 1.8e-4 > 1e-5), because
//   the mapped Q1 space does not hold the linear functions;
// - curved Q2, Gauss: +1.40 %, within 2 %; k_e = k_d to 1e-6 again
//   (isoparametric Q2 holds them).
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  // Perrins et al.'s square array (../shared/reference/README.md) at k_r = 5
  const double phi = M_PI * 0.25 / 64., kr = 5., T = (1 + kr) / (1 - kr);
  const double reference =
    -2 * phi / (T + phi - 0.305827 * std::pow(phi, 4) * T / (T * T - 1.402958 * std::pow(phi, 8)) -
                0.013362 * std::pow(phi, 8) / T);
  out << "k_e - 1 of the cell's square array: " << dlmfd_tests::digits(reference, 7) << std::endl;

  struct Element
  {
    std::string element, rule;
    double      lowest, highest; // of the error in %
    bool        identity;        // k_e = k_d to 1e-6 (else: apart by more than 1e-5)
  };
  for (const auto &e : std::vector<Element>{{"polygon Q1", "trapezoidal", -5., -2., true},
                                            {"curved Q1", "trapezoidal", -5., -2., false},
                                            {"curved Q2", "gauss", -2., 2., true}})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/effective_conductivity_dilute.prm"),
        {"geometry/length=8", "geometry/height=8", "geometry/cells per unit length=16",
         "boundary conditions/top/wall temperature=8", "particles/particles=4, 4, 0.5",
         "particles/conductivity ratio=5", "particles/density ratio=1.1",
         "particles/solid temperature scheme=coupled", "particles/solid element=" + e.element,
         "particles/solid multiplier quadrature=" + e.rule, "time/output interval=1000",
         "output/output directory=run", "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s     = simulation.run();
      const double     k_e   = s.last.at("k_e"), k_d = s.last.at("k_d");
      const double     error = 100. * (k_e - 1. - reference) / reference;
      const double     gap   = std::abs(k_e - k_d);
      out << e.element << ", " << e.rule << ": k_e - 1 = " << dlmfd_tests::digits(k_e - 1., 5) << " ("
          << dlmfd_tests::digits(error, 3) << " %), in [" << e.lowest << ", " << e.highest
          << "] %: " << dlmfd_tests::yes_no(e.lowest < error && error < e.highest) << "; "
          << (e.identity ? "|k_e - k_d| < 1e-6: " : "|k_e - k_d| > 1e-5: ")
          << dlmfd_tests::yes_no(e.identity ? gap < 1e-6 : gap > 1e-5) << std::endl;
    }
}
