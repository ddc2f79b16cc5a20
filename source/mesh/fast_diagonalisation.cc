#include <dlmfd/mesh/fast_diagonalisation.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/lapack_templates.h>

#include <fftw3.h>

#include <algorithm>
#include <cmath>

namespace dlmfd
{
  unsigned int GridLine::n_free() const
  {
    int n = -1;
    for (const int k : free_index)
      n = std::max(n, k);
    return static_cast<unsigned int>(n + 1);
  }

  namespace
  {
    // Adds a 2x2 cell matrix of nodes (a, b) into the free rows and columns.
    void add_cell(FullMatrix<double> &A, const int a, const int b, const double (&m)[2][2])
    {
      const int idx[2] = {a, b};
      for (unsigned int r = 0; r < 2; ++r)
        for (unsigned int s = 0; s < 2; ++s)
          if (idx[r] >= 0 && idx[s] >= 0)
            A(idx[r], idx[s]) += m[r][s];
    }

    /// The lumped nodal mass of node i of the line (h, or h/2 at an open end).
    double lumped_node_mass(const GridLine &line, const unsigned int i)
    {
      if (line.periodic || (i > 0 && i < line.n_cells))
        return line.h;
      return 0.5 * line.h;
    }

    // The free point of node i, -1 if it is not free.
    int free_point(const GridLine &line, const unsigned int i) { return line.free_index[i]; }

    /// A cell factor F M_L^-1 F^T on the cells, F(e, node) = f_low for the
    /// cell's low node and f_high for its high one (free nodes only).
    FullMatrix<double> cell_factor(const GridLine &line, const double f_low, const double f_high,
                                   const bool lumped_weights)
    {
      AssertThrow(line.free_index.size() == line.n_cells + 1, ExcMessage("GridLine: one entry per node"));
      const unsigned int n = line.n_cells;
      FullMatrix<double> A(n, n);
      // the cells touching free node i: i - 1 (its high node) and i (its low node)
      for (unsigned int i = 0; i <= n; ++i)
        {
          if (free_point(line, i) < 0 || (line.periodic && i == n))
            continue; // node n of a periodic line is node 0
          std::vector<std::pair<unsigned int, double>> cells;
          if (i > 0)
            cells.emplace_back(i - 1, f_high);
          else if (line.periodic)
            cells.emplace_back(n - 1, f_high);
          if (i < n)
            cells.emplace_back(i, f_low);
          const double w = 1. / (lumped_weights ? lumped_node_mass(line, i) : line.h);
          for (const auto &[e, fe] : cells)
            for (const auto &[g, fg] : cells)
              A(e, g) += fe * w * fg;
        }
      return A;
    }

    using blas_int = types::blas_int;

    // C = op(A) op(B), column-major
    void gemm_(const char ta, const char tb, const blas_int m, const blas_int n, const blas_int k, const double *A,
               const blas_int lda, const double *B, const blas_int ldb, double *C, const blas_int ldc)
    {
      const double one = 1., zero = 0.;
      dealii::gemm(&ta, &tb, &m, &n, &k, &one, A, &lda, B, &ldb, &zero, C, &ldc);
    }

    /// The nonzeros of a (mostly tridiagonal) matrix, for the basis checks.
    struct Sparse
    {
      std::vector<std::vector<std::pair<unsigned int, double>>> rows;
      explicit Sparse(const FullMatrix<double> &A)
        : rows(A.m())
      {
        for (unsigned int i = 0; i < A.m(); ++i)
          for (unsigned int j = 0; j < A.n(); ++j)
            if (A(i, j) != 0.)
              rows[i].emplace_back(j, A(i, j));
      }
      void vmult(const double *x, std::vector<double> &y) const
      {
        y.assign(rows.size(), 0.);
        for (unsigned int i = 0; i < rows.size(); ++i)
          for (const auto &[j, a] : rows[i])
            y[i] += a * x[j];
      }
    };
  } // namespace

  FullMatrix<double> line_mass(const GridLine &line, const bool lumped)
  {
    const double       h = line.h;
    FullMatrix<double> M(line.n_free(), line.n_free());
    const double       consistent[2][2] = {{h / 3., h / 6.}, {h / 6., h / 3.}};
    const double       lumped_m[2][2]   = {{h / 2., 0.}, {0., h / 2.}};
    for (unsigned int e = 0; e < line.n_cells; ++e)
      add_cell(M, free_point(line, e), free_point(line, e + 1), lumped ? lumped_m : consistent);
    return M;
  }

