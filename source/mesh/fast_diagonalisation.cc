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
  // V and V^T are applied along the direction to an n_x x n_y array.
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
    bool                along_x = true;
    unsigned int        n_other = 0;

    ~Line()
    {
      if (forward)
        fftw_destroy_plan(forward);
      if (backward && backward != forward)
        fftw_destroy_plan(backward);
    }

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
      if (kind == Kind::dense || n_other == 0)
        return;
      const int      size[1] = {int(n)};
      const int      howmany = int(n_other);
      const int      stride  = along_x ? 1 : int(n_other);
      const int      dist    = along_x ? int(n) : 1;
      fftw_r2r_kind  kf, kb;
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
      forward  = fftw_plan_many_r2r(1, size, howmany, buffer, nullptr, stride, dist, buffer, nullptr, stride, dist,
                                    &kf, flags);
      backward = kb == kf ? forward :
                            fftw_plan_many_r2r(1, size, howmany, buffer, nullptr, stride, dist, buffer, nullptr,
                                               stride, dist, &kb, flags);
      AssertThrow(forward && backward, ExcMessage("FastDiagonalisation: FFTW could not plan the transform"));
    }

    // entry k of line l
    double &at(double *X, const unsigned int k, const unsigned int l) const
    {
      return along_x ? X[k + std::size_t(n) * l] : X[l + std::size_t(n_other) * k];
    }

    /// X <- V^T X along this direction (work: scratch of the array's size).
    void analysis(double *X, double *work) const
    {
      if (n_other == 0)
        return;
      switch (kind)
        {
          case Kind::sine:
          case Kind::cosine: // V symmetric: V^T = V
            synthesis(X, work);
            return;
          case Kind::fourier:
            fftw_execute_r2r(forward, X, X);
            for (unsigned int l = 0; l < n_other; ++l)
              for (unsigned int k = n / 2 + 1; k < n; ++k)
                at(X, k, l) = -at(X, k, l); // FFTW's halfcomplex holds -sum x sin
            return;
          default:
            dense(X, work, true);
        }
    }

    /// X <- V X along this direction.
    void synthesis(double *X, double *work) const
    {
      if (n_other == 0)
        return;
      switch (kind)
        {
          case Kind::sine: // RODFT00 is 2 V
            fftw_execute_r2r(forward, X, X);
            for (std::size_t i = 0; i < std::size_t(n) * n_other; ++i)
              X[i] *= 0.5;
            return;
          case Kind::cosine: // REDFT00 is V with the interior entries doubled
            for (unsigned int l = 0; l < n_other; ++l)
              for (unsigned int k = 1; k + 1 < n; ++k)
                at(X, k, l) *= 0.5;
            fftw_execute_r2r(forward, X, X);
            return;
          case Kind::fourier: // HC2R doubles the cos/sin pairs and takes -sin
            for (unsigned int l = 0; l < n_other; ++l)
              for (unsigned int k = 1; k < n; ++k)
                if (2 * k != n)
                  at(X, k, l) *= (2 * k < n ? 0.5 : -0.5);
            fftw_execute_r2r(backward, X, X);
            return;
          default:
            dense(X, work, false);
        }
    }

    void dense(double *X, double *work, const bool transpose) const
    {
      const blas_int N = n, M = n_other;
      if (along_x)
        gemm_(transpose ? 'T' : 'N', 'N', N, M, N, V.data(), N, X, N, work, N);
      else // X is n_other x n: X V (analysis) or X V^T (synthesis)
        gemm_('N', transpose ? 'N' : 'T', M, N, N, X, M, V.data(), N, work, M);
      std::copy(work, work + std::size_t(n) * n_other, X);
    }
  };

  FastDiagonalisation::FastDiagonalisation()  = default;
  FastDiagonalisation::~FastDiagonalisation() = default;

  void FastDiagonalisation::initialize(const LinePencil &x, const LinePencil &y, const double c_, const MPI_Comm comm_)
  {
    AssertThrow(x.P.m() == x.Q.m() && y.P.m() == y.Q.m() && x.P.m() > 0 && y.P.m() > 0,
                ExcMessage("FastDiagonalisation: P and Q of a direction must have the same size"));
    c          = c_;
    comm       = comm_;
    rank       = Utilities::MPI::this_mpi_process(comm);
    n_ranks    = Utilities::MPI::n_mpi_processes(comm);
    nx         = x.P.m();
    ny         = y.P.m();
    x_pencil.P = x.P;
    x_pencil.Q = x.Q;
    y_pencil.P = y.P;
    y_pencil.Q = y.Q;
    rows_of.resize(n_ranks + 1);
    modes_of.resize(n_ranks + 1);
    for (unsigned int r = 0; r <= n_ranks; ++r)
      {
        rows_of[r]  = static_cast<unsigned int>((std::size_t(ny) * r) / n_ranks);
        modes_of[r] = static_cast<unsigned int>((std::size_t(nx) * r) / n_ranks);
      }
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank], my_modes = modes_of[rank + 1] - modes_of[rank];
    work.assign(std::max(std::size_t(nx) * my_rows, std::size_t(ny) * my_modes), 0.);
    std::vector<double> buffer(work.size(), 0.);

    auto make_line = [&](const LinePencil &pencil, const bool along_x) {
      auto line     = std::make_unique<Line>();
      line->n       = pencil.P.m();
      line->along_x = along_x;
      line->n_other = along_x ? my_rows : my_modes;
      const Sparse P(pencil.P), Q(pencil.Q);
      const unsigned int n = line->n;
      // the weights under which the trigonometric bases are orthogonal
      std::vector<double> ones(n, 1.), cosine_weight(n, 1.);
      cosine_weight.front() = cosine_weight.back() = 0.5;
      bool found = false;
      for (const auto kind : {Line::Kind::sine, Line::Kind::cosine, Line::Kind::fourier})
        {
          if (kind == Line::Kind::cosine && n < 2)
            continue;
          line->make_basis(kind);
          if (line->diagonalises(P, Q, kind == Line::Kind::cosine ? cosine_weight : ones))
            {
              found = true;
              break;
            }
        }
      if (!found)
        line->make_dense_basis(pencil.P, pencil.Q);
      line->plan(buffer.data());
      return line;
    };
    x_line = make_line(x, true);
    y_line = make_line(y, false);

    // the divisions of this rank's x modes, columns[kk + my_modes j]
    double largest = 0.;
    for (unsigned int l = 0; l < ny; ++l)
      for (unsigned int k = 0; k < nx; ++k)
        largest = std::max(largest, std::abs(x_line->p[k] * y_line->q[l] + x_line->q[k] * y_line->p[l]));
    inverse_diagonal.assign(std::size_t(my_modes) * ny, 0.);
    null_modes = 0;
    for (unsigned int l = 0; l < ny; ++l)
      for (unsigned int k = 0; k < nx; ++k)
        {
          const double d    = x_line->p[k] * y_line->q[l] + x_line->q[k] * y_line->p[l];
          const bool   null = std::abs(d) <= 1e-10 * largest;
          null_modes += null;
          if (!null && k >= modes_of[rank] && k < modes_of[rank + 1])
            inverse_diagonal[(k - modes_of[rank]) + std::size_t(my_modes) * l] = 1. / (c * d);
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
        columns.assign(std::size_t(my_modes) * ny, 0.);
        send.assign(std::max(std::size_t(nx) * my_rows, columns.size()), 0.);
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
          send[k_send++] = rows[k + std::size_t(nx) * jl];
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
          rows[k + std::size_t(nx) * jl] = receive[k_receive++];
  }

  void FastDiagonalisation::solve_rows(std::vector<double> &X) const
  {
    const unsigned int my_rows = rows_of[rank + 1] - rows_of[rank];
    AssertThrow(X.size() == std::size_t(nx) * my_rows,
                ExcMessage("FastDiagonalisation::solve_rows: not this rank's rows"));
    x_line->analysis(X.data(), work.data());
    // one rank: the rows are the columns of all modes (the same layout)
    std::vector<double> &C = n_ranks == 1 ? X : columns;
    if (n_ranks > 1)
      rows_to_modes(X);
    y_line->analysis(C.data(), work.data());
    for (std::size_t i = 0; i < C.size(); ++i)
      C[i] *= inverse_diagonal[i];
    y_line->synthesis(C.data(), work.data());
    if (n_ranks > 1)
      modes_to_rows(X);
    x_line->synthesis(X.data(), work.data());
  }

  void FastDiagonalisation::solve(std::vector<double> &X) const
  {
    AssertThrow(n_ranks == 1, ExcMessage("FastDiagonalisation::solve: the whole grid on one rank only"));
    solve_rows(X);
  }

  void FastDiagonalisation::apply(const std::vector<double> &X, std::vector<double> &Y) const
  {
    // Y = c (P_x X Q_y + Q_x X P_y), X as an n_x x n_y matrix (Q, P symmetric)
    Y.assign(std::size_t(nx) * ny, 0.);
    for (unsigned int term = 0; term < 2; ++term)
      {
        const FullMatrix<double> &A = term == 0 ? x_pencil.P : x_pencil.Q;
        const FullMatrix<double> &B = term == 0 ? y_pencil.Q : y_pencil.P;
        for (unsigned int j = 0; j < ny; ++j)
          for (unsigned int i = 0; i < nx; ++i)
            {
              double s = 0.;
              for (unsigned int jj = 0; jj < ny; ++jj)
                {
                  if (B(j, jj) == 0.)
                    continue;
                  double t = 0.;
                  for (unsigned int ii = 0; ii < nx; ++ii)
                    t += A(i, ii) * X[ii + std::size_t(nx) * jj];
                  s += t * B(j, jj);
                }
              Y[i + std::size_t(nx) * j] += c * s;
            }
      }
  }

  std::string FastDiagonalisation::transform_names() const
  {
    return std::string(Line::name(x_line->kind)) + " x " + Line::name(y_line->kind);
  }
} // namespace dlmfd
