// The run-time parameters of a dlmfd case: one struct per .prm subsection,
// each with declare_parameters()/parse_parameters(), gathered in Parameters.
//
// Entries are dimensionless, scaled as in Section 2.3 of Yu, Shao & Wachs
// (2006): lengths by L_c, velocities by U_c, temperature by T_m - T_0.
#pragma once

#include <cmath>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <string>
#include <vector>

namespace dlmfd
{
  using namespace dealii;

  /// The sides of the box, in deal.II's colorize order (the boundary id of
  /// a side equals its index here): x = 0, x = length, y = 0, y = height,
  /// and in 3D z = 0, z = depth.
  enum class Side : unsigned int
  {
    left   = 0,
    right  = 1,
    bottom = 2,
    top    = 3,
    front  = 4,
    back   = 5
  };
  /// The sides of a 2D box (the code that is 2D only: particles, the
  /// finite-difference path).
  constexpr unsigned int n_sides = 4;
  /// The sides of a box in @p dim dimensions.
  constexpr unsigned int sides_of(const int dim) { return 2 * dim; }
  /// The boundary conditions of both dimensions.
  constexpr unsigned int max_sides = 6;
  const char *side_name(unsigned int side);

  /// The first dim components of a vector entry (entries hold three: a
  /// 2D case gives two, the third is 0).
  template <int dim, int spacedim>
  Tensor<1, dim> to_dim(const Tensor<1, spacedim> &v)
  {
    static_assert(dim <= spacedim, "to_dim: fewer components than asked for");
    Tensor<1, dim> w;
    for (unsigned int d = 0; d < dim; ++d)
      w[d] = v[d];
    return w;
  }

  struct GeometryParameters
  {
    double       length                 = 1.;
    double       height                 = 1.;
    double       depth                  = 1.; // 3D only
    unsigned int cells_per_unit_length  = 32;
    bool         periodic_in_x          = false;
    bool         periodic_in_y          = false;
    bool         periodic_in_z          = false; // 3D only