  FullMatrix<double> line_stiffness(const GridLine &line)
  {
    const double       h = line.h;
    FullMatrix<double> K(line.n_free(), line.n_free());
    const double       k[2][2] = {{1. / h, -1. / h}, {-1. / h, 1. / h}};
    for (unsigned int e = 0; e < line.n_cells; ++e)
      add_cell(K, free_point(line, e), free_point(line, e + 1), k);
    return K;
  }

  FullMatrix<double> line_pressure_difference(const GridLine &velocity_line, const bool lumped_weights)
  {
    return cell_factor(velocity_line, -1., 1., lumped_weights);
  }

  FullMatrix<double> line_pressure_average(const GridLine &velocity_line, const bool lumped_weights)
  {
    return cell_factor(velocity_line, 0.5 * velocity_line.h, 0.5 * velocity_line.h, lumped_weights);
  }

  // One direction: its basis V (V^T P V = diag p, V^T Q V = diag q) and how
  // V and V^T are applied along the direction to an array of lines: entry k
  // of line (a, b) at X[a + inner (k + n b)], a < inner, b < outer (inner is
  // the product of the points of the directions before this one in the
  // array, outer of those after).
  struct FastDiagonalisation::Line
  {
    enum class Kind
    {
      sine,    // DST-I: V_jk = sin(pi (j+1)(k+1)/(n+1))
      cosine,  // DCT-I: V_jk = cos(pi j k/(n-1))
      fourier, // real Fourier: 1, cos(2 pi j k/n), sin(2 pi j k/n) (halfcomplex order), (-1)^j
      dense,   // generalised eigenvectors of (P, P + Q)
    };
    Kind                kind = Kind::dense;
    unsigned int        n     = 0;
    std::vector<double> V; // column-major n x n (every kind: for the checks; dense: for the products)
    std::vector<double> p, q;
    fftw_plan           forward = nullptr, backward = nullptr; // V^T and V (up to the pre/post scalings)
    unsigned int        inner = 1, outer = 0;

    ~Line()
    {
      if (forward)
        fftw_destroy_plan(forward);
      if (backward && backward != forward)
        fftw_destroy_plan(backward);
    }

    std::size_t size() const { return std::size_t(inner) * n * outer; }

    static const char *name(const Kind k)
    {
      switch (k)
        {
          case Kind::sine:
            return "DST-I";
          case Kind::cosine:
            return "DCT-I";
          case Kind::fourier:
            return "Fourier";
          default:
            return "dense";
        }
    }

    void make_basis(const Kind k)
    {
      kind = k;
      V.assign(std::size_t(n) * n, 0.);
      for (unsigned int c = 0; c < n; ++c)
        for (unsigned int j = 0; j < n; ++j)
          {
            double v = 0.;
            switch (k)
              {
                case Kind::sine:
                  v = std::sin(M_PI * (j + 1.) * (c + 1.) / (n + 1.));
                  break;
                case Kind::cosine:
                  v = std::cos(M_PI * double(j) * c / (n - 1.));
                  break;
                case Kind::fourier:
                  if (c == 0)
                    v = 1.;
                  else if (2 * c < n)
                    v = std::cos(2. * M_PI * double(j) * c / n);
                  else if (2 * c == n)
                    v = (j % 2 == 0) ? 1. : -1.;
                  else
                    v = std::sin(2. * M_PI * double(j) * (n - c) / n);
                  break;
                default:
                  break;
              }
            V[std::size_t(c) * n + j] = v;
          }
    }

    /// Whether V diagonalises P and Q (each column an eigenvector of the
    /// pencil's matrices against the basis' weight); fills p and q.
    bool diagonalises(const Sparse &P, const Sparse &Q, const std::vector<double> &weight)
    {
      p.assign(n, 0.);
      q.assign(n, 0.);
      std::vector<double> y;
      // each matrix against its own size: P and Q may differ by many orders
      auto largest_entry = [](const Sparse &A) {
        double m = 0.;
        for (const auto &row : A.rows)
          for (const auto &e : row)
            m = std::max(m, std::abs(e.second));
        return m;
      };
      const double scale_P = largest_entry(P), scale_Q = largest_entry(Q);
      for (unsigned int c = 0; c < n; ++c)
        {
          const double *v  = &V[std::size_t(c) * n];
          double        vv = 0.;
          for (unsigned int j = 0; j < n; ++j)
            vv += v[j] * weight[j] * v[j];
          for (const Sparse *A : {&P, &Q})
            {
              A->vmult(v, y);
              double vAv = 0.;
              for (unsigned int j = 0; j < n; ++j)
                vAv += v[j] * y[j];
              const double sigma = vAv / vv;
              double       r2 = 0., v2 = 0.;
              for (unsigned int j = 0; j < n; ++j)
                {
                  r2 += std::pow(y[j] - sigma * weight[j] * v[j], 2);
                  v2 += v[j] * v[j];
                }
              if (std::sqrt(r2) > 1e-11 * (A == &P ? scale_P : scale_Q) * std::sqrt(v2))
                return false;
              (A == &P ? p : q)[c] = vAv;
            }
        }
      return true;
    }

