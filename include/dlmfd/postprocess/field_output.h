// VTU/PVTU files of the fluid fields (velocity, pressure, temperature,
// vorticity, MPI rank) per output step, and a PVD series for ParaView that
// is rewritten after every step so that it is valid whenever the run stops.
#pragma once

#include <dlmfd/core/discretisation.h>

#include <string>
#include <utility>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class FieldOutput
  {
  public:
    FieldOutput(const std::string &directory, const std::string &basename, MPI_Comm comm);

    void write(unsigned int step, double time, const FlowDiscretisation<dim> &flow,
               const TemperatureDiscretisation<dim> &temperature);

    /// The files written so far, (time, record): the PVD series, which a
    /// resumed run continues.
    const std::vector<std::pair<double, std::string>> &written() const { return series; }
    void continue_series(const std::vector<std::pair<double, std::string>> &written) { series = written; }

  private:
    std::string                               directory, basename;
    MPI_Comm                                  comm;
    std::vector<std::pair<double, std::string>> series;
  };
} // namespace dlmfd
