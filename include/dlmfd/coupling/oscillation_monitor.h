// Detects a growing step-to-step oscillation in a sequence of vectors
// (the changes lambda^{n+1} - lambda^n of an explicit scheme's multiplier).
//
// A transient that the time step resolves changes smoothly: the second
// difference |c_n - c_{n-1}| is much smaller than the change |c_n|. An
// explicit scheme beyond its stability limit has an eigenvalue of modulus
// above 1 and an argument near pi (period 2 to 3 steps), so that its mode
// makes |c_n - c_{n-1}| larger than |c_n|. The monitor sums both over
// windows of steps; a window is oscillating when the second differences
// outweigh the changes, and the instability is declared when several
// windows in a row oscillate and the mean change grows from each window to
// the next by more than a factor. A decaying oscillation (a start-up
// transient, a particle crossing a cell) and a smooth growth (heating) do not
// satisfy both (checked on the stable catalyst runs, doc/verification.md, section 9).
#pragma once

#include <dlmfd/core/state_archive.h>

#include <deal.II/lac/vector.h>

#include <algorithm>
#include <vector>

namespace dlmfd
{
  class OscillationMonitor
  {
  public:
    /// @p window steps per window, @p windows oscillating windows in a row,
    /// each one's mean change above @p growth times its predecessor's.
    OscillationMonitor(unsigned int window = 10, unsigned int windows = 3, double growth = 1.5)
      : window(window), windows(windows), growth(growth)
    {}

    /// Adds the change of one step; @p scale is the size of the quantity
    /// itself (changes below 1e-8 scale are round-off and never oscillate).
    /// Returns true when the growing oscillation is detected.
    bool add(const dealii::Vector<double> &change, double scale)
    {
      if (previous.size() == change.size())
        {
          dealii::Vector<double> second = change;
          second -= previous;
          sum_change += change.l2_norm();
          sum_second += second.l2_norm();
          max_scale = std::max(max_scale, scale);
          if (++steps == window)
            close_window();
        }
      previous = change;
      return detected();
    }

    bool detected() const
    {
      if (run.size() < windows)
        return false;
      for (std::size_t i = 1; i < run.size(); ++i)
        if (run[i] <= growth * run[i - 1])
          return false;
      return true;
    }

    /// The growth of the mean change over the detected windows.
    double growth_factor() const { return run.size() < windows ? 1. : run.back() / run.front(); }
    /// Steps covered by the detection.
    unsigned int detected_steps() const { return windows * window; }

    /// The checkpoint: the open window and the run of oscillating windows.
    void save(StateWriter &out, const std::string &name) const
    {
      out.write(name + "_previous_change", previous);
      out.write(name + "_window", std::vector<double>{static_cast<double>(steps), sum_change, sum_second, max_scale});
      out.write(name + "_run", run);
    }
    void load(StateReader &in, const std::string &name)
    {
      in.read(name + "_previous_change", previous);
      const auto w = in.doubles(name + "_window", 4);
      steps        = static_cast<unsigned int>(w[0]);
      sum_change   = w[1];
      sum_second   = w[2];
      max_scale    = w[3];
      run          = in.doubles(name + "_run");
    }

  private:
    void close_window()
    {
      const double mean        = sum_change / window;
      const bool   oscillating = sum_second > sum_change && mean > 1e-8 * max_scale;
      if (!oscillating)
        run.clear();
      else
        {
          run.push_back(mean);
          if (run.size() > windows)
            run.erase(run.begin());
        }
      steps      = 0;
      sum_change = sum_second = max_scale = 0.;
    }

    unsigned int           window, windows;
    double                 growth;
    dealii::Vector<double> previous;
    unsigned int           steps      = 0;
    double                 sum_change = 0., sum_second = 0., max_scale = 0.;
    std::vector<double>    run; // mean change of the last oscillating windows in a row
  };
} // namespace dlmfd