    /// Whether side s (dlmfd::Side) is periodic.
    bool periodic_side(const unsigned int side) const
    {
      return side < 2 ? periodic_in_x : side < 4 ? periodic_in_y : periodic_in_z;
    }
    /// Whether direction d is periodic.
    bool periodic(const unsigned int d) const { return periodic_side(2 * d); }
    /// The extent of the box in direction d (length, height, depth).
    double extent(const unsigned int d) const { return d == 0 ? length : d == 1 ? height : depth; }
    unsigned int n_cells_x() const;
    unsigned int n_cells_y() const;
    unsigned int n_cells_z() const;
    /// The cells along direction d.
    unsigned int n_cells(const unsigned int d) const;
    double       cell_size() const { return 1. / cells_per_unit_length; }
    /// Whether the disk or ball (c, r) lies strictly inside the box (only
    /// in the directions that are not periodic).
    template <int dim>
    bool contains_ball(const Point<dim> &c, const double r) const
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (!periodic(d) && !(c[d] - r > 0 && c[d] + r < extent(d)))
          return false;
      return true;
    }
    /// b - a, the shortest way round in the periodic directions.
    template <int dim>
    Tensor<1, dim> separation(const Point<dim> &a, const Point<dim> &b) const
    {
      Tensor<1, dim> s = b - a;
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic(d))
          s[d] -= extent(d) * std::round(s[d] / extent(d));
      return s;
    }
    /// @p x wrapped into the box in its periodic directions.
    template <int dim>
    Point<dim> wrap(Point<dim> x) const
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic(d))
          x[d] -= extent(d) * std::floor(x[d] / extent(d));
      return x;
    }

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  /// Dimensionless numbers of Section 2.3: Re (38), Pe (45), Gr (37), Fr (39).
  struct PhysicsParameters
  {
    double         reynolds = 1.;
    double         peclet   = 1.;
    double         grashof  = 0.;
    double         froude   = 0.;
    Tensor<1, 3>   gravity_direction; // unit vector g/|g| (2D: the third component is 0)

    /// Coefficient of the buoyancy term -(Gr/Re^2) T g/|g| in G of (49).
    double buoyancy_coefficient() const { return grashof / (reynolds * reynolds); }

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  struct SideCondition
  {
    enum class Velocity
    {
      no_slip,
      moving_wall
    };
    enum class Temperature
    {
      dirichlet,
      adiabatic
    };
    Velocity     velocity    = Velocity::no_slip;
    Tensor<1, 3> wall_velocity; // 2D: the third component is 0
    Temperature  temperature = Temperature::adiabatic;
    /// The wall temperature of 'dirichlet': an expression in x, y (, z),
    /// and its value where it is a number (NaN where it is not).
    std::string  wall_temperature_expression = "0";
    double       wall_temperature            = 0.;
    bool         constant_wall_temperature() const { return !std::isnan(wall_temperature); }
  };

  struct BoundaryParameters
  {
    std::array<SideCondition, max_sides> sides; // front and back: 3D only

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  /// Expressions in x, y, t (deal.II FunctionParser syntax; vector
  /// components separated by ';').
  struct FieldExpressions
  {
    std::string velocity    = "0; 0";
    std::string pressure    = "0";
    std::string temperature = "0";
  };

  struct InitialConditionParameters
  {
    FieldExpressions fields;
    static void      declare_parameters(ParameterHandler &prm);
    void             parse_parameters(ParameterHandler &prm);
  };

  /// Volume sources: a body force in the momentum equation (for verification
  /// by manufactured solutions) and the fluid heat source Q_f of (40).
  struct SourceParameters
  {
    std::string momentum_source = "0; 0";
    std::string heat_source     = "0";
    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  /// An exact solution to measure errors against (optional).
  struct ExactSolutionParameters
  {
    bool             enabled = false;
    FieldExpressions fields;
    static void      declare_parameters(ParameterHandler &prm);
    void             parse_parameters(ParameterHandler &prm);
  };

  struct TimeParameters
  {
    double       time_step              = 1e-3;
    double       end_time               = 1.;
    double       steady_state_tolerance = 0.; // 0: run to the end time
    unsigned int output_interval        = 10;
    unsigned int checkpoint_interval    = 0;  // steps; 0: at the end and on a signal only
    double       checkpoint_wall_interval = 0.; // minutes; 0: off

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  struct FiniteElementParameters
  {
    enum class Quadrature
    {
      gauss,
      trapezoidal
    };
    enum class MassMatrix
    {
      lumped,
      consistent
    };
    /// Form of the temperature convection term: advective, int (u.grad T) Y
    /// (the paper's central differences), or conservative, -int T u.grad Y,
    /// which keeps the heat content exact where div u != 0 (inside the
    /// particles after the particle step (51)).
    enum class Convection
    {
      advective,
      conservative
    };
    Quadrature quadrature             = Quadrature::gauss;
    MassMatrix mass_matrix            = MassMatrix::consistent;
    Convection temperature_convection = Convection::advective;
    /// Implicitness of the temperature diffusion, fluid and solid: 0.5 is
    /// the paper's Crank-Nicolson (60), (63)-(64); 1 (backward Euler) damps
    /// the stiff modes that Crank-Nicolson keeps at large dt (steady states).
    double temperature_theta = 0.5;

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  struct LinearSolverParameters
  {
    double       velocity_tolerance    = 1e-10;
    double       pressure_tolerance    = 1e-10;
    double       temperature_tolerance = 1e-10;
    unsigned int max_iterations        = 1000;

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  struct OutputParameters
  {
    std::string directory = "output";
    bool        write_vtu = true;
    unsigned int vtu_interval = 1; // in output steps
    bool        verbose   = true; // progress lines on rank 0

    static void declare_parameters(ParameterHandler &prm);
    void        parse_parameters(ParameterHandler &prm);
  };

  /// A particle as the input gives it (dimensionless, Section 2.3).
  /// A particle as the .prm gives it, in three components for both
  /// dimensions (2D: z = 0, and the angular velocity about z only);
  /// particles/particle.h turns it into the state of a dim-dimensional body.
  struct ParticleDescription
  {
    Point<3>     center;
    double       radius = 0.;
    Tensor<1, 3> velocity;                  // U
    Tensor<1, 3> angular_velocity;          // omega (2D: its z component)
    double       surface_temperature = 0.; // T_b of (48)
  };

  /// The short-range forces between particles and walls, Section 3.3
  /// (particles/collision_model.h).
  struct CollisionParameters
  {
    enum class Model
    {
      soft_contact,    // spring-dashpot contact with Coulomb friction + the calibrated lubrication correction
      lubrication,     // F^sH (73) with the 2D cylinder forms + the repulsive F^sP of the ASD code
      repulsive_force, // Glowinski et al. (2001): an artificial repulsive force
      none             // overlap stops the run
    };
    Model  model                 = Model::soft_contact;
    double lubrication_cutoff    = 1.;   // r_0, in fluid cells h (the paper: h)
    double repulsive_range       = 1e-3; // of F^sP, in particle radii (the paper: 1e-3 a)
    double repulsive_force_scale = 1e-3; // F_0 of F^sP, in units of the viscous force mu U_c (= 1/Re)
    double glowinski_range       = 1.;   // rho of the artificial force, in fluid cells h
    double glowinski_stiffness   = 1e-6; // epsilon_p (particle pairs; walls epsilon_p / 2)
    double overlap_gap           = 1e-8; // the gap the forces use for overlapping surfaces, in radii
    double overlap_limit         = 0.05; // an overlap beyond this (in radii) stops the run
    // soft contact (particles/contact_law.h, particles/lubrication_correction.h)
    double       restitution_coefficient = 0.97; // e_dry of a collision without fluid
    double       contact_duration        = 10.;  // T_c, in fluid time steps
    double       friction_coefficient    = 0.15; // mu_c of Coulomb's law
    unsigned int substeps_per_contact    = 40;   // sub-steps of the particle equations over T_c
    double       lubrication_activation  = 2.;   // the gap below which the correction acts, in radii
    double       shear_activation        = 1.;   // the same for its shear part (at most the above), in radii
    double       roughness_gap           = 5e-3; // epsilon_r: the correction is frozen below it, in radii
    double       contact_overlap_limit   = 0.1;  // soft contact: an overlap beyond this (in radii) stops the run
    std::string  lubrication_table;              // the calibration's CSV file; empty: the compiled-in one
  };

  /// A random configuration of non-overlapping particles, drawn at the start
  /// (particles/random_configuration.h).
  struct RandomSuspensionParameters
  {
    unsigned int number        = 0;  // 0: none (or from the area fraction)
    double       area_fraction = 0.; // used when number = 0
    double       radius        = 0.5;
    double       minimum_gap   = 0.; // between surfaces, in radii
    double       wall_gap      = 0.; // to the walls, in radii
    unsigned int seed          = 1;
  };

  /// Brownian motion of the free particles (Section 4.3.2,
  /// particles/brownian_force.h).
  struct BrownianParameters
  {
    enum class Model
    {
      none,
      particle_force,           // the paper's random force (86)-(88) on each particle
      fluctuating_hydrodynamics // a random stress in the fluid, discrete fluctuation-dissipation
    };
    Model        model             = Model::none;
    double       friction_constant = 6.; // K of the friction coefficient xi = K eta in (86)
    unsigned int seed              = 1;  // the random numbers are keyed on (seed, step, particle or cell)
    double       thermal_energy    = 0.; // k_B T in rho_f U_c^2 L_c^2; 0: rho_r S_p of the particles, (87)
  };

  struct ParticleParameters
  {
    enum class Motion
    {
      fixed,      // U = omega = 0
      prescribed, // U, omega as given, constant
      free        // U, omega from the particle equations (52)
    };
    enum class RigidityMultiplier
    {
      disk_mesh,           // Q1 multiplier on a quadrilateral disk mesh
      collocation_elements // the paper's Fig. 2: constant on small circular elements
    };
    /// Where the outer ring of collocation-element centres lies (the paper's
    /// text allows both readings of Fig. 2).
    enum class CollocationOuterRing
    {
      inside,    // one element radius inside the surface: the outer elements reach it
      on_surface // on the surface, where collocation points would be
    };
    enum class ThermalCondition
    {
      none,                     // no temperature multiplier
      fixed_surface_temperature, // T = T_b on dP, (47)-(48)
      solid_temperature          // T_s on the particle's disk mesh, (40)-(42)
    };
    /// How the solid temperature and its multiplier are advanced (Section 3.2.2).
    enum class SolidTemperatureScheme
    {
      coupled,        // (63)-(65): lambda_T^{n+1} implicit, Uzawa CG on lambda_T
      coupled_primal, // (63)-(65) with T_s and lambda_T eliminated: CG on T_f
      simple          // (66)-(67): lambda_T explicit
    };
    /// Where the solid's excess conduction (k_r - 1)/Pe of (64) is evaluated.
    enum class SolidConduction
    {
      solid_mesh,    // on T_s, with the solid mesh's stiffness A_s (the paper)
      fluid_gradient // with T_f's own gradient over the particle, in the fluid equation (solid_conduction.h)
    };
    /// The preconditioner of the coupled scheme's Uzawa CG on lambda_T.
    enum class SolidMultiplierPreconditioner
    {
      particle, // the Schur complement of the particles alone, factorised once
      jacobi    // the diagonal, with the fluid's S_f ~ M_L/dt
    };
    enum class MultiplierQuadrature
    {
      trapezoidal, // vertices of the Lagrangian mesh: the collocation-point-like scheme
      gauss
    };

    enum class SolidElement
    {
      polygon_q1,
      curved_q1,
      curved_q2
    };

    std::vector<ParticleDescription> particles;
    Motion                motion               = Motion::fixed;
    ThermalCondition      thermal              = ThermalCondition::none;
    MultiplierQuadrature  quadrature           = MultiplierQuadrature::trapezoidal;
    double                surface_element_size = 1.25; // in fluid cell sizes
    double                disk_element_size    = 2.;  // in fluid cell sizes
    RigidityMultiplier    rigidity_multiplier  = RigidityMultiplier::disk_mesh;
    double                collocation_element_radius  = 1.1; // in fluid cell sizes
    double                collocation_ring_spacing    = 2.;  // in fluid cell sizes
    unsigned int          collocation_boundary_points = 4;  // N of Fig. 2
    CollocationOuterRing  collocation_outer_ring      = CollocationOuterRing::inside;
    double                density_ratio           = 1.; // rho_r (35)
    double                thermal_expansion_ratio = 0.; // beta_r (36)
    double                channel_shift_height    = 0.; // Section 4.2; 0: off
    Tensor<1, 3>          impulse;                       // P on every free particle at t = 0: the force P/dt in step 1 (2D: z = 0)
    SolidTemperatureScheme solid_scheme            = SolidTemperatureScheme::coupled;
    double                conductivity_ratio      = 1.; // k_r = k_s / k_f
    double                heat_capacity_ratio     = 1.; // c_pr = c_ps / c_pf
    double                solid_heat_source       = 0.; // Q_s of (41), dimensionless
    double                solid_element_size      = 2.; // of the solid-temperature disk mesh, in h
    /// The element of T_s and lambda_T on the solid mesh: Q1 on straight
    /// cells (the inscribed polygon), Q1 on cells curved to the circle
    /// (MappingQ(2)), or Q2 on the same curved cells (isoparametric: the
    /// space holds the linear functions again).
    SolidElement          solid_element           = SolidElement::polygon_q1;
    MultiplierQuadrature  solid_quadrature        = MultiplierQuadrature::trapezoidal; // for lambda_T
    SolidMultiplierPreconditioner solid_preconditioner = SolidMultiplierPreconditioner::particle;
    SolidConduction       solid_conduction        = SolidConduction::solid_mesh;
    /// rho_r c_pr - 1 and k_r - 1: the solid's excess over the fictitious fluid in (64).
    double excess_heat_capacity() const { return density_ratio * heat_capacity_ratio - 1.; }
    double excess_conductivity() const { return conductivity_ratio - 1.; }
    /// Either form of the coupled scheme (63)-(65).
    bool coupled_solid_scheme() const
    {
      return solid_scheme == SolidTemperatureScheme::coupled || solid_scheme == SolidTemperatureScheme::coupled_primal;
    }
    double                uzawa_tolerance      = 1e-8;
    unsigned int          uzawa_max_iterations = 200;
    CollisionParameters        collisions;
    RandomSuspensionParameters random;
    BrownianParameters         brownian;
    /// k_B T of the Brownian motion: the given thermal energy, or rho_r S_p
    /// of the first particle (87).
    double thermal_energy() const;

    static void declare_parameters(ParameterHandler &prm);
    /// Reads the entries and the particle file (if any); relative particle
    /// file names are relative to the directory of @p prm_file.
    /// @p dim: the particle entries' format (2D: x, y, radius, ux, uy,
    /// omega, T; 3D: x, y, z, radius, ux, uy, uz, omega_x, omega_y, omega_z, T).
    void parse_parameters(ParameterHandler &prm, const std::string &prm_file, unsigned int dim);
    /// Particles inside the box and not overlapping; InputError otherwise.
    void check(const GeometryParameters &geometry, const std::string &prm_file, unsigned int dim) const;
  };
  /// All parameters of one case.
  struct Parameters
  {
    enum class Discretisation
    {
      finite_element,
      finite_difference
    };
    Discretisation discretisation = Discretisation::finite_element;
    /// 2 (the paper's) or 3.
    unsigned int dimension = 2;

    GeometryParameters         geometry;
    PhysicsParameters          physics;
    BoundaryParameters         boundary;
    InitialConditionParameters initial;
    SourceParameters           sources;
    ExactSolutionParameters    exact;
    TimeParameters             time;
    FiniteElementParameters    fe;
    LinearSolverParameters     solvers;
    OutputParameters           output;
    ParticleParameters         particles;

    /// Every entry as "subsection/entry = value" (read_parameters() fills
    /// it), and the particles it describes as one entry: what a checkpoint
    /// records to refuse a resumed run that would change the state.
    std::vector<std::string> entries;

    static void declare_parameters(ParameterHandler &prm);
    /// @p file: the parameter file, against which particle files are found.
    void parse_parameters(ParameterHandler &prm, const std::string &file = "");

    /// Consistency checks across entries; throws InputError naming the
    /// entry (and its line in @p file, where the file sets it).
    void check(const std::string &file) const;
  };

  /// Reads @p file into @p prm, applies the overrides "subsection/entry=value"
  /// in order, and returns the parsed and checked Parameters. Every problem
  /// is reported as an InputError with a one-line message.
  Parameters read_parameters(ParameterHandler               &prm,
                             const std::string              &file,
                             const std::vector<std::string> &overrides);

  /// Every entry of @p prm as "subsection/entry = value", in the order printed.
  std::vector<std::string> flatten(const ParameterHandler &prm);
} // namespace dlmfd
