// The particles' own temperature T_s (Section 2.1.1): a Q1 (or, on curved
// cells, Q2: `solid element`) field on each particle's disk mesh, which moves and rotates with the particle, so that
// T_s lives in the particle frame and (64) has no convection term. The
// temperature multiplier lambda_T lives on the same mesh (Lambda = H^1(P))
// and couples T_s to the fluid temperature T_f through the mesh's coupling
// points (trapezoidal: the paper's collocation-point-like scheme; or Gauss):
//
//   C_ij = sum_q w_q phi_i(x_q) psi_j(x_q)   (fluid phi_i, solid psi_j),
//   D_jk = sum_q w_q psi_j(x_q) psi_k(x_q)   (int_P lambda Y_s and (65)).
//
// The solid sub-problem (64) is
//
//   S_s T_s^{n+1} = b_s - D lambda_T^{n+1},
//   S_s = (rho_r c_pr - 1) M_s/dt + theta (k_r - 1)/Pe A_s,
//   b_s = ((rho_r c_pr - 1) M_s/dt - (1 - theta)(k_r - 1)/Pe A_s) T_s^n + int (Q_s - Q_f) psi,
//
// (theta = 1/2, Crank-Nicolson, in the paper; `temperature theta`) with
// the consistent mass M_s and stiffness A_s of the disk mesh. They
// do not change when the particle moves, so S_s is factorised once.
//
// Two schemes (Section 3.2.2):
// - coupled, (63)-(65): T_f^{n+1}, T_s^{n+1} and lambda_T^{n+1} together.
//   With the fluid operator S_f of (63), the constraint C^T T_f = D T_s
//   leaves the Schur problem (C^T S_f^-1 C + D S_s^-1 D) lambda = ..., SPD
//   when S_s is (rho_r c_pr > 1, k_r >= 1), solved by Uzawa CG: one fluid
//   solve (CG) and one solid solve (the factorisation) per iteration.
//   Preconditioner (`solid multiplier preconditioner = particle`): the same
//   Schur complement for the particles alone, with the fictitious fluid
//   inside each one on its disk mesh, S_N = M_s/dt + theta/Pe A_s, and no
//   fluid outside:
//     P = D S_N^-1 D + D S_s^-1 D,  P^-1 = D^-1 S_s (S_N + S_s)^-1 S_N D^-1,
//   S_N + S_s = rho_r c_pr M_s/dt + theta k_r/Pe A_s being the whole
//   particle's operator. C^T S_f^-1 C and D S_N^-1 D agree for the
//   multiplier's fine modes (diffusion-dominated, local) and its smooth
//   ones up to the heat that leaves the disk in one step, so P^-1 S is
//   bounded independently of h, where the diagonal (jacobi: S_f ~ M_L/dt)
//   misses the fine modes' A^-1 and leaves a condition number ~ dt/(Pe h^2).
//   P moves with the particle unchanged: factorised once.
// - coupled primal: the same discrete system with T_s = D^-1 C^T T_f (the
//   constraint) and D lambda_T = b_s - S_s T_s (64) eliminated:
//     (S_f + C D^-1 S_s D^-1 C^T) T_f = b_f + C D^-1 b_s,
//   S_f plus the particles' excess operator seen through the coupling. It
//   is positive definite wherever the real material's operator is (S_f +
//   P^T S_s P with P = D^-1 C^T, the fluid inside the particle replaced by
//   the solid: rho_r c_pr > 0, k_r > 0, up to how P maps the fluid's modes),
//   so it runs where (rho_r c_pr - 1)(k_r - 1) < 0 makes the Uzawa operator
//   indefinite and S_s itself may be singular. For k_r < 1 the negative
//   (k_r - 1) P^T A_s P can outweigh the fluid's stiffness on modes the solid
//   mesh resolves and the fluid mesh does not (a solid mesh finer than the
//   fluid's, doc/method.md), so the solver is MINRES on the fluid
//   temperature (symmetric, definite or not), preconditioned by S_f^-1 (the
//   fluid's own solve); no S_s^-1 anywhere.
//   With `solid conduction = fluid gradient` (solid_conduction.h) the
//   excess conduction leaves S_s and b_s: S_s = (rho_r c_pr - 1) M_s/dt,
//   and the fluid operator gets the deficit theta (k_r - 1)/Pe G on T_f's
//   own gradient over the particles, its explicit half -(1 - theta)
//   (k_r - 1)/Pe G T_f^n (G at the particles' current place for both);
//   lambda_T then carries the excess heat capacity (and the sources)
//   only. The steady operator K_f + (k_r - 1) G stays positive definite for
//   every k_r > 0.
// - simple, (66)-(67): the fluid step with lambda_T^n, then T_s^{n+1} = T_f^{n+1}
//   at the coupling points (D T_s = C^T T_f), then lambda_T^{n+1} from (64).
//   Stable for small |rho_r c_pr - 1| only: the amplification factor of the
//   explicit coupling is computed at the start, and a factor above 1 stops
//   the run with a message. Its conduction part limits the time step; a
//   multiplier that oscillates from step to step with a growing amplitude
//   stops the run as well.
#pragma once

