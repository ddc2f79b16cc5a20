// The differentially heated cube (prm/heated_cube_ra1e4.prm, dimension = 3,
// Ra = 1e4, Pr = 0.71) at h = 1/16 (dt = 1e-3), run to the steady state its
// tolerance defines, against the accurate 3D solution of Tric et al. (2000),
// tests/reference/heated_cube_3d.csv. The mean hot-wall Nusselt number must
// be within 2 % of it (the h^2 error of h = 1/16: -1.4 %, bench/heated_cube),
// the heat entering at the hot wall must leave at the cold one, the four
// adiabatic walls pass no heat, the divergence stays within the pressure
// solve's bound, and the pressure kernel filtered is the whole 3D one, 3n - 1
// modes (doc/method.md). The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::ifstream reference_table(dlmfd_tests::repository_file("tests/reference/heated_cube_3d.csv"));
  std::string   line;
  std::getline(reference_table, line); // header: Ra,Pr,Nu_mean,Nu_mean_fusegi_1991
  std::getline(reference_table, line);
  std::istringstream fields(line);
  std::vector<double> v;
  for (std::string f; std::getline(fields, f, ',');)
    v.push_back(std::stod(f));
  const double reference = v.at(2);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/heated_cube_ra1e4.prm"),
    {"geometry/cells per unit length=16", "time/time step=1e-3", "output/output directory=run",
     "output/write vtu=false", "output/verbose=false"});
  Simulation<3>    simulation(p, comm);
  const RunSummary s       = simulation.run();
  const double     nu_hot  = s.last.at("Nu_left");
  const double     nu_cold = -s.last.at("Nu_right");
  const double     error   = (nu_hot - reference) / reference;
  const double     h       = 1. / p.geometry.cells_per_unit_length;
  const double     divergence_bound =
    p.solvers.pressure_tolerance * std::sqrt(2. * s.last.at("kinetic_energy")) / (h * h);
  double adiabatic = 0.;
  for (const char *side : {"Nu_bottom", "Nu_top", "Nu_front", "Nu_back"})
    adiabatic = std::max(adiabatic, std::abs(s.last.at(side)));
  out << "Ra = 1e4, h = 1/" << p.geometry.cells_per_unit_length << ": steady " << dlmfd_tests::yes_no(s.steady)
      << " at t = " << dlmfd_tests::digits(s.last.at("time"), 3) << ", Nu_hot = " << dlmfd_tests::digits(nu_hot, 5)
      << " (Tric et al. " << reference << ", error " << dlmfd_tests::digits(100 * error, 2)
      << " %), within 2 %: " << dlmfd_tests::yes_no(std::abs(error) < 0.02) << std::endl;
  out << "  heat balance |Nu_hot - Nu_cold| / Nu_hot < 1e-3: "
      << dlmfd_tests::yes_no(std::abs(nu_hot - nu_cold) < 1e-3 * nu_hot)
      << ", adiabatic walls |Nu| < 1e-8: " << dlmfd_tests::yes_no(adiabatic < 1e-8)
      << ", max |div u| within the pressure solve's bound: "
      << dlmfd_tests::yes_no(s.last.at("max_div_u") < divergence_bound) << std::endl;
  out << "  pressure kernel filtered: " << simulation.flow().n_pressure_null_vectors() << " modes (3n - 1 = "
      << 3 * p.geometry.cells_per_unit_length - 1 << ")" << std::endl;
}
