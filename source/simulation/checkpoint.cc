#include <dlmfd/core/input_error.h>
#include <dlmfd/simulation/checkpoint.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>

#include <boost/crc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

namespace dlmfd
{
  namespace fs = std::filesystem;

  namespace
  {
    constexpr double format_version = 1;

    /// Entries a resumed run may change: they decide when to stop and what
    /// to write, not the state.
    bool may_change_on_resume(const std::string &path)
    {
      return path.rfind("output/", 0) == 0 || path == "time/end time" || path == "time/output interval" ||
             path == "time/steady state tolerance" || path == "time/checkpoint interval" ||
             path == "time/checkpoint wall interval";
    }

    std::map<std::string, std::string> by_path(const std::vector<std::string> &entries)
    {
      std::map<std::string, std::string> m;
      for (const auto &e : entries)
        {
          const auto eq = e.find(" = ");
          m[e.substr(0, eq)] = eq == std::string::npos ? "" : e.substr(eq + 3);
        }
      return m;
    }

    /// (bytes, CRC-32) of a file.
    std::pair<std::uintmax_t, unsigned int> file_checksum(const std::string &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw RunError(file + ": cannot open");
      boost::crc_32_type crc;
      std::uintmax_t     bytes = 0;
      std::vector<char>  buffer(1 << 20);
      while (in)
        {
          in.read(buffer.data(), buffer.size());
          crc.process_bytes(buffer.data(), in.gcount());
          bytes += in.gcount();
        }
      return {bytes, crc.checksum()};
    }

    /// The steps of the checkpoint-<step> directories in @p directory, newest first.
    std::vector<unsigned int> checkpoint_steps(const std::string &directory)
    {
      std::vector<unsigned int> steps;
      const std::regex          name("checkpoint-([0-9]+)");
      std::error_code           error;
      for (const auto &entry : fs::directory_iterator(directory, error))
        {
          std::smatch      m;
          const std::string file = entry.path().filename().string();
          if (entry.is_directory() && std::regex_match(file, m, name))
            steps.push_back(std::stoul(m[1]));
        }
      std::sort(steps.rbegin(), steps.rend());
      return steps;
    }

    std::string join(const std::vector<std::string> &items)
    {
      std::string s;
      for (const auto &i : items)
        s += (s.empty() ? "" : ", ") + i;
      return s;
    }

    std::string checkpoint_name(const unsigned int step)
    {
      return "checkpoint-" + std::to_string(step);
    }

    /// Rank 0 did @p work; every rank throws its RunError (collective).
    void on_root_collectively(MPI_Comm comm, const std::function<void()> &work)
    {
      std::string error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            work();
          }
        catch (const std::exception &e)
          {
            error = one_line(e.what());
            if (error.empty())
              error = "unknown error";
          }
      error = Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw RunError(error);
    }

