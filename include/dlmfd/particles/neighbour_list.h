// The pairs of particles whose surfaces are closer than a given reach, found
// by binning the centres into square cells (O(N) per update for a bounded
// number of particles per bin), with the periodic distance in x where the
// box is periodic. Used by the collision forces (reach: the lubrication
// cut-off or the repulsive range) and their overlap check; the bins also
// serve the random placement of a suspension.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/particles/particle.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace dlmfd
{
  /// Square bins of points over the box, at least @p width wide, periodic in
  /// x and in y where the box is: the points within @p width of x are in x's
  /// bin or in the eight around it.
  class CellBins
  {
  public:
    CellBins(const GeometryParameters &geometry, double width);
    void insert(unsigned int index, const Point<2> &x);
    /// Calls f(index) for every point inserted into the 3 x 3 bins around x
    /// (each bin once, also where fewer than three columns wrap around).
    template <typename Function>
    void for_each_near(const Point<2> &x, const Function &f) const;

  private:
    std::pair<int, int> bin(const Point<2> &x) const;

    bool                                   periodic_x, periodic_y;
    double                                 length, height;
    int                                    nx, ny;
    std::vector<std::vector<unsigned int>> bins;
  };

  class NeighbourList
  {
  public:
    explicit NeighbourList(const GeometryParameters &geometry);

    struct Pair
    {
      unsigned int p, q;          // p < q
      Tensor<1, 2> separation;    // X_q - X_p, the shortest way round if periodic
      double       gap;           // |separation| - a_p - a_q (negative: overlap)
    };

    /// Every pair (p < q) with gap < @p reach, sorted by (p, q), so that the
    /// result does not depend on the binning.
    void update(const std::vector<Particle> &particles, double reach);
    const std::vector<Pair> &pairs() const { return found; }

  private:
    GeometryParameters geometry;
    std::vector<Pair>  found;
  };

  template <typename Function>
  void CellBins::for_each_near(const Point<2> &x, const Function &f) const
  {
    const auto [I, J] = bin(x);
    // the bin index of I + d in a direction of n bins, or -1 where there is none;
    // with fewer than three bins, the wrap reaches a bin twice: once
    auto wrap = [](const int i, const int d, const int n, const bool periodic) {
      int k = i + d;
      if (k < 0 || k >= n)
        {
          if (!periodic)
            return -1;
          k = (k + n) % n;
        }
      if (periodic && ((n == 1 && d != 0) || (n == 2 && d == 1)))
        return -1;
      return k;
    };
    for (int dI = -1; dI <= 1; ++dI)
      {
        const int K = wrap(I, dI, nx, periodic_x);
        if (K < 0)
          continue;
        for (int dJ = -1; dJ <= 1; ++dJ)
          {
            const int L = wrap(J, dJ, ny, periodic_y);
            if (L < 0)
              continue;
            for (const unsigned int q : bins[K + nx * L])
              f(q);
          }
      }
  }
} // namespace dlmfd