#include <dlmfd/core/parameters.h>
#include <dlmfd/coupling/coupling_operator.h>
#include <dlmfd/coupling/field_correction.h>
#include <dlmfd/coupling/multiplier_constraint.h>
#include <dlmfd/coupling/oscillation_monitor.h>
#include <dlmfd/coupling/solid_conduction.h>
#include <dlmfd/core/discretisation.h>
#include <dlmfd/mesh/fluid_mesh.h>
#include <dlmfd/particles/lagrangian_mesh.h>

#include <deal.II/base/function.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <functional>
#include <memory>
#include <vector>

namespace dlmfd
{
  template <int dim>
  class SolidTemperature
  {
  public:
    SolidTemperature(const std::vector<Particle<dim>> &particles, const Parameters &parameters, double h,
                     TemperatureDiscretisation<dim> &fluid_temperature, const UniformCellLocator<dim> &locator, MPI_Comm comm);

    /// The mesh follows the particles; the coupling is re-located.
    void move(const std::vector<Particle<dim>> &particles);

    /// One temperature step from t^n to t^{n+1} = @p time: the fluid
    /// temperature (63) or (66) into fluid_temperature.new_temperature(), and
    /// T_s^{n+1}, lambda_T^{n+1} here. The fluid's right-hand side must have
    /// been assembled (TemperatureSolver::assemble_step).
    void step(double time);
    /// Makes T_s^{n+1} the current level (with the fluid's advance()).
    void advance();

    /// The Uzawa iterations of the last coupled step (0 for the simple scheme)
    /// and the constraint residual |C^T T_f - D T_s| / scale reached.
    const UzawaResult &last() const { return last_result; }
    /// |lambda_T^{n+1} - lambda_T^n| / |lambda_T^{n+1}| of the last step (the
    /// change itself if lambda_T is zero): part of the steady-state residual,
    /// since the simple scheme's first step changes lambda_T but not T_f. The
    /// primal form, whose T_s and lambda_T follow from T_f, gives the change
    /// of T_s instead (its lambda_T carries the MINRES error amplified).
    double multiplier_change() const { return lambda_change; }

    /// int_P f(x, particle) T_s over each particle, at the level
    /// 3/2 T_s^n - 1/2 T_s^{n-1} (the buoyancy of (52)).
    std::vector<double> extrapolated_integral(const std::function<double(const Point<dim> &, unsigned int)> &f) const;
    /// int_P T_s / |P| per particle (|P| the disk mesh's area).
    std::vector<double> mean_temperature() const;
    /// int_dP n_y T_s = int_P dT_s/dy per particle, for (81); with `solid
    /// conduction = fluid gradient` int_P dT_f/dy, the gradient the solid's
    /// conduction is evaluated with (then k_d of (81) is the plate's k_e of
    /// (83) at a steady state, as the solid mesh's own identity gives it).
    std::vector<double> boundary_flux_moment() const;
    /// The part of each wall's Nusselt number that the multiplier force of
    /// the last fluid step puts on the wall's Dirichlet nodes, where the
    /// fluid's wall flux (the residual of (60)) leaves it out: nonzero only
    /// where a particle's coupling points reach the cells at the wall (a
    /// particle in contact), where it is the heat the solid conducts through
    /// its part of the wall. The flux with it: wall_nusselt_numbers() minus
    /// this. (For the simple scheme with a consistent mass, the M M_L^-1 of
    /// its force is left out: the lumped form.)
    std::array<double, max_sides> multiplier_wall_nusselt_numbers() const;
    /// The disk mesh's area per particle.
    const std::vector<double> &areas() const { return area; }
    /// The area the solid's conduction is integrated over, per particle: the
    /// disk mesh's, or with `solid conduction = fluid gradient` the disks'
    /// as G integrates them (the inscribed polygon of a polygon Q1 mesh has
    /// 2.5 % less at 48 cells).
    std::vector<double> conduction_areas() const { return conduction ? conduction->areas() : area; }
    /// Heat the particle gives to the fluid per unit time, in units of
    /// k_f (T_m - T_0): Pe (Q_s |P| - rho_r c_pr d/dt int_P T_s) over the last step.
    std::vector<double> heat_to_fluid() const;
    /// (rho_r c_pr - 1) int_P T_s summed over the particles: the solid's part
    /// of the heat content int_Omega T_f + (rho_r c_pr - 1) int_P T_s.
    double excess_heat_content() const;
    /// max_j |(C^T T_f)_j - (D T_s)_j| / m_j: how far T_s is from the fluid
    /// temperature at the coupling points (T_f ghosted).
    double constraint_defect(const TrilinosWrappers::MPI::Vector &T_f) const;
    /// The amplification factor of the simple scheme from its excess heat
    /// capacity, estimated at the start (0 for the coupled scheme; above 1
    /// the constructor throws).
    double simple_scheme_amplification() const { return amplification; }

