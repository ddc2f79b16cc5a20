// The lubrication the mesh misses, for the soft-contact model: the thin-gap
// resistance minus the resolved one, both measured from the activation gap
// g_a down,
//
//   c(g) = [S(g) - S(g_a)] - [C(g) - C(g_a)]   for g < g_a, 0 beyond,
//
// with g frozen at the roughness gap epsilon_r below it and 0 in contact (g <= 0),
// g_a and epsilon_r in radii of the smaller body. S are the 2D thin-gap
// (Reynolds) forms of two cylinders or a cylinder and a wall
// (../shared/reference/lubrication_2d.md: squeeze 3 sqrt(2) pi mu
// (R/g)^{3/2}, shear pi mu sqrt(2R/g), R the reduced radius), the squeeze
// with its next-order term (R/g)^{1/2}, which is a third of the force at
// g = a/4 and must be in S because g_a lies where the mesh resolves the
// gap, well above the few cells where the resolved force falls short; C is the
// resistance the DLM/FD method itself resolves at this a/h, measured by
// bench/lubrication_calibration in prescribed-motion Stokes runs and
// compiled in (data/resolved_lubrication.csv). Why differences from g_a:
// the resolved force carries the far field (which depends on the box and is
// resolved); what the mesh misses below g_a is the change of the near field,
// which the thin-gap forms describe independently of the box. The
// correction is 0 at g_a (continuous) and bounded (it takes its value at
// epsilon_r below it), so no pair can lock, and the contact model takes over
// at g = 0, where the correction stops (the surfaces touch).
//
// The resolved near-contact force depends on the fractional step through
// Pi = nu V dt^2 / h^3 = (nu dt/h^2)(V dt/h), the viscous spreading and the
// motion of a step (doc/verification.md section 11): the fluid between the
// bodies leaks through their surfaces in proportion to both. So C is tabulated on a Pi
// axis and looked up at the run's nu dt/h^2 and each pair's own speeds at
// the start of the step: the closing speed for the squeeze, the sliding
// speed of the surfaces for the shear (the speeds the calibration's Pi is
// measured with). Outside a radius's tabulated Pi the nearest column is used
// (a pair at rest has Pi = 0; its correction multiplies a vanishing speed).
//
// The shear part has its own, smaller activation gap (a radius by default): the
// thin-gap shear form pi mu (2R/g)^{1/2} has no next-order term here, and
// above a radius its change differs from what the mesh resolves there, so
// it would add resistance the mesh already has (doc/verification.md
// section 11, the cylinder settling between two walls).
//
// Radii beyond the table's (up to a factor radius_extrapolation above it,
// down to smallest_radius_in_cells below) take the correction of the
// nearest tabulated radius at the same gap in cells and the same Pi, scaled
// by the ratio of the two radii's thin-gap changes, both from the smaller
// of the two activation gaps (in cells):
//
//   c(a, g) = c(a*, g) [S(a, g) - S(a, g*)] / [S(a*, g) - S(a*, g*)].
//
// That is, the share of the thin-gap change the mesh misses depends on the
// gap in cells and on Pi, not on the radius: the Reynolds film of a larger
// cylinder is the same film at the same gap in cells, stretched along the
// surface, where the mesh resolves it (measured on the table, a/h = 4, 8 and
// 16, and on the squeeze at a/3 and a/32 against the reference:
// doc/verification.md section 11).
//
// The two coefficients enter the contact-point form of the thin-gap
// resistance (collision_model.cc): c_n multiplies the closing speed, c_s the
// surface velocities. The pair's shear is calibrated on a cylinder of the
// same size sliding along a wall (cylinders below 4 cells in radius are not
// resolved near a wall at all: the calibration starts at 4).
//
// In 3D (spheres) the same correction with the sphere forms and the sphere
// columns of the table (sphere_pair_normal, sphere_wall_normal,
// sphere_wall_tangential: bench/lubrication_calibration --dimension 3): the
// squeeze of Jeffrey & Onishi (1984), X^A_11 = g_1/xi + g_2 ln(1/xi) + g_3 xi
// ln(1/xi) with xi = 2g/(a_p + a_q) and g_1..g_3 of beta = a_q/a_p (a wall:
// Brenner's 6 pi mu a [a/g + (1/5) ln(a/g) + (1/21) (g/a) ln(a/g)], Cox &
// Brenner 1967), whose 1/g term is 6 pi mu R^2/g; the shear coefficient the
// film constant pi mu R ln(1/g) of thin_gap_resistance.h, whose sliding past a
// wall is (16/5) c_s U. The logarithmic terms are the sphere's own: the
// cylinder's next order (kappa) has no part here.
#pragma once

