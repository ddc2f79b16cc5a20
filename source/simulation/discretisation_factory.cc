#include <dlmfd/core/input_error.h>
#include <dlmfd/fd/fd_flow.h>
#include <dlmfd/fd/fd_temperature.h>
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/temperature_solver.h>
#include <dlmfd/simulation/discretisation_factory.h>

namespace dlmfd
{
  namespace
  {
    void check_serial(const FluidMesh<2> &mesh)
    {
      if (Utilities::MPI::n_mpi_processes(mesh.communicator()) != 1)
        throw InputError("entry <discretisation>: finite difference runs on one MPI rank (the paper's serial "
                         "scheme), not on " + std::to_string(Utilities::MPI::n_mpi_processes(mesh.communicator())) +
                         "; run it without mpirun or with -np 1");
    }
  } // namespace

  template <>
  std::unique_ptr<FlowDiscretisation<2>> make_flow_discretisation(const FluidMesh<2> &mesh, const Parameters &parameters)
  {
    if (parameters.discretisation == Parameters::Discretisation::finite_difference)
      {
        check_serial(mesh);
        return std::make_unique<fd::FiniteDifferenceFlow>(mesh, parameters);
      }
    return std::make_unique<FlowSolver<2>>(mesh, parameters);
  }

  template <>
  std::unique_ptr<TemperatureDiscretisation<2>> make_temperature_discretisation(const FluidMesh<2> &mesh,
                                                                                const Parameters   &parameters)
  {
    if (parameters.discretisation == Parameters::Discretisation::finite_difference)
      return std::make_unique<fd::FiniteDifferenceTemperature>(mesh, parameters);
    return std::make_unique<TemperatureSolver<2>>(mesh, parameters);
  }

  // 3D: the finite element path (Parameters::check stops a finite-difference case)
  template <>
  std::unique_ptr<FlowDiscretisation<3>> make_flow_discretisation(const FluidMesh<3> &mesh, const Parameters &parameters)
  {
    AssertThrow(parameters.discretisation == Parameters::Discretisation::finite_element,
                ExcMessage("the finite-difference path is 2D"));
    return std::make_unique<FlowSolver<3>>(mesh, parameters);
  }

  template <>
  std::unique_ptr<TemperatureDiscretisation<3>> make_temperature_discretisation(const FluidMesh<3> &mesh,
                                                                                const Parameters   &parameters)
  {
    AssertThrow(parameters.discretisation == Parameters::Discretisation::finite_element,
                ExcMessage("the finite-difference path is 2D"));
    return std::make_unique<TemperatureSolver<3>>(mesh, parameters);
  }
} // namespace dlmfd
