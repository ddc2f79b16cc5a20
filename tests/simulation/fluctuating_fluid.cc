// Fluctuating hydrodynamics, the fluid alone at rest in a fully periodic box
// (prm/fluctuating_fluid.prm, 16 x 16 cells, k_B T = 1e-6, nu = 1): the
// mean kinetic energy per thermalised velocity mode against k_B T / 2 (N^2
// modes: the N^2 + 2 divergence-free ones but the mean velocity, which the
// random stress conserves)
// (discrete fluctuation-dissipation: the covariance of the random stress is
// 2 k_B T / dt times the assembled viscous stiffness, and the Crank-Nicolson
// viscous step keeps the equilibrium at k_B T M^-1 for any dt), at the
// diffusion numbers nu dt / h^2 = 0.1, 1 and 10. The mean is taken after a
// transient of 5 relaxation times of the slowest mode (1 / (nu (2 pi)^2)),
// over the next 60 of them (at least 2000 steps), with its standard error
// from 20 batch means; the longer means and the spectrum are in
// bench/fluctuating_fluid.
#include <dlmfd/simulation/simulation.h>

#include "../batch_means.h"
#include "../tests.h"

#include <cmath>
#include <iomanip>
#include <sstream>

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const unsigned int N = 16;
  const double       kT = 1e-6, nu = 1., h = 1. / N, slowest = 1. / (nu * 4. * M_PI * M_PI);
  // the divergence-free modes of the periodic Q1-P0 mesh (N^2 + 2) but the two
  // of the mean velocity, which a random stress (a divergence) cannot change
  const double modes = N * N;
  for (const double d : {0.1, 1., 10.})
    {
      const double       dt      = d * h * h / nu;
      // the transient: 5 relaxation times of the slowest mode, and at least
      // 200 steps (at large dt the stiff modes of Crank-Nicolson approach
      // their variance as alpha^(2n), alpha close to -1)
      const double start = std::max(5 * slowest, 200 * dt), end = start + 60 * slowest;
      // at least 2000 steps in the mean (at large dt the stiff modes of
      // Crank-Nicolson flip sign every step and decorrelate slowly)
      const unsigned int n_steps =
        std::max(static_cast<unsigned int>(std::ceil(end / dt)), static_cast<unsigned int>(std::ceil(start / dt)) + 2000);
      std::ostringstream time_step, end_time;
      time_step << std::setprecision(17) << dt;
      end_time << std::setprecision(17) << n_steps * dt;
      const Parameters   p       = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/fluctuating_fluid.prm"),
        {"time/time step=" + time_step.str(), "time/end time=" + end_time.str(),
         "output/output directory=run", "output/verbose=false"});
      Simulation<2> simulation(p, comm);
      simulation.run();
      MPI_Barrier(comm);
      std::vector<double> energy;
      for (const auto &r : dlmfd_tests::read_table("run/statistics.csv"))
        if (r.at("time") > start)
          energy.push_back(r.at("kinetic_energy") / (0.5 * kT * modes));
      MPI_Barrier(comm);
      const auto [mean, error] = dlmfd_tests::batch_mean(energy, 20);
      out << "nu dt / h^2 = " << d << ": E_k / ((k_B T / 2) N^2) = " << dlmfd_tests::digits(mean, 4)
          << " over " << energy.size() << " steps (standard error " << dlmfd_tests::digits(error, 1)
          << "); within 1 %: " << dlmfd_tests::yes_no(std::abs(mean - 1.) < 0.01)
          << ", within 4 standard errors: " << dlmfd_tests::yes_no(std::abs(mean - 1.) < 4 * error) << std::endl;
    }
}
