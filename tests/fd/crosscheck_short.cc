// Issue 6, the solution-level cross-check on short coarse versions of the
// cases: the FD path against the FE path in `trapezoidal` + `lumped` mode
// (the same spatial operators: they differ only by the ADI splitting of
// (59), O(dt^2) per step, and nothing at a steady state) and against the
// genuine FE method (Gauss, consistent mass: discretisation error).
// - heated cavity, Ra = 1e3, 16^2, to the steady state: Nu_left;
// - periodic Couette flow with conduction (an exact solution, Nu = 2 on
//   both plates), 16 x 8, to the steady state: the plate heat fluxes of a
//   periodic cell (the periodic image node counts once) and the L2 errors;
// - settling cylinder (h = a/4, t = 0.5): U_y and y of the particle;
// - catalyst particle (h = 1/8, t = 1), coupled and simple schemes: U_y,
//   the mean solid temperature and the heat content.
#include <dlmfd/simulation/simulation.h>

#include "../tests.h"

using namespace dlmfd;

namespace
{
  struct Result
  {
    RunSummary summary;
    double     uy = 0., y = 0., Ts = 0.;
  };

  Result run(const std::string &prm, std::vector<std::string> overrides, const std::string &variant, MPI_Comm comm)
  {
    if (variant == "fd")
      overrides.push_back("discretisation=finite difference");
    if (variant == "fd" || variant == "fe-lumped")
      {
        overrides.push_back("finite element/quadrature=trapezoidal");
        overrides.push_back("finite element/mass matrix=lumped");
      }
    if (variant == "fe")
      {
        overrides.push_back("finite element/quadrature=gauss");
        overrides.push_back("finite element/mass matrix=consistent");
      }
    overrides.push_back("output/output directory=run_" + variant);
    overrides.push_back("output/verbose=false");
    overrides.push_back("output/write vtu=false");
    const Parameters p = dlmfd_tests::case_parameters(dlmfd_tests::repository_file(prm), overrides);
    Simulation<2>    simulation(p, comm);
    Result           r;
    r.summary = simulation.run();
    if (const auto *coupling = simulation.particle_coupling())
      {
        r.uy = coupling->particles()[0].velocity[1];
        r.y  = coupling->particles()[0].center[1];
        r.Ts = coupling->diagnostics()[0].temperature;
      }
    return r;
  }

  double relative(const double a, const double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);

