#include <dlmfd/coupling/local_direct_solver.h>

#include <klu.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace dlmfd
{
  struct LocalDirectSolver::Klu
  {
    Klu() { klu_defaults(&common); }
    ~Klu() { release(); }
    void release()
    {
      if (numeric)
        klu_free_numeric(&numeric, &common);
      if (symbolic)
        klu_free_symbolic(&symbolic, &common);
    }

    int                         n = 0;
    std::vector<int>            start, index; // compressed columns (= rows: A is symmetric)
    std::vector<double>         values;
    mutable std::vector<double> rhs;
    mutable klu_common          common;
    klu_symbolic               *symbolic = nullptr;
    klu_numeric                *numeric  = nullptr;
  };

  LocalDirectSolver::LocalDirectSolver()
    : klu(std::make_unique<Klu>())
  {}

  LocalDirectSolver::~LocalDirectSolver() = default;

  unsigned int LocalDirectSolver::size() const
  {
    return klu->n;
  }

  void LocalDirectSolver::factorise(const SparseMatrix<double> &A, const bool keep_stored_zeros)
  {
    Klu &k = *klu;
    k.release();
    k.n = A.m();
    k.start.assign(1, 0);
    k.index.clear();
    k.values.clear();
    std::vector<std::pair<int, double>> row;
    for (unsigned int i = 0; i < A.m(); ++i)
      {
        // deal.II keeps the diagonal first; KLU gets each row sorted
        row.clear();
        for (auto entry = A.begin(i); entry != A.end(i); ++entry)
          if (keep_stored_zeros || entry->value() != 0. || entry->column() == i)
            row.emplace_back(entry->column(), entry->value());
        std::sort(row.begin(), row.end());
        for (const auto &[j, v] : row)
          {
            k.index.push_back(j);
            k.values.push_back(v);
          }
        k.start.push_back(k.index.size());
      }
    k.rhs.resize(k.n);
    if (k.n == 0)
      return;
    k.symbolic = klu_analyze(k.n, k.start.data(), k.index.data(), &k.common);
    if (!k.symbolic)
      throw std::runtime_error("KLU: the analysis failed (status " + std::to_string(k.common.status) + ")");
    k.numeric = klu_factor(k.start.data(), k.index.data(), k.values.data(), k.symbolic, &k.common);
    if (!k.numeric)
      throw std::runtime_error("KLU: the factorisation failed (status " + std::to_string(k.common.status) +
                               (k.common.status == KLU_SINGULAR ? ", singular" : "") + ")");
  }

  void LocalDirectSolver::refactorise(const SparseMatrix<double> &A)
  {
    Klu &k = *klu;
    if (k.n == 0)
      return;
    if (!k.numeric || A.m() != static_cast<unsigned int>(k.n) || A.n_nonzero_elements() != k.values.size())
      throw std::runtime_error("KLU: refactorise needs a factorise(A, true) of the same sparsity pattern first");
    std::vector<std::pair<int, double>> row;
    unsigned int                        position = 0;
    for (unsigned int i = 0; i < A.m(); ++i)
      {
        row.clear();
        for (auto entry = A.begin(i); entry != A.end(i); ++entry)
          row.emplace_back(entry->column(), entry->value());
        std::sort(row.begin(), row.end());
        for (const auto &entry : row)
          k.values[position++] = entry.second;
      }
    if (!klu_refactor(k.start.data(), k.index.data(), k.values.data(), k.symbolic, k.numeric, &k.common))
      throw std::runtime_error("KLU: the refactorisation failed (status " + std::to_string(k.common.status) +
                               (k.common.status == KLU_SINGULAR ? ", singular" : "") + ")");
  }

  void LocalDirectSolver::solve(const double *src, double *dst) const
  {
    const Klu &k = *klu;
    if (k.n == 0)
      return;
    std::copy(src, src + k.n, k.rhs.begin());
    if (!klu_solve(k.symbolic, k.numeric, k.n, 1, k.rhs.data(), &k.common))
      throw std::runtime_error("KLU: the solve failed (status " + std::to_string(k.common.status) + ")");
    std::copy(k.rhs.begin(), k.rhs.end(), dst);
  }
} // namespace dlmfd
