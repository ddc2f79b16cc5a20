// The fast diagonalisation solve (mesh/fast_diagonalisation.h) against its
// own operator A = c (P_x (x) Q_y + Q_x (x) P_y) on small grids: for every
// kind of line end the solve must invert A to round-off, and the transform
// picked must be the one the ends allow.
#include <dlmfd/mesh/fast_diagonalisation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace dlmfd;

namespace
{
  enum class Ends
  {
    fixed,    // Dirichlet at both ends
    free,     // Neumann at both ends
    periodic, // node n is node 0
    mixed     // fixed at the low end, free at the high one
  };

  GridLine make_line(const unsigned int n_cells, const double h, const Ends ends)
  {
    GridLine line;
    line.n_cells  = n_cells;
    line.h        = h;
    line.periodic = ends == Ends::periodic;
    line.free_index.assign(n_cells + 1, -1);
    int k = 0;
    for (unsigned int i = 0; i <= n_cells; ++i)
      {
        const bool fixed = (i == 0 && (ends == Ends::fixed || ends == Ends::mixed)) ||
                           (i == n_cells && ends == Ends::fixed);
        if (!fixed && !(line.periodic && i == n_cells))
          line.free_index[i] = k++;
      }
    if (line.periodic)
      line.free_index[n_cells] = line.free_index[0];
    return line;
  }

  LinePencil diffusion_pencil(const GridLine &line, const bool lumped, const double c, const double dt)
  {
    LinePencil p;
    p.Q = line_mass(line, lumped);
    p.P = line_stiffness(line);
    p.P.add(1. / (2. * c * dt), p.Q);
    return p;
  }

  std::vector<double> pseudo_random(const std::size_t n)
  {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::sin(3.7 * i + 1.) + 0.3 * std::cos(11.1 * i);
    return x;
  }

  double relative_difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    double d = 0, s = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      {
        d += (a[i] - b[i]) * (a[i] - b[i]);
        s += b[i] * b[i];
      }
    return std::sqrt(d / s);
  }

  /// x -> A^-1 A x for the diffusion operator with the given ends.
  double diffusion_round_trip(const Ends ex, const Ends ey, const bool lumped, std::string &names)
  {
    const double        h = 1. / 12, c = 0.7 * 0.5, dt = 0.01; // diffusion number c dt / h^2 ~ 0.5
    FastDiagonalisation fd;
    fd.initialize(diffusion_pencil(make_line(12, h, ex), lumped, c, dt),
                  diffusion_pencil(make_line(9, h, ey), lumped, c, dt), c);
    names                       = fd.transform_names();
    const std::vector<double> x = pseudo_random(std::size_t(fd.n_x()) * fd.n_y());
    std::vector<double>       b;
    fd.apply(x, b);
    fd.solve(b);
    EXPECT_EQ(fd.n_null_modes(), 0u);
    return relative_difference(b, x);
  }
} // namespace

TEST(FastDiagonalisation, InvertsTheDiffusionOperatorForEveryKindOfLineEnd)
{
  struct Case
  {
    Ends        x, y;
    bool        lumped;
    std::string names;
  };
  const std::vector<Case> cases = {{Ends::fixed, Ends::fixed, false, "DST-I x DST-I"},
                                   {Ends::fixed, Ends::free, false, "DST-I x DCT-I"},
                                   {Ends::periodic, Ends::fixed, false, "Fourier x DST-I"},
                                   {Ends::periodic, Ends::periodic, true, "Fourier x Fourier"},
                                   {Ends::free, Ends::free, true, "DCT-I x DCT-I"},
                                   {Ends::mixed, Ends::fixed, false, "dense x DST-I"}};
  for (const auto &c : cases)
    {
      std::string names;
      const double error = diffusion_round_trip(c.x, c.y, c.lumped, names);
      EXPECT_EQ(names, c.names);
      EXPECT_LT(error, 1e-12) << names;
    }
}

namespace
{
  /// The Q1-P0 pressure operator L (x) N + N (x) L of an nx x ny cell box
  /// (fixed velocity at the walls of a non-periodic direction).
  void initialize_pressure(FastDiagonalisation &fd, const unsigned int nx, const unsigned int ny, const Ends ends_x)
  {
    const double   h  = 1. / nx;
    const GridLine lx = make_line(nx, h, ends_x), ly = make_line(ny, h, Ends::fixed);
    fd.initialize({line_pressure_difference(lx), line_pressure_average(lx)},
                  {line_pressure_difference(ly), line_pressure_average(ly)}, 1.);
  }

  /// |A A^+ b - b| / |b| for a consistent right-hand side b = A z.
  double consistent_residual(const FastDiagonalisation &fd)
  {
    std::vector<double> b, x, r;
    fd.apply(pseudo_random(std::size_t(fd.n_x()) * fd.n_y()), b);
    x = b;
    fd.solve(x);
    fd.apply(x, r);
    return relative_difference(r, b);
  }

  double largest_entry(const std::vector<double> &v)
  {
    double m = 0;
    for (const double e : v)
      m = std::max(m, std::abs(e));
    return m;
  }
} // namespace

