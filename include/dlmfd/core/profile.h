// Wall time below the sub-steps of timing.csv: named regions of the code
// (multiplier solves, point location, matrix assembly, ...) timed on every
// rank, so that a benchmark can say where a sub-step spends its time and on
// which rank (doc/benchmarks.md). Written as profile.csv at the end of a run:
// one row per region, the calls and the seconds of each rank.
//
// A region is timed by a scope object:
//
//   { const ProfileScope scope("rigidity: Uzawa CG"); ... }
//
// Regions may nest (the time of the inner one is part of the outer one).
// The cost is two clock reads per scope; the regions are at the level of a
// solve or an assembly, not of a quadrature point.
#pragma once

#include <deal.II/base/mpi.h>

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>

#include <chrono>
#include <utility>
#include <map>
#include <string>

namespace dlmfd
{
  class Profile
  {
  public:
    struct Region
    {
      unsigned long calls   = 0;
      double        seconds = 0.;
      template <class Archive>
      void serialize(Archive &archive, const unsigned int)
      {
        archive &calls &seconds;
      }
    };

    /// The regions of this process (one run per process).
    static Profile &process();

    void add(const std::string &region, double seconds);
    /// Forgets all regions (a new run in the same process, e.g. a test).
    void clear() { regions.clear(); }
    const std::map<std::string, Region> &data() const { return regions; }

    /// Writes @p file on rank 0: region, calls, seconds on each rank
    /// (collective). The calls are rank 0's (every rank runs the same code).
    void write(const std::string &file, MPI_Comm comm) const;

  private:
    std::map<std::string, Region> regions;
  };

  /// Adds the wall time from its construction to its destruction to a region.
  class ProfileScope
  {
  public:
    explicit ProfileScope(std::string region)
      : region(std::move(region))
      , start(std::chrono::steady_clock::now())
    {}
    ~ProfileScope()
    {
      Profile::process().add(region, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    ProfileScope(const ProfileScope &) = delete;
    ProfileScope &operator=(const ProfileScope &) = delete;

  private:
    std::string                           region;
    std::chrono::steady_clock::time_point start;
  };
} // namespace dlmfd
