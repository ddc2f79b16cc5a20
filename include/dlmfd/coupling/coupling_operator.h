// The coupling matrix of a multiplier discretisation (a Lagrangian mesh or
// the collocation elements) with a fluid field, assembled through its
// coupling points x_q (weights w_q):
//
//   C_ij = sum_q phi_i(x_q) psi_j(x_q) w_q,
//
// phi_i fluid shape functions (rows), psi_j multiplier shape functions
// (columns), same vector component. Each rank keeps the entries of the points
// that lie in its locally owned fluid cells. Two forms are stored: the plain
// C (sampling a fluid field, C^T u) and C condensed with the fluid
// constraints (spreading a multiplier into a right-hand side, C lambda).
#pragma once

#include <dlmfd/mesh/fluid_field.h>
#include <dlmfd/mesh/uniform_cell_locator.h>
#include <dlmfd/particles/multiplier_support.h>

#include <deal.II/lac/vector.h>

#include <functional>
#include <list>

namespace dlmfd
{
  /// The assembled C (both forms) and what is done with it: independent of
  /// the dimension once the entries are there.
  class CouplingMatrix
  {
  public:
    /// f += C lambda, condensed (rows of constrained fluid DoFs moved to
    /// their masters or dropped); f is a non-ghosted vector; compresses.
    void spread(const Vector<double> &lambda, TrilinosWrappers::MPI::Vector &f) const;
    /// f += C lambda on the rows of the fluid DoFs that a Dirichlet
    /// condition constrains (the heat that spread() drops there); compresses.
    void spread_on_dirichlet_rows(const Vector<double> &lambda, const AffineConstraints<double> &fluid_constraints,
                                  TrilinosWrappers::MPI::Vector &f) const;
    /// s = C^T u: s_j = sum_q u_h(x_q) psi_j(x_q) w_q (u ghosted), summed over ranks.
    void sample(const TrilinosWrappers::MPI::Vector &u, Vector<double> &s) const;
    /// The same sum over the points in this rank's cells only (no reduction):
    /// the other ranks' parts are still to be added (SchurMatrix::sum_to_owners).
    void sample_on_this_rank(const TrilinosWrappers::MPI::Vector &u, Vector<double> &s) const;
    /// m_j = int psi_j (with the coupling rule): the lumped multiplier mass.
    const Vector<double> &lumped_mass() const { return multiplier_mass; }
    /// An approximation of diag(C^T M^-1 C) that does not depend on the
    /// partition: sum over the points q of sum_i (phi_i psi_j w_q)^2 / M_i
    /// (exact for the trapezoidal rule, one point per multiplier DoF).
    /// @p inverse_mass ghosted.
    Vector<double> schur_diagonal(const TrilinosWrappers::MPI::Vector &inverse_mass) const;
    /// sum_ij C_ij over all ranks (plain C).
    double sum_of_entries() const;
    /// Number of Lagrangian quadrature points (each owned by exactly one rank).
    unsigned int n_points() const { return n_total_points; }
    unsigned int n_dofs() const { return multiplier_mass.size(); }
    /// Per particle: how many of its points lie in this rank's cells.
    const std::vector<unsigned int> &local_points_per_particle() const { return local_points; }

    struct Entry
    {
      types::global_dof_index fluid_dof;
      types::global_dof_index multiplier_dof;
      double                  value;
    };
    const std::vector<Entry> &plain_entries() const { return plain; }
    const std::vector<Entry> &condensed_entries() const { return condensed; }

  protected:
    explicit CouplingMatrix(MPI_Comm comm)
      : comm(comm)
    {}
    /// After the entries per point: sorts and merges them.
    void finish(const std::vector<Entry> &condensed_per_point, unsigned int n_local_points, unsigned int n_points);

    MPI_Comm                             comm;
    std::vector<Entry>                   plain, condensed, per_point;
    std::vector<types::global_dof_index> spread_rows;   // fluid rows of the condensed entries
    mutable std::vector<double>          spread_values; // scratch of spread()
    // per vector map seen by sample(): the local index of each plain entry's fluid DoF
    mutable std::list<std::pair<const Epetra_BlockMap *, std::vector<int>>> local_indices;
    Vector<double>                       multiplier_mass;
    unsigned int                         n_total_points = 0;
    std::vector<unsigned int>            local_points;
  };

  template <int dim>
  class CouplingOperator : public CouplingMatrix
  {
  public:
    /// Locates the current points of @p multiplier; build a new operator
    /// after the particles have moved.
    CouplingOperator(const MultiplierSupport<dim> &multiplier, const DoFHandler<dim> &fluid_dofs,
                     const AffineConstraints<double> &fluid_constraints, const UniformCellLocator<dim> &locator,
                     MPI_Comm comm);
    /// g_j = sum_q w_q psi_j(x_q) . f(x_q, particle), e.g. the rigid velocity
    /// (component c of f returned for component c of psi_j).
    Vector<double> project(const std::function<double(const Point<dim> &, unsigned int component,
                                                      unsigned int particle)> &f) const;

  private:
    const MultiplierSupport<dim> &multiplier;
  };
} // namespace dlmfd
