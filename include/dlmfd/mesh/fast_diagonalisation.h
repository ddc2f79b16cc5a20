// The direct solve of a tensor-product operator on the uniform mesh: the
// fast diagonalisation method (Lynch, Rice & Thomas, Numer. Math. 6 (1964)
// 185). On a box of uniform cells the implicit operators of the scheme are
//   A = c sum_d P_d (x) prod_{e != d} Q_e   (2D: c (P_x (x) Q_y + Q_x (x) P_y)),
// with one pair of symmetric 1D matrices (P, Q) per direction, P + Q
// positive definite:
// - the Crank-Nicolson diffusion steps M/dt + c K of (54) and (60), with
//   P = K_1 + M_1/(dim c dt), Q = M_1 (Q1 mass and stiffness of one line);
// - the projection's pressure operator B M_L^-1 B^T of (55), with P = the
//   1D divergence D M_L^-1 D^T and Q = the 1D average W M_L^-1 W^T of the
//   Q1-P0 pair (the FD half-staggered D G has the same factors).
// In each direction one basis V diagonalises both matrices (V^T P V = diag
// p, V^T Q V = diag q), so A = (V_x (x) V_y ...)^-T diag(c sum_d p_{k_d}
// prod_{e != d} q_{k_e}) (V_x (x) V_y ...)^-1 and A^-1 is two transforms per
// direction and a division. Null modes (where that sum is 0: in 2D the
// pressure's constant and checkerboard, in 3D whole families of them,
// doc/method.md) get 0: a generalised inverse, which solves A x = b for any b
// in the range of A (V is not orthogonal, so x may carry null components:
// the callers filter the null vectors out of x and of b).
//
// The basis of a direction is a sine (DST-I: both ends fixed), cosine
// (DCT-I: both ends free) or Fourier (periodic) transform done by FFTW in
// O(n log n) when it diagonalises the pair, which is checked, not assumed;
// otherwise the pair's generalised eigenvectors from LAPACK, applied as a
// dense product (O(n^2) per line: a line fixed at one end and free at the
// other). The pressure factors of a closed box are a cosine pair: both
// are, row for row, half of the reflected interior stencil at the ends,
// like the nodal Neumann matrices, so DCT-I on the cells fits both.
//
// Arrays are indexed X[i_0 + n_0 (i_1 + n_1 (i_2 ...))] over the free points
// of the directions, the first fastest.
//
// In parallel the rows (the index of the last direction: lines in 2D,
// planes in 3D) are split in contiguous ranges over the ranks (slabs): a
// rank transforms its rows along the other directions, the array is
// transposed (one all-to-all) so that it holds whole lines along the last
// direction of a range of modes of the others, which it transforms,
// divides and transforms back; a second all-to-all returns the rows. The
// work and the memory per rank fall with the ranks, up to as many ranks as
// rows.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/lac/full_matrix.h>

