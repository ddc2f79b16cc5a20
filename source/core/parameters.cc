#include <dlmfd/core/input_error.h>
#include <dlmfd/core/expression.h>
#include <dlmfd/core/parameters.h>

#include <boost/crc.hpp>
#include <dlmfd/particles/random_configuration.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace dlmfd
{
  namespace
  {
    const double max_double = std::numeric_limits<double>::max();

    /// Two or three components (a 2D case gives x, y; the third is then 0);
    /// Parameters::check matches them with the dimension.
    Tensor<1, 3> parse_vector(const std::string &text, const std::string &entry)
    {
      const auto parts = Utilities::split_string_list(text, ',');
      if (parts.size() != 2 && parts.size() != 3)
        throw InputError("entry <" + entry + "> needs two (2D) or three (3D) comma-separated components, got <" +
                         text + ">");
      Tensor<1, 3> v;
      for (unsigned int d = 0; d < parts.size(); ++d)
        v[d] = Utilities::string_to_double(parts[d]);
      return v;
    }

    const std::string vector_pattern_doc = " (comma-separated numbers: x, y, and z in 3D)";
    Patterns::List    vector_pattern() { return Patterns::List(Patterns::Double(), 2, 3, ","); }
  } // namespace

  const char *side_name(const unsigned int side)
  {
    static const char *names[max_sides] = {"left", "right", "bottom", "top", "front", "back"};
    return names[side];
  }

  // ---------------------------------------------------------------- geometry
  unsigned int GeometryParameters::n_cells_x() const
  {
    return static_cast<unsigned int>(std::lround(length * cells_per_unit_length));
  }
  unsigned int GeometryParameters::n_cells_y() const
  {
    return static_cast<unsigned int>(std::lround(height * cells_per_unit_length));
  }
  unsigned int GeometryParameters::n_cells_z() const
  {
    return static_cast<unsigned int>(std::lround(depth * cells_per_unit_length));
  }
  unsigned int GeometryParameters::n_cells(const unsigned int d) const
  {
    return d == 0 ? n_cells_x() : d == 1 ? n_cells_y() : n_cells_z();
  }

  void GeometryParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("geometry");
    prm.declare_entry("length", "1", Patterns::Double(0., max_double),
                      "Length of the box in x (box is [0, length] x [0, height]).");
    prm.declare_entry("height", "1", Patterns::Double(0., max_double),
                      "Height of the box in y.");
    prm.declare_entry("depth", "1", Patterns::Double(0., max_double),
                      "3D only: depth of the box in z (the box is [0, length] x [0, height] x [0, depth]).");
    prm.declare_entry("cells per unit length", "32", Patterns::Integer(1, 1 << 16),
                      "Uniform mesh: cells per unit length, h = 1/this. Length and height "
                      "times this must be whole numbers.");
    prm.declare_entry("periodic in x", "false", Patterns::Bool(),
                      "Periodic left/right sides (shear cells, plate systems). The "
                      "left/right boundary conditions are then not used.");
    prm.declare_entry("periodic in y", "false", Patterns::Bool(),
                      "Periodic bottom/top sides (with periodic in x: a fully periodic box, for the fluid "
                      "at rest or a particle in a periodic array; finite element only). The bottom/top "
                      "boundary conditions are then not used, and there are no plates for k_e, c, k_d.");
    prm.declare_entry("periodic in z", "false", Patterns::Bool(),
                      "3D only: periodic front/back sides (z = 0 and z = depth). The front/back boundary "
                      "conditions are then not used.");
    prm.leave_subsection();
  }

  void GeometryParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("geometry");
    length                = prm.get_double("length");
    height                = prm.get_double("height");
    depth                 = prm.get_double("depth");
    cells_per_unit_length = prm.get_integer("cells per unit length");
    periodic_in_x         = prm.get_bool("periodic in x");
    periodic_in_y         = prm.get_bool("periodic in y");
    periodic_in_z         = prm.get_bool("periodic in z");
    prm.leave_subsection();
  }

  // ----------------------------------------------------------------- physics
  void PhysicsParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("physics");
    prm.declare_entry("Reynolds number", "1", Patterns::Double(0., max_double),
                      "Re = rho_f U_c L_c / eta, (38).");
    prm.declare_entry("Peclet number", "1", Patterns::Double(0., max_double),
                      "Pe = rho_f c_pf U_c L_c / k_f = Re Pr, (45).");
    prm.declare_entry("Grashof number", "0", Patterns::Double(-max_double, max_double),
                      "Gr = rho_f^2 beta_f L_c^3 g (T_m - T_0) / eta^2, (37). The buoyancy "
                      "force in (31) is -(Gr/Re^2) T g/|g|.");
    prm.declare_entry("Froude number", "0", Patterns::Double(0., max_double),
                      "Fr = g L_c / U_c^2, (39); enters the particle equation (33).");
    prm.declare_entry("gravity direction", "0, -1", vector_pattern(),
                      "Direction of gravity g/|g|" + vector_pattern_doc + "; normalised.");
    prm.leave_subsection();
  }

  void PhysicsParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("physics");
    reynolds          = prm.get_double("Reynolds number");
    peclet            = prm.get_double("Peclet number");
    grashof           = prm.get_double("Grashof number");
    froude            = prm.get_double("Froude number");
    gravity_direction = parse_vector(prm.get("gravity direction"), "physics/gravity direction");
    if (gravity_direction.norm() > 0.) // stored as the unit vector g/|g| (the zero vector fails the check)
      gravity_direction /= gravity_direction.norm();
    prm.leave_subsection();
  }

  // ------------------------------------------------------------- boundaries
  void BoundaryParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("boundary conditions");
    for (unsigned int s = 0; s < max_sides; ++s) // front and back: 3D only
      {
        prm.enter_subsection(side_name(s));
        prm.declare_entry("velocity", "no-slip", Patterns::Selection("no-slip|moving wall"),
                          "Velocity condition: no-slip (u = 0) or moving wall (u = wall velocity).");
        prm.declare_entry("wall velocity", "0, 0", vector_pattern(),
                          "Wall velocity for 'moving wall'" + vector_pattern_doc + ".");
        prm.declare_entry("temperature", "adiabatic", Patterns::Selection("dirichlet|adiabatic"),
                          "Temperature condition: dirichlet (T = wall temperature) or adiabatic.");
        prm.declare_entry("wall temperature", "0", Patterns::Anything(),
                          "Dimensionless wall temperature for 'dirichlet': a number, or an expression in "
                          "x, y (, z) that does not depend on t (e.g. the far field of an exact solution).");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void BoundaryParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("boundary conditions");
    for (unsigned int s = 0; s < max_sides; ++s)
      {
        prm.enter_subsection(side_name(s));
        SideCondition &c = sides[s];
        c.velocity = prm.get("velocity") == "no-slip" ? SideCondition::Velocity::no_slip :
                                                        SideCondition::Velocity::moving_wall;
        c.wall_velocity =
          parse_vector(prm.get("wall velocity"),
                       std::string("boundary conditions/") + side_name(s) + "/wall velocity");
        if (c.velocity == SideCondition::Velocity::no_slip)
          c.wall_velocity = Tensor<1, 3>();
        c.temperature      = prm.get("temperature") == "dirichlet" ?
                               SideCondition::Temperature::dirichlet :
                               SideCondition::Temperature::adiabatic;
        c.wall_temperature_expression = prm.get("wall temperature");
        const auto value              = constant_value(c.wall_temperature_expression, 1);
        c.wall_temperature            = value ? (*value)(0) : std::numeric_limits<double>::quiet_NaN();
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  // ------------------------------------------------------ field expressions
  namespace
  {
    void declare_fields(ParameterHandler &prm, const std::string &what)
    {
      prm.declare_entry("velocity", "0; 0", Patterns::Anything(),
                        what + " velocity: two expressions in x, y, t separated by ';' (3D: three in x, y, z, "
                        "t; \"0; 0\" is the zero vector in either).");
      prm.declare_entry("pressure", "0", Patterns::Anything(),
                        what + " pressure: expression in x, y, t (3D: x, y, z, t).");
      prm.declare_entry("temperature", "0", Patterns::Anything(),
                        what + " temperature: expression in x, y, t (3D: x, y, z, t).");
    }
    void parse_fields(ParameterHandler &prm, FieldExpressions &f)
    {
      f.velocity    = prm.get("velocity");
      f.pressure    = prm.get("pressure");
      f.temperature = prm.get("temperature");
    }
  } // namespace

  void InitialConditionParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("initial conditions");
    declare_fields(prm, "Initial");
    prm.leave_subsection();
  }
  void InitialConditionParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("initial conditions");
    parse_fields(prm, fields);
    prm.leave_subsection();
  }

  void SourceParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("sources");
    prm.declare_entry("momentum source", "0; 0", Patterns::Anything(),
                      "Body force added to the right of (31): two expressions in x, y, t "
                      "separated by ';' (for verification with manufactured solutions).");
    prm.declare_entry("heat source", "0", Patterns::Anything(),
                      "Fluid heat source Q_f of (40): expression in x, y, t.");
    prm.leave_subsection();
  }
  void SourceParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("sources");
    momentum_source = prm.get("momentum source");
    heat_source     = prm.get("heat source");
    prm.leave_subsection();
  }

  void ExactSolutionParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("exact solution");
    prm.declare_entry("enabled", "false", Patterns::Bool(),
                      "Measure L2 errors against the expressions below at every output step.");
    declare_fields(prm, "Exact");
    prm.leave_subsection();
  }
  void ExactSolutionParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("exact solution");
    enabled = prm.get_bool("enabled");
    parse_fields(prm, fields);
    prm.leave_subsection();
  }

  // -------------------------------------------------------------------- time
  void TimeParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("time");
    prm.declare_entry("time step", "1e-3", Patterns::Double(0., max_double), "Delta t.");
    prm.declare_entry("end time", "1", Patterns::Double(0., max_double),
                      "The run stops at this time at the latest.");
    prm.declare_entry("steady state tolerance", "0", Patterns::Double(0., max_double),
                      "Stop when max(|u^{n+1}-u^n|_2/|u^{n+1}|_2, |T^{n+1}-T^n|_2/|T^{n+1}|_2)/dt "
                      "falls below this; 0 switches the test off.");
    prm.declare_entry("output interval", "10", Patterns::Integer(1),
                      "Write statistics (and VTU) every this many steps.");
    prm.declare_entry("checkpoint interval", "0", Patterns::Integer(0),
                      "Write a checkpoint (output directory/checkpoint-<step>) every this many steps; 0: "
                      "only at the end of the run and when stopped by SIGTERM, SIGINT or SIGUSR1. The "
                      "newest two are kept; dlmfd --resume continues from the newest.");
    prm.declare_entry("checkpoint wall interval", "0", Patterns::Double(0., max_double),
                      "Also write a checkpoint whenever this many minutes of wall time have passed "
                      "since the last one; 0: off.");
    prm.leave_subsection();
  }
  void TimeParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("time");
    time_step              = prm.get_double("time step");
    end_time               = prm.get_double("end time");
    steady_state_tolerance = prm.get_double("steady state tolerance");
    output_interval        = prm.get_integer("output interval");
    checkpoint_interval    = prm.get_integer("checkpoint interval");
    checkpoint_wall_interval = prm.get_double("checkpoint wall interval");
    prm.leave_subsection();
  }

  // ---------------------------------------------------------- finite element
  void FiniteElementParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("finite element");
    prm.declare_entry("quadrature", "gauss", Patterns::Selection("gauss|trapezoidal"),
                      "Cell quadrature: 2x2 gauss, or trapezoidal (vertex rule; with a lumped "
                      "mass matrix the operators equal the finite-difference stencils).");
    prm.declare_entry("mass matrix", "consistent", Patterns::Selection("lumped|consistent"),
                      "Mass matrix of the viscous and temperature steps. The projection "
                      "always uses the lumped one, B M_L^-1 B^T.");
    prm.declare_entry("temperature convection", "advective", Patterns::Selection("advective|conservative"),
                      "advective: int (u.grad T) Y, the paper's form; conservative: -int T u.grad Y, "
                      "which conserves the heat content exactly also where the particle step leaves "
                      "div u != 0.");
    prm.declare_entry("temperature theta", "0.5", Patterns::Double(0.5, 1.),
                      "Implicitness of the temperature diffusion (fluid and solid): 0.5, the paper's "
                      "Crank-Nicolson (60), (63)-(64); 1, backward Euler, which damps the stiff modes "
                      "Crank-Nicolson keeps at large time steps (for steady states such as the "
                      "conductivity cases).");
    prm.leave_subsection();
  }
  void FiniteElementParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("finite element");
    quadrature  = prm.get("quadrature") == "gauss" ? Quadrature::gauss : Quadrature::trapezoidal;
    mass_matrix = prm.get("mass matrix") == "lumped" ? MassMatrix::lumped : MassMatrix::consistent;
    temperature_convection =
      prm.get("temperature convection") == "advective" ? Convection::advective : Convection::conservative;
    temperature_theta = prm.get_double("temperature theta");
    prm.leave_subsection();
  }

  // ---------------------------------------------------------------- solvers
  void LinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("linear solvers");
    prm.declare_entry("velocity tolerance", "1e-10", Patterns::Double(1e-300, 1.),
                      "CG stops when the residual is this times the right-hand side norm.");
    prm.declare_entry("pressure tolerance", "1e-10", Patterns::Double(1e-300, 1.),
                      "CG (ML AMG) for B M_L^-1 B^T: relative residual.");
    prm.declare_entry("temperature tolerance", "1e-10", Patterns::Double(1e-300, 1.),
                      "CG for the temperature step: relative residual.");
    prm.declare_entry("max iterations", "1000", Patterns::Integer(1),
                      "A solve that needs more stops the run with an error.");
    prm.leave_subsection();
  }
  void LinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("linear solvers");
    velocity_tolerance    = prm.get_double("velocity tolerance");
    pressure_tolerance    = prm.get_double("pressure tolerance");
    temperature_tolerance = prm.get_double("temperature tolerance");
    max_iterations        = prm.get_integer("max iterations");
    prm.leave_subsection();
  }

  // ------------------------------------------------------------------ output
  void OutputParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("output");
    prm.declare_entry("output directory", "output", Patterns::Anything(),
                      "Directory for VTU/PVD and CSV files (created if missing).");
    prm.declare_entry("write vtu", "true", Patterns::Bool(),
                      "Write VTU/PVTU files and a PVD series at every output step.");
    prm.declare_entry("vtu interval", "1", Patterns::Integer(1),
                      "With write vtu: the VTU files at every this many output steps (and at the "
                      "last step), the CSV tables at every output step: long runs keep their "
                      "statistics dense and their field files few.");
    prm.declare_entry("verbose", "true", Patterns::Bool(),
                      "Print one progress line per output step on rank 0.");
    prm.leave_subsection();
  }
  void OutputParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("output");
    directory = prm.get("output directory");
    write_vtu = prm.get_bool("write vtu");
    vtu_interval = prm.get_integer("vtu interval");
    verbose   = prm.get_bool("verbose");
    prm.leave_subsection();
  }

  // --------------------------------------------------------------- particles
  namespace
  {
    /// 2D: "x, y, radius, ux, uy, omega, T" (the last four optional, default 0);
    /// 3D: "x, y, z, radius, ux, uy, uz, omega_x, omega_y, omega_z, T" (the last seven optional).
    ParticleDescription parse_particle(const std::string &text, const std::string &where, const unsigned int dim)
    {
      std::vector<double> v;
      try
        {
          for (const auto &f : Utilities::split_string_list(text, ','))
            v.push_back(Utilities::string_to_double(f));
        }
      catch (...)
        {
          throw InputError(where + ": particle <" + text + ">: fields must be numbers");
        }
      const unsigned int n_rotations = dim == 2 ? 1 : 3, n_fields = 2 * dim + n_rotations + 2;
      if (v.size() < dim + 1 || v.size() > n_fields)
        throw InputError(where + ": particle <" + text + ">: expected " +
                         (dim == 2 ? std::string("x, y, radius[, ux, uy, omega, T] (3 to 7 numbers)") :
                                     std::string("x, y, z, radius[, ux, uy, uz, omega_x, omega_y, omega_z, T] "
                                                 "(4 to 11 numbers)")) +
                         ", got " + std::to_string(v.size()));
      v.resize(n_fields, 0.);
      ParticleDescription d;
      for (unsigned int k = 0; k < dim; ++k)
        {
          d.center[k]   = v[k];
          d.velocity[k] = v[dim + 1 + k];
        }
      d.radius = v[dim];
      for (unsigned int k = 0; k < n_rotations; ++k)
        d.angular_velocity[3 - n_rotations + k] = v[2 * dim + 1 + k];
      d.surface_temperature = v[n_fields - 1];
      return d;
    }
  } // namespace

  void ParticleParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("particles");
    prm.declare_entry("particles", "", Patterns::Anything(),
                      "Particles given inline: 'x, y, radius, ux, uy, omega, T' separated by ';' "
                      "(ux .. T optional, default 0; T is the surface temperature T_b).");
    prm.declare_entry("particle file", "", Patterns::Anything(),
                      "File with one particle per line: x y radius ux uy omega T ('#' comments); "
                      "relative to the parameter file. Added to the inline particles.");
    prm.declare_entry("motion", "fixed", Patterns::Selection("fixed|prescribed|free"),
                      "fixed: U = omega = 0; prescribed: U and omega as given (constant); free: U and "
                      "omega from the particle equations (52), starting from the given values.");
    prm.declare_entry("density ratio", "1", Patterns::Double(0.),
                      "rho_r = rho_s / rho_f of (35) (free particles).");
    prm.declare_entry("thermal expansion ratio", "0", Patterns::Double(),
                      "beta_r = beta_s / beta_f of (36): the particle's buoyancy from its temperature, "
                      "(rho_r beta_r - 1) Gr/Re^2 in (52). 0 (the paper's cases): the particle's density "
                      "does not change with temperature.");
    prm.declare_entry("rigidity multiplier", "disk mesh", Patterns::Selection("disk mesh|collocation elements"),
                      "disk mesh: Q1 multiplier on a quadrilateral disk mesh, coupled through its "
                      "quadrature points; collocation elements: the paper's Fig. 2, a constant "
                      "multiplier on small circular elements on concentric rings.");
    prm.declare_entry("collocation element radius", "1.1", Patterns::Double(0.1, 100.),
                      "Radius of the collocation elements in fluid cell sizes h (the paper: slightly "
                      "larger than h, for the Uzawa convergence).");
    prm.declare_entry("collocation ring spacing", "2", Patterns::Double(0.1, 100.),
                      "Distance of the rings of collocation-element centres, in fluid cell sizes h "
                      "(the outer ring lies one element radius inside the surface). 2: elements of "
                      "radius 1.1 h just overlap; much closer rings make the Uzawa iteration slow.");
    prm.declare_entry("collocation boundary points", "4", Patterns::Integer(3, 64),
                      "N points on each collocation element's boundary (centre weight N/2; the paper: "
                      "4 is enough at h = a/8).");
    prm.declare_entry("collocation outer ring", "inside", Patterns::Selection("inside|on surface"),
                      "Where the centres of the outermost collocation elements lie: inside (one element "
                      "radius inside the surface, so that the elements reach it) or on surface (where the "
                      "collocation-point method puts its boundary points; the elements then reach one "
                      "radius beyond it). The paper's text fits both.");
    prm.declare_entry("channel shift height", "0", Patterns::Double(0.),
                      "The infinite channel of Section 4.2: when a particle centre falls below this "
                      "height above the bottom, all fields and particles are shifted up one cell. 0: off.");
    prm.declare_entry("impulse", "0, 0", vector_pattern(),
                      "An impulse P on every free particle at t = 0: the force P/dt in the particle "
                      "equations (52) of the first time step" + vector_pattern_doc +
                      ". With the fluid at rest and no Brownian motion the run is the discretisation's "
                      "impulse response (bench/brownian_particle).");
    prm.declare_entry("temperature condition", "none",
                      Patterns::Selection("none|fixed surface temperature|solid temperature"),
                      "none; fixed surface temperature: T_b enforced by a boundary multiplier, "
                      "(47)-(48); solid temperature: the particle's own temperature T_s on its disk "
                      "mesh, coupled to the fluid by a distributed multiplier, (40)-(42).");
    prm.declare_entry("solid temperature scheme", "coupled", Patterns::Selection("coupled|coupled primal|simple"),
                      "coupled: (63)-(65), the multiplier implicit, by Uzawa CG on lambda_T (needs "
                      "rho_r c_pr > 1 and k_r >= 1); coupled primal: the same discrete system with "
                      "T_s = D^-1 C^T T_f and lambda_T eliminated, MINRES on the fluid temperature, for "
                      "every rho_r c_pr and k_r (finite element only); simple: "
                      "(66)-(67), the multiplier explicit (stable only for small rho_r c_pr - 1: checked "
                      "at the start).");
    prm.declare_entry("conductivity ratio", "1", Patterns::Double(0.), "k_r = k_s / k_f.");
    prm.declare_entry("heat capacity ratio", "1", Patterns::Double(0.), "c_pr = c_ps / c_pf.");
    prm.declare_entry("solid heat source", "0", Patterns::Double(),
                      "Q_s of (41): heat generated per unit volume in the particles (dimensionless).");
    prm.declare_entry("solid element size", "2", Patterns::Double(0.1, 100.),
                      "Mean cell size of the disk mesh carrying T_s and lambda_T, in fluid cell "
                      "sizes h (the rule of 'disk element size'). Larger than h keeps the Uzawa "
                      "iteration well conditioned.");
    prm.declare_entry("solid element", "polygon Q1", Patterns::Selection("polygon Q1|curved Q1|curved Q2"),
                      "Element of T_s and lambda_T on the solid mesh: polygon Q1 (straight cells: "
                      "the inscribed polygon, 2.5 % less area than the disk at 48 cells), curved Q1 "
                      "(the surface cells on the circle, MappingQ(2); the mapped Q1 space no longer "
                      "holds the linear functions, so k_e and k_d of (81)/(83) part) or curved Q2 "
                      "(the same cells, isoparametric Q2: the whole disk and the linear functions; "
                      "the Gauss rule is then QGauss(3), the trapezoidal rule the nodal Gauss-Lobatto "
                      "rule of the Q2 nodes).");
    prm.declare_entry("solid multiplier quadrature", "trapezoidal", Patterns::Selection("trapezoidal|gauss"),
                      "Rule on the solid mesh for the lambda_T terms of (63)-(67): trapezoidal (the "
                      "paper's collocation-point-like scheme: T_s = T_f at the mesh nodes) or gauss "
                      "(T_s = T_f in the L2 sense; stabler for the simple scheme, whose explicit "
                      "multiplier the trapezoidal rule concentrates on single fluid nodes).");
    prm.declare_entry("solid conduction", "solid mesh", Patterns::Selection("solid mesh|fluid gradient"),
                      "Where the solid's excess conduction (k_r - 1)/Pe of (64) is evaluated: solid mesh "
                      "(on T_s with the solid mesh's stiffness, the paper) or fluid gradient (with the "
                      "fluid temperature's own gradient, integrated on the fluid cells over the "
                      "particles' disks and added to the fluid equation; the multiplier then carries "
                      "the excess heat capacity only, and the steady operator stays positive definite "
                      "for every k_r > 0: the form for k_r < 1, less accurate than the solid mesh for "
                      "k_r > 1, doc/method.md). fluid gradient needs solid temperature scheme = coupled primal.");
    prm.declare_entry("solid multiplier preconditioner", "particle", Patterns::Selection("particle|jacobi"),
                      "Preconditioner of the coupled scheme's Uzawa CG on lambda_T: particle (the "
                      "Schur complement of the particles alone, the fictitious fluid inside them "
                      "on the solid mesh and no fluid outside, factorised once; iterations nearly "
                      "independent of h) or jacobi (the diagonal, with the fluid operator as M_L/dt; "
                      "iterations grow like 1/h).");
    prm.declare_entry("multiplier quadrature", "trapezoidal", Patterns::Selection("trapezoidal|gauss"),
                      "Rule on the Lagrangian meshes for the coupling integrals: trapezoidal (the "
                      "mesh vertices: the paper's collocation-point-like scheme) or gauss.");
    prm.declare_entry("surface element size", "1.25", Patterns::Double(0.1, 100.),
                      "Length of the particle-surface elements in fluid cell sizes h (the paper: 40 "
                      "elements at h = a/8, i.e. 1.26 h).");
    prm.declare_entry("disk element size", "2", Patterns::Double(0.1, 100.),
                      "Mean cell size of the disk mesh carrying the rigidity multiplier, in fluid "
                      "cell sizes h: a 12-cell balanced ball is refined until sqrt(area/cells) is this "
                      "small (at h = a/6.4: 48 cells, h = a/12.8: 192; the paper's M1/M3 have 88/333). "
                      "Larger than h keeps the Uzawa iteration well conditioned.");
    prm.declare_entry("uzawa tolerance", "1e-8", Patterns::Double(1e-300, 1.),
                      "Uzawa CG stops when the constraint residual falls to this fraction of its "
                      "initial value (or of the constraint's scale).");
    prm.declare_entry("uzawa max iterations", "200", Patterns::Integer(1),
                      "An Uzawa iteration that needs more stops the run with an error.");
    prm.enter_subsection("collisions");
    prm.declare_entry("collision model", "soft contact",
                      Patterns::Selection("soft contact|lubrication|repulsive force|none"),
                      "Short-range forces between free particles and with the walls: soft contact (the most "
                      "accurate near contact, doc/verification.md 11) = a "
                      "spring-dashpot contact with Coulomb friction (restitution coefficient, contact "
                      "duration, friction coefficient) sub-stepped inside the fluid step, plus the "
                      "lubrication the mesh misses (the thin-gap resistance minus the resolved one measured "
                      "for this h/a, time step and closing speed; disks of 3 to 32 cells in radius, spheres "
                      "of 3 to 12 with the sphere forms and their own columns of the table), "
                      "frozen below the roughness gap and off in contact; "
                      "lubrication = the paper's (Section 3.3) unresolved lubrication force (73) of 2D cylinders, cut off at "
                      "r_0, plus the short-range repulsive force F^sP; repulsive force = the artificial "
                      "force of Glowinski et al. (2001) (both 2D only); none = an overlap stops the run. Solved "
                      "implicitly after the multiplier step, (72).");
    prm.declare_entry("lubrication cut-off", "1", Patterns::Double(0.),
                      "r_0 of (73), in fluid cells h: the gap below which the lubrication force the "
                      "mesh cannot resolve is added (the paper: one cell).");
    prm.declare_entry("repulsive range", "1e-3", Patterns::Double(1e-12),
                      "Range of F^sP = F_0 tau exp(-tau e)/(1 - exp(-tau e)), tau = 1/range, e = gap/a "
                      "(the paper: 1e-3).");
    prm.declare_entry("repulsive force scale", "1e-3", Patterns::Double(0.),
                      "F_0 of F^sP in units of the viscous force mu U_c (F_0 = value / Re).");
    prm.declare_entry("artificial force range", "1", Patterns::Double(0.),
                      "rho of Glowinski's repulsive force, in fluid cells h: it acts below a gap rho.");
    prm.declare_entry("artificial force stiffness", "1e-6", Patterns::Double(1e-300),
                      "epsilon_p of Glowinski's repulsive force F = (rho - gap)^2 / epsilon_p between "
                      "particles; epsilon_p / 2 with a wall.");
    prm.declare_entry("overlap gap", "1e-8", Patterns::Double(1e-300, 1.),
                      "The gap (in particle radii) the forces use for overlapping surfaces; the "
                      "positions stay as they are (the paper, after the ASD code).");
    prm.declare_entry("overlap limit", "0.05", Patterns::Double(0., 1.),
                      "An overlap of two particles (or a particle and a wall) beyond this (in radii) "
                      "stops the run.");
    prm.declare_entry("restitution coefficient", "0.97", Patterns::Double(0., 1.),
                      "soft contact: e_dry, the ratio of the separation and approach speeds of a collision "
                      "without fluid (glass: 0.97). With the contact duration it sets the normal spring "
                      "and dashpot: k_n = m_e (pi^2 + ln^2 e)/T_c^2, eta_n = -2 m_e ln(e)/T_c.");
    prm.declare_entry("contact duration", "10", Patterns::Double(1.),
                      "soft contact: T_c, the duration of a dry collision, in fluid time steps. Shorter is "
                      "stiffer (smaller overlaps: about T_c |V|/pi for the impact speed V).");
    prm.declare_entry("friction coefficient", "0.15", Patterns::Double(0.),
                      "soft contact: mu_c of Coulomb's law |F_t| <= mu_c |F_n| (glass on glass: 0.1 to "
                      "0.2); 0: frictionless.");
    prm.declare_entry("sub-steps per contact", "40", Patterns::Integer(8),
                      "soft contact: the particle equations are integrated with this many sub-steps per "
                      "contact duration (at 40 a dry collision keeps e_dry to 0.5 %, doc/verification.md 11).");
    prm.declare_entry("lubrication activation gap", "2", Patterns::Double(0.),
                      "soft contact: the gap (in radii of the smaller particle) below which the lubrication "
                      "the mesh misses is added; it is 0 there (continuous). Set it where the mesh resolves the "
                      "gap, where the resolved squeeze force is within a few per cent of the exact one "
                      "(doc/verification.md 11). 0: no lubrication correction.");
    prm.declare_entry("lubrication shear activation gap", "1", Patterns::Double(0.),
                      "soft contact: the gap (in radii of the smaller particle) below which the shear part of "
                      "the lubrication correction acts (at most the activation gap above). The thin-gap shear "
                      "form describes the change of the sliding resistance from about a radius down; above it, "
                      "it would add resistance the mesh resolves (doc/verification.md 11).");
    prm.declare_entry("roughness gap", "5e-3", Patterns::Double(1e-8, 1.),
                      "soft contact: epsilon_r, in radii: below this gap the lubrication correction keeps "
                      "its value at epsilon_r (the surface roughness); in contact (overlap) it is 0 and the "
                      "contact law acts alone.");
    prm.declare_entry("lubrication calibration table", "", Patterns::Anything(),
                      "soft contact: a CSV file geometry,a_over_h,pi,gap_over_h,resistance of the resolved "
                      "near-contact resistance (bench/lubrication_calibration --combine writes one) to use "
                      "instead of the compiled-in data/resolved_lubrication.csv; empty: the compiled-in one.");
    prm.declare_entry("contact overlap limit", "0.1", Patterns::Double(0., 1.),
                      "soft contact: an overlap beyond this (in radii) stops the run (shorten the contact "
                      "duration for stiffer contacts).");
    prm.leave_subsection();
    prm.enter_subsection("random suspension");
    prm.declare_entry("number of particles", "0", Patterns::Integer(0),
                      "Particles placed at random (uniformly, not overlapping) at the start, added to "
                      "the given ones; 0: none, or as many as the area fraction asks.");
    prm.declare_entry("area fraction", "0", Patterns::Double(0., 0.7),
                      "Area fraction (3D: volume fraction) of the random particles (when the number is 0).");
    prm.declare_entry("radius", "0.5", Patterns::Double(0.), "Radius of the random particles.");
    prm.declare_entry("minimum gap", "0", Patterns::Double(0.),
                      "Smallest gap between two random particles' surfaces, in radii.");
    prm.declare_entry("wall gap", "0", Patterns::Double(0.),
                      "Smallest gap between a random particle and a wall, in radii.");
    prm.declare_entry("seed", "1", Patterns::Integer(0), "Seed of the random placement.");
    prm.leave_subsection();
    prm.enter_subsection("brownian motion");
    prm.declare_entry("brownian model", "none", Patterns::Selection("none|particle force|fluctuating hydrodynamics"),
                      "none; particle force = the paper's random force (88) on every free particle, "
                      "F^B = sqrt(2 rho_r S_p K / (Re dt)) Psi, Psi a standard Gaussian per component, "
                      "particle and step (velocity scale U_c from M U_c^2 = k_B T, (87)); fluctuating "
                      "hydrodynamics = a random stress in the fluid momentum equation everywhere "
                      "(particles included), its covariance 2 k_B T / dt times the assembled viscous "
                      "stiffness (discrete fluctuation-dissipation; finite element only).");
    prm.declare_entry("thermal energy", "0", Patterns::Double(0.),
                      "k_B T in units of rho_f U_c^2 L_c^2 (per unit depth), of both models (particle force: "
                      "F^B = sqrt(2 k_B T K / (Re dt)) Psi); 0: the particles' rho_r S_p, which is k_B T in "
                      "the paper's scales (87).");
    prm.declare_entry("friction constant", "6", Patterns::Double(0.),
                      "K of the friction coefficient xi = K eta of (86) (the paper: 6).");
    prm.declare_entry("seed", "1", Patterns::Integer(0),
                      "Seed of the random force: the numbers are a function of (seed, step, particle), the "
                      "same on any number of ranks and after a restart.");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void ParticleParameters::parse_parameters(ParameterHandler &prm, const std::string &prm_file, const unsigned int dim)
  {
    prm.enter_subsection("particles");
    particles.clear();
    const std::string where_inline = "entry <particles/particles>";
    for (const auto &item : Utilities::split_string_list(prm.get("particles"), ';'))
      if (!Utilities::trim(item).empty())
        particles.push_back(parse_particle(item, where_inline, dim));
    const std::string file = Utilities::trim(prm.get("particle file"));
    if (!file.empty())
      {
        std::string path = file;
        if (path[0] != '/' && prm_file.find('/') != std::string::npos)
          path = prm_file.substr(0, prm_file.rfind('/') + 1) + path;
        std::ifstream in(path);
        if (!in)
          throw InputError("entry <particles/particle file>: cannot open <" + path + ">");
        std::string  line;
        unsigned int number = 0;
        while (std::getline(in, line))
          {
            ++number;
            line = Utilities::trim(line.substr(0, line.find('#')));
            if (line.empty())
              continue;
            std::istringstream words(line);
            std::string        w, joined;
            while (words >> w)
              joined += (joined.empty() ? "" : ",") + w;
            particles.push_back(parse_particle(joined, path + ":" + std::to_string(number), dim));
          }
      }
    motion = prm.get("motion") == "fixed" ? Motion::fixed :
             prm.get("motion") == "prescribed" ? Motion::prescribed : Motion::free;
    density_ratio               = prm.get_double("density ratio");
    thermal_expansion_ratio     = prm.get_double("thermal expansion ratio");
    rigidity_multiplier         = prm.get("rigidity multiplier") == "disk mesh" ? RigidityMultiplier::disk_mesh :
                                                                                 RigidityMultiplier::collocation_elements;
    collocation_element_radius  = prm.get_double("collocation element radius");
    collocation_boundary_points = prm.get_integer("collocation boundary points");
    collocation_ring_spacing    = prm.get_double("collocation ring spacing");
    collocation_outer_ring      = prm.get("collocation outer ring") == "inside" ? CollocationOuterRing::inside :
                                                                                 CollocationOuterRing::on_surface;
    channel_shift_height        = prm.get_double("channel shift height");
    impulse                     = parse_vector(prm.get("impulse"), "particles/impulse");
    thermal = prm.get("temperature condition") == "none"                      ? ThermalCondition::none :
              prm.get("temperature condition") == "fixed surface temperature" ?
                                                                                ThermalCondition::fixed_surface_temperature :
                                                                                ThermalCondition::solid_temperature;
    {
      const std::string scheme = prm.get("solid temperature scheme");
      solid_scheme = scheme == "coupled"        ? SolidTemperatureScheme::coupled :
                     scheme == "coupled primal" ? SolidTemperatureScheme::coupled_primal :
                                                  SolidTemperatureScheme::simple;
    }
    conductivity_ratio  = prm.get_double("conductivity ratio");
    heat_capacity_ratio = prm.get_double("heat capacity ratio");
    solid_heat_source   = prm.get_double("solid heat source");
    solid_element_size  = prm.get_double("solid element size");
    {
      const std::string element = prm.get("solid element");
      solid_element = element == "polygon Q1" ? SolidElement::polygon_q1 :
                      element == "curved Q1"  ? SolidElement::curved_q1 :
                                                SolidElement::curved_q2;
    }
    solid_quadrature    = prm.get("solid multiplier quadrature") == "trapezoidal" ? MultiplierQuadrature::trapezoidal :
                                                                                    MultiplierQuadrature::gauss;
    solid_conduction = prm.get("solid conduction") == "solid mesh" ? SolidConduction::solid_mesh :
                                                                      SolidConduction::fluid_gradient;
    solid_preconditioner = prm.get("solid multiplier preconditioner") == "particle" ?
                             SolidMultiplierPreconditioner::particle :
                             SolidMultiplierPreconditioner::jacobi;
    quadrature = prm.get("multiplier quadrature") == "trapezoidal" ? MultiplierQuadrature::trapezoidal :
                                                                     MultiplierQuadrature::gauss;
    surface_element_size = prm.get_double("surface element size");
    disk_element_size    = prm.get_double("disk element size");
    uzawa_tolerance      = prm.get_double("uzawa tolerance");
    uzawa_max_iterations = prm.get_integer("uzawa max iterations");
    prm.enter_subsection("collisions");
    {
      const std::string m = prm.get("collision model");
      collisions.model    = m == "soft contact"    ? CollisionParameters::Model::soft_contact :
                            m == "lubrication"     ? CollisionParameters::Model::lubrication :
                            m == "repulsive force" ? CollisionParameters::Model::repulsive_force :
                                                     CollisionParameters::Model::none;
    }
    collisions.lubrication_cutoff    = prm.get_double("lubrication cut-off");
    collisions.repulsive_range       = prm.get_double("repulsive range");
    collisions.repulsive_force_scale = prm.get_double("repulsive force scale");
    collisions.glowinski_range       = prm.get_double("artificial force range");
    collisions.glowinski_stiffness   = prm.get_double("artificial force stiffness");
    collisions.overlap_gap           = prm.get_double("overlap gap");
    collisions.overlap_limit         = prm.get_double("overlap limit");
    collisions.restitution_coefficient = prm.get_double("restitution coefficient");
    collisions.contact_duration        = prm.get_double("contact duration");
    collisions.friction_coefficient    = prm.get_double("friction coefficient");
    collisions.substeps_per_contact    = prm.get_integer("sub-steps per contact");
    collisions.lubrication_activation  = prm.get_double("lubrication activation gap");
    collisions.roughness_gap           = prm.get_double("roughness gap");
    collisions.lubrication_table       = prm.get("lubrication calibration table");
    collisions.shear_activation        = prm.get_double("lubrication shear activation gap");
    collisions.contact_overlap_limit   = prm.get_double("contact overlap limit");
    prm.leave_subsection();
    prm.enter_subsection("random suspension");
    random.number        = prm.get_integer("number of particles");
    random.area_fraction = prm.get_double("area fraction");
    random.radius        = prm.get_double("radius");
    random.minimum_gap   = prm.get_double("minimum gap");
    random.wall_gap      = prm.get_double("wall gap");
    random.seed          = prm.get_integer("seed");
    prm.leave_subsection();
    prm.enter_subsection("brownian motion");
    {
      const std::string m = prm.get("brownian model");
      brownian.model      = m == "particle force"            ? BrownianParameters::Model::particle_force :
                            m == "fluctuating hydrodynamics" ? BrownianParameters::Model::fluctuating_hydrodynamics :
                                                               BrownianParameters::Model::none;
    }
    brownian.thermal_energy    = prm.get_double("thermal energy");
    brownian.friction_constant = prm.get_double("friction constant");
    brownian.seed              = prm.get_integer("seed");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  double ParticleParameters::thermal_energy() const
  {
    if (brownian.thermal_energy > 0. || particles.empty())
      return brownian.thermal_energy;
    return density_ratio * M_PI * particles[0].radius * particles[0].radius; // M U_c^2 = k_B T (87)
  }

  void ParticleParameters::check(const GeometryParameters &geometry, const std::string &prm_file,
                                 const unsigned int dim) const
  {
    const std::string where = prm_file + ": particles: ";
    auto point = [dim](const Point<3> &x) {
      std::string s = "(";
      for (unsigned int d = 0; d < dim; ++d)
        s += (d > 0 ? ", " : "") + std::to_string(x[d]);
      return s + ")";
    };
    std::string box;
    for (unsigned int d = 0; d < dim; ++d)
      box += (d > 0 ? " x [0, " : "[0, ") + std::to_string(geometry.extent(d)) + "]";
    for (unsigned int i = 0; i < particles.size(); ++i)
      {
        const auto &p    = particles[i];
        const auto  name = "particle " + std::to_string(i) + " at " + point(p.center);
        if (p.radius <= 0)
          throw InputError(where + name + " has radius " + std::to_string(p.radius) + " (must be positive)");
        bool inside = dim == 2 ? geometry.contains_ball(Point<2>(p.center[0], p.center[1]), p.radius) :
                                 geometry.contains_ball(p.center, p.radius);
        for (unsigned int d = 0; d < dim; ++d)
          if (geometry.periodic(d) && (p.center[d] < 0 || p.center[d] >= geometry.extent(d)))
            inside = false;
        if (!inside)
          throw InputError(where + name + " with radius " + std::to_string(p.radius) + " is not inside the box " +
                           box);
        for (unsigned int j = 0; j < i; ++j)
          {
            // (2D: the third components are 0)
            const double distance = geometry.separation(particles[j].center, p.center).norm();
            if (distance < p.radius + particles[j].radius)
              throw InputError(where + name + " overlaps particle " + std::to_string(j) +
                               " (centre distance " + std::to_string(distance) + " < sum of radii " +
                               std::to_string(p.radius + particles[j].radius) + ")");
          }
      }
  }

  // ------------------------------------------------------------ all of them
  void Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("dimension", "2", Patterns::Integer(2, 3),
                      "2 (the paper's) or 3: the box, the fields, the particles (disks or spheres) and their "
                      "output in that many dimensions (3D: the finite element path; spheres with the rigidity "
                      "multiplier on the ball mesh, a fixed surface temperature, collision model = none).");
    prm.declare_entry("discretisation", "finite element", Patterns::Selection("finite element|finite difference"),
                      "The discretisation of the model: finite element (deal.II, Section 3 in "
                      "weak form, MPI), or finite difference (the paper's half-staggered scheme of "
                      "Section 3.1.1 with ADI and a direct pressure solve; serial; the finite element "
                      "subsection's quadrature and mass matrix do not apply).");
    GeometryParameters::declare_parameters(prm);
    PhysicsParameters::declare_parameters(prm);
    BoundaryParameters::declare_parameters(prm);
    InitialConditionParameters::declare_parameters(prm);
    SourceParameters::declare_parameters(prm);
    ExactSolutionParameters::declare_parameters(prm);
    TimeParameters::declare_parameters(prm);
    FiniteElementParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
    ParticleParameters::declare_parameters(prm);
  }

  void Parameters::parse_parameters(ParameterHandler &prm, const std::string &file)
  {
    discretisation = prm.get("discretisation") == "finite difference" ? Discretisation::finite_difference :
                                                                        Discretisation::finite_element;
    dimension      = prm.get_integer("dimension");
    geometry.parse_parameters(prm);
    physics.parse_parameters(prm);
    boundary.parse_parameters(prm);
    initial.parse_parameters(prm);
    sources.parse_parameters(prm);
    exact.parse_parameters(prm);
    time.parse_parameters(prm);
    fe.parse_parameters(prm);
    solvers.parse_parameters(prm);
    output.parse_parameters(prm);
    particles.parse_parameters(prm, file, dimension);
    add_random_particles(geometry, particles.random, particles.particles, dimension);
    // "0; 0", the default of the vector expressions, is the zero vector in 3D too
    if (dimension == 3)
      for (std::string *e : {&initial.fields.velocity, &exact.fields.velocity, &sources.momentum_source})
        if (const auto v = constant_value(*e, 2); v && v->l2_norm() == 0.)
          *e = "0; 0; 0";
  }

  namespace
  {
    /// Whether the scalar expression takes other values at t > 0 than at
    /// t = 0 at a few points (parsed already: no syntax errors here).
    template <int dim>
    bool depends_on_time_at_samples(const std::string &expression)
    {
      auto f = make_function<dim>(expression, 1, "");
      for (const double t : {0.37, 2.9})
        for (const double s : {0.13, 0.71})
          {
            Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = s + 0.1 * d;
            f->set_time(0.);
            const double at_0 = f->value(x);
            f->set_time(t);
            if (f->value(x) != at_0)
              return true;
          }
      return false;
    }
  } // namespace

  void Parameters::check(const std::string &file) const
  {
    auto fail = [&](const std::vector<std::string> &sub, const std::string &entry,
                    const std::string &what) {
      std::string path;
      for (const auto &s : sub)
        path += s + "/";
      const unsigned int line = file.empty() ? 0 : find_entry_line(file, sub, entry);
      std::string where = file.empty() ? std::string() : file + (line > 0 ? ":" + std::to_string(line) : std::string());
      throw InputError((where.empty() ? "" : where + ": ") + "entry <" + path + entry + ">: " + what);
    };

    const unsigned int dim = dimension;
    auto whole = [](const double x) { return std::abs(x - std::round(x)) < 1e-9 * std::max(1., std::abs(x)); };
    const char *extent_entry[3] = {"length", "height", "depth"};
    for (unsigned int d = 0; d < dim; ++d)
      if (!whole(geometry.extent(d) * geometry.cells_per_unit_length))
        fail({"geometry"}, extent_entry[d],
             std::string(extent_entry[d]) + " times cells per unit length must be a whole number (uniform cells)");
    {
      // the velocity unknowns must fit deal.II's global index type (32 bits in Debian's build)
      double n_velocity_dofs = dim;
      std::string cells;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double n = geometry.extent(d) * geometry.cells_per_unit_length;
          n_velocity_dofs *= n + 1.;
          char c[32];
          std::snprintf(c, sizeof(c), "%s%.0f", d > 0 ? " x " : "", n);
          cells += c;
        }
      if (n_velocity_dofs > static_cast<double>(std::numeric_limits<types::global_dof_index>::max()))
        {
          char m[240];
          std::snprintf(m, sizeof(m), "%s cells have %.3g velocity unknowns, beyond deal.II's index range (%.3g)",
                        cells.c_str(), n_velocity_dofs,
                        static_cast<double>(std::numeric_limits<types::global_dof_index>::max()));
          fail({"geometry"}, "cells per unit length", m);
        }
    }
    for (unsigned int d = 0; d < dim; ++d)
      if (geometry.n_cells(d) < 2)
        fail({"geometry"}, "cells per unit length", "the mesh needs at least 2 cells in each direction");
    if (dim == 3)
      {
        if (discretisation == Discretisation::finite_difference)
          fail({}, "discretisation", "the finite-difference path is 2D (dimension = 2); in 3D use finite element");
        // what the spheres do not have yet (particle_coupling.h): each stops with its remedy
        if (!particles.particles.empty())
          {
            if (particles.rigidity_multiplier != ParticleParameters::RigidityMultiplier::disk_mesh)
              fail({"particles"}, "rigidity multiplier",
                   "the collocation elements are 2D; in 3D use rigidity multiplier = disk mesh (the ball mesh)");
            if (particles.thermal == ParticleParameters::ThermalCondition::solid_temperature &&
                particles.solid_conduction == ParticleParameters::SolidConduction::fluid_gradient)
              fail({"particles"}, "solid conduction",
                   "fluid gradient integrates the fluid's gradient over disk-cell intersections, 2D so far; in 3D "
                   "use solid mesh");
            if (particles.collisions.model != CollisionParameters::Model::none &&
                particles.collisions.model != CollisionParameters::Model::soft_contact)
              fail({"particles", "collisions"}, "collision model",
                   "the paper's lubrication and repulsive forces are the cylinder forms of 2D; in 3D use soft "
                   "contact (or none)");
            if (particles.brownian.model == BrownianParameters::Model::fluctuating_hydrodynamics)
              fail({"particles", "brownian motion"}, "brownian model",
                   "fluctuating hydrodynamics with particles is 2D so far; in 3D use particle force or none");
          }
      }
    else
      {
        // a third component of a vector entry, or periodicity in z, belongs to a 3D case
        if (geometry.periodic_in_z)
          fail({"geometry"}, "periodic in z", "needs dimension = 3 (a 2D box has no z direction)");
        if (physics.gravity_direction[2] != 0.)
          fail({"physics"}, "gravity direction", "a third component needs dimension = 3");
        for (unsigned int side = 0; side < max_sides; ++side)
          if (boundary.sides[side].wall_velocity[2] != 0.)
            fail({"boundary conditions", side_name(side)}, "wall velocity", "a third component needs dimension = 3");
        if (particles.impulse[2] != 0.)
          fail({"particles"}, "impulse", "a third component needs dimension = 3");
      }
    // every expression, also one the run would not evaluate (an exact
    // solution that is not enabled): a typo is reported before the set-up
    auto expression = [&](const std::string &sub, const std::string &entry, const std::string &value,
                          const unsigned int n_components) {
      try
        {
          if (dim == 2)
            make_function<2>(value, n_components, sub + "/" + entry);
          else
            make_function<3>(value, n_components, sub + "/" + entry);
        }
      catch (const InputError &e)
        {
          const unsigned int line  = file.empty() ? 0 : find_entry_line(file, {sub}, entry);
          const std::string  where = file.empty() ? std::string() :
                                                    file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
          throw InputError(where + e.what());
        }
    };
    for (const auto &[sub, fields] : {std::make_pair("initial conditions", &initial.fields),
                                      std::make_pair("exact solution", &exact.fields)})
      {
        expression(sub, "velocity", fields->velocity, dim);
        expression(sub, "pressure", fields->pressure, 1);
        expression(sub, "temperature", fields->temperature, 1);
      }
    expression("sources", "momentum source", sources.momentum_source, dim);
    // (every side's, also where the condition is adiabatic: a typo is reported, not kept)
    for (unsigned int side = 0; side < max_sides; ++side)
      if (const auto &c = boundary.sides[side]; !c.constant_wall_temperature())
        {
          const std::string sub = std::string("boundary conditions/") + side_name(side);
          expression(sub, "wall temperature", c.wall_temperature_expression, 1);
          // the Dirichlet values are set once: a wall temperature that changes in time would be lost
          const bool depends_on_time = dim == 2 ? depends_on_time_at_samples<2>(c.wall_temperature_expression) :
                                                  depends_on_time_at_samples<3>(c.wall_temperature_expression);
          if (depends_on_time)
            fail({"boundary conditions", side_name(side)}, "wall temperature",
                 "must not depend on t (the Dirichlet values are set once, at the start)");
        }
    expression("sources", "heat source", sources.heat_source, 1);
    if (discretisation == Discretisation::finite_difference && geometry.periodic_in_y)
      fail({"geometry"}, "periodic in y", "the finite-difference path is periodic in x only");
    if (discretisation == Discretisation::finite_difference && fe.temperature_theta != 0.5)
      fail({"finite element"}, "temperature theta",
           "the finite-difference temperature step is the ADI Crank-Nicolson of (59): theta must be 0.5");
    if (physics.reynolds <= 0.)
      fail({"physics"}, "Reynolds number", "must be positive");
    if (physics.peclet <= 0.)
      fail({"physics"}, "Peclet number", "must be positive");
    if (physics.gravity_direction.norm() == 0.)
      fail({"physics"}, "gravity direction", "must not be the zero vector");
    if (time.time_step <= 0.)
      fail({"time"}, "time step", "must be positive");
    if (time.end_time < time.time_step)
      fail({"time"}, "end time", "must be at least one time step");
    if (particles.motion == ParticleParameters::Motion::free && particles.density_ratio <= 0.)
      fail({"particles"}, "density ratio", "must be positive for free particles");
    if (particles.channel_shift_height > 0. && particles.motion == ParticleParameters::Motion::fixed)
      fail({"particles"}, "channel shift height", "needs moving particles (motion = free or prescribed)");
    if (particles.impulse.norm() > 0. && particles.motion != ParticleParameters::Motion::free)
      fail({"particles"}, "impulse", "needs free particles (motion = free)");
    if (particles.channel_shift_height >= geometry.height)
      fail({"particles"}, "channel shift height", "must be below the top of the box");
    if (particles.thermal == ParticleParameters::ThermalCondition::solid_temperature &&
        particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled &&
        !(particles.excess_heat_capacity() > 0. && particles.excess_conductivity() >= 0.))
      {
        // (64) must be positive definite for the Uzawa CG on the multiplier
        // (the paper, Section 3.2.2: no convergence for (rho_r c_pr - 1)(k_r - 1) < 0)
        char m[320];
        std::snprintf(m, sizeof(m),
                      "the coupled scheme needs rho_r c_pr - 1 > 0 and k_r - 1 >= 0 (here %g and %g): "
                      "its Uzawa iteration does not converge otherwise; use solid temperature scheme = "
                      "coupled primal (or simple)",
                      particles.excess_heat_capacity(), particles.excess_conductivity());
        fail({"particles"}, "solid temperature scheme", m);
      }
    if (particles.thermal == ParticleParameters::ThermalCondition::solid_temperature &&
        particles.solid_scheme == ParticleParameters::SolidTemperatureScheme::coupled_primal &&
        discretisation == Discretisation::finite_difference)
      fail({"particles"}, "solid temperature scheme",
           "coupled primal is implemented for the finite element discretisation only (it applies the "
           "fluid temperature operator, which the ADI step of the finite-difference path does not form)");
    if (particles.thermal == ParticleParameters::ThermalCondition::solid_temperature &&
        particles.solid_conduction == ParticleParameters::SolidConduction::fluid_gradient &&
        particles.solid_scheme != ParticleParameters::SolidTemperatureScheme::coupled_primal)
      fail({"particles"}, "solid conduction",
           "fluid gradient needs solid temperature scheme = coupled primal (it adds the solid's "
           "conduction to the fluid temperature operator, which only that form applies)");
    if (particles.brownian.model == BrownianParameters::Model::particle_force &&
        particles.motion != ParticleParameters::Motion::free)
      fail({"particles", "brownian motion"}, "brownian model", "a random force needs free particles (motion = free)");
    if (particles.brownian.model == BrownianParameters::Model::fluctuating_hydrodynamics)
      {
        if (particles.brownian.thermal_energy == 0. && particles.particles.empty())
          fail({"particles", "brownian motion"}, "thermal energy",
               "fluctuating hydrodynamics without particles needs k_B T (thermal energy > 0)");
      }
    if (particles.collisions.model == CollisionParameters::Model::soft_contact &&
        !(particles.collisions.restitution_coefficient > 0.))
      fail({"particles", "collisions"}, "restitution coefficient",
           "soft contact needs e_dry > 0 (its dashpot is -2 m ln(e)/T_c); a nearly plastic contact is e = 0.01");
    if (particles.random.number > 0 && particles.random.area_fraction > 0.)
      fail({"particles", "random suspension"}, "area fraction",
           "give the number of particles or the area fraction of the random suspension, not both");
    particles.check(geometry, file, dimension);
  }

  Parameters read_parameters(ParameterHandler               &prm,
                             const std::string              &file,
                             const std::vector<std::string> &overrides)
  {
    Parameters::declare_parameters(prm);
    {
      std::ifstream in(file);
      if (!in)
        throw InputError(file + ": cannot open the parameter file");
    }
    try
      {
        prm.parse_input(file, "", /*skip_undefined=*/false, /*assert_mandatory_entries_are_found=*/false);
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        throw InputError(one_line(s.str()));
      }

    for (const std::string &o : overrides)
      {
        const auto eq = o.find('=');
        if (eq == std::string::npos)
          throw InputError("--set <" + o + ">: expected \"subsection/entry=value\"");
        const std::string path  = Utilities::trim(o.substr(0, eq));
        const std::string value = Utilities::trim(o.substr(eq + 1));
        auto              parts = Utilities::split_string_list(path, '/');
        const std::string entry = parts.back();
        parts.pop_back();
        unsigned int entered = 0;
        try
          {
            for (const auto &s : parts)
              {
                prm.enter_subsection(s);
                ++entered;
              }
            prm.set(entry, value);
          }
        catch (const ExceptionBase &e)
          {
            std::ostringstream s;
            e.print_info(s);
            for (; entered > 0; --entered)
              prm.leave_subsection();
            throw InputError("--set <" + o + ">: " + one_line(s.str()));
          }
        for (; entered > 0; --entered)
          prm.leave_subsection();
      }

    Parameters p;
    try
      {
        p.parse_parameters(prm, file);
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        throw InputError(file + ": " + one_line(s.str()));
      }
    catch (const InputError &e)
      {
        throw InputError(file + ": " + e.what());
      }
    p.check(file);
    p.entries = flatten(prm);
    // the particles themselves (from a file or a random placement): exact digits
    std::ostringstream particles;
    particles << std::hexfloat;
    for (const auto &d : p.particles.particles)
      {
        // (2D: the two components a 2D case gives, so that its CRC does not see the zero third)
        for (unsigned int k = 0; k < p.dimension; ++k)
          particles << (k > 0 ? " " : "") << d.center[k];
        particles << ' ' << d.radius << ' ';
        for (unsigned int k = 0; k < p.dimension; ++k)
          particles << (k > 0 ? " " : "") << d.velocity[k];
        particles << ' ';
        if (p.dimension == 2)
          particles << d.angular_velocity[2];
        else
          particles << d.angular_velocity;
        particles << ' ' << d.surface_temperature << ';';
      }
    boost::crc_32_type crc;
    crc.process_bytes(particles.str().data(), particles.str().size());
    p.entries.push_back("particles/(the particles) = " + std::to_string(p.particles.particles.size()) +
                        " particles, CRC-32 " + std::to_string(crc.checksum()));
    return p;
  }

  std::vector<std::string> flatten(const ParameterHandler &prm)
  {
    std::ostringstream printed;
    prm.print_parameters(printed, ParameterHandler::ShortPRM);
    std::istringstream       in(printed.str());
    std::vector<std::string> path, entries;
    for (std::string line; std::getline(in, line);)
      {
        line = Utilities::trim(line);
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(Utilities::trim(line.substr(11)));
        else if (line == "end" && !path.empty())
          path.pop_back();
        else if (line.rfind("set ", 0) == 0)
          {
            const auto  eq    = line.find('=');
            std::string entry = Utilities::trim(line.substr(4, eq - 4));
            std::string full;
            for (const auto &s : path)
              full += s + "/";
            entries.push_back(full + entry + " = " + Utilities::trim(line.substr(eq + 1)));
          }
      }
    return entries;
  }
} // namespace dlmfd
