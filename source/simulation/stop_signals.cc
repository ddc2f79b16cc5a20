#include <dlmfd/simulation/stop_signals.h>

#include <deal.II/base/mpi.h>

#include <csignal>

namespace dlmfd
{
  namespace
  {
    volatile std::sig_atomic_t received_signal = 0;

    void note_signal(const int s)
    {
      received_signal = s;
    }

    constexpr int handled[] = {SIGTERM, SIGINT, SIGUSR1};
    struct sigaction previous[3];
  } // namespace

  StopSignals::StopSignals()
  {
    received_signal = 0;
    struct sigaction action = {};
    action.sa_handler       = note_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    for (unsigned int i = 0; i < 3; ++i)
      sigaction(handled[i], &action, &previous[i]);
  }

  StopSignals::~StopSignals()
  {
    for (unsigned int i = 0; i < 3; ++i)
      sigaction(handled[i], &previous[i], nullptr);
  }

  int StopSignals::received(MPI_Comm comm, bool &root_flag) const
  {
    int local[2] = {static_cast<int>(received_signal),
                    dealii::Utilities::MPI::this_mpi_process(comm) == 0 && root_flag ? 1 : 0};
    int global[2];
    MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, comm);
    root_flag = global[1] != 0;
    return global[0];
  }

  const char *StopSignals::name(const int s)
  {
    switch (s)
      {
        case SIGTERM:
          return "SIGTERM";
        case SIGINT:
          return "SIGINT";
        case SIGUSR1:
          return "SIGUSR1";
        default:
          return "a signal";
      }
  }
} // namespace dlmfd
