// The assembled Schur complement of the rigidity multiplier (schur_matrix.h)
// against the matrix-free product it replaces, dt C^T D M_L^-1 C (spread,
// scale by the inverse lumped mass, distribute the periodic copies, sample),
// on a periodic Couette cell with moving walls and 12 random particles,
// some of them close enough to share fluid nodes, one against a wall:
// |A v - A_mf v| <= 1e-13 |A_mf v| for random v, on both discretisations.
// The particle blocks (particle_blocks.h) invert A's diagonal blocks: for v
// on one particle's DoFs, A_bd^-1 A v = v there (1e-9). Every particle's
// DoFs are on one rank, and the ranks' DoFs partition the multiplier. The
// particles that share fluid rows form clusters, each on one rank, so that
// the ranks' factorisations together solve with A exactly: A^-1 A v = v
// (1e-9), on 2 ranks too. (The finite differences run on one rank only.)
#include <dlmfd/coupling/particle_blocks.h>
#include <dlmfd/coupling/particle_coupling.h>
#include <dlmfd/simulation/discretisation_factory.h>

#include <deal.II/dofs/dof_tools.h>

#include "../tests.h"

#include <random>

using namespace dealii;
using namespace dlmfd;

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);

  for (const std::string discretisation : {"finite element", "finite difference"})
    {
      if (discretisation == "finite difference" && Utilities::MPI::n_mpi_processes(comm) > 1)
        continue; // the paper's scheme is serial
      const Parameters p = dlmfd_tests::case_parameters(
        dlmfd_tests::repository_file("prm/particle_scaling.prm"),
        {"discretisation=" + discretisation, "geometry/length=8", "geometry/height=4",
         "geometry/cells per unit length=8", "boundary conditions/bottom/wall velocity=-2, 0",
         "boundary conditions/top/wall velocity=2, 0", "particles/random suspension/number of particles=12",
         "particles/random suspension/minimum gap=0.02", "particles/random suspension/wall gap=0.01",
         "particles/random suspension/seed=5"});
      FluidMesh<2> mesh(p.geometry, comm);
      auto         flow        = make_flow_discretisation(mesh, p);
      auto         temperature = make_temperature_discretisation(mesh, p);
      flow->setup();
      temperature->setup();
      ParticleCoupling<2> coupling(p, mesh, *flow, *temperature);

      const auto        &constraint = coupling.rigidity();
      const auto        &C          = constraint.coupling();
      const auto        &A          = constraint.schur();
      const FluidField<2> field     = flow->multiplier_field();
      const unsigned int n          = C.n_dofs();
      const double       dt         = 0.01;

      // the partition
      const unsigned int n_owned = Utilities::MPI::sum(static_cast<unsigned int>(A.owned_list().size()), comm);
      bool               whole   = n_owned == n;
      for (const auto j : A.owned_list())
        whole = whole && A.owner(constraint.support().particle_of_dof(j)) == Utilities::MPI::this_mpi_process(comm);
      whole = Utilities::MPI::min(whole ? 1u : 0u, comm) == 1u;

      // matrix-free reference: dt C^T D M_L^-1 C v
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(*field.dof_handler, relevant);
      TrilinosWrappers::MPI::Vector owned_f(field.dof_handler->locally_owned_dofs(), comm),
        ghosted_f(field.dof_handler->locally_owned_dofs(), relevant, comm);
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> uniform(-1., 1.);
      double                                 worst = 0.;
      for (unsigned int trial = 0; trial < 3; ++trial)
        {
          Vector<double> v(n), reference;
          for (auto &x : v)
            x = uniform(random);
          owned_f = 0.;
          C.spread(v, owned_f);
          owned_f.scale(*field.inverse_lumped_mass);
          owned_f *= dt;
          field.homogeneous_constraints->distribute(owned_f);
          ghosted_f = owned_f;
          C.sample(ghosted_f, reference);

          TrilinosWrappers::MPI::Vector v_owned, Av(A.owned_dofs(), comm);
          A.restrict_to_owned(v, v_owned);
          A.vmult(Av, v_owned);
          Av *= dt;
          Vector<double> assembled(Av);
          assembled -= reference;
          worst = std::max(worst, assembled.linfty_norm() / reference.linfty_norm());
        }

      // the blocks: A_bd^-1 A v = v on a particle's DoFs
      ParticleBlocks blocks;
      blocks.update(A, constraint.support());
      double block_error = 0.;
      for (const unsigned int p_test : {0u, 5u, 11u})
        {
          Vector<double> v(n);
          for (unsigned int j = 0; j < n; ++j)
            if (constraint.support().particle_of_dof(j) == p_test)
              v(j) = uniform(random);
          TrilinosWrappers::MPI::Vector v_owned, Av(A.owned_dofs(), comm), z(A.owned_dofs(), comm);
          A.restrict_to_owned(v, v_owned);
          A.vmult(Av, v_owned);
          blocks.apply_inverse(Av, z, 1.);
          Vector<double> back(z);
          double         e = 0.;
          for (unsigned int j = 0; j < n; ++j)
            if (constraint.support().particle_of_dof(j) == p_test)
              e = std::max(e, std::abs(back(j) - v(j)));
          block_error = std::max(block_error, e / v.linfty_norm());
        }

      // A block diagonal by rank: each rank's factorisation is A^-1, A^-1 A v = v on every DoF
      double solve_error = 0.;
      {
        Vector<double> v(n);
        for (auto &x : v)
          x = uniform(random);
        TrilinosWrappers::MPI::Vector v_owned, Av(A.owned_dofs(), comm), z(A.owned_dofs(), comm);
        A.restrict_to_owned(v, v_owned);
        A.vmult(Av, v_owned);
        A.solve(z, Av);
        Vector<double> back;
        A.gather(z, back);
        back -= v;
        solve_error = back.linfty_norm() / v.linfty_norm();
      }

      out << discretisation << ": " << coupling.particles().size() << " particles, " << n
          << " multiplier DoFs, " << Utilities::MPI::sum(A.local_matrix().n_nonzero_elements(), comm) << " entries of A" << std::endl
          << "  clusters of coupled particles: " << A.clusters() << ", the largest of " << A.largest_cluster()
          << std::endl
          << "  each particle on one rank, the ranks' DoFs a partition: " << dlmfd_tests::yes_no(whole) << std::endl
          << "  assembled = matrix-free to 1e-13: " << dlmfd_tests::yes_no(worst < 1e-13) << std::endl
          << "  block inverse on a particle's own DoFs to 1e-9: " << dlmfd_tests::yes_no(block_error < 1e-9)
          << std::endl
          << "  the ranks' factorisations solve with A exactly, to 1e-9: " << dlmfd_tests::yes_no(solve_error < 1e-9)
          << std::endl;
    }
}
