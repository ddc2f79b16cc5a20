// An inertial sphere-wall collision with collision model = soft contact in 3D:
// prm/sphere_wall_collision.prm coarse (h = a/4, rho_r = 8, Re = 100), the sphere thrown at the
// bottom wall from a radius above it at the speed 1. It reaches the wall at U_in (at the gap
// a/4, before the film has slowed it), the surfaces touch (the smallest gap is an overlap, far
// below the contact limit 0.1 a), it rebounds with U_out (the largest speed away from the wall),
// and the run ends without a stop. e/e_dry = U_out/(U_in e_dry) against the experiments' fit
// exp(-35/St) (Legendre et al. 2006, of Joseph et al. 2001 and Gondret et al. 2002; their scatter
// about the fit is about 0.1): within 0.15. The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double     a = 0.5, rho_r = 8., Re = 100., e_dry = 0.97;
  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_wall_collision.prm"),
    {"geometry/cells per unit length=8", "time/end time=1.5", "output/output directory=run", "output/verbose=false"});
  Simulation<3> simulation(p, comm);
  simulation.run();
  const auto   rows = dlmfd_tests::read_table("run/particles.csv");
  unsigned int lowest = 0;
  for (unsigned int i = 0; i < rows.size(); ++i)
    if (rows[i].at("y") < rows[lowest].at("y"))
      lowest = i;
  unsigned int first = lowest;
  for (unsigned int i = 0; i < lowest; ++i)
    if (rows[i].at("y") - a < 0.25 * a)
      {
        first = i;
        break;
      }
  const double U_in = -rows[first].at("uy");
  double       U_out = 0.;
  for (unsigned int i = lowest; i < rows.size(); ++i)
    U_out = std::max(U_out, rows[i].at("uy"));
  const double St = rho_r * U_in * 2 * a * Re / 9, e = U_out / U_in / e_dry, fit = std::exp(-35. / St);
  const double overlap = a - rows[lowest].at("y");
  out << "U_in " << dlmfd_tests::digits(U_in, 3) << " (St " << dlmfd_tests::digits(St, 3) << "), U_out "
      << dlmfd_tests::digits(U_out, 3) << ": e/e_dry " << dlmfd_tests::digits(e, 3) << " against exp(-35/St) "
      << dlmfd_tests::digits(fit, 3) << " (within 0.15: " << dlmfd_tests::yes_no(std::abs(e - fit) < 0.15) << ")"
      << std::endl;
  out << "the surfaces touched: " << dlmfd_tests::yes_no(overlap > 0.) << ", the overlap "
      << dlmfd_tests::digits(overlap / a, 2) << " a below the limit 0.1 a: " << dlmfd_tests::yes_no(overlap < 0.1 * a)
      << "; lateral speed < 1e-12: "
      << dlmfd_tests::yes_no(std::abs(rows.back().at("ux")) + std::abs(rows.back().at("uz")) < 1e-12) << std::endl;
}