#include <dlmfd/core/parameters.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace dlmfd
{
  /// The resolved resistance F / (mu V) of the calibration runs against
  /// gap / h, for several a / h and Pi, per geometry (pair_normal, wall_normal,
  /// wall_tangential).
  class ResolvedResistance
  {
  public:
    /// The compiled-in table (data/resolved_lubrication.csv).
    ResolvedResistance();
    /// A table in the CSV form geometry,a_over_h,pi,gap_over_h,resistance.
    explicit ResolvedResistance(const std::string &csv);
    /// The table of CollisionParameters::lubrication_table: the compiled-in one if it is
    /// empty, else that file (InputError if it cannot be read).
    static ResolvedResistance of(const CollisionParameters &parameters);

    /// The resolved F / (mu V) of @p geometry for a cylinder of @p a_over_h
    /// cells at the gap @p gap_over_h and @p pi: linear in the gap, linear in
    /// log Pi between the two tabulated Pi around it (the nearest outside
    /// them), linear in a/h between the two tabulated radii around it. Throws
    /// InputError outside the table's radii and gaps.
    double operator()(const std::string &geometry, double a_over_h, double pi, double gap_over_h) const;
    /// The smallest and the largest tabulated a/h of @p geometry.
    std::pair<double, double> radii(const std::string &geometry) const;

  private:
    using Curve = std::vector<std::pair<double, double>>; // (gap/h, F/(mu V)), by gap
    using ByPi  = std::map<double, Curve>;
    std::map<std::string, std::map<double, ByPi>> curves; // geometry -> a/h -> Pi -> curve
    double at_radius(const std::string &geometry, const ByPi &columns, double pi, double gap_over_h) const;
  };

  class LubricationCorrection
  {
  public:
    /// @p h the fluid cell size, @p mu the viscosity 1/Re (= nu: the fluid's density is 1),
    /// @p dt the fluid time step.
    /// @p dimension: 2 (cylinders) or 3 (spheres: the forms and the table columns of spheres).
    LubricationCorrection(const CollisionParameters &parameters, double h, double mu, double dt,
                          const ResolvedResistance &resolved = ResolvedResistance(), unsigned int dimension = 2);

    struct Coefficients
    {
      double squeeze = 0.; // c_n
      double shear   = 0.; // c_s
    };
    /// The relative motion of the two surfaces at the contact point that sets Pi:
    /// the closing speed (along the line of centres) and the sliding speed (across it).
    struct Motion
    {
      double closing = 0.;
      double sliding = 0.;
    };
    /// Two cylinders of radii @p a_p, @p a_q at the gap @p gap.
    Coefficients pair(double a_p, double a_q, double gap, const Motion &motion) const;
    /// A cylinder of radius @p a at the gap @p gap from a wall.
    Coefficients wall(double a, double gap, const Motion &motion) const;
    /// Pi = nu V dt^2/h^3 of the speed @p V in this run.
    double pi(double V) const { return nu_dt_over_h2 * std::abs(V) * dt_over_h; }
    /// Throws InputError (naming the bench that calibrates it) if the correction of a
    /// particle of radius @p a is outside the table (its radius, or its activation gap).
    void check_radius(double a) const;
    /// The largest activation gap of particles up to the radius @p a_max.
    double reach(double a_max) const;

    /// The thin-gap forms S per unit mu: the squeeze 3 sqrt(2) pi (R/g)^{3/2} (1 + kappa g/R)
    /// with its next-order term, the shear pi (2R/g)^{1/2}.
    static double squeeze_form(double R, double gap, double kappa = 0.);
    static double shear_form(double R, double gap);
    /// The sphere forms per unit mu: the squeeze of two spheres of reduced radius @p R and
    /// radius ratio @p beta = a_q/a_p (infinite: a sphere of radius R and a wall) in the
    /// form of Jeffrey & Onishi, and the film constant pi R ln(R/g) of the shear.
    static double sphere_squeeze_form(double R, double beta, double gap);
    static double sphere_shear_form(double R, double gap);
    /// kappa of two equal cylinders: our boundary-integral solution (bench/two_cylinder_stokes,
    /// doc/data/two_cylinder_stokes.csv), F = 3 pi mu U (a/g)^{3/2} + 16.1 mu U (a/g)^{1/2}
    /// at +-U, i.e. kappa = 16.1 / (3 pi) / 2 with R = a/2 (used for unequal pairs too, in R).
    static constexpr double pair_next_order = 16.1 / (3. * M_PI) / 2.;
    /// kappa of a cylinder and a wall: 21/20, the expansion of the closed form
    /// F = 4 pi mu V / (alpha - tanh alpha), cosh alpha = 1 + g/a (Jeffrey & Onishi, 1981).
    static constexpr double wall_next_order = 21. / 20.;
    /// How far beyond the table's radii the correction is carried by the thin-gap scaling
    /// (above): the factor it was checked over (doc/verification.md 11).
    static constexpr double radius_extrapolation = 2.;
    /// But not below 3 cells: at a/2 the method's own squeeze of two cylinders explodes once
    /// the gap is below a cell, the two bodies' constraints acting on the same cells; no
    /// correction can mend that.
    static constexpr double smallest_radius_in_cells = 3.;

  private:
    /// The film of one geometry: the reduced radius R, the cylinders' next-order term kappa,
    /// the spheres' radius ratio beta (infinite: a wall).
    struct Film
    {
      double R, kappa, beta;
      Film scaled(double s) const { return {s * R, kappa, beta}; }
    };
    /// The thin-gap forms S of @p film in this dimension, per unit mu.
    double squeeze(const Film &film, double gap) const;
    double shear(const Film &film, double gap) const;
    /// c(g) of one geometry: a_eq the radius of the calibration run with the same reduced
    /// radius, a_small the radius the activation and roughness gaps are measured in.
    Coefficients correction(const Film &film, double gap, const Motion &motion, const std::string &normal,
                            double a_eq, double a_small) const;
    /// The correction of a tabulated radius a_eq (in the table): [S(g) - S(g_a)] - [C(g) - C(g_a)]
    /// for the squeeze, the same with g_s for the shear, not yet clipped at 0.
    Coefficients tabulated(const Film &film, double g, double g_a, double g_s, const Motion &motion,
                           const std::string &normal, double a_eq) const;
    /// The tabulated radius (a/h) a correction of @p a_eq is taken from; throws InputError
    /// below smallest_radius_in_cells and above radius_extrapolation times the largest.
    double calibrated_radius(double a_eq, const std::string &normal) const;

    /// The tabulated a/h of a normal geometry and the wall's sliding (which every
    /// correction uses), both.
    struct TabulatedRadii
    {
      double smallest, largest;
    };
    TabulatedRadii tabulated_radii(const std::string &normal) const;

    ResolvedResistance resolved;
    unsigned int       dimension;
    std::string        pair_normal, wall_normal, wall_tangential; // the table's geometries of this dimension
    TabulatedRadii     pair_radii, wall_radii;
    double             h, mu, activation, shear_activation, epsilon_r;
    double             nu_dt_over_h2, dt_over_h;
  };
} // namespace dlmfd
