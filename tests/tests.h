// Shared helpers of the deal.II-style tests: every test writes its results
// to the file "output" (rank 0 only), which ctest compares with numdiff
// against the committed *.output file.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace dlmfd_tests
{
  /// The file "output" on rank 0, a sink elsewhere.
  class Output
  {
  public:
    explicit Output(MPI_Comm comm)
    {
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        file.open("output");
    }
    template <typename T>
    Output &operator<<(const T &x)
    {
      if (file.is_open())
        file << x;
      return *this;
    }
    Output &operator<<(std::ostream &(*manip)(std::ostream &))
    {
      if (file.is_open())
        manip(file);
      return *this;
    }

  private:
    std::ofstream file;
  };

  /// x printed with n significant digits (stable, comparable text).
  inline std::string digits(const double x, const int n)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", n, x);
    return buffer;
  }

  inline const char *yes_no(const bool b) { return b ? "yes" : "NO"; }

  /// Parameters from a case file of the repository, with overrides.
  inline dlmfd::Parameters case_parameters(const std::string &file, const std::vector<std::string> &overrides)
  {
    dealii::ParameterHandler prm;
    return dlmfd::read_parameters(prm, file, overrides);
  }

  /// The rows of a CSV table a run wrote (statistics.csv, particles.csv),
  /// each as its values by column name.
  inline std::vector<std::map<std::string, double>> read_table(const std::string &file)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    const auto                                 header = dealii::Utilities::split_string_list(line, ',');
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line))
      {
        const auto                    values = dealii::Utilities::split_string_list(line, ',');
        std::map<std::string, double> row;
        for (unsigned int c = 0; c < header.size() && c < values.size(); ++c)
          row[header[c]] = std::stod(values[c]);
        rows.push_back(std::move(row));
      }
    return rows;
  }

  /// Path of a file relative to the repository root.
  inline std::string repository_file(const std::string &relative)
  {
    return std::string(SOURCE_DIR) + "/../../" + relative;
  }
} // namespace dlmfd_tests
