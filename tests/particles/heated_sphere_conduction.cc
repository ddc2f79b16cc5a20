// Steady conduction from a sphere at a fixed surface temperature
// (prm/heated_sphere_conduction.prm: a = 0.25 at T_b = 1 in the unit cube,
// the walls at the exact far field a/r, so that Nu = heat / (pi d) = 2
// exactly) on the coarse mesh h = a/4, the boundary multiplier lambda_T on
// the sphere's surface mesh. Checked: the heat the multiplier gives, Pe
// int lambda_T, leaves through the six walls (to 1e-8), equally through each
// (the cube's symmetry, 1e-10); Nu within 16 % of 2 (measured +14.6 % at
// a/4, +6.6 % at a/8, +3.0 % at a/16: first order, bench/heated_sphere_conduction);
// the L2 error of T against min(1, a/r) below 0.03 (measured 0.026). The same
// digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(dlmfd_tests::repository_file("prm/heated_sphere_conduction.prm"),
                                                    {"output/output directory=run", "output/verbose=false"});
  Simulation<3>    simulation(p, comm);
  const RunSummary s        = simulation.run();
  const auto      *coupling = simulation.particle_coupling();
  const double     heat     = coupling->diagnostics()[0].heat;
  const double     d        = 2. * coupling->particles()[0].radius;
  const double     Nu       = heat / (M_PI * d);
  double           walls = 0., spread = 0.;
  for (const char *side : {"Nu_left", "Nu_right", "Nu_bottom", "Nu_top", "Nu_front", "Nu_back"})
    {
      walls -= s.last.at(side); // each wall has unit area; Nu_side is its mean flux into the fluid
      spread = std::max(spread, std::abs(s.last.at(side) - s.last.at("Nu_left")));
    }
  out << "h = a/" << dlmfd_tests::digits(d / 2 * p.geometry.cells_per_unit_length, 3) << ": steady "
      << dlmfd_tests::yes_no(s.steady) << " at t = " << dlmfd_tests::digits(s.last.at("time"), 3) << ", "
      << coupling->surface_temperature()->coupling().n_dofs() << " surface multiplier nodes" << std::endl;
  out << "  heat out through the walls = heat of the sphere to 1e-8: "
      << dlmfd_tests::yes_no(std::abs(walls - heat) < 1e-8 * heat)
      << ", the six walls equal to 1e-10: " << dlmfd_tests::yes_no(spread < 1e-10 * heat) << std::endl;
  out << "  Nu = " << dlmfd_tests::digits(Nu, 4) << " (exact 2, " << dlmfd_tests::digits(100. * (Nu / 2. - 1.), 3)
      << " %), within 16 %: " << dlmfd_tests::yes_no(std::abs(Nu / 2. - 1.) < 0.16)
      << "; L2 error of T " << dlmfd_tests::digits(s.last.at("L2_error_temperature"), 2)
      << " < 0.03: " << dlmfd_tests::yes_no(s.last.at("L2_error_temperature") < 0.03) << std::endl;
}