  {
    const std::vector<std::string> o = {"geometry/cells per unit length=16"};
    const auto fd = run("prm/heated_cavity_ra1e3.prm", o, "fd", comm);
    const auto fl = run("prm/heated_cavity_ra1e3.prm", o, "fe-lumped", comm);
    const auto fe = run("prm/heated_cavity_ra1e3.prm", o, "fe", comm);
    const double nu = fd.summary.last.at("Nu_left");
    out << "heated cavity Ra = 1e3, 16^2: steady FD " << fd.summary.steady << ", Nu_left FD = " << dlmfd_tests::digits(nu, 5)
        << ", FE-lumped = " << dlmfd_tests::digits(fl.summary.last.at("Nu_left"), 5)
        << ", FE = " << dlmfd_tests::digits(fe.summary.last.at("Nu_left"), 5) << std::endl;
    out << "  |FD - FE-lumped| / Nu < 1e-6 (same steady equations): "
        << dlmfd_tests::yes_no(relative(nu, fl.summary.last.at("Nu_left")) < 1e-6) << std::endl;
    out << "  |FD - FE| / Nu < 1e-2 (discretisation error at h = 1/16): "
        << dlmfd_tests::yes_no(relative(nu, fe.summary.last.at("Nu_left")) < 1e-2) << std::endl;
    out << "  FD Nu_right = -Nu_left to 1e-6: "
        << dlmfd_tests::yes_no(relative(-fd.summary.last.at("Nu_right"), nu) < 1e-6) << std::endl;
    out << "  FD max div u < 1e-10: " << dlmfd_tests::yes_no(fd.summary.last.at("max_div_u") < 1e-10) << std::endl;
  }
  {
    const std::vector<std::string> o = {};
    const auto fd = run("prm/couette_conduction_periodic.prm", o, "fd", comm);
    const auto fl = run("prm/couette_conduction_periodic.prm", o, "fe-lumped", comm);
    const double nb = fd.summary.last.at("Nu_bottom"), nt = fd.summary.last.at("Nu_top");
    out << "periodic Couette with conduction, 16 x 8: steady FD " << fd.summary.steady
        << ", Nu_bottom FD = " << dlmfd_tests::digits(nb, 6) << ", FE-lumped = "
        << dlmfd_tests::digits(fl.summary.last.at("Nu_bottom"), 6) << ", Nu_top FD = " << dlmfd_tests::digits(nt, 6)
        << std::endl;
    out << "  |FD - FE-lumped| / Nu < 1e-6: " << dlmfd_tests::yes_no(relative(nb, fl.summary.last.at("Nu_bottom")) < 1e-6)
        << ", Nu_bottom = -Nu_top to 1e-8: " << dlmfd_tests::yes_no(std::abs(nb + nt) < 1e-8)
        << ", |Nu - 2| < 1e-2: " << dlmfd_tests::yes_no(std::abs(nb - 2.) < 1e-2) << std::endl;
    out << "  L2 error of T: FD " << dlmfd_tests::digits(fd.summary.last.at("L2_error_temperature"), 3) << ", FE-lumped "
        << dlmfd_tests::digits(fl.summary.last.at("L2_error_temperature"), 3) << ", the same to 1e-6: "
        << dlmfd_tests::yes_no(relative(fd.summary.last.at("L2_error_temperature"),
                                        fl.summary.last.at("L2_error_temperature")) < 1e-6)
        << std::endl;
  }
  {
    const std::vector<std::string> o = {"geometry/cells per unit length=8", "time/end time=0.5",
                                        "particles/uzawa tolerance=1e-10", "time/output interval=50"};
    const auto fd = run("prm/settling_stokes.prm", o, "fd", comm);
    const auto fl = run("prm/settling_stokes.prm", o, "fe-lumped", comm);
    out << "settling cylinder, h = a/4, t = 0.5: U_y FD = " << dlmfd_tests::digits(fd.uy, 5)
        << ", FE-lumped = " << dlmfd_tests::digits(fl.uy, 5) << std::endl;
    out << "  |dU_y| / |U_y| < 1e-3 (ADI splitting): " << dlmfd_tests::yes_no(relative(fd.uy, fl.uy) < 1e-3)
        << ", |dy| < 1e-4: " << dlmfd_tests::yes_no(std::abs(fd.y - fl.y) < 1e-4) << std::endl;
  }
  for (const std::string scheme : {"coupled", "simple"})
    {
      const std::vector<std::string> o = {"geometry/cells per unit length=8", "time/end time=1",
                                          "time/output interval=100", "particles/solid temperature scheme=" + scheme};
      const auto fd = run("prm/catalyst_particle.prm", o, "fd", comm);
      const auto fl = run("prm/catalyst_particle.prm", o, "fe-lumped", comm);
      out << "catalyst, " << scheme << " scheme, h = 1/8, t = 1: U_y FD = " << dlmfd_tests::digits(fd.uy, 5)
          << ", FE-lumped = " << dlmfd_tests::digits(fl.uy, 5) << "; mean T_s FD = " << dlmfd_tests::digits(fd.Ts, 5)
          << ", FE-lumped = " << dlmfd_tests::digits(fl.Ts, 5) << std::endl;
      out << "  |dU_y| / |U_y| < 1e-3: " << dlmfd_tests::yes_no(relative(fd.uy, fl.uy) < 1e-3)
          << ", |dT_s| / T_s < 1e-4: " << dlmfd_tests::yes_no(relative(fd.Ts, fl.Ts) < 1e-4)
          << ", heat content to 1e-4: "
          << dlmfd_tests::yes_no(relative(fd.summary.last.at("heat_content"), fl.summary.last.at("heat_content")) < 1e-4)
          << std::endl;
    }
}
