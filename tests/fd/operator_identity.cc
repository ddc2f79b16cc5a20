// Issue 6, the matrix-level cross-check of the finite-difference path: the
// FE operators in `trapezoidal` + `lumped` mode equal the FD stencils of
// fd/stencils.h, as the FD solver applies them, entry by entry (1e-12):
//   A_ij = -m_i (d_xx + d_yy) e_j |_i   (temperature and velocity; m_i = M_L),
//   B_Kj = h^2 div_h e_j |_K,  -(M_L^-1 B^T e_K)_i = grad_h e_K |_i,
//   B M_L^-1 B^T = -h^2 (div_h grad_h) of (55) as the FD solver factorises it;
// the ADI step satisfies the Peaceman-Rachford identity
//   (I - aX)(I - aY) phi^{n+1} = (I + aX)(I + aY) phi^n + dt F
// exactly on the free nodes; and the multiplier coupling is the same
// operator on both (same fluid DoFs, lumped masses and coupling entries:
// with the trapezoidal rule, the bilinear interpolation of (58), checked in
// coupling/coupling_matrix). Two layouts: a box (Dirichlet left/right,
// adiabatic bottom/top) and a periodic plate cell (Dirichlet bottom/top).
#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/fd/adi_diffusion.h>
#include <dlmfd/fd/fd_flow.h>
#include <dlmfd/fd/fd_temperature.h>
#include <dlmfd/fd/stencils.h>
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/temperature_solver.h>
#include <dlmfd/mesh/uniform_cell_locator.h>
#include <dlmfd/particles/lagrangian_mesh.h>

#include <random>

#include "../tests.h"

using namespace dealii;
using namespace dlmfd;

namespace
{
  /// The nodal field of DoF @p dof of @p grid's component c set to one,
  /// and its periodic image (as a field of unconstrained DoFs: without).
  std::vector<double> unit_field(const fd::StructuredGrid &grid, const types::global_dof_index dof,
                                 const unsigned int component, const bool with_image = true)
  {
    std::vector<double> e(grid.n_nodes(), 0.);
    for (unsigned int k = 0; k < grid.n_nodes(); ++k)
      if (grid.node_dof(k, component) == dof)
        e[k] = 1.;
    if (with_image)
      grid.update_periodic_images(e);
    return e;
  }

  unsigned int node_of(const fd::StructuredGrid &grid, const types::global_dof_index dof, const unsigned int c)
  {
    for (unsigned int k = 0; k < grid.n_nodes(); ++k)
      if (grid.node_dof(k, c) == dof)
        return k;
    return numbers::invalid_unsigned_int;
  }