    /// The fields grouped by DoFHandler, in the order of their first appearance.
    template <int dim>
    std::vector<std::vector<const StateVector<dim> *>> by_dof_handler(const std::vector<StateVector<dim>> &fields)
    {
      std::vector<std::vector<const StateVector<dim> *>> groups;
      for (const auto &f : fields)
        {
          auto g = std::find_if(groups.begin(), groups.end(),
                                [&](const auto &group) { return group.front()->dof_handler == f.dof_handler; });
          if (g == groups.end())
            groups.push_back({&f});
          else
            g->push_back(&f);
        }
      return groups;
    }
  } // namespace

  std::string changed_state_entry(const std::vector<std::string> &saved, const std::vector<std::string> &current,
                                  const std::vector<std::string> &defaults)
  {
    const auto before  = by_path(saved);
    const auto now     = by_path(current);
    const auto initial = by_path(defaults);
    for (const auto &[path, value] : before)
      {
        if (may_change_on_resume(path))
          continue;
        const auto n = now.find(path);
        if (n == now.end())
          return path + " (in the checkpoint, not known to this run)";
        if (n->second != value)
          return path + " = " + value + " at the checkpoint, " + n->second + " now";
      }
    for (const auto &[path, value] : now)
      if (!may_change_on_resume(path) && before.find(path) == before.end())
        {
          const auto d = initial.find(path);
          if (d == initial.end() || d->second != value)
            return path + " = " + value + " (not in the checkpoint, and not its default)";
        }
    return "";
  }

  template <int dim>
  Checkpoint<dim>::Checkpoint(const std::string &output_directory, MPI_Comm comm)
    : output_directory(output_directory)
    , comm(comm)
  {}

  template <int dim>
  std::string Checkpoint<dim>::write(const CheckpointHeader &header, const std::vector<std::string> &parameter_entries,
                                     const FluidMesh<dim> &mesh, const std::vector<StateVector<dim>> &fields,
                                     const std::function<void(StateWriter &)> &write_state) const
  {
    const std::string name      = checkpoint_name(header.step);
    const std::string directory = output_directory + "/" + name;
    const std::string temporary = directory + ".tmp";
    on_root_collectively(comm, [&]() {
      std::error_code error;
      fs::remove_all(temporary, error);
      if (!fs::create_directories(temporary, error) || error)
        throw RunError(temporary + ": cannot create the checkpoint directory (" + error.message() + ")");
    });

    // the fields, attached to the mesh: SolutionTransfer reads the values on
    // the locally owned cells, so it needs ghosted vectors
    using Transfer = parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector>;
    std::vector<std::unique_ptr<Transfer>>                      transfers;
    std::vector<std::unique_ptr<TrilinosWrappers::MPI::Vector>> ghosted;
    for (const auto &group : by_dof_handler(fields))
      {
        const DoFHandler<dim> &dofs = *group.front()->dof_handler;
        IndexSet               relevant;
        DoFTools::extract_locally_relevant_dofs(dofs, relevant);
        std::vector<const TrilinosWrappers::MPI::Vector *> in;
        for (const auto *f : group)
          {
            TrilinosWrappers::MPI::Vector owned(dofs.locally_owned_dofs(), comm);
            owned = *f->vector;
            ghosted.push_back(std::make_unique<TrilinosWrappers::MPI::Vector>(dofs.locally_owned_dofs(), relevant, comm));
            *ghosted.back() = owned;
            in.push_back(ghosted.back().get());
          }
        transfers.push_back(std::make_unique<Transfer>(dofs));
        transfers.back()->prepare_for_serialization(in);
      }
    mesh.triangulation().save(temporary + "/mesh");

    on_root_collectively(comm, [&]() {
      {
        std::ofstream out(temporary + "/state.txt");
        StateWriter   state(out);
        write_state(state);
        state.finish();
        out.close();
        if (!out)
          throw RunError(temporary + "/state.txt: cannot write (disk full?)");
      }
      std::vector<std::string> files, field_names;
      for (const auto &entry : fs::directory_iterator(temporary))
        files.push_back(entry.path().filename().string());
      std::sort(files.begin(), files.end());
      for (auto &f : files)
        {
          const auto [bytes, crc] = file_checksum(temporary + "/" + f);
          f += " " + std::to_string(bytes) + " " + std::to_string(crc);
        }
      for (const auto &group : by_dof_handler(fields))
        for (const auto *f : group)
          field_names.push_back(f->name);
      std::ofstream out(temporary + "/checkpoint.txt");
      StateWriter   w(out);
      w.write("format", format_version);
      w.write("step", static_cast<double>(header.step));
      w.write("time", header.time);
      w.write("wall_time", header.wall_time);
      w.write("ranks", static_cast<double>(Utilities::MPI::n_mpi_processes(comm)));
      w.write("parameters", parameter_entries);
      w.write("fields", field_names);
      w.write("files", files);
      w.finish();
      out.close();
      if (!out)
        throw RunError(temporary + "/checkpoint.txt: cannot write (disk full?)");

      // the rename makes it a checkpoint; then only the newest two stay
      std::error_code error;
      fs::remove_all(directory, error);
      fs::rename(temporary, directory, error);
      if (error)
        throw RunError(directory + ": cannot rename the checkpoint into place (" + error.message() + ")");
      const auto steps = checkpoint_steps(output_directory);
      for (unsigned int i = 2; i < steps.size(); ++i)
        fs::remove_all(output_directory + "/" + checkpoint_name(steps[i]), error);
    });
    return directory;
  }

  template <int dim>
  CheckpointHeader Checkpoint<dim>::read_header(const std::string &directory,
                                                std::vector<std::string> &parameter_entries) const
  {
    StateReader      in(directory + "/checkpoint.txt");
    CheckpointHeader header;
    if (in.scalar("format") != format_version)
      throw RunError(in.file_name() + ": written by another version of dlmfd (format " +
                     std::to_string(in.scalar("format")) + ")");
    header.step       = static_cast<unsigned int>(in.scalar("step"));
    header.time       = in.scalar("time");
    header.wall_time  = in.scalar("wall_time");
    header.ranks      = static_cast<unsigned int>(in.scalar("ranks"));
    parameter_entries = in.strings("parameters");
    header.fields     = in.strings("fields");
    const auto files  = in.strings("files");
    in.finish();
    for (const auto &f : files)
      {
        std::istringstream s(f);
        std::string        name;
        std::uintmax_t     bytes = 0;
        unsigned long      crc   = 0;
        if (!(s >> name >> bytes >> crc))
          throw RunError(in.file_name() + ": a malformed file record <" + f + ">");
        const std::string file = directory + "/" + name;
        if (!fs::exists(file))
          throw RunError(file + " is missing");
        const auto [found_bytes, found_crc] = file_checksum(file);
        if (found_bytes != bytes)
          throw RunError(file + " has " + std::to_string(found_bytes) + " bytes where the checkpoint recorded " +
                         std::to_string(bytes) + " (truncated?)");
        if (found_crc != crc)
          throw RunError(file + ": its checksum differs from the recorded one (the file was changed)");
      }
    header.directory = directory;
    return header;
  }

  template <int dim>
  CheckpointHeader Checkpoint<dim>::find(const std::vector<std::string> &parameter_entries) const
  {
    std::string chosen;
    on_root_collectively(comm, [&]() {
      if (!fs::is_directory(output_directory))
        throw RunError(output_directory + ": no such output directory, so no checkpoint to resume from");
      const auto steps = checkpoint_steps(output_directory);
      if (steps.empty())
        throw RunError(output_directory + ": no checkpoint to resume from");
      std::vector<std::string> reasons;
      for (const unsigned int step : steps)
        {
          const std::string directory = output_directory + "/" + checkpoint_name(step);
          try
            {
              std::vector<std::string> entries;
              read_header(directory, entries);
              chosen = directory;
              break;
            }
          catch (const RunError &e)
            {
              reasons.push_back(e.what());
            }
        }
      if (chosen.empty())
        {
          std::string message = output_directory + ": no readable checkpoint";
          for (const auto &r : reasons)
            message += "; " + r;
          throw RunError(message);
        }
      // the unreadable newer ones are not part of the history that continues
      for (unsigned int i = 0; i < reasons.size(); ++i)
        {
          const std::string bad = output_directory + "/" + checkpoint_name(steps[i]);
          std::error_code   error;
          fs::remove_all(bad + ".unreadable", error);
          fs::rename(bad, bad + ".unreadable", error);
          std::cout << "dlmfd: warning: " << reasons[i] << "; set aside as " << bad << ".unreadable, resuming from "
                    << chosen << std::endl;
        }
    });
    chosen = Utilities::MPI::broadcast(comm, chosen, 0);

    std::vector<std::string> saved;
    const CheckpointHeader   header = read_header(chosen, saved);
    ParameterHandler         declared;
    Parameters::declare_parameters(declared);
    const std::string changed = changed_state_entry(saved, parameter_entries, flatten(declared));
    if (!changed.empty())
      throw RunError(chosen + ": the parameters change <" + changed +
                     ">; a resumed run may change only the end time, the output and steady-state entries and the "
                     "checkpoint intervals");
    return header;
  }

  template <int dim>
  void Checkpoint<dim>::load_mesh(const CheckpointHeader &header, FluidMesh<dim> &mesh)
  {
    try
      {
        mesh.load(header.directory + "/mesh");
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        throw RunError(header.directory + "/mesh: cannot load (" + one_line(s.str()) + ")");
      }
  }

  template <int dim>
  void Checkpoint<dim>::load_fields(const CheckpointHeader &header, const std::vector<StateVector<dim>> &fields)
  {
    std::vector<std::string> names;
    for (const auto &group : by_dof_handler(fields))
      for (const auto *f : group)
        names.push_back(f->name);
    if (names != header.fields)
      throw RunError(header.directory + ": holds the fields <" + join(header.fields) +
                     ">, this run has <" + join(names) + ">");

    using Transfer = parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector>;
    for (const auto &group : by_dof_handler(fields))
      {
        const DoFHandler<dim> &dofs = *group.front()->dof_handler;
        const MPI_Comm         comm = dofs.get_triangulation().get_communicator();
        std::vector<TrilinosWrappers::MPI::Vector>   owned(group.size());
        std::vector<TrilinosWrappers::MPI::Vector *> out;
        for (auto &v : owned)
          {
            v.reinit(dofs.locally_owned_dofs(), comm);
            out.push_back(&v);
          }
        Transfer transfer(dofs);
        transfer.deserialize(out);
        for (unsigned int i = 0; i < group.size(); ++i)
          *group[i]->vector = owned[i];
      }
  }

  template <int dim>
  StateReader Checkpoint<dim>::open_state(const CheckpointHeader &header)
  {
    return StateReader(header.directory + "/state.txt");
  }

  template class Checkpoint<2>;
  template class Checkpoint<3>;
} // namespace dlmfd
