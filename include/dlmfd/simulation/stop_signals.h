// Clean stops: SIGTERM, SIGINT and SIGUSR1 (what batch systems send before
// a job's time is up) do not kill the run; they are noted, and the time loop
// asks at the end of every step whether any rank got one, writes a
// checkpoint and returns. A second signal of the same kind acts as usual
// (the handler is reset after the first), so that a stuck run can still be
// killed.
#pragma once

#include <mpi.h>

namespace dlmfd
{
  class StopSignals
  {
  public:
    /// Installs the handlers (the previous ones come back with the destructor).
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals &) = delete;
    StopSignals &operator=(const StopSignals &) = delete;

    /// The signal any rank has received so far, 0 if none (collective).
    /// With @p root_flag, rank 0's flag is combined in the same reduction
    /// (e.g. "a wall-clock checkpoint is due"), and returned in it.
    int received(MPI_Comm comm, bool &root_flag) const;

    /// The name of signal @p s (SIGTERM, ...).
    static const char *name(int s);
  };
} // namespace dlmfd
