#include <dlmfd/core/input_error.h>
#include <dlmfd/postprocess/csv_table.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace dlmfd
{
  namespace
  {
    std::string header_line(const std::vector<std::string> &names)
    {
      std::string h;
      for (unsigned int i = 0; i < names.size(); ++i)
        h += (i ? "," : "") + names[i];
      return h;
    }
  } // namespace

  CsvTable::CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm)
    : file(file)
    , names(columns)
    , writer(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
    if (!writer)
      return;
    out.open(file);
    if (!out)
      throw RunError(file + ": cannot open for writing");
    out << header_line(names) << '\n' << std::flush;
  }

  CsvTable::CsvTable(const std::string &file, const std::vector<std::string> &columns, MPI_Comm comm,
                     const unsigned int last_step)
    : file(file)
    , names(columns)
    , writer(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
    std::string error;
    if (writer)
      {
        const auto step_column = std::find(names.begin(), names.end(), "step");
        std::ifstream in(file);
        std::string   header;
        if (step_column == names.end())
          error = file + ": a table without a step column cannot be continued";
        else if (!in || !std::getline(in, header))
          error = file + ": missing or empty; the resumed run cannot continue it";
        else if (header != header_line(names))
          error = file + ": its columns <" + header + "> are not this run's <" + header_line(names) + ">";
        else
          {
            // keep the rows up to the checkpoint; a row cut off by a kill ends the file
            const std::size_t        column = step_column - names.begin();
            std::vector<std::string> kept;
            for (std::string line; std::getline(in, line);)
              {
                std::vector<std::string> fields;
                std::stringstream        s(line);
                for (std::string f; std::getline(s, f, ',');)
                  fields.push_back(f);
                if (fields.size() != names.size())
                  break;
                char        *end  = nullptr;
                const double step = std::strtod(fields[column].c_str(), &end);
                if (end == fields[column].c_str() || *end != '\0' || step > last_step)
                  break;
                kept.push_back(line);
              }
            in.close();
            const std::string temporary = file + ".tmp";
            {
              std::ofstream rewritten(temporary);
              rewritten << header << '\n';
              for (const auto &line : kept)
                rewritten << line << '\n';
              rewritten.close();
              if (!rewritten)
                error = temporary + ": cannot write";
            }
            std::error_code e;
            if (error.empty())
              std::filesystem::rename(temporary, file, e);
            if (e)
              error = file + ": cannot replace (" + e.message() + ")";
            if (error.empty())
              {
                out.open(file, std::ios::app);
                if (!out)
                  error = file + ": cannot open for appending";
              }
          }
      }
    error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      throw RunError(error);
  }

  void CsvTable::add_row(const CsvRow &row)
  {
    for (const auto &[name, value] : row)
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw RunError(file + ": a row names the column <" + name + ">, which the table does not have");
    if (row.size() != names.size())
      for (const auto &name : names)
        if (row.find(name) == row.end())
          throw RunError(file + ": a row has no value for the column <" + name + ">");
    if (!writer)
      return;
    char buffer[64];
    for (unsigned int i = 0; i < names.size(); ++i)
      {
        std::snprintf(buffer, sizeof(buffer), "%.12g", row.at(names[i]));
        out << (i ? "," : "") << buffer;
      }
    out << '\n' << std::flush;
  }
} // namespace dlmfd