  void check_case(dlmfd_tests::Output &out, const std::string &name, const std::vector<std::string> &overrides,
                  MPI_Comm comm)
  {
    std::vector<std::string> all = {"finite element/quadrature=trapezoidal", "finite element/mass matrix=lumped",
                                    "time/time step=0.1"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    const Parameters p = dlmfd_tests::case_parameters(dlmfd_tests::repository_file("prm/heated_cavity_ra1e3.prm"), all);
    FluidMesh<2>     mesh(p.geometry, comm);
    FlowSolver<2>    fe_flow(mesh, p);
    TemperatureSolver<2>             fe_T(mesh, p);
    fd::FiniteDifferenceFlow         fd_flow(mesh, p);
    fd::FiniteDifferenceTemperature  fd_T(mesh, p);
    fe_flow.setup();
    fe_T.setup();
    fd_flow.setup();
    fd_T.setup();
    const double h = mesh.cell_size();
    out << name << " (" << p.geometry.n_cells_x() << " x " << p.geometry.n_cells_y() << " cells)" << std::endl;
    auto report = [&](const std::string &what, const double dev, const unsigned int n) {
      out << "  " << what << " (" << n << " entries checked): max deviation < 1e-12: "
          << dlmfd_tests::yes_no(dev < 1e-12) << std::endl;
    };

    // --------------------------------------------------- temperature stiffness
    {
      const auto &g  = fd_T.grid();
      const auto &cT = fe_T.constraints();
      const auto  T_field = fe_T.multiplier_field();
      double       dev = 0;
      unsigned int n   = 0;
      std::vector<double> lap;
      for (types::global_dof_index j = 0; j < fe_T.dof_handler().n_dofs(); ++j)
        {
          if (cT.is_constrained(j))
            continue;
          fd::laplacian(g, fd_T.layout(), unit_field(g, j, 0), lap);
          for (types::global_dof_index i = 0; i < fe_T.dof_handler().n_dofs(); ++i)
            {
              if (cT.is_constrained(i))
                continue;
              const double m        = 1. / (*T_field.inverse_lumped_mass)[i];
              const double expected = -m * lap[node_of(g, i, 0)];
              dev = std::max(dev, std::abs(fe_T.stiffness_matrix().el(i, j) - expected));
              ++n;
            }
        }
      report("temperature: A = -M_L (d_xx + d_yy)", dev, n);
      const auto fd_field = fd_T.multiplier_field();
      double     dev_m    = 0;
      for (types::global_dof_index i = 0; i < fe_T.dof_handler().n_dofs(); ++i)
        dev_m = std::max(dev_m, std::abs((*fd_field.inverse_lumped_mass)[i] - (*T_field.inverse_lumped_mass)[i]) * h * h);
      report("temperature: the same M_L^-1 on the multiplier field", dev_m, fe_T.dof_handler().n_dofs());
    }

    // ---------------------------------------------- velocity, divergence, (55)
    {
      const auto &g   = fd_flow.grid();
      const auto &cu  = fe_flow.velocity_constraints();
      const auto &fe_u = fe_flow.velocity_dof_handler();
      std::vector<unsigned int> component(fe_u.n_dofs());
      for (unsigned int k = 0; k < g.n_nodes(); ++k)
        for (unsigned int c = 0; c < 2; ++c)
          component[g.node_dof(k, c)] = c;
      double       dev_A = 0, dev_B = 0, dev_G = 0;
      unsigned int n_A = 0, n_B = 0, n_G = 0;
      std::vector<double> lap, zero(g.n_nodes(), 0.), div;
      for (types::global_dof_index j = 0; j < fe_u.n_dofs(); ++j)
        {
          const unsigned int c = component[j];
          const auto         e = unit_field(g, j, c);
          if (!cu.is_constrained(j))
            {
              fd::laplacian(g, fd_flow.layout(), e, lap);
              for (types::global_dof_index i = 0; i < fe_u.n_dofs(); ++i)
                if (!cu.is_constrained(i) && component[i] == c)
                  {
                    const double expected = -h * h * lap[node_of(g, i, c)];
                    dev_A = std::max(dev_A, std::abs(fe_flow.stiffness_matrix().el(i, j) - expected));
                    ++n_A;
                  }
            }
          // B is unconstrained: the column of a periodic image is its own
          const auto raw = unit_field(g, j, c, false);
          fd::cell_divergence(g, c == 0 ? raw : zero, c == 1 ? raw : zero, div);
          for (unsigned int K = 0; K < g.n_cells(); ++K)
            {
              dev_B = std::max(dev_B, std::abs(fe_flow.divergence_matrix().el(g.cell_dof(K), j) - h * h * div[K]));
              ++n_B;
            }
        }
      report("velocity: A = -h^2 (d_xx + d_yy) per component", dev_A, n_A);
      report("divergence: B = h^2 div_h", dev_B, n_B);

      std::vector<double> gx, gy;
      for (unsigned int K = 0; K < g.n_cells(); ++K)
        {
          std::vector<double> eK(g.n_cells(), 0.);
          eK[K] = 1.;
          fd::cell_gradient(g, fd_flow.layout(), eK, gx, gy);
          for (types::global_dof_index i = 0; i < fe_u.n_dofs(); ++i)
            {
              if (cu.is_constrained(i))
                continue;
              // -(M_L^-1 B^T e_K)_i, B^T from the unconstrained divergence and the periodic image
              double bt = fe_flow.divergence_matrix().el(g.cell_dof(K), i);
              for (const auto &line : cu.get_lines())
                for (const auto &[master, weight] : line.entries)
                  if (master == i)
                    bt += weight * fe_flow.divergence_matrix().el(g.cell_dof(K), line.index);
              const unsigned int k = node_of(g, i, component[i]);
              const double fd_value = component[i] == 0 ? gx[k] : gy[k];
              dev_G = std::max(dev_G, std::abs(-bt / (h * h) - fd_value) * h);
              ++n_G;
            }
        }
      report("gradient: -M_L^-1 B^T = grad_h (times h)", dev_G, n_G);

      double       dev_P = 0;
      unsigned int n_P   = 0;
      const auto  &L     = fd_flow.pressure_poisson_matrix();
      for (unsigned int K = 0; K < g.n_cells(); ++K)
        for (unsigned int J = 0; J < g.n_cells(); ++J)
          {
            dev_P = std::max(dev_P, std::abs(fe_flow.pressure_poisson_matrix().el(g.cell_dof(K), g.cell_dof(J)) +
                                             h * h * L.el(K, J)));
            ++n_P;
          }
      report("pressure Poisson (55): B M_L^-1 B^T = -h^2 div_h grad_h", dev_P, n_P);
      out << "  pressure null vectors: FE " << fe_flow.n_pressure_null_vectors() << ", FD "
          << fd_flow.n_pressure_null_vectors() << std::endl;
    }

    // --------------------------------------------- the ADI step (59), exactly
    {
      const auto        &g      = fd_T.grid();
      const auto        &layout = fd_T.layout();
      const double       kappa = 0.7, dt = 0.05, a = 0.5 * kappa * dt;
      fd::AdiDiffusion   adi(g, layout, kappa, dt);
      std::mt19937       random(7);
      std::uniform_real_distribution<double> u(-1., 1.);
      std::vector<double> phi(g.n_nodes()), F(g.n_nodes()), next;
      for (unsigned int j = 0; j <= g.ny(); ++j)
        for (unsigned int i = 0; i <= g.nx(); ++i)
          {
            const unsigned int k = g.node(i, j);
            phi[k]               = layout.is_free(i, j) ? u(random) : 0.; // homogeneous fixed nodes
            F[k]                 = u(random);
          }
      g.update_periodic_images(phi);
      adi.step(phi, F, next);
      // (I - aX)(I - aY) next - (I + aX)(I + aY) phi - dt F on the free nodes
      auto apply = [&](const std::vector<double> &f, const double sign, std::vector<double> &r) {
        std::vector<double> y, xy, x;
        fd::second_difference_y(g, layout, f, y);
        std::vector<double> t(f.size());
        for (unsigned int k = 0; k < f.size(); ++k)
          t[k] = f[k] + sign * a * y[k];
        // fixed nodes of t must be zero for X to act on the free part only
        for (unsigned int j = 0; j <= g.ny(); ++j)
          for (unsigned int i = 0; i <= g.nx(); ++i)
            if (!layout.is_free(i, j) && !(g.periodic() && i == g.nx()))
              t[g.node(i, j)] = 0.;
        g.update_periodic_images(t);
        fd::second_difference_x(g, layout, t, x);
        r.resize(f.size());
        for (unsigned int k = 0; k < f.size(); ++k)
          r[k] = t[k] + sign * a * x[k];
      };
      std::vector<double> left, right;
      apply(next, -1., left);
      apply(phi, +1., right);
      double dev = 0;
      for (unsigned int j = 0; j <= g.ny(); ++j)
        for (unsigned int i = 0; i <= g.nx(); ++i)
          if (layout.is_free(i, j))
            {
              const unsigned int k = g.node(i, j);
              dev = std::max(dev, std::abs(left[k] - right[k] - dt * F[k]));
            }
      report("ADI (59): (I - aX)(I - aY) phi^{n+1} = (I + aX)(I + aY) phi^n + dt F", dev, g.n_nodes());
    }

    // ------------------------------------------- the multiplier coupling (58)
    {
      UniformCellLocator<2>       locator(mesh);
      ParticleDescription         d;
      d.center                              = Point<3>(0.43 * p.geometry.length, 0.52 * p.geometry.height, 0.);
      d.radius                              = 0.2;
      const std::vector<Particle<2>> particles = {Particle<2>(d)};
      LagrangianMesh<2, 2>        disk(particles, p.particles, h, 2);
      const auto                  fe_field = fe_flow.multiplier_field();
      const auto                  fd_field = fd_flow.multiplier_field();
      CouplingOperator<2> C_fe(disk, *fe_field.dof_handler, *fe_field.constraints, locator, comm);
      CouplingOperator<2> C_fd(disk, *fd_field.dof_handler, *fd_field.constraints, locator, comm);
      double           dev = C_fe.plain_entries().size() == C_fd.plain_entries().size() ? 0. : 1.;
      for (unsigned int e = 0; dev == 0. && e < C_fe.plain_entries().size(); ++e)
        {
          const auto &a = C_fe.plain_entries()[e], &b = C_fd.plain_entries()[e];
          dev = std::max(dev, (a.fluid_dof != b.fluid_dof || a.multiplier_dof != b.multiplier_dof) ? 1. :
                                                                                                     std::abs(a.value - b.value));
        }
      double dev_m = 0;
      for (types::global_dof_index i = 0; i < fe_field.dof_handler->n_dofs(); ++i)
        dev_m = std::max(dev_m, std::abs((*fe_field.inverse_lumped_mass)[i] - (*fd_field.inverse_lumped_mass)[i]) * h * h);
      report("coupling: the same C (disk mesh, " + std::to_string(C_fe.n_points()) + " points) on the FD field",
             dev, C_fe.plain_entries().size());
      report("coupling: the same M_L^-1 (the 1/h^2 of (58))", dev_m, fe_field.dof_handler->n_dofs());
    }
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);
  check_case(out, "box: Dirichlet left/right, adiabatic bottom/top",
             {"geometry/cells per unit length=8", "geometry/height=0.75"}, comm);
  check_case(out, "periodic plate cell: Dirichlet bottom/top",
             {"geometry/cells per unit length=6", "geometry/periodic in x=true",
              "boundary conditions/bottom/temperature=dirichlet", "boundary conditions/top/temperature=dirichlet",
              "boundary conditions/top/wall temperature=1"},
             comm);
}
