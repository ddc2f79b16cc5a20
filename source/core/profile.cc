#include <dlmfd/core/input_error.h>
#include <dlmfd/core/profile.h>

#include <fstream>
#include <set>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  Profile &Profile::process()
  {
    static Profile profile;
    return profile;
  }

  void Profile::add(const std::string &region, const double seconds)
  {
    auto &r = regions[region];
    ++r.calls;
    r.seconds += seconds;
  }

  void Profile::write(const std::string &file, const MPI_Comm comm) const
  {
    // the union of the regions of all ranks (a rank without particles, say,
    // may never enter some): a region a rank did not enter has 0 s there
    const auto all = Utilities::MPI::gather(comm, regions, 0);
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::set<std::string> names;
    for (const auto &rank : all)
      for (const auto &[name, region] : rank)
        names.insert(name);
    std::ofstream f(file);
    f << "region,calls";
    for (unsigned int r = 0; r < all.size(); ++r)
      f << ",seconds_rank" << r;
    f << '\n';
    for (const auto &name : names)
      {
        unsigned long calls = 0;
        for (const auto &rank : all)
          if (const auto it = rank.find(name); it != rank.end())
            calls = std::max(calls, it->second.calls);
        f << '"' << name << "\"," << calls;
        for (const auto &rank : all)
          {
            const auto it = rank.find(name);
            f << ',' << (it == rank.end() ? 0. : it->second.seconds);
          }
        f << '\n';
      }
    if (!f)
      throw RunError("cannot write " + file);
  }
} // namespace dlmfd
