// A Lagrange-multiplier constraint C^T x = g on a fluid field x, enforced
// after the field's own step by the multiplier sub-problem of the paper,
//
//   M_L (x^{n+1} - x*) / dt = C (lambda^{n+1} - lambda^n),   C^T x^{n+1} = g,
//
// i.e. (51)+(53) for the rigidity multiplier (g the rigid-body velocity) and
// (61)-(62) for the surface temperature (g = T_b int psi_j). Eliminating
// x^{n+1} leaves the Schur problem dt C^T M_L^-1 C dlambda = g - C^T x*,
// solved by Uzawa CG (Glowinski et al. 1999): CG on the multiplier, one
// spread-scale-sample per iteration. The old multiplier lambda^n stays on
// the right of the field's own step (49)/(60): old_multiplier_force().
#pragma once

#include <dlmfd/coupling/coupling_operator.h>

#include <string>

namespace dlmfd
{
  struct UzawaResult
  {
    unsigned int iterations = 0;
    double       residual   = 0.; // |C^T x - g| / scale at the end
  };

  template <int lagdim>
  class MultiplierConstraint
  {
  public:
    MultiplierConstraint(const std::string &name, const LagrangianMesh<lagdim, 2> &lagrangian,
                         const FluidField<2> &field, const UniformCellLocator<2> &locator,
                         const ParticleParameters &parameters, MPI_Comm comm);

    /// f += C lambda^n (condensed fluid vector): the old multiplier's force.
    void add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const;

    /// Solves the multiplier sub-problem for the target @p g, corrects
    /// field.new_solution in place and updates lambda.
    UzawaResult enforce(const Vector<double> &g, double dt, double time);

    const Vector<double>            &multiplier() const { return lambda; }
    const CouplingOperator<lagdim>  &coupling() const { return C; }
    const LagrangianMesh<lagdim, 2> &mesh() const { return lagrangian; }
    const UzawaResult               &last() const { return last_result; }

  private:
    /// dt M_L^-1 C v as a ghosted fluid vector (constraints distributed).
    void correction(const Vector<double> &v, double dt, TrilinosWrappers::MPI::Vector &ghosted) const;

    std::string                      name;
    const LagrangianMesh<lagdim, 2> &lagrangian;
    FluidField<2>                    field;
    CouplingOperator<lagdim>         C;
    double                           tolerance;
    unsigned int                     max_iterations;
    MPI_Comm                         comm;
    Vector<double>                   lambda;
    Vector<double>                   inverse_schur_diagonal; // Jacobi for Uzawa CG, per unit dt
    UzawaResult                      last_result;

    mutable TrilinosWrappers::MPI::Vector owned_scratch, ghosted_scratch;
    TrilinosWrappers::MPI::Vector         solution_owned;
  };
} // namespace dlmfd
