// A particle carried across the periodic boundary x = L by a uniform flow
// (tests/particles/prm/periodic_crossing.prm: it starts at x = 3.605 in a
// box of length 4 and crosses at t = 0.395, straddling the boundary from
// t = 0.145 to 0.645), against the same run in a box twice as long, where it does not
// cross. Row by row of particles.csv: the position is the unwrapped one
// modulo L, and velocity, hydrodynamic force and heat to the fluid are the
// same, so they are continuous across the crossing.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <fstream>
#include <map>

using namespace dlmfd;


int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  std::vector<std::vector<std::map<std::string, double>>> runs;
  for (const double length : {4., 8.})
    {
      const Parameters p = dlmfd_tests::case_parameters(SOURCE_DIR "/prm/periodic_crossing.prm",
                                                        {"geometry/length=" + std::to_string(length)});
      Simulation<2> simulation(p, comm);
      simulation.run();
      MPI_Barrier(comm);
      runs.push_back(dlmfd_tests::read_table("run/particles.csv"));
      MPI_Barrier(comm);
    }
  const auto &wrapped = runs[0], &unwrapped = runs[1];
  double      position = 0, velocity = 0, force = 0, heat = 0, heat_scale = 0;
  unsigned int crossing = 0, straddling = 0;
  for (unsigned int i = 0; i < wrapped.size(); ++i)
    {
      const auto &w = wrapped[i], &u = unwrapped[i];
      const double dx = std::abs(w.at("x") - std::fmod(u.at("x"), 4.));
      position        = std::max(position, std::min(dx, 4. - dx) + std::abs(w.at("y") - u.at("y")));
      velocity = std::max({velocity, std::abs(w.at("ux") - u.at("ux")), std::abs(w.at("uy") - u.at("uy")),
                           std::abs(w.at("omega") - u.at("omega"))});
      force    = std::max({force, std::abs(w.at("Fx") - u.at("Fx")), std::abs(w.at("Fy") - u.at("Fy"))});
      heat       = std::max(heat, std::abs(w.at("heat") - u.at("heat")));
      heat_scale = std::max(heat_scale, std::abs(u.at("heat")));
      if (i > 0 && w.at("x") < wrapped[i - 1].at("x"))
        crossing = i;
      if (w.at("x") + 0.25 > 4. || w.at("x") - 0.25 < 0.)
        ++straddling;
    }
  out << wrapped.size() << " rows; the particle crosses x = L at row " << crossing << " (t = "
      << dlmfd_tests::digits(wrapped[crossing].at("time"), 3) << ") and straddles it in " << straddling << " rows"
      << std::endl;
  out << "x at the end: " << dlmfd_tests::digits(wrapped.back().at("x"), 6) << " (unwrapped "
      << dlmfd_tests::digits(unwrapped.back().at("x"), 6) << "), U_x = " << dlmfd_tests::digits(wrapped.back().at("ux"), 6)
      << std::endl;
  out << "heat to the fluid at the end: " << dlmfd_tests::digits(wrapped.back().at("heat"), 4) << std::endl;
  out << "wrapped vs unwrapped, every row: position < 1e-9: " << dlmfd_tests::yes_no(position < 1e-9)
      << ", velocity < 1e-9: " << dlmfd_tests::yes_no(velocity < 1e-9) << ", force < 1e-6: "
      << dlmfd_tests::yes_no(force < 1e-6) << ", heat < 1e-6 of its largest value: "
      << dlmfd_tests::yes_no(heat < 1e-6 * heat_scale) << std::endl;
  // the heat wobbles by a few per cent as the particle moves across the
  // cells, in both runs alike: the crossing adds nothing to it
  out << "heat at the rows around the crossing: " << dlmfd_tests::digits(wrapped[crossing - 1].at("heat"), 5) << ", "
      << dlmfd_tests::digits(wrapped[crossing].at("heat"), 5) << ", "
      << dlmfd_tests::digits(wrapped[crossing + 1].at("heat"), 5) << std::endl;
}