    void make_dense_basis(const FullMatrix<double> &P, const FullMatrix<double> &Q)
    {
      kind = Kind::dense;
      LAPACKFullMatrix<double> A(n, n), B(n, n);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            A(i, j) = P(i, j);
            B(i, j) = P(i, j) + Q(i, j);
          }
      std::vector<Vector<double>> eigenvectors(n, Vector<double>(n));
      A.compute_generalized_eigenvalues_symmetric(B, eigenvectors);
      V.assign(std::size_t(n) * n, 0.);
      for (unsigned int c = 0; c < n; ++c)
        for (unsigned int j = 0; j < n; ++j)
          V[std::size_t(c) * n + j] = eigenvectors[c][j];
      const Sparse        Ps(P), Qs(Q);
      std::vector<double> y;
      p.assign(n, 0.);
      q.assign(n, 0.);
      for (unsigned int c = 0; c < n; ++c)
        {
          const double *v = &V[std::size_t(c) * n];
          Ps.vmult(v, y);
          for (unsigned int j = 0; j < n; ++j)
            p[c] += v[j] * y[j];
          Qs.vmult(v, y);
          for (unsigned int j = 0; j < n; ++j)
            q[c] += v[j] * y[j];
        }
    }

    void plan(double *buffer)
    {
      if (kind == Kind::dense || outer == 0)
        return;
      // one transform of length n and stride inner per line (a, b): the guru
      // interface's two loops, over a (stride 1) and over b (stride inner n)
      const fftw_iodim length     = {int(n), int(inner), int(inner)};
      const fftw_iodim lines[2]   = {{int(inner), 1, 1}, {int(outer), int(inner * n), int(inner * n)}};
      fftw_r2r_kind    kf, kb;
      switch (kind)
        {
          case Kind::sine:
            kf = kb = FFTW_RODFT00;
            break;
          case Kind::cosine:
            kf = kb = FFTW_REDFT00;
            break;
          default:
            kf = FFTW_R2HC;
            kb = FFTW_HC2R;
            break;
        }
      // FFTW_ESTIMATE: the same algorithm on every machine and run (FFTW_MEASURE
      // would pick by timing, and the last bits of the result with it)
      const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
      forward  = fftw_plan_guru_r2r(1, &length, 2, lines, buffer, buffer, &kf, flags);
      backward = kb == kf ? forward : fftw_plan_guru_r2r(1, &length, 2, lines, buffer, buffer, &kb, flags);
      AssertThrow(forward && backward, ExcMessage("FastDiagonalisation: FFTW could not plan the transform"));
    }

    /// Multiplies entry k of every line by f(k).
    template <typename Factor>
    void scale(double *X, const Factor &f) const
    {
      for (unsigned int b = 0; b < outer; ++b)
        for (unsigned int k = 0; k < n; ++k)
          {
            const double s = f(k);
            if (s == 1.)
              continue;
            double *line = X + std::size_t(inner) * (k + std::size_t(n) * b);
            for (unsigned int a = 0; a < inner; ++a)
              line[a] *= s;
          }
    }

    /// X <- V^T X along this direction (work: scratch of the array's size).
    void analysis(double *X, double *work) const
    {
      if (outer == 0)
        return;
      switch (kind)
        {
          case Kind::sine:
          case Kind::cosine: // V symmetric: V^T = V
            synthesis(X, work);
            return;
          case Kind::fourier: // FFTW's halfcomplex holds -sum x sin
            fftw_execute_r2r(forward, X, X);
            scale(X, [this](const unsigned int k) { return k > n / 2 ? -1. : 1.; });
            return;
          default:
            dense(X, work, true);
        }
    }