#include <memory>
#include <string>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// The two symmetric matrices of one direction, on its free points.
  struct LinePencil
  {
    FullMatrix<double> P, Q;
  };

  /// The free nodes of one grid line of n_cells uniform cells: node i
  /// (0..n_cells) is free point free_index[i], or not free (-1). In a
  /// periodic direction node n_cells is node 0 (both carry one index).
  struct GridLine
  {
    unsigned int     n_cells  = 0;
    double           h        = 1.;
    bool             periodic = false;
    std::vector<int> free_index;
    unsigned int     n_free() const;
  };

  /// Q1 on one line: the mass (consistent, or lumped: h/2 per cell end) and
  /// the stiffness, on the free nodes.
  FullMatrix<double> line_mass(const GridLine &line, bool lumped);
  FullMatrix<double> line_stiffness(const GridLine &line);

  /// The Q1-P0 pressure factors of one line, on its cells: P = D M_L^-1 D^T
  /// and Q = W M_L^-1 W^T with D the cell differences (+-1), W the cell
  /// averages (h/2 per end) and M_L the lumped nodal mass, on the free
  /// nodes of @p velocity_line only (fixed velocities are not corrected).
  /// For the direction of one velocity component the P factor uses that
  /// component's line and the Q factor the other component's. Without
  /// @p lumped_weights every free node weighs 1/h (the FD operator).
  FullMatrix<double> line_pressure_difference(const GridLine &velocity_line, bool lumped_weights = true);
  FullMatrix<double> line_pressure_average(const GridLine &velocity_line, bool lumped_weights = true);

  class FastDiagonalisation
  {
  public:
    FastDiagonalisation();
    ~FastDiagonalisation();
    FastDiagonalisation(const FastDiagonalisation &) = delete;
    FastDiagonalisation &operator=(const FastDiagonalisation &) = delete;

    /// A = c sum_d directions[d].P (x) prod_{e != d} directions[e].Q (two
    /// or three directions, the first fastest in the arrays), the rows of
    /// the last direction split over @p comm.
    void initialize(const std::vector<LinePencil> &directions, double c, MPI_Comm comm = MPI_COMM_SELF);
    /// 2D: A = c (x.P (x) y.Q + x.Q (x) y.P).
    void initialize(const LinePencil &x, const LinePencil &y, double c, MPI_Comm comm = MPI_COMM_SELF);

    unsigned int n_directions() const { return n.size(); }
    /// The free points along direction d.
    unsigned int n_points(const unsigned int d) const { return n[d]; }
    unsigned int n_x() const { return n[0]; }
    unsigned int n_y() const { return n[1]; }
    /// The points of one row: the product of all directions but the last.
    unsigned int row_size() const { return n_first; }

    /// The rows j of rank r: [row_begin(r), row_begin(r + 1)).
    unsigned int row_begin(unsigned int rank) const { return rows_of[rank]; }
    /// The rank whose rows hold row j.
    unsigned int row_owner(unsigned int j) const;
    /// This rank's rank.
    unsigned int this_rank() const { return rank; }

    /// X <- A^+ X on this rank's rows, X[i + row_size() (j - row_begin(rank))]
    /// with i the point within the row
    /// (a generalised inverse: the null modes are divided by nothing, set to 0). Collective.
    void solve_rows(std::vector<double> &X) const;

    /// X <- A^+ X on the whole grid (a serial solver only).
    void solve(std::vector<double> &X) const;

    /// Y = A X (the tensor-product operator itself, for checks).
    void apply(const std::vector<double> &X, std::vector<double> &Y) const;

    /// The transform of each direction, e.g. "DST-I x DCT-I", "dense x dense".
    std::string transform_names() const;

    /// How many modes the solve leaves out.
    unsigned int n_null_modes() const { return null_modes; }

    struct Line; // one direction's transform (defined in the .cc)

  private:
    /// per direction: the transform along it (of the rows for all but the
    /// last, of the columns for the last) and its pencil
    std::vector<std::unique_ptr<Line>> lines;
    std::vector<LinePencil>            pencils;
    double                             c = 1.;
    std::vector<unsigned int>          n;           // free points per direction
    unsigned int                       n_first = 0; // points per row (all directions but the last)
    unsigned int                       n_last  = 0; // rows
    MPI_Comm              comm = MPI_COMM_SELF;
    unsigned int          rank = 0, n_ranks = 1;
    std::vector<unsigned int> rows_of, modes_of; // row ranges, row-mode ranges per rank
    std::vector<double>   inverse_diagonal;       // 1/(c times the eigenvalue) of this rank's modes, 0 on null modes
    unsigned int          null_modes = 0;
    std::vector<int>      rows_to_modes_counts, rows_to_modes_offsets, modes_to_rows_counts, modes_to_rows_offsets;
    mutable std::vector<double> work, columns, send, receive;

    void rows_to_modes(const std::vector<double> &rows) const;
    void modes_to_rows(std::vector<double> &rows) const;
  };
} // namespace dlmfd
