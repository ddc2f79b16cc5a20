// Differentially heated square cavity against de Vahl Davis (1983), Pr = 0.71:
// the cases prm/heated_cavity_ra1e3.prm and prm/heated_cavity_ra1e5.prm as
// committed (h = 1/64), run to the steady state their tolerance defines. The
// mean hot-wall Nusselt number must be within 1 % of the reference, and the
// heat entering at the hot wall must leave at the cold wall.
#include <dlmfd/simulation/simulation.h>

#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dlmfd;

namespace
{
  /// Nu_mean of de Vahl Davis at Rayleigh number @p ra, from the reference table.
  double reference_nusselt(const double ra)
  {
    std::ifstream in(dlmfd_tests::repository_file("tests/reference/de_vahl_davis_1983.csv"));
    std::string   line;
    std::getline(in, line); // header: Ra,Pr,Nu_mean,...
    while (std::getline(in, line))
      {
        std::istringstream s(line);
        std::string        field;
        std::vector<double> v;
        while (std::getline(s, field, ','))
          v.push_back(std::stod(field));
        if (std::abs(v[0] - ra) < 1e-6 * ra)
          return v[2];
      }
    throw std::runtime_error("no reference for this Rayleigh number");
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  for (const auto &[name, ra] : std::vector<std::pair<std::string, double>>{{"ra1e3", 1e3}, {"ra1e5", 1e5}})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/heated_cavity_" + name + ".prm"),
        {"output/output directory=run_" + name, "output/write vtu=false", "output/verbose=false"});
      Simulation<2>    simulation(p, comm);
      const RunSummary s         = simulation.run();
      const double     nu_hot    = s.last.at("Nu_left");
      const double     nu_cold   = -s.last.at("Nu_right");
      const double     reference = reference_nusselt(ra);
      const double     error     = (nu_hot - reference) / reference;
      // div u* = -dt r / |K| for the residual r of (55), and CG stops at
      // |r| <= tol |u#| h^(dim-1) / dt: max |div u| <= tol |u#| / h, with
      // |u#| ~ sqrt(2 E_kin) / h for the nodal values (1.2e-5 at Ra = 1e5)
      const double h                = 1. / p.geometry.cells_per_unit_length;
      const double divergence_bound =
        p.solvers.pressure_tolerance * std::sqrt(2. * s.last.at("kinetic_energy")) / (h * h);
      out << "Ra = " << dlmfd_tests::digits(ra, 3) << ", h = 1/" << p.geometry.cells_per_unit_length
          << ": steady " << dlmfd_tests::yes_no(s.steady) << ", Nu_hot = " << dlmfd_tests::digits(nu_hot, 4)
          << " (de Vahl Davis " << reference << ", error " << dlmfd_tests::digits(100 * error, 2)
          << " %), within 1 %: " << dlmfd_tests::yes_no(std::abs(error) < 0.01) << std::endl;
      out << "  heat balance |Nu_hot - Nu_cold| / Nu_hot < 1e-4: "
          << dlmfd_tests::yes_no(std::abs(nu_hot - nu_cold) < 1e-4 * nu_hot)
          << ", adiabatic walls |Nu| < 1e-8: "
          << dlmfd_tests::yes_no(std::abs(s.last.at("Nu_bottom")) < 1e-8 && std::abs(s.last.at("Nu_top")) < 1e-8)
          << ", max |div u| within the pressure solve's bound: "
          << dlmfd_tests::yes_no(s.last.at("max_div_u") < divergence_bound) << std::endl;
    }
}