    const LagrangianMesh<dim, dim> &mesh() const { return disk; }
    const Vector<double>       &temperature() const { return T_s; }
    const Vector<double>       &multiplier() const { return lambda; }
    const CouplingOperator<dim>  &coupling() const { return *C; }

    /// The checkpoint: T_s^n, T_s^{n-1}, lambda_T^n and the simple scheme's
    /// oscillation monitor (the operators follow from the parameters).
    void save(StateWriter &out) const;
    void load(StateReader &in);

  private:
    void assemble_solid_operators();
    /// b_s of (64) at t^n (the source at the mid-step time).
    void assemble_solid_rhs(double time);
    /// x = D^-1 y (D diagonal for the trapezoidal rule, factorised otherwise).
    void apply_inverse_D(const Vector<double> &y, Vector<double> &x) const;
    void solve_coupled(double time);
    /// The coupled scheme in its primal form (CG on T_f, see above).
    void solve_coupled_primal(double time);
    /// y = (S_f + C D^-1 S_s D^-1 C^T + theta (k_r - 1)/Pe G) x for x zero on
    /// the constrained fluid DoFs (G only with `solid conduction = fluid gradient`).
    void apply_primal(const TrilinosWrappers::MPI::Vector &x, TrilinosWrappers::MPI::Vector &y) const;
    /// S p = (C^T S_f^-1 C + D S_s^-1 D) p: the Schur complement of (63)-(65).
    void apply_schur(const Vector<double> &p, Vector<double> &Sp, double time) const;
    double inner_tolerance() const;
    void solve_simple(double time);
    /// The spectral radius of the simple scheme's linearised step for
    /// particle 0 from its excess heat capacity (fluid diffusion and
    /// convection and the solid's conduction left out).
    double estimate_amplification() const;
    /// Stops the simple scheme when lambda_T oscillates from step to step
    /// with a growing amplitude (an instability the estimate does not see).
    void check_simple_scheme_oscillation(const Vector<double> &change, double time);
    /// z = P^-1 v: the coupled scheme's preconditioner (the particles alone
    /// or the diagonal, `solid multiplier preconditioner`).
    void apply_preconditioner(const Vector<double> &v, Vector<double> &z) const;
    /// v = C^T M_L^-1 C w (w a multiplier vector).
    void apply_fluid_mass_schur(const Vector<double> &w, Vector<double> &v) const;

    const Parameters            &parameters;
    TemperatureDiscretisation<dim> &fluid;
    FluidField<dim>                field;
    const UniformCellLocator<dim> &locator;
    MPI_Comm                     comm;
    LagrangianMesh<dim, dim>         disk;
    std::unique_ptr<CouplingOperator<dim>> C;
    std::unique_ptr<Function<dim>>      fluid_heat_source;

    SparsityPattern      pattern;
    SparseMatrix<double> mass, stiffness, solid_system, coupling_mass; // M_s, A_s, S_s, D
    SparseMatrix<double> fluid_on_disk; // S_N = M_s/dt + theta/Pe A_s: the fictitious fluid in the particles
    SparseDirectUMFPACK  solid_solver, coupling_mass_solver;
    SparseDirectUMFPACK  particle_solver; // (S_N + S_s)^-1 for the preconditioner
    bool                 coupling_mass_is_diagonal = false;
    Vector<double>       coupling_mass_diagonal;
    Vector<double>       solid_schur_diagonal; // diag(D S_s^-1 D)
    Vector<double>       inverse_schur_diagonal;
    std::vector<double>  area;

    Vector<double> T_s, T_s_old, T_s_new, lambda, b_s;
    Vector<double> lambda_of_fluid_step; // the multiplier the last fluid step saw
    double         amplification = 0.;
    double         lambda_change = 0.;
    OscillationMonitor multiplier_oscillation; // of the simple scheme's lambda_T
    UzawaResult    last_result;
    double         dt;

    mutable TrilinosWrappers::MPI::Vector force, owned_scratch, ghosted_scratch, T_f, chi;
    std::unique_ptr<FieldCorrection>      fluid_mass_inverse; // M_L^-1 C w for apply_fluid_mass_schur()
    // `solid conduction = fluid gradient`: the deficit operator G, int_P
    // dT_f/dy per particle of the current level and of the step's new one
    // (taken where G was, before the particles move on), and the deficit's
    // heat on the wall rows over the last step
    std::unique_ptr<SolidConduction>      conduction;
    std::vector<double>                   conduction_moment, conduction_moment_new;
    mutable TrilinosWrappers::MPI::Vector conduction_wall_heat;
    std::unique_ptr<FieldExchange>        homogeneous_exchange; // periodic copies and ghosts of a correction
  };
} // namespace dlmfd
