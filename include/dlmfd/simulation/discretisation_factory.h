// The discretisation of the prm's `discretisation` entry: the FE solvers
// (fe/) or the paper's finite differences (fd/), behind the interfaces of
// core/discretisation.h.
#pragma once

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <memory>

namespace dlmfd
{
  template <int dim>
  std::unique_ptr<FlowDiscretisation<dim>> make_flow_discretisation(const FluidMesh<dim> &mesh,
                                                                    const Parameters     &parameters);
  template <int dim>
  std::unique_ptr<TemperatureDiscretisation<dim>> make_temperature_discretisation(const FluidMesh<dim> &mesh,
                                                                                  const Parameters     &parameters);
} // namespace dlmfd
