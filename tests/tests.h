// Shared helpers of the deal.II-style tests: every test writes its results
// to the file "output" (rank 0 only), which ctest compares with numdiff
// against the committed *.output file.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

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

  /// Path of a file relative to the repository root.
  inline std::string repository_file(const std::string &relative)
  {
    return std::string(SOURCE_DIR) + "/../../" + relative;
  }
} // namespace dlmfd_tests
