// periodic_crossing turned by 90 degrees in a fully periodic box (periodic
// in x and in y, no walls): the particle of tests/particles/prm/periodic_crossing.prm
// carried by the uniform flow u = (0, 1) from y = 3.605 across y = H = 4
// (at t = 0.395), against the same run in a box twice as high, where it does
// not cross. Row by row of particles.csv: the position is the unwrapped one
// modulo H, and velocity, hydrodynamic force and heat to the fluid are the
// same, so they are continuous across the crossing of the top/bottom
// periodic boundary.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <cmath>
#include <map>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::vector<std::vector<std::map<std::string, double>>> runs;
  for (const double height : {4., 8.})
    {
      const Parameters p = dlmfd_tests::case_parameters(
        SOURCE_DIR "/prm/periodic_crossing.prm",
        {"geometry/length=2", "geometry/height=" + std::to_string(height), "geometry/periodic in y=true",
         "initial conditions/velocity=0; 1", "particles/particles=1, 3.605, 0.25, 0, 1, 0, 1"});
      Simulation<2> simulation(p, comm);
      simulation.run();
      MPI_Barrier(comm);
      runs.push_back(dlmfd_tests::read_table("run/particles.csv"));
      MPI_Barrier(comm);
    }
  const auto  &wrapped = runs[0], &unwrapped = runs[1];
  double       position = 0, velocity = 0, force = 0, heat = 0, heat_scale = 0;
  unsigned int crossing = 0, straddling = 0;
  for (unsigned int i = 0; i < wrapped.size(); ++i)
    {
      const auto  &w  = wrapped[i], &u = unwrapped[i];
      const double dy = std::abs(w.at("y") - std::fmod(u.at("y"), 4.));
      position        = std::max(position, std::min(dy, 4. - dy) + std::abs(w.at("x") - u.at("x")));
      velocity = std::max({velocity, std::abs(w.at("ux") - u.at("ux")), std::abs(w.at("uy") - u.at("uy")),
                           std::abs(w.at("omega") - u.at("omega"))});
      force    = std::max({force, std::abs(w.at("Fx") - u.at("Fx")), std::abs(w.at("Fy") - u.at("Fy"))});
      heat       = std::max(heat, std::abs(w.at("heat") - u.at("heat")));
      heat_scale = std::max(heat_scale, std::abs(u.at("heat")));
      if (i > 0 && w.at("y") < wrapped[i - 1].at("y"))
        crossing = i;
      if (w.at("y") + 0.25 > 4. || w.at("y") - 0.25 < 0.)
        ++straddling;
    }
  out << wrapped.size() << " rows; the particle crosses y = H at row " << crossing << " (t = "
      << dlmfd_tests::digits(wrapped[crossing].at("time"), 3) << ") and straddles it in " << straddling << " rows"
      << std::endl;
  out << "y at the end: " << dlmfd_tests::digits(wrapped.back().at("y"), 6) << " (unwrapped "
      << dlmfd_tests::digits(unwrapped.back().at("y"), 6) << "), U_y = " << dlmfd_tests::digits(wrapped.back().at("uy"), 6)
      << std::endl;
  out << "heat to the fluid at the end: " << dlmfd_tests::digits(wrapped.back().at("heat"), 4) << std::endl;
  out << "wrapped vs unwrapped, every row: position < 1e-9: " << dlmfd_tests::yes_no(position < 1e-9)
      << ", velocity < 1e-9: " << dlmfd_tests::yes_no(velocity < 1e-9) << ", force < 1e-6: "
      << dlmfd_tests::yes_no(force < 1e-6) << ", heat < 1e-6 of its largest value: "
      << dlmfd_tests::yes_no(heat < 1e-6 * heat_scale) << std::endl;
}
