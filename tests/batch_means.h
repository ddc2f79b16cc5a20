// The mean of a correlated series and its standard error from batch means:
// the series cut into @p batches equal batches (a remainder is left out),
// the error the spread of the batch means over sqrt(batches - 1). Shared by
// the fluctuation tests (simulation/fluctuating_fluid, fd/random_flux).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace dlmfd_tests
{
  /// (mean, standard error) of @p series by @p batches batch means.
  inline std::pair<double, double> batch_mean(const std::vector<double> &series, const unsigned int batches = 20)
  {
    const unsigned int per  = series.size() / batches;
    double             mean = 0, sq = 0;
    for (unsigned int b = 0; b < batches; ++b)
      {
        double m = 0;
        for (unsigned int i = b * per; i < (b + 1) * per; ++i)
          m += series[i] / per;
        mean += m / batches;
        sq += m * m / batches;
      }
    return {mean, std::sqrt(std::max(sq - mean * mean, 0.) / (batches - 1))};
  }
} // namespace dlmfd_tests
