// Two cylinders squeezed together at +-U in the closed 32a box (prm/squeeze.prm, h = a/8, prescribed
// motion) with collision model = soft contact: the resolved force plus the lubrication correction
// against the converged Stokes solution ../shared/reference/two_cylinders_squeeze_32a.csv, at two
// Pi = nu V dt^2/h^3 (doc/verification.md section 11): Re = 0.1 (Pi = 2.6, where the resolved force
// is 52 % short at g = a/4) and Re = 1 (Pi = 0.26, 22 % short there), both at dt = 0.025. The
// correction is looked up at each run's Pi, so both totals must be within 5 % from g = a/2 to a/16
// (the goal; bench/squeeze_reference from g = 3.5a: +0.5 % and +2.8 % at most); with the
// Re = 0.1 calibration alone the Re = 1 total was 30 % high at a/4. The short runs start at g =
// 1.5a (at Re = 0.1 the full run's totals from g = a/2 down to 0.4 %). A third run at h = a/3, below the
// table's radii (4 to 16 cells), takes the correction carried from a/4 by the thin-gap scaling: within 3 %
// (doc/verification.md 11, "Radii beyond the table"). The same digits on 1 and 2 ranks.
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

  const double a = 0.5, U = 0.05, L = 16., start = 1.5 * a, end = 0.05 * a;
  // F / (mu U) on one cylinder, ../shared/reference/two_cylinders_squeeze_32a.csv
  const std::vector<std::pair<double, double>> reference = {
    {0.5, 50.272}, {0.25, 108.449}, {0.125, 259.721}, {0.0625, 668.657}};
  struct Run
  {
    double cells, Re, dt, tolerance; // cells per unit length = 2 a/h
  };
  for (const Run run : {Run{16, 0.1, 0.025, 0.05}, Run{16, 1., 0.025, 0.05}, Run{6, 0.1, 0.025 * 16 / 6, 0.03}})
    {
      const double Re = run.Re, dt = run.dt, n = run.cells, mu = 1. / Re;
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/squeeze.prm"),
        {"geometry/cells per unit length=" + std::to_string(int(n)), "geometry/length=16", "geometry/height=16",
         "physics/Reynolds number=" + std::to_string(Re), "time/time step=" + std::to_string(dt),
         "time/end time=" + std::to_string(std::round((start - end) / (2 * U) / dt) * dt),
         "particles/particles=" + std::to_string(L / 2 - a - start / 2) + ", 8, 0.5, 0.05, 0; " +
           std::to_string(L / 2 + a + start / 2) + ", 8, 0.5, -0.05, 0",
         "particles/collisions/collision model=soft contact", "output/output directory=run", "output/verbose=false",
         "output/write vtu=false"});
      Simulation<2> simulation(p, comm);
      simulation.run();

      // (gap / a, total F / (mu U)) on the right cylinder; a step's forces act at its start X^n
      std::map<int, double> left;
      std::vector<std::pair<double, double>> total;
      const auto rows = dlmfd_tests::read_table("run/particles.csv");
      for (const auto &row : rows)
        if (row.at("particle") == 0)
          left[int(row.at("step"))] = row.at("x");
      for (const auto &row : rows)
        if (row.at("particle") == 1)
          total.emplace_back((row.at("x") - left.at(int(row.at("step"))) - 2 * a + 2 * U * dt) / a,
                             (row.at("Fx") + row.at("Fx_contact")) / (mu * U));
      std::sort(total.begin(), total.end());
      if (n != 16)
        out << "h = a/" << n / 2 << " (carried from a/4), ";
      out << "Re = " << Re << ", Pi = nu V dt^2/h^3 = " << dlmfd_tests::digits(mu * 2 * U * dt * dt * n * n * n, 3)
          << ": total / reference - 1 at g/a =";
      double worst = 0.;
      for (const auto &[g, F_ref] : reference)
        {
          const auto   next = std::lower_bound(total.begin(), total.end(), std::make_pair(g, -1e300));
          const auto   prev = next - 1;
          const double w    = (g - prev->first) / (next->first - prev->first);
          const double F    = (1. - w) * prev->second + w * next->second;
          worst             = std::max(worst, std::abs(F / F_ref - 1.));
          out << " " << g << ": " << dlmfd_tests::digits(100. * (F / F_ref - 1.), 2) << " %";
        }
      out << std::endl
          << "  within " << 100 * run.tolerance << " %: " << dlmfd_tests::yes_no(worst < run.tolerance) << std::endl;
    }
}
