// The solid's excess conduction on the fluid's own gradient (`solid
// conduction = fluid gradient`, issue 17; coupled primal scheme), steady
// conduction without flow in prm/effective_conductivity_dilute.prm:
// - the dilute cell at the paper's mesh h = a/8 for k_r = 0.1 and 0.2, where
//   the solid mesh's conduction makes the steady operator indefinite: the
//   heat the particle carries, k_e - 1, within 1.5 % of the cell's exact
//   value (a square array of period 16d through the plates' images, Perrins
//   et al.'s closed form; measured -0.84 % and -0.99 %, first order in h:
//   bench/effective_conductivity, bench/interface_convergence), and k_e of
//   (83) equal to k_d of (81) to 1e-6 (both see the same gradient). The
//   solid mesh's conduction at k_r = 0.2: c 8.6 % above the dilute limit
//   (doc/verification.md section 9), checked as more than 5 % off;
// - the same particle (k_r = 0.2) centred on the periodic boundary x = 0,
//   a whole number of cells from x = 8, so that the mesh sees it alike:
//   the deficit's cells wrap round the box, and k_e is the same to 1e-10;
// - a particle touching the top plate (h = a/4, 100 steps, as
//   plate_contact_heat_balance): the deficit's heat on the plate's
//   Dirichlet rows is in k_e_contact, which balances the bottom plate to
//   0.5 % (measured 0.03 %), where the fluid's flux alone, k_e, misses it by
//   more than 0.5 % (0.8 %).
// The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

namespace
{
  /// Perrins et al.'s k_e of a square array (../shared/reference/README.md).
  double square_array(const double phi, const double kr)
  {
    const double T = (1 + kr) / (1 - kr);
    return 1 - 2 * phi / (T + phi - 0.305827 * std::pow(phi, 4) * T / (T * T - 1.402958 * std::pow(phi, 8)) -
                          0.013362 * std::pow(phi, 8) / T);
  }

  RunSummary run(const MPI_Comm comm, std::vector<std::string> settings)
  {
    for (const char *s : {"particles/solid temperature scheme=coupled primal", "time/output interval=1000",
                          "output/output directory=run", "output/verbose=false"})
      settings.emplace_back(s);
    const Parameters p =
      dlmfd_tests::case_parameters(dlmfd_tests::repository_file("prm/effective_conductivity_dilute.prm"), settings);
    Simulation<2> simulation(p, comm);
    return simulation.run();
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double phi = M_PI * 0.25 / 256.; // one particle of radius 1/2 in the 16 x 16 cell
  double       k_e_centred = 0.;
  for (const double kr : {0.1, 0.2})
    {
      const RunSummary s = run(comm, {"particles/conductivity ratio=" + dlmfd_tests::digits(kr, 6),
                                      "particles/solid conduction=fluid gradient"});
      k_e_centred        = s.last.at("k_e");
      const double cell  = square_array(phi, kr);
      const double error = (s.last.at("k_e") - cell) / (cell - 1);
      out << "k_r = " << kr << ", fluid gradient: k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 6)
          << ", k_e - 1 within 1.5 % of the cell's exact value: " << dlmfd_tests::yes_no(std::abs(error) < 0.015)
          << ", |k_e - k_d| < 1e-6: " << dlmfd_tests::yes_no(std::abs(s.last.at("k_e") - s.last.at("k_d")) < 1e-6)
          << std::endl;
    }
  {
    const RunSummary s = run(comm, {"particles/particles=0, 8, 0.5", "particles/conductivity ratio=0.2",
                                    "particles/solid conduction=fluid gradient"});
    out << "k_r = 0.2, centred on the periodic boundary: k_e as at x = 8 to 1e-10: "
        << dlmfd_tests::yes_no(std::abs(s.last.at("k_e") - k_e_centred) < 1e-10) << std::endl;
  }
  {
    const RunSummary s     = run(comm, {"particles/conductivity ratio=0.2"});
    const double     limit = 2 * (0.2 - 1) / (0.2 + 1);
    out << "k_r = 0.2, solid mesh: c more than 5 % off the dilute limit: "
        << dlmfd_tests::yes_no(std::abs(s.last.at("c") / limit - 1) > 0.05) << std::endl;
  }
  {
    const RunSummary s = run(comm, {"geometry/cells per unit length=8", "particles/particles=8, 15.47, 0.5",
                                    "particles/conductivity ratio=0.2", "particles/solid conduction=fluid gradient",
                                    "time/end time=100"});
    const double bottom = -s.last.at("Nu_bottom");
    out << "contact, k_r = 0.2: k_e = " << dlmfd_tests::digits(s.last.at("k_e"), 5)
        << ", k_e_contact = " << dlmfd_tests::digits(s.last.at("k_e_contact"), 5) << ", bottom plate "
        << dlmfd_tests::digits(bottom, 5) << "; k_e_contact within 0.5 % of the bottom plate: "
        << dlmfd_tests::yes_no(std::abs(s.last.at("k_e_contact") / bottom - 1) < 0.005)
        << ", k_e more than 0.5 % off: " << dlmfd_tests::yes_no(std::abs(s.last.at("k_e") / bottom - 1) > 0.005)
        << std::endl;
  }
}
