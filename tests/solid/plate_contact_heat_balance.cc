// A particle in contact with a heated plate: prm/effective_conductivity_dilute.prm
// at h = a/4 with the particle 0.03 below the top plate, 100 steps of 1 (near
// the steady state). The fluid's flux through the top plate (the paper's
// (83), statistics k_e) leaves out the heat that the multiplier puts on the
// plate's Dirichlet nodes, the heat the solid (k_r = 5) conducts there: it
// misses the bottom plate's flux by 4 %. With that heat (k_e_contact) the
// two plates balance to 0.5 %, and k_e_contact is close to k_d of (81).
// The same digits on 1 and 2 ranks.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  const Parameters p = dlmfd_tests::case_parameters(
    dlmfd_tests::repository_file("prm/effective_conductivity_dilute.prm"),
    {"geometry/cells per unit length=8", "particles/particles=8, 15.47, 0.5", "time/end time=100",
     "time/output interval=100", "output/output directory=run", "output/verbose=false"});
  Simulation<2>    simulation(p, comm);
  const RunSummary s = simulation.run();
  const double     k_e = s.last.at("k_e"), k_contact = s.last.at("k_e_contact"), k_d = s.last.at("k_d");
  const double     bottom = -s.last.at("Nu_bottom"); // the heat leaving through the bottom plate, per unit gradient
  out << s.steps << " steps, steady residual below 1e-5: " << dlmfd_tests::yes_no(s.last.at("steady_residual") < 1e-5)
      << std::endl;
  out << "k_e (83) = " << dlmfd_tests::digits(k_e, 5) << ", k_e_contact = " << dlmfd_tests::digits(k_contact, 5)
      << ", bottom plate " << dlmfd_tests::digits(bottom, 5) << ", k_d = " << dlmfd_tests::digits(k_d, 5) << std::endl;
  out << "(83) misses the bottom plate by more than 2 %: " << dlmfd_tests::yes_no(std::abs(k_e / bottom - 1) > 0.02)
      << "; with the contact heat within 0.5 %: " << dlmfd_tests::yes_no(std::abs(k_contact / bottom - 1) < 0.005)
      << ", and within 0.5 % of k_d: " << dlmfd_tests::yes_no(std::abs(k_contact / k_d - 1) < 0.005) << std::endl;
}
