// A fixed sphere in a box periodic in all three directions, the fluid driven
// by a uniform body force (prm/sphere_array_stokes.prm: the simple cubic
// array at volume fraction c = 0.064, Stokes flow), on the coarse mesh h =
// a/4 (16^3 cells), run to its steady state. Checked: the force on the
// sphere is the momentum the body force puts into the cell, f L^3, to 1e-5
// (the rigidity multiplier holds all of it); it has no lateral force and no
// torque; the drag coefficient K = F / (6 pi mu a U), U the mean velocity
// over the cell, is within 4 % of Sangani & Acrivos (1982), 2.810 (measured
// +3.0 % at a/4; bench/sphere_array: a/8 and a/16). The same digits on 1
// and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_array_stokes.prm"),
    {"geometry/cells per unit length=16", "time/time step=5e-3", "time/end time=3", "output/output directory=run",
     "output/verbose=false"});
  Simulation<3>    simulation(p, comm);
  const RunSummary s        = simulation.run();
  const auto      *coupling = simulation.particle_coupling();
  const auto       d        = coupling->diagnostics()[0];
  const double     a        = coupling->particles()[0].radius;
  const double     mu       = 1. / p.physics.reynolds;
  const double     f        = 0.1; // the .prm's momentum source, f L^3 with L = 1
  const double     U        = s.last.at("mean_ux");
  const double     K        = d.force[0] / (6. * M_PI * mu * a * U);
  // Sangani & Acrivos (1982), the simple cubic array
  const double c    = 4. / 3. * M_PI * a * a * a;
  const double K_SA = 1. / (1. - 1.7601 * std::cbrt(c) + c - 1.5593 * c * c + 3.9799 * std::pow(c, 8. / 3.) -
                            3.0734 * std::pow(c, 10. / 3.));
  out << "c = " << dlmfd_tests::digits(c, 4) << ", h = a/" << dlmfd_tests::digits(a * p.geometry.cells_per_unit_length, 3)
      << ": steady " << dlmfd_tests::yes_no(s.steady) << " at t = " << dlmfd_tests::digits(s.last.at("time"), 3)
      << ", " << coupling->rigidity().coupling().n_dofs() << " multiplier DoFs" << std::endl;
  out << "  F_x = f L^3 to 1e-5: " << dlmfd_tests::yes_no(std::abs(d.force[0] - f) < 1e-5 * f)
      << ", |F_y|, |F_z|, |torque| < 1e-12: "
      << dlmfd_tests::yes_no(std::abs(d.force[1]) < 1e-12 && std::abs(d.force[2]) < 1e-12 && d.torque.norm() < 1e-12)
      << ", mean u_y, u_z < 1e-12: "
      << dlmfd_tests::yes_no(std::abs(s.last.at("mean_uy")) < 1e-12 && std::abs(s.last.at("mean_uz")) < 1e-12)
      << std::endl;
  out << "  U = " << dlmfd_tests::digits(U, 5) << ", K = " << dlmfd_tests::digits(K, 4) << " (Sangani & Acrivos "
      << dlmfd_tests::digits(K_SA, 4) << ", " << dlmfd_tests::digits(100. * (K / K_SA - 1.), 2)
      << " %), within 4 %: " << dlmfd_tests::yes_no(std::abs(K / K_SA - 1.) < 0.04) << std::endl;
}
