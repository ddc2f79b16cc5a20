#include <dlmfd/core/input_error.h>
#include <dlmfd/postprocess/csv_table.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <cstdio>

namespace dlmfd
{
  CsvTable::CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm)
    : names(columns)
    , writer(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
    if (!writer)
      return;
    out.open(file);
    if (!out)
      throw RunError(file + ": cannot open for writing");
    for (unsigned int i = 0; i < names.size(); ++i)
      out << (i ? "," : "") << names[i];
    out << '\n' << std::flush;
  }

  void CsvTable::add_row(const std::vector<double> &values)
  {
    AssertThrow(values.size() == names.size(),
                dealii::ExcDimensionMismatch(values.size(), names.size()));
    if (!writer)
      return;
    char buffer[64];
    for (unsigned int i = 0; i < values.size(); ++i)
      {
        std::snprintf(buffer, sizeof(buffer), "%.12g", values[i]);
        out << (i ? "," : "") << buffer;
      }
    out << '\n' << std::flush;
  }
} // namespace dlmfd
