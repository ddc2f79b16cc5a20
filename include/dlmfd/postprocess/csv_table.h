// A CSV table written row by row on rank 0 and flushed after every row, so
// that a run that stops (an error, a kill) leaves a valid file behind.
// Values are given by column name, so that a row cannot shift: a row must
// name every column once and nothing else.
#pragma once

#include <deal.II/base/mpi.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace dlmfd
{
  /// One row: value by column name.
  using CsvRow = std::map<std::string, double>;

  class CsvTable
  {
  public:
    /// A new table with the header @p columns (an existing file is replaced).
    CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm);
    /// The table of a resumed run: @p file must exist with the same header;
    /// its rows after @p last_step (column "step"), which the resumed run
    /// writes again, are dropped, and new rows are appended.
    CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm, unsigned int last_step);
    /// Appends one row; it must hold exactly the table's columns.
    void add_row(const CsvRow &row);
    const std::vector<std::string> &columns() const { return names; }

  private:
    std::string              file;
    std::vector<std::string> names;
    bool                     writer;
    std::ofstream            out;
  };
} // namespace dlmfd
