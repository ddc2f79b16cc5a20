// A Lagrange-multiplier constraint C^T x = g on a fluid field x, enforced
// after the field's own step by the multiplier sub-problem of the paper,
//
//   M_L (x^{n+1} - x*) / dt = C (lambda^{n+1} - lambda^n),   C^T x^{n+1} = g,
//
// i.e. (51)+(53) for the rigidity multiplier (g the rigid-body velocity) and
// (61)-(62) for the surface temperature (g = T_b int psi_j). Eliminating
// x^{n+1} leaves the Schur problem A dlambda = g - C^T x*, A = dt C^T M_L^-1 C,
// solved by Uzawa CG (Glowinski et al. 1999): CG on the multiplier, one
// spread-scale-sample per iteration. The old multiplier lambda^n stays on
// the right of the field's own step (49)/(60): add_old_multiplier_force().
//
// Freely moving particles add their velocities V = (U, omega) as unknowns:
// g = g_0 + R V (R: the rigid motions projected like g) and the particle
// equations (52), K (V - V^n)/dt = F - R^T lambda^{n+1} (K = (rho_r - 1) x
// (area, area, inertia)). With W = -V the system is
//
//   [ A    R   ] [dlambda]   [ g_0 - C^T x*                ]
//   [ R^T -K/dt] [   W   ] = [ F - R^T lambda^n + K V^n/dt ].
//
// Glowinski's Uzawa CG on A + dt R K^-1 R^T needs rho_r > 1. Here the
// particle unknowns are eliminated exactly instead: Uzawa CG gives
// mu_0 = A^-1 (g_0 - C^T x*) and the responses mu_k = A^-1 R_k to the unit
// rigid motions (warm-started from the last step), and the small dense
// system (R^T A^-1 R + K/dt) W = R^T mu_0 - b gives V. R^T A^-1 R is the
// discrete mass of the fluid inside the particle per dt, so the system is
// regular for every rho_r > 0: neutrally buoyant (K = 0) and light (K < 0)
// particles included.
#pragma once

#include <dlmfd/coupling/coupling_operator.h>

#include <memory>
#include <string>

namespace dlmfd
{
  struct UzawaResult
  {
    unsigned int iterations = 0;
    double       residual   = 0.; // |C^T x - g| / scale at the end
  };

  /// The freely moving particles' part of (51)-(53): one column of R per
  /// rigid-body mode (U_x, U_y, omega of each free particle).
  struct RigidBodyModes
  {
    std::vector<Vector<double>> modes;        // R_k, multiplier vectors
    Vector<double>              mass_over_dt; // K_k / dt
    Vector<double>              rhs;          // F_k - R_k^T lambda^n + K_k V_k^n / dt
    Vector<double>              velocity;     // V^{n+1}: the result

    unsigned int size() const { return modes.size(); }
  };

  class MultiplierConstraint
  {
  public:
    MultiplierConstraint(const std::string &name, const MultiplierSupport &multiplier,
                         const FluidField<2> &field, const UniformCellLocator<2> &locator,
                         const ParticleParameters &parameters, MPI_Comm comm);

    /// Re-locates the multiplier points after the particles have moved
    /// (the multiplier values stay: they move with their points).
    void update_geometry();

    /// f += C lambda^n (condensed fluid vector): the old multiplier's force.
    void add_old_multiplier_force(TrilinosWrappers::MPI::Vector &f) const;

    /// Solves the multiplier sub-problem for the target @p g (plus R V for
    /// the free particles in @p bodies, whose velocity it returns), corrects
    /// field.new_solution in place and updates lambda.
    UzawaResult enforce(const Vector<double> &g, double dt, double time, RigidBodyModes *bodies = nullptr);

    const Vector<double>    &multiplier() const { return lambda; }
    const CouplingOperator  &coupling() const { return *C; }
    const MultiplierSupport &support() const { return multiplier_support; }
    const UzawaResult       &last() const { return last_result; }

  private:
    /// dt M_L^-1 C v as a ghosted fluid vector (constraints distributed).
    void correction(const Vector<double> &v, double dt, TrilinosWrappers::MPI::Vector &ghosted) const;
    /// A v = dt C^T M_L^-1 C v.
    void apply_schur(const Vector<double> &v, double dt, Vector<double> &Av) const;
    unsigned int solve_cg(Vector<double> &r, double target, double dt, double time, Vector<double> &dlambda);
    unsigned int solve_with_bodies(Vector<double> &r, double target, double dt, double time,
                                   RigidBodyModes &bodies, Vector<double> &dlambda);
    [[noreturn]] void fail(unsigned int iterations, double residual, double scale, double target,
                           double time) const;

    std::string                       name;
    const MultiplierSupport          &multiplier_support;
    FluidField<2>                     field;
    const UniformCellLocator<2>      &locator;
    std::unique_ptr<CouplingOperator> C;
    double                            tolerance;
    unsigned int                      max_iterations;
    MPI_Comm                          comm;
    Vector<double>                    lambda;
    Vector<double>                    inverse_schur_diagonal; // Jacobi for Uzawa, per unit dt
    std::vector<Vector<double>>       unit_responses;         // A^-1 R_k of the last step
    UzawaResult                       last_result;

    mutable TrilinosWrappers::MPI::Vector owned_scratch, ghosted_scratch;
    TrilinosWrappers::MPI::Vector         solution_owned;
  };
} // namespace dlmfd
