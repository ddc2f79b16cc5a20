// A particle carried across a periodic boundary by a uniform flow
// (tests/particles/prm/periodic_crossing.prm: it starts 0.395 before the
// boundary of a box 4 long in the flow direction and crosses at t = 0.395,
// straddling the boundary from t = 0.145 to 0.645), against the same run in
// a box twice as long, where it does not cross. First across x = L (periodic
// in x, plates moving with the flow), then turned by 90 degrees across y = H
// in a fully periodic box (periodic in x and y, no walls). Row by row of
// particles.csv: the position is the unwrapped one modulo the period, and
// velocity, hydrodynamic force and heat to the fluid are the same, so they
// are continuous across the crossing.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <cmath>
#include <map>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const double period = 4.;
  for (const unsigned int axis : {0u, 1u})
    {
      const char *x = axis == 0 ? "x" : "y", *L = axis == 0 ? "L" : "H";
      std::vector<std::vector<std::map<std::string, double>>> runs;
      for (const double length : {period, 2 * period})
        {
          const std::vector<std::string> overrides =
            axis == 0 ? std::vector<std::string>{"geometry/length=" + std::to_string(length)} :
                        std::vector<std::string>{"geometry/length=2", "geometry/height=" + std::to_string(length),
                                                 "geometry/periodic in y=true", "initial conditions/velocity=0; 1",
                                                 "particles/particles=1, 3.605, 0.25, 0, 1, 0, 1"};
          const Parameters p = dlmfd_tests::case_parameters(SOURCE_DIR "/prm/periodic_crossing.prm", overrides);
          Simulation<2>    simulation(p, comm);
          simulation.run();
          MPI_Barrier(comm);
          runs.push_back(dlmfd_tests::read_table("run/particles.csv"));
          MPI_Barrier(comm);
        }
      const std::string along = axis == 0 ? "x" : "y", across = axis == 0 ? "y" : "x";
      const std::string u_along = axis == 0 ? "ux" : "uy";
      const auto       &wrapped = runs[0], &unwrapped = runs[1];
      double            position = 0, velocity = 0, force = 0, heat = 0, heat_scale = 0;
      unsigned int      crossing = 0, straddling = 0;
      for (unsigned int i = 0; i < wrapped.size(); ++i)
        {
          const auto  &w = wrapped[i], &u = unwrapped[i];
          const double d = std::abs(w.at(along) - std::fmod(u.at(along), period));
          position       = std::max(position, std::min(d, period - d) + std::abs(w.at(across) - u.at(across)));
          velocity = std::max({velocity, std::abs(w.at("ux") - u.at("ux")), std::abs(w.at("uy") - u.at("uy")),
                               std::abs(w.at("omega") - u.at("omega"))});
          force    = std::max({force, std::abs(w.at("Fx") - u.at("Fx")), std::abs(w.at("Fy") - u.at("Fy"))});
          heat       = std::max(heat, std::abs(w.at("heat") - u.at("heat")));
          heat_scale = std::max(heat_scale, std::abs(u.at("heat")));
          if (i > 0 && w.at(along) < wrapped[i - 1].at(along))
            crossing = i;
          if (w.at(along) + 0.25 > period || w.at(along) - 0.25 < 0.)
            ++straddling;
        }
      out << wrapped.size() << " rows; the particle crosses " << x << " = " << L << " at row " << crossing << " (t = "
          << dlmfd_tests::digits(wrapped[crossing].at("time"), 3) << ") and straddles it in " << straddling << " rows"
          << std::endl;
      out << x << " at the end: " << dlmfd_tests::digits(wrapped.back().at(along), 6) << " (unwrapped "
          << dlmfd_tests::digits(unwrapped.back().at(along), 6) << "), U_" << x << " = "
          << dlmfd_tests::digits(wrapped.back().at(u_along), 6) << std::endl;
      out << "heat to the fluid at the end: " << dlmfd_tests::digits(wrapped.back().at("heat"), 4) << std::endl;
      out << "wrapped vs unwrapped, every row: position < 1e-9: " << dlmfd_tests::yes_no(position < 1e-9)
          << ", velocity < 1e-9: " << dlmfd_tests::yes_no(velocity < 1e-9) << ", force < 1e-6: "
          << dlmfd_tests::yes_no(force < 1e-6) << ", heat < 1e-6 of its largest value: "
          << dlmfd_tests::yes_no(heat < 1e-6 * heat_scale) << std::endl;
      // the heat wobbles by a few per cent as the particle moves across the
      // cells, in both runs alike: the crossing adds nothing to it
      out << "heat at the rows around the crossing: " << dlmfd_tests::digits(wrapped[crossing - 1].at("heat"), 5)
          << ", " << dlmfd_tests::digits(wrapped[crossing].at("heat"), 5) << ", "
          << dlmfd_tests::digits(wrapped[crossing + 1].at("heat"), 5) << std::endl;
    }
}
