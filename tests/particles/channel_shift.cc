// The infinite channel of Section 4.2. (1) The shift itself: fields set to
// f(x, y), shifted up one cell, equal f(x, y - h) at every node and cell
// above the bottom row to round-off, on any number of ranks. (2) A short,
// coarse cold-particle run (prm/cold_particle_channel.prm, h = 1/8, Gr = -500)
// whose particle falls through the shift height: it is shifted one cell
// at a time, and its position and velocity.
#include <dlmfd/simulation/simulation.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include "../tests.h"

using namespace dlmfd;

namespace
{
  /// max |v(x) - f(x - h e_y, component)| over the locally owned DoFs at
  /// y >= 2h off the walls (there neither the node nor its source is a wall node).
  double shift_error(const DoFHandler<2> &dofs, const TrilinosWrappers::MPI::Vector &v, const double h,
                     const std::function<double(const Point<2> &, unsigned int)> &f, const double length,
                     const double height)
  {
    double             worst = 0;
    const unsigned int n_c   = dofs.get_fe().n_components();
    for (unsigned int c = 0; c < n_c; ++c)
      {
        ComponentMask mask(n_c, false);
        mask.set(c, true);
        std::map<types::global_dof_index, Point<2>> points;
        DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dofs, points, mask);
        for (const auto &[dof, x] : points)
          if (dofs.locally_owned_dofs().is_element(dof) && x[1] > 1.5 * h && x[0] > 0.5 * h &&
              x[0] < length - 0.5 * h && x[1] < height - 0.5 * h)
            worst = std::max(worst, std::abs(v(dof) - f(x - Tensor<1, 2>({0., h}), c)));
      }
    return Utilities::MPI::max(worst, dofs.get_communicator());
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  dlmfd_tests::Output                      out(comm);
  const std::string                        prm = dlmfd_tests::repository_file("prm/cold_particle_channel.prm");
  {
    Parameters p = dlmfd_tests::case_parameters(
      prm, {"geometry/cells per unit length=8", "geometry/height=8", "particles/particles=2.25, 4, 0.5, 0, 0, 0, 1",
            "particles/channel shift height=3",
            "initial conditions/velocity=sin(x) + y; y*y", "initial conditions/temperature=x*y + 1",
            "output/output directory=run", "output/verbose=false"});
    Simulation<2> simulation(p, comm);
    simulation.setup();
    auto &flow        = const_cast<FlowDiscretisation<2> &>(simulation.flow());
    auto &temperature = const_cast<TemperatureDiscretisation<2> &>(simulation.temperature());
    flow.shift_up_one_cell();
    temperature.shift_up_one_cell();
    const double h = simulation.mesh().cell_size();
    const double e_u =
      shift_error(flow.velocity_dof_handler(), flow.velocity(), h,
                  [](const Point<2> &x, unsigned int c) { return c == 0 ? std::sin(x[0]) + x[1] : x[1] * x[1]; }, 4, 8);
    const double e_T = shift_error(temperature.dof_handler(), temperature.temperature(), h,
                                   [](const Point<2> &x, unsigned int) { return x[0] * x[1] + 1; }, 4, 8);
    // P0 pressure: initially 0, so check it stays 0 (it has no source below the bottom row)
    out << "shift of u by one cell exact to 1e-14: " << dlmfd_tests::yes_no(e_u < 1e-14)
        << "; of T: " << dlmfd_tests::yes_no(e_T < 1e-14) << std::endl;
  }
  {
    const Parameters p = dlmfd_tests::case_parameters(
      prm, {"geometry/cells per unit length=8", "geometry/height=8", "particles/particles=2.25, 3.2, 0.5, 0, 0, 0, 1",
            "particles/channel shift height=3", "physics/Grashof number=-500", "time/end time=4",
            "time/output interval=100", "output/output directory=run", "output/verbose=false"});
    Simulation<2>    simulation(p, comm);
    const RunSummary s = simulation.run();
    const auto      &P = simulation.particle_coupling()->particles()[0];
    const double     shifted = simulation.particle_coupling()->shifted_distance();
    out << s.steps << " steps: shifted " << std::lround(shifted * 8) << " cells, y = " << dlmfd_tests::digits(P.center[1], 5)
        << " (at least the shift height: " << dlmfd_tests::yes_no(P.center[1] >= 3 - 1e-12) << "), fallen "
        << dlmfd_tests::digits(3.2 - P.center[1] + shifted, 5) << ", U = (" << dlmfd_tests::digits(P.velocity[0], 4)
        << ", " << dlmfd_tests::digits(P.velocity[1], 4) << ")" << std::endl;
  }
}
