// A sphere (rho_r = 1.5, a = 4.8 h, the Gauss multiplier rule of the collision cases) released a
// fifth of a radius above the bottom of a closed box settles onto it and comes to rest there:
// collision model = soft contact in 3D, with the lubrication correction the mesh misses (the
// sphere columns of the calibration table) and the contact law. The run ends without an overlap
// stop; the sphere comes to rest (|U| below 1e-3 of its Stokes velocity) on its contact with the
// wall (an overlap below the contact overlap limit 0.1 a), its buoyant weight (rho_r - 1) |P| Fr
// carried to 1 % by the resolved fluid force and the short-range force together, nearly all of it
// by the contact. The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double     a = 0.3, Re = 10., Fr = 10., rho_r = 1.5, h = 1. / 16;
  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/sphere_array_stokes.prm"),
    {"geometry/cells per unit length=16", "geometry/periodic in x=false", "geometry/periodic in y=false",
     "geometry/periodic in z=false", "physics/Reynolds number=10", "physics/Froude number=10",
     "physics/gravity direction=0, -1, 0", "sources/momentum source=0; 0; 0", "time/time step=5e-3",
     "time/end time=4", "time/output interval=1", "time/steady state tolerance=0", "particles/motion=free",
     "particles/density ratio=1.5", "particles/particles=0.5, 0.36, 0.5, 0.3", "particles/multiplier quadrature=gauss",
     "particles/collisions/collision model=soft contact", "output/output directory=run", "output/verbose=false"});
  Simulation<3> simulation(p, comm);
  simulation.run();
  const auto   particles = dlmfd_tests::read_table("run/particles.csv");
  const double V         = 4. / 3. * M_PI * a * a * a;
  const double weight    = (rho_r - 1.) * V * Fr;
  const double U_stokes  = 2. / 9. * (rho_r - 1.) * Fr * a * a * Re; // unbounded, for the scale
  const auto  &last      = particles.back();
  double       fastest = 0., gap_of_fastest = 0., deepest = 1.;
  for (const auto &r : particles)
    {
      const double gap = r.at("y") - a;
      if (-r.at("uy") > fastest)
        {
          fastest        = -r.at("uy");
          gap_of_fastest = gap;
        }
      deepest = std::min(deepest, gap);
    }
  const double U = std::sqrt(std::pow(last.at("ux"), 2) + std::pow(last.at("uy"), 2) + std::pow(last.at("uz"), 2));
  const double carried = last.at("Fy") + last.at("Fy_contact");
  out << particles.size() << " steps, a/h = " << a / h << ": the largest speed " << dlmfd_tests::digits(fastest / U_stokes, 3)
      << " U_Stokes at the gap " << dlmfd_tests::digits(gap_of_fastest / h, 3) << " h" << std::endl;
  out << "  at t = " << last.at("time") << ": |U| < 1e-3 U_Stokes: " << dlmfd_tests::yes_no(U < 1e-3 * U_stokes)
      << "; in contact: " << dlmfd_tests::yes_no(last.at("y") < a) << ", the deepest overlap "
      << dlmfd_tests::digits(-deepest / a, 2) << " a (below the limit 0.1 a: "
      << dlmfd_tests::yes_no(-deepest < 0.1 * a) << ")" << std::endl;
  out << "  (resolved + short-range force) / buoyant weight " << dlmfd_tests::digits(carried / weight, 4)
      << " (to 1 %: " << dlmfd_tests::yes_no(std::abs(carried / weight - 1.) < 0.01) << "), the short-range force's share "
      << dlmfd_tests::digits(last.at("Fy_contact") / weight, 2) << "; lateral |F| < 1e-9 weight: "
      << dlmfd_tests::yes_no(std::abs(last.at("Fx_contact")) + std::abs(last.at("Fz_contact")) < 1e-9 * weight)
      << std::endl;
}
