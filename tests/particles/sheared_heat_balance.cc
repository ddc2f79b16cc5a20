// The heat balance of a sheared, conducting Couette cell with a free
// particle (prm/sheared_particle.prm shrunk to 4d x 4d at h = a/4, Pe = 0.2,
// k_r = 5, the coupled scheme): once the temperature has settled (t >= 8,
// about 2.5 diffusion times H^2 Pe), the heat that enters through the bottom
// plate leaves through the top one, -Nu_bottom = Nu_top to 0.5 % (the
// issue's tolerance), and the heat content stays put. The particle sits at
// the centre, away from the plates, so the plate flux with the solid's
// conductivity (k_e_contact) is the fluid's (k_e). The same digits on 1 and
// 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include <algorithm>
#include <cmath>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sheared_particle.prm"),
    {"geometry/length=4", "geometry/height=4", "geometry/cells per unit length=8", "particles/particles=2, 2, 0.5",
     "boundary conditions/bottom/wall velocity=-2, 0", "boundary conditions/top/wall velocity=2, 0",
     "boundary conditions/top/wall temperature=4", "initial conditions/velocity=y - 2; 0",
     "physics/Peclet number=0.2", "time/time step=0.01", "time/end time=12", "time/output interval=100", "output/output directory=run",
     "output/verbose=false"});
  Simulation<2> simulation(p, comm);
  simulation.run();

  double worst_balance = 0., contact_difference = 0., first_heat = 0., last_heat = 0., last_top = 0.;
  bool   first = true;
  for (const auto &row : dlmfd_tests::read_table("run/statistics.csv"))
    {
      if (row.at("time") < 8.)
        continue;
      const double q_bottom = -row.at("Nu_bottom"), q_top = row.at("Nu_top");
      worst_balance      = std::max(worst_balance, std::abs(q_bottom - q_top) / q_top);
      contact_difference = std::max(contact_difference, std::abs(row.at("k_e_contact") - row.at("k_e")));
      last_heat          = row.at("heat_content");
      last_top           = q_top;
      if (first)
        first_heat = last_heat;
      first = false;
    }
  out << "heat out at the top, t = 12: " << dlmfd_tests::digits(last_top, 4) << std::endl;
  out << "|heat in - heat out| / heat out over t = 8 .. 12 below 0.5 %: " << dlmfd_tests::yes_no(worst_balance < 5e-3)
      << ", below 1e-4: " << dlmfd_tests::yes_no(worst_balance < 1e-4) << std::endl;
  out << "heat content steady (relative change over t = 8 .. 12 below 1e-5): "
      << dlmfd_tests::yes_no(std::abs(last_heat - first_heat) < 1e-5 * std::abs(first_heat)) << std::endl;
  out << "k_e_contact = k_e (particle away from the plates): " << dlmfd_tests::yes_no(contact_difference < 1e-12)
      << std::endl;
}
