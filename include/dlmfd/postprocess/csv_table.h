// A CSV table written row by row on rank 0 and flushed after every row, so
// that a run that stops (an error, a kill) leaves a valid file behind.
#pragma once

#include <deal.II/base/mpi.h>

#include <fstream>
#include <string>
#include <vector>

namespace dlmfd
{
  class CsvTable
  {
  public:
    CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm);

    /// Appends one row; the values must match the columns in number.
    void add_row(const std::vector<double> &values);

    const std::vector<std::string> &columns() const { return names; }

  private:
    std::vector<std::string> names;
    bool                     writer;
    std::ofstream            out;
  };
} // namespace dlmfd
