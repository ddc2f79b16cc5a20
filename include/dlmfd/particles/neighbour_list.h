// The pairs of particles whose surfaces are closer than a given reach, found
// by binning the centres into cells (O(N) per update for a bounded number of
// particles per bin), with the periodic distance in the periodic
// directions. Used by the collision forces (reach: the lubrication cut-off
// or the repulsive range) and their overlap check; the bins also serve the
// random placement of a suspension.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/particles/particle.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace dlmfd
{
  /// Bins of points over the box, at least @p width wide in each direction,
  /// periodic where the box is: the points within @p width of x are in x's
  /// bin or in the 3^dim - 1 around it.
  template <int dim>
  class CellBins
  {
  public:
    CellBins(const GeometryParameters &geometry, double width);
    void insert(unsigned int index, const Point<dim> &x);
    /// Calls f(index) for every point inserted into the 3^dim bins around x
    /// (each bin once, also where fewer than three bins wrap around).
    template <typename Function>
    void for_each_near(const Point<dim> &x, const Function &f) const;

  private:
    std::array<int, dim> bin(const Point<dim> &x) const;
    std::array<bool, dim>                  periodic;
    std::array<double, dim>                extent;
    std::array<int, dim>                   n;
    std::vector<std::vector<unsigned int>> bins;
  };

  template <int dim>
  class NeighbourList
  {
  public:
    explicit NeighbourList(const GeometryParameters &geometry);
    struct Pair
    {
      unsigned int   p, q;       // p < q
      Tensor<1, dim> separation; // X_q - X_p, the shortest way round if periodic
      double         gap;        // |separation| - a_p - a_q (negative: overlap)
    };
    /// Every pair (p < q) with gap < @p reach, sorted by (p, q), so that the
    /// result does not depend on the binning.
    void update(const std::vector<Particle<dim>> &particles, double reach);
    const std::vector<Pair> &pairs() const { return found; }

  private:
    GeometryParameters geometry;
    std::vector<Pair>  found;
  };

  template <int dim>
  template <typename Function>
  void CellBins<dim>::for_each_near(const Point<dim> &x, const Function &f) const
  {
    const std::array<int, dim> I = bin(x);
    // the bin index of i + d in a direction of n bins, or -1 where there is none;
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
    // the offsets (-1, 0, 1)^dim, the first direction fastest (the order
    // does not matter: the callers sort what they find or only test it)
    std::array<int, dim> K;
    for (int offset = 0; offset < (dim == 2 ? 9 : 27); ++offset)
      {
        bool exists = true;
        int  code   = offset;
        for (unsigned int d = 0; d < dim; ++d, code /= 3)
          {
            K[d] = wrap(I[d], code % 3 - 1, n[d], periodic[d]);
            exists = exists && K[d] >= 0;
          }
        if (!exists)
          continue;
        int index = 0;
        for (int d = dim - 1; d >= 0; --d)
          index = index * n[d] + K[d];
        for (const unsigned int q : bins[index])
          f(q);
      }
  }
} // namespace dlmfd