    /// X <- V X along this direction.
    void synthesis(double *X, double *work) const
    {
      if (outer == 0)
        return;
      switch (kind)
        {
          case Kind::sine: // RODFT00 is 2 V
            fftw_execute_r2r(forward, X, X);
            for (std::size_t i = 0; i < size(); ++i)
              X[i] *= 0.5;
            return;
          case Kind::cosine: // REDFT00 is V with the interior entries doubled
            scale(X, [this](const unsigned int k) { return k > 0 && k + 1 < n ? 0.5 : 1.; });
            fftw_execute_r2r(forward, X, X);
            return;
          case Kind::fourier: // HC2R doubles the cos/sin pairs and takes -sin
            scale(X, [this](const unsigned int k) { return k == 0 || 2 * k == n ? 1. : (2 * k < n ? 0.5 : -0.5); });
            fftw_execute_r2r(backward, X, X);
            return;
          default:
            dense(X, work, false);
        }
    }

    void dense(double *X, double *work, const bool transpose) const
    {
      const blas_int N = n;
      if (inner == 1) // the lines are the columns of an n x outer matrix: V^T X or V X
        gemm_(transpose ? 'T' : 'N', 'N', N, blas_int(outer), N, V.data(), N, X, N, work, N);
      else // per b, an inner x n block whose rows are the lines: X V (analysis) or X V^T (synthesis)
        for (unsigned int b = 0; b < outer; ++b)
          {
            const std::size_t o = std::size_t(inner) * n * b;
            gemm_('N', transpose ? 'N' : 'T', blas_int(inner), N, N, X + o, blas_int(inner), V.data(), N, work + o,
                  blas_int(inner));
          }
      std::copy(work, work + size(), X);
    }
  };

  FastDiagonalisation::FastDiagonalisation()  = default;
  FastDiagonalisation::~FastDiagonalisation() = default;

  void FastDiagonalisation::initialize(const LinePencil &x, const LinePencil &y, const double c_, const MPI_Comm comm_)
  {
    initialize(std::vector<LinePencil>{x, y}, c_, comm_);
  }

  void FastDiagonalisation::initialize(const std::vector<LinePencil> &directions, const double c_,
                                       const MPI_Comm comm_)
  {
    AssertThrow(directions.size() == 2 || directions.size() == 3,
                ExcMessage("FastDiagonalisation: two or three directions"));
    for (const auto &d : directions)
      AssertThrow(d.P.m() == d.Q.m() && d.P.m() > 0,
                  ExcMessage("FastDiagonalisation: P and Q of a direction must have the same size"));
    const unsigned int D = directions.size();
    c                    = c_;
    comm                 = comm_;
    rank                 = Utilities::MPI::this_mpi_process(comm);
    n_ranks              = Utilities::MPI::n_mpi_processes(comm);
    pencils              = directions;
    n.resize(D);
    for (unsigned int d = 0; d < D; ++d)
      n[d] = directions[d].P.m();
    n_last  = n[D - 1];
    n_first = 1;
    for (unsigned int d = 0; d + 1 < D; ++d)
      n_first *= n[d];
    rows_of.resize(n_ranks + 1);
    modes_of.resize(n_ranks + 1);
    for (unsigned int r = 0; r <= n_ranks; ++r)
      {
        rows_of[r]  = static_cast<unsigned int>((std::size_t(n_last) * r) / n_ranks);
        modes_of[r] = static_cast<unsigned int>((std::size_t(n_first) * r) / n_ranks);
      }
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank], my_modes = modes_of[rank + 1] - modes_of[rank];
    work.assign(std::max(std::size_t(n_first) * my_rows, std::size_t(n_last) * my_modes), 0.);
    std::vector<double> buffer(work.size(), 0.);

    // direction d < D - 1 acts on this rank's rows (inner: the directions before
    // it, outer: those after it and the rows), the last one on its columns
    // (inner: the rank's modes, outer: 1)
    auto make_line = [&](const unsigned int d) {
      auto line = std::make_unique<Line>();
      line->n   = n[d];
      if (d + 1 < D)
        {
          line->inner = 1;
          for (unsigned int e = 0; e < d; ++e)
            line->inner *= n[e];
          line->outer = (n_first / (line->inner * n[d])) * my_rows;
        }
      else
        {
          line->inner = my_modes;
          line->outer = my_modes > 0 ? 1 : 0;
        }
      const Sparse       P(directions[d].P), Q(directions[d].Q);
      const unsigned int m = line->n;
      // the weights under which the trigonometric bases are orthogonal
      std::vector<double> ones(m, 1.), cosine_weight(m, 1.);
      cosine_weight.front() = cosine_weight.back() = 0.5;
      bool found = false;
      for (const auto kind : {Line::Kind::sine, Line::Kind::cosine, Line::Kind::fourier})
        {
          if (kind == Line::Kind::cosine && m < 2)
            continue;
          line->make_basis(kind);
          if (line->diagonalises(P, Q, kind == Line::Kind::cosine ? cosine_weight : ones))
            {
              found = true;
              break;
            }
        }
      if (!found)
        line->make_dense_basis(directions[d].P, directions[d].Q);
      line->plan(buffer.data());
      return line;
    };
    lines.clear();
    for (unsigned int d = 0; d < D; ++d)
      lines.push_back(make_line(d));

    // the eigenvalue of mode (k_0, ..., k_{D-1}): c sum_d p_d prod_{e != d} q_e; the
    // divisions of this rank's row modes m = k_0 + n_0 (k_1 ...), columns[mm + my_modes l]
    auto eigenvalue = [&](unsigned int m, const unsigned int l) {
      unsigned int k[3];
      for (unsigned int d = 0; d + 1 < D; ++d)
        {
          k[d] = m % n[d];
          m /= n[d];
        }
      k[D - 1] = l;
      double sum = 0.;
      for (unsigned int d = 0; d < D; ++d)
        {
          double term = lines[d]->p[k[d]];
          for (unsigned int e = 0; e < D; ++e)
            if (e != d)
              term *= lines[e]->q[k[e]];
          sum += term;
        }
      return sum;
    };
    double largest = 0.;
    for (unsigned int l = 0; l < n_last; ++l)
      for (unsigned int m = 0; m < n_first; ++m)
        largest = std::max(largest, std::abs(eigenvalue(m, l)));
    inverse_diagonal.assign(std::size_t(my_modes) * n_last, 0.);
    null_modes = 0;
    for (unsigned int l = 0; l < n_last; ++l)
      for (unsigned int m = 0; m < n_first; ++m)
        {
          const double e    = eigenvalue(m, l);
          const bool   null = std::abs(e) <= 1e-10 * largest;
          null_modes += null;
          if (!null && m >= modes_of[rank] && m < modes_of[rank + 1])
            inverse_diagonal[(m - modes_of[rank]) + std::size_t(my_modes) * l] = 1. / (c * e);
        }

    // the transposes: this rank's rows x rank s's modes, and back
    rows_to_modes_counts.assign(n_ranks, 0);
    modes_to_rows_counts.assign(n_ranks, 0);
    rows_to_modes_offsets.assign(n_ranks, 0);
    modes_to_rows_offsets.assign(n_ranks, 0);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        rows_to_modes_counts[r] = int(my_rows * (modes_of[r + 1] - modes_of[r]));
        modes_to_rows_counts[r] = int((rows_of[r + 1] - rows_of[r]) * my_modes);
        if (r > 0)
          {
            rows_to_modes_offsets[r] = rows_to_modes_offsets[r - 1] + rows_to_modes_counts[r - 1];
            modes_to_rows_offsets[r] = modes_to_rows_offsets[r - 1] + modes_to_rows_counts[r - 1];
          }
      }
    if (n_ranks > 1)
      {
        columns.assign(std::size_t(my_modes) * n_last, 0.);
        send.assign(std::max(std::size_t(n_first) * my_rows, columns.size()), 0.);
        receive.assign(send.size(), 0.);
      }
  }

  unsigned int FastDiagonalisation::row_owner(const unsigned int j) const
  {
    return static_cast<unsigned int>(std::upper_bound(rows_of.begin(), rows_of.end(), j) - rows_of.begin()) - 1;
  }

  void FastDiagonalisation::rows_to_modes(const std::vector<double> &rows) const
  {
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank], my_modes = modes_of[rank + 1] - modes_of[rank];
    std::size_t        k_send  = 0;
    for (unsigned int s = 0; s < n_ranks; ++s)
      for (unsigned int jl = 0; jl < my_rows; ++jl)
        for (unsigned int k = modes_of[s]; k < modes_of[s + 1]; ++k)
          send[k_send++] = rows[k + std::size_t(n_first) * jl];
    MPI_Alltoallv(send.data(), rows_to_modes_counts.data(), rows_to_modes_offsets.data(), MPI_DOUBLE, receive.data(),
                  modes_to_rows_counts.data(), modes_to_rows_offsets.data(), MPI_DOUBLE, comm);
    std::size_t k_receive = 0;
    for (unsigned int r = 0; r < n_ranks; ++r)
      for (unsigned int j = rows_of[r]; j < rows_of[r + 1]; ++j)
        for (unsigned int kk = 0; kk < my_modes; ++kk)
          columns[kk + std::size_t(my_modes) * j] = receive[k_receive++];
  }

  void FastDiagonalisation::modes_to_rows(std::vector<double> &rows) const
  {
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank], my_modes = modes_of[rank + 1] - modes_of[rank];
    std::size_t        k_send  = 0;
    for (unsigned int r = 0; r < n_ranks; ++r)
      for (unsigned int j = rows_of[r]; j < rows_of[r + 1]; ++j)
        for (unsigned int kk = 0; kk < my_modes; ++kk)
          send[k_send++] = columns[kk + std::size_t(my_modes) * j];
    MPI_Alltoallv(send.data(), modes_to_rows_counts.data(), modes_to_rows_offsets.data(), MPI_DOUBLE, receive.data(),
                  rows_to_modes_counts.data(), rows_to_modes_offsets.data(), MPI_DOUBLE, comm);
    std::size_t k_receive = 0;
    for (unsigned int s = 0; s < n_ranks; ++s)
      for (unsigned int jl = 0; jl < my_rows; ++jl)
        for (unsigned int k = modes_of[s]; k < modes_of[s + 1]; ++k)
          rows[k + std::size_t(n_first) * jl] = receive[k_receive++];
  }

  void FastDiagonalisation::solve_rows(std::vector<double> &X) const
  {
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank];
    AssertThrow(X.size() == std::size_t(n_first) * my_rows,
                ExcMessage("FastDiagonalisation::solve_rows: not this rank's rows"));
    const unsigned int last = lines.size() - 1;
    for (unsigned int d = 0; d < last; ++d)
      lines[d]->analysis(X.data(), work.data());
    // one rank: the rows are the columns of all modes (the same layout)
    std::vector<double> &C = n_ranks == 1 ? X : columns;
    if (n_ranks > 1)
      rows_to_modes(X);
    lines[last]->analysis(C.data(), work.data());
    for (std::size_t i = 0; i < C.size(); ++i)
      C[i] *= inverse_diagonal[i];
    lines[last]->synthesis(C.data(), work.data());
    if (n_ranks > 1)
      modes_to_rows(X);
    for (unsigned int d = last; d-- > 0;)
      lines[d]->synthesis(X.data(), work.data());
  }

  void FastDiagonalisation::solve(std::vector<double> &X) const
  {
    AssertThrow(n_ranks == 1, ExcMessage("FastDiagonalisation::solve: the whole grid on one rank only"));
    solve_rows(X);
  }

  void FastDiagonalisation::apply(const std::vector<double> &X, std::vector<double> &Y) const
  {
    // Y = c sum_d (A_d along d) X with A_d = P for the term's direction, Q for the others
    const unsigned int D     = n.size();
    const std::size_t  total = std::size_t(n_first) * n_last;
    Y.assign(total, 0.);
    std::vector<double> T, U(total);
    for (unsigned int term = 0; term < D; ++term)
      {
        T = X;
        std::size_t inner = 1;
        for (unsigned int e = 0; e < D; ++e)
          {
            const FullMatrix<double> &A     = e == term ? pencils[e].P : pencils[e].Q;
            const std::size_t         outer = total / (inner * n[e]);
            std::fill(U.begin(), U.end(), 0.);
            for (std::size_t b = 0; b < outer; ++b)
              for (unsigned int k = 0; k < n[e]; ++k)
                for (unsigned int kk = 0; kk < n[e]; ++kk)
                  if (A(k, kk) != 0.)
                    for (std::size_t a = 0; a < inner; ++a)
                      U[a + inner * (k + n[e] * b)] += A(k, kk) * T[a + inner * (kk + n[e] * b)];
            std::swap(T, U);
            inner *= n[e];
          }
        for (std::size_t i = 0; i < total; ++i)
          Y[i] += c * T[i];
      }
  }

  std::string FastDiagonalisation::transform_names() const
  {
    std::string names;
    for (const auto &line : lines)
      names += (names.empty() ? "" : " x ") + std::string(Line::name(line->kind));
    return names;
  }
} // namespace dlmfd
