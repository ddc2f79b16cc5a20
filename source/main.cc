// dlmfd: run a case from a deal.II parameter file.
//
//   dlmfd [--resume] [--set "subsection/entry=value"]... case.prm
//   dlmfd --help | --print-parameters[=json]
//
// Every error the input or the run can cause ends with one line on stderr
// and exit code 1.
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/parameters.h>
#include <dlmfd/simulation/simulation.h>

#include <deal.II/base/mpi.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace
{
  const char *usage =
    "usage: dlmfd [--resume] [--set \"subsection/entry=value\"]... case.prm\n"
    "       dlmfd --help | --print-parameters[=json]\n"
    "\n"
    "Runs the case described by the deal.II parameter file case.prm. --set overrides\n"
    "one entry after the file is read (repeatable; e.g. --set \"physics/Grashof number=1e4\").\n"
    "--resume continues from the newest checkpoint in the case's output directory (the\n"
    "end time, the output and the checkpoint entries may change; nothing else). SIGTERM,\n"
    "SIGINT or SIGUSR1 stop a run after the current step with a checkpoint (exit code 0).\n"
    "The entries, their documentation and defaults:\n";

  void print_parameters(std::ostream &out, const bool json = false)
  {
    dealii::ParameterHandler prm;
    dlmfd::Parameters::declare_parameters(prm);
    prm.print_parameters(out, json ? dealii::ParameterHandler::JSON : dealii::ParameterHandler::PRM);
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                          comm = MPI_COMM_WORLD;
  const bool                               root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  // Outside the try block: their destructors (MPI-collective timer summaries)
  // must not run while an exception unwinds. One of the two, by the case's
  // `dimension`.
  std::unique_ptr<dlmfd::Simulation<2>> simulation_2d;
  std::unique_ptr<dlmfd::Simulation<3>> simulation_3d;
  try
    {
      std::vector<std::string> overrides;
      std::string              file;
      bool                     resume = false;
      for (int i = 1; i < argc; ++i)
        {
          const std::string a = argv[i];
          if (a == "--help" || a == "-h")
            {
              if (root)
                {
                  std::cout << usage << '\n';
                  print_parameters(std::cout);
                }
              return 0;
            }
          if (a == "--print-parameters" || a == "--print-parameters=json")
            {
              // json: with each entry's pattern (the parameter sweep of tests/cli reads it)
              if (root)
                print_parameters(std::cout, a != "--print-parameters");
              return 0;
            }
          if (a == "--resume")
            resume = true;
          else if (a == "--set")
            {
              if (i + 1 >= argc)
                throw dlmfd::InputError("--set needs an argument \"subsection/entry=value\"");
              overrides.push_back(argv[++i]);
            }
          else if (a.rfind("--", 0) == 0)
            throw dlmfd::InputError("unknown option <" + a + "> (see dlmfd --help)");
          else if (!file.empty())
            throw dlmfd::InputError("more than one parameter file given: <" + file + "> and <" + a + ">");
          else
            file = a;
        }
      if (file.empty())
        throw dlmfd::InputError("no parameter file given (see dlmfd --help)");

      dealii::ParameterHandler prm;
      const dlmfd::Parameters  parameters = dlmfd::read_parameters(prm, file, overrides);

      if (parameters.dimension == 3)
        {
          simulation_3d = std::make_unique<dlmfd::Simulation<3>>(parameters, comm, resume);
          simulation_3d->run();
        }
      else
        {
          simulation_2d = std::make_unique<dlmfd::Simulation<2>>(parameters, comm, resume);
          simulation_2d->run();
        }
    }
  catch (const dlmfd::InputError &e)
    {
      if (root)
        std::cerr << "dlmfd: error: " << e.what() << std::endl;
      return 1;
    }
  catch (const dlmfd::RunError &e)
    {
      if (root)
        std::cerr << "dlmfd: error: " << e.what() << std::endl;
      return 1;
    }
  catch (const dealii::ExceptionBase &e)
    {
      if (root)
        std::cerr << "dlmfd: internal error: " << dlmfd::one_line(e.what()) << std::endl;
      return 1;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "dlmfd: error: " << dlmfd::one_line(e.what()) << std::endl;
      return 1;
    }
  return 0;
}
