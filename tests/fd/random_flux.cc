// Issue 19, fluctuating hydrodynamics on the finite-difference path
// (fd/random_flux.h): the Peaceman-Rachford ADI viscous step (59) driven by
// the random flux alone, the velocity starting at rest in the plate cell
// of prm/fluctuating_fluid.prm with no-slip plates (16 x 16 cells, periodic
// in x, k_B T = 1e-6, nu = 1). Its stationary variance must be k_B T / h^2
// per free node and component (equipartition over the lumped masses) for
// every diffusion number nu dt / h^2, which the flux's ADI terms (a L_x D_y^T
// zeta_y + a L_y D_x^T zeta_x) provide: without them the variance of a mode
// would be k_B T / (1 + p q), p and q the mode's eigenvalues of a L_x and a
// L_y, a = nu dt / 2h^2; the test prints that prediction next to the
// measurement. The mean is taken after 5 relaxation times of the slowest
// mode, over the next 60 of them (at least 20000 steps), with its standard
// error from 20 batch means. Serial (the FD path is).
#include <dlmfd/fd/adi_diffusion.h>
#include <dlmfd/fd/fd_flow.h>
#include <dlmfd/fd/random_flux.h>

#include "../batch_means.h"
#include "../tests.h"

#include <cmath>

using namespace dealii;
using namespace dlmfd;

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);

  const Parameters p = dlmfd_tests::case_parameters(dlmfd_tests::repository_file("prm/fluctuating_fluid.prm"),
                                                    {"discretisation=finite difference", "geometry/periodic in y=false"});
  FluidMesh<2>             mesh(p.geometry, comm);
  fd::FiniteDifferenceFlow flow(mesh, p);
  flow.setup();
  const fd::StructuredGrid &grid   = flow.grid();
  const fd::FieldLayout    &layout = flow.layout();
  const double              kT = p.particles.thermal_energy(), nu = 1. / p.physics.reynolds, h = grid.h();
  const unsigned int        nx = layout.x.n_free(), ny = layout.y.n_free();
  out << "plate cell " << grid.nx() << " x " << grid.ny() << " cells, " << nx << " x " << ny
      << " free nodes per component, k_B T = " << kT << std::endl;

  // the slowest mode: constant in x, the first sine in y
  const double slowest = 1. / (nu * 4. * std::pow(std::sin(M_PI / (2. * grid.ny())), 2) / (h * h));
  for (const double d : {0.1, 1., 10.})
    {
      const double dt = d * h * h / nu, a = 0.5 * d;
      // the prediction without the ADI terms: the mean of 1 / (1 + p q) over the modes
      double uncorrected = 0.;
      for (unsigned int k = 0; k < nx; ++k)
        for (unsigned int m = 1; m <= ny; ++m)
          {
            const double lx = -4. * std::pow(std::sin(M_PI * k / grid.nx()), 2);
            const double ly = -4. * std::pow(std::sin(M_PI * m / (2. * grid.ny())), 2);
            uncorrected += 1. / (1. + a * lx * a * ly) / (nx * ny);
          }

      fd::AdiDiffusion    adi(grid, layout, nu, dt);
      fd::RandomFlux      flux(grid, layout, nu, kT, 1);
      std::vector<double> ux(grid.n_nodes(), 0.), uy(grid.n_nodes(), 0.), fx, fy, next(grid.n_nodes());
      const unsigned int  start   = static_cast<unsigned int>(std::ceil(5 * slowest / dt));
      const unsigned int  n_steps = start + std::max(20000u, static_cast<unsigned int>(std::ceil(60 * slowest / dt)));
      std::vector<double> energy; // per free node and component, in k_B T / 2
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          fx.assign(grid.n_nodes(), 0.);
          fy.assign(grid.n_nodes(), 0.);
          flux.add(step, dt, fx, fy);
          adi.step(ux, fx, next);
          ux.swap(next);
          adi.step(uy, fy, next);
          uy.swap(next);
          if (step > start)
            {
              double e = 0.;
              for (unsigned int j = 0; j <= grid.ny(); ++j)
                for (unsigned int i = 0; i <= grid.nx(); ++i)
                  if (layout.is_free(i, j))
                    e += 0.5 * h * h * (ux[grid.node(i, j)] * ux[grid.node(i, j)] + uy[grid.node(i, j)] * uy[grid.node(i, j)]);
              energy.push_back(e / (0.5 * kT * 2 * nx * ny));
            }
        }
      const auto [mean, error] = dlmfd_tests::batch_mean(energy, 20);
      out << "nu dt / h^2 = " << d << ": E / ((k_B T / 2) per node and component) = " << dlmfd_tests::digits(mean, 4)
          << " over " << energy.size() << " steps (standard error " << dlmfd_tests::digits(error, 1)
          << "); without the ADI terms " << dlmfd_tests::digits(uncorrected, 3)
          << "; within 1 %: " << dlmfd_tests::yes_no(std::abs(mean - 1.) < 0.01)
          << ", within 4 standard errors: " << dlmfd_tests::yes_no(std::abs(mean - 1.) < 4 * error) << std::endl;
    }
}