TEST(FastDiagonalisation, PseudoInvertsTheClosedBoxPressureOperatorWithItsTwoNullModes)
{
  // B M_L^-1 B^T of Q1-P0 with no-slip walls: L (x) N + N (x) L on the
  // cells; null modes: the constant and the checkerboard
  FastDiagonalisation fd;
  initialize_pressure(fd, 10, 7, Ends::fixed);
  EXPECT_EQ(fd.transform_names(), "DCT-I x DCT-I");
  EXPECT_EQ(fd.n_null_modes(), 2u);
  EXPECT_LT(consistent_residual(fd), 1e-11);
  // the constant is a null vector of the operator (the solve is a
  // generalised inverse: its result may carry null components, which the
  // callers filter, as they filter the right-hand side)
  std::vector<double> one(10 * 7, 1.), image;
  fd.apply(one, image);
  EXPECT_LT(largest_entry(image), 1e-12);
}

TEST(FastDiagonalisation, PeriodicPressureOperatorIsDiagonalisedByFourierAndCosine)
{
  FastDiagonalisation fd;
  initialize_pressure(fd, 8, 6, Ends::periodic);
  EXPECT_EQ(fd.transform_names(), "Fourier x DCT-I");
  EXPECT_LT(consistent_residual(fd), 1e-11);
}

namespace
{
  /// x -> A^+ A x on an array of the three directions' free points.
  double round_trip(const FastDiagonalisation &fd)
  {
    std::size_t total = 1;
    for (unsigned int d = 0; d < fd.n_directions(); ++d)
      total *= fd.n_points(d);
    const std::vector<double> x = pseudo_random(total);
    std::vector<double>       b;
    fd.apply(x, b);
    fd.solve(b);
    return relative_difference(b, x);
  }
} // namespace

TEST(FastDiagonalisation, InvertsTheThreeDimensionalDiffusionOperator)
{
  // M/dt + c K in 3D: P = K_1 + M_1/(3 c dt), Q = M_1 per direction; every
  // kind of end in each position of the array (first, middle, last)
  const double h = 1. / 8, c = 0.35, dt = 0.01;
  auto pencil = [&](const unsigned int n, const Ends ends, const bool lumped) {
    const GridLine line = make_line(n, h, ends);
    LinePencil     p;
    p.Q = line_mass(line, lumped);
    p.P = line_stiffness(line);
    p.P.add(1. / (3. * c * dt), p.Q);
    return p;
  };
  struct Case
  {
    Ends        x, y, z;
    bool        lumped;
    std::string names;
  };
  const std::vector<Case> cases = {{Ends::fixed, Ends::periodic, Ends::mixed, false, "DST-I x Fourier x dense"},
                                   {Ends::mixed, Ends::free, Ends::periodic, true, "dense x DCT-I x Fourier"},
                                   {Ends::periodic, Ends::mixed, Ends::fixed, false, "Fourier x dense x DST-I"},
                                   {Ends::free, Ends::fixed, Ends::free, true, "DCT-I x DST-I x DCT-I"}};
  for (const auto &k : cases)
    {
      FastDiagonalisation fd;
      fd.initialize({pencil(7, k.x, k.lumped), pencil(6, k.y, k.lumped), pencil(5, k.z, k.lumped)}, c);
      EXPECT_EQ(fd.transform_names(), k.names);
      EXPECT_EQ(fd.n_null_modes(), 0u);
      EXPECT_LT(round_trip(fd), 1e-12) << k.names;
    }
}

TEST(FastDiagonalisation, PseudoInvertsTheThreeDimensionalPressureOperatorWithItsWholeKernel)
{
  // B M_L^-1 B^T of Q1-P0 in a closed 6 x 5 x 4 box. Its kernel is larger
  // than in 2D: the constant, and every mode that is a checkerboard in two
  // directions, whatever it does in the third ((-1)^(i+j) g(k) and its two
  // permutations: 4 + 5 + 6 modes, the full 3D checkerboard counted in all
  // three), 1 + 4 + 5 + 6 - 2 = 14 in all
  const unsigned int n[3] = {6, 5, 4};
  std::vector<LinePencil> directions;
  for (const unsigned int m : n)
    {
      const GridLine line = make_line(m, 1. / 6, Ends::fixed);
      directions.push_back({line_pressure_difference(line), line_pressure_average(line)});
    }
  FastDiagonalisation fd;
  fd.initialize(directions, 1.);
  EXPECT_EQ(fd.transform_names(), "DCT-I x DCT-I x DCT-I");
  EXPECT_EQ(fd.n_null_modes(), 14u);
  std::vector<double> b, x, r;
  fd.apply(pseudo_random(6 * 5 * 4), b);
  x = b;
  fd.solve(x);
  fd.apply(x, r);
  EXPECT_LT(relative_difference(r, b), 1e-11);
  // a two-direction checkerboard times anything along the third is in the kernel
  std::vector<double> kernel(6 * 5 * 4), image;
  for (unsigned int k = 0; k < 4; ++k)
    for (unsigned int j = 0; j < 5; ++j)
      for (unsigned int i = 0; i < 6; ++i)
        kernel[i + 6 * (j + 5 * k)] = ((j + k) % 2 ? -1. : 1.) * std::sin(1. + 2.3 * i);
  fd.apply(kernel, image);
  EXPECT_LT(largest_entry(image), 1e-12);
}
