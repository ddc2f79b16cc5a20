// DESIGN.md section 2: with trapezoidal quadrature and a lumped mass, the FE
// operators on a uniform mesh equal the finite-difference stencils of the
// paper's half-staggered scheme entry by entry (to 1e-12):
//   lumped mass h^2 (h^2/2 on an adiabatic wall), vertex-rule stiffness the
//   5-point Laplacian (its Neumann half-stencil on an adiabatic wall),
//   B = h^2 div_h (half-staggered divergence), B M_L^-1 B^T = -h^2 div_h grad_h
//   of (55), with the constant and the checkerboard as its null vectors.
// The expected stencils are built here from grid indices, independently of
// the FE assembly; a 8 x 6 box with no-slip walls, Dirichlet temperature on
// the left and right, adiabatic top and bottom.
#include <dlmfd/fe/flow_solver.h>
#include <dlmfd/fe/temperature_solver.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <map>

#include "../tests.h"

using namespace dealii;
using namespace dlmfd;

namespace
{
  using Index = std::pair<int, int>;
  using Row   = std::map<types::global_dof_index, double>;

  /// max |A_row - expected| over the union of the entries of a row.
  double row_deviation(const TrilinosWrappers::SparseMatrix &A, const types::global_dof_index row,
                       const Row &expected)
  {
    double dev = 0;
    Row    actual;
    for (auto it = A.begin(row); it != A.end(row); ++it)
      actual[it->column()] = it->value();
    for (const auto &[c, v] : actual)
      dev = std::max(dev, std::abs(v - (expected.count(c) ? expected.at(c) : 0.)));
    for (const auto &[c, v] : expected)
      dev = std::max(dev, std::abs(v - (actual.count(c) ? actual.at(c) : 0.)));
    return dev;
  }

  Index node_of(const Point<2> &p, const double h)
  {
    return {static_cast<int>(std::lround(p[0] / h)), static_cast<int>(std::lround(p[1] / h))};
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  dlmfd_tests::Output              out(comm);

  ParameterHandler prm;
  Parameters::declare_parameters(prm);
  prm.parse_input_from_string(R"(
    subsection geometry
      set length = 1
      set height = 0.75
      set cells per unit length = 8
    end
    subsection boundary conditions
      subsection left
        set temperature = dirichlet
        set wall temperature = 1
      end
      subsection right
        set temperature = dirichlet
      end
    end
    subsection finite element
      set quadrature  = trapezoidal
      set mass matrix = lumped
    end
    subsection time
      set time step = 0.1
    end)");
  Parameters p;
  p.parse_parameters(prm);

  FluidMesh<2>         mesh(p.geometry, comm);
  FlowSolver<2>        flow(mesh, p);
  TemperatureSolver<2> temperature(mesh, p);
  flow.setup();
  temperature.setup();
  const double h  = mesh.cell_size();
  const int    nx = p.geometry.n_cells_x(), ny = p.geometry.n_cells_y();
  const double tol = 1e-12;

  auto report = [&](const std::string &what, double dev, unsigned int rows) {
    dev  = Utilities::MPI::max(dev, comm);
    rows = Utilities::MPI::sum(rows, comm);
    out << what << " (" << rows << " rows): max deviation < 1e-12: " << dlmfd_tests::yes_no(dev < tol)
        << std::endl;
  };

  // ---------------------------------------------------------------- temperature
  {
    std::map<types::global_dof_index, Point<2>> points;
    DoFTools::map_dofs_to_support_points(MappingQ1<2>(), temperature.dof_handler(), points);
    std::map<Index, types::global_dof_index> dof_at;
    for (const auto &[i, x] : points)
      dof_at[node_of(x, h)] = i;
    const auto &constraints = temperature.constraints();

    double       dev_mass = 0, dev_stiff = 0;
    unsigned int rows = 0;
    for (const auto i : temperature.dof_handler().locally_owned_dofs())
      {
        if (constraints.is_constrained(i))
          continue;
        const auto [a, b] = node_of(points.at(i), h);
        const bool wall   = (b == 0 || b == ny); // adiabatic: half control volume
        Row        mass_row, stiff_row;
        mass_row[i]  = wall ? h * h / 2 : h * h;
        stiff_row[i] = wall ? 2. : 4.;
        const Index neighbours[4] = {{a - 1, b}, {a + 1, b}, {a, b - 1}, {a, b + 1}};
        for (const auto &n : neighbours)
          {
            if (n.second < 0 || n.second > ny)
              continue;
            const auto j = dof_at.at(n);
            if (constraints.is_constrained(j))
              continue; // Dirichlet value moved to the right-hand side
            const bool along_wall = wall && n.second == b;
            stiff_row[j]          = along_wall ? -0.5 : -1.;
          }
        dev_mass  = std::max(dev_mass, row_deviation(temperature.mass_matrix(), i, mass_row));
        dev_stiff = std::max(dev_stiff, row_deviation(temperature.stiffness_matrix(), i, stiff_row));
        ++rows;
      }
    report("temperature: lumped mass = h^2 I (h^2/2 on adiabatic walls)", dev_mass, rows);
    report("temperature: vertex-rule stiffness = 5-point Laplacian (Neumann half-stencil on walls)",
           dev_stiff, rows);
  }

  // ------------------------------------------------------------------ velocity
  const auto &dof_u = flow.velocity_dof_handler();
  const auto &cu    = flow.velocity_constraints();
  std::map<types::global_dof_index, Point<2>> points_u;
  DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_u, points_u);
  std::map<std::pair<Index, unsigned int>, types::global_dof_index> u_dof_at; // (node, component)
  std::map<types::global_dof_index, unsigned int>                   component_of;
  {
    std::vector<types::global_dof_index> dofs(dof_u.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_u.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int k = 0; k < dofs.size(); ++k)
            {
              const unsigned int c = dof_u.get_fe().system_to_component_index(k).first;
              component_of[dofs[k]] = c;
              u_dof_at[{node_of(points_u.at(dofs[k]), h), c}] = dofs[k];
            }
        }
  }
  {
    double       dev_mass = 0, dev_stiff = 0;
    unsigned int rows = 0;
    for (const auto i : dof_u.locally_owned_dofs())
      {
        if (cu.is_constrained(i))
          continue;
        const auto [a, b] = node_of(points_u.at(i), h);
        const auto c      = component_of.at(i);
        Row        mass_row, stiff_row;
        mass_row[i]  = h * h;
        stiff_row[i] = 4.;
        const Index neighbours[4] = {{a - 1, b}, {a + 1, b}, {a, b - 1}, {a, b + 1}};
        for (const auto &n : neighbours)
          {
            const auto j = u_dof_at.at({n, c});
            if (!cu.is_constrained(j))
              stiff_row[j] = -1.;
          }
        dev_mass  = std::max(dev_mass, row_deviation(flow.mass_matrix(), i, mass_row));
        dev_stiff = std::max(dev_stiff, row_deviation(flow.stiffness_matrix(), i, stiff_row));
        dev_mass  = std::max(dev_mass, std::abs(flow.lumped_mass()[i] - h * h));
        ++rows;
      }
    report("velocity: lumped mass = h^2 I", dev_mass, rows);
    report("velocity: vertex-rule stiffness = 5-point Laplacian per component", dev_stiff, rows);
  }

  // ------------------------------------------- divergence and pressure Poisson
  {
    const auto &dof_p = flow.pressure_dof_handler();
    std::map<Index, types::global_dof_index> p_dof_at;
    std::vector<types::global_dof_index>     dof(1);
    for (const auto &cell : dof_p.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(dof);
          p_dof_at[{static_cast<int>(std::floor(cell->center()[0] / h)),
                    static_cast<int>(std::floor(cell->center()[1] / h))}] = dof[0];
        }

    // FD half-staggered divergence of cell (I, J) times h^2:
    // h/2 [u(I+1,J) + u(I+1,J+1) - u(I,J) - u(I,J+1)] + h/2 [v(I,J+1) + v(I+1,J+1) - v(I,J) - v(I+1,J)]
    auto fd_divergence = [&](const Index &K) {
      std::vector<std::pair<types::global_dof_index, double>> r;
      const auto [I, J] = K;
      const double s    = h / 2;
      r.emplace_back(u_dof_at.at({{I + 1, J}, 0}), s);
      r.emplace_back(u_dof_at.at({{I + 1, J + 1}, 0}), s);
      r.emplace_back(u_dof_at.at({{I, J}, 0}), -s);
      r.emplace_back(u_dof_at.at({{I, J + 1}, 0}), -s);
      r.emplace_back(u_dof_at.at({{I, J + 1}, 1}), s);
      r.emplace_back(u_dof_at.at({{I + 1, J + 1}, 1}), s);
      r.emplace_back(u_dof_at.at({{I, J}, 1}), -s);
      r.emplace_back(u_dof_at.at({{I + 1, J}, 1}), -s);
      return r;
    };

    double       dev_div = 0, dev_poisson = 0, dev_interior_stencil = 0;
    unsigned int rows = 0, interior_rows = 0;
    for (const auto &[K, k] : p_dof_at)
      {
        if (!dof_p.locally_owned_dofs().is_element(k))
          continue;
        Row div_row;
        for (const auto &[j, v] : fd_divergence(K))
          div_row[j] = v;
        dev_div = std::max(dev_div, row_deviation(flow.divergence_matrix(), k, div_row));

        // (55): -h^2 div_h grad_h with the gradient applied at free nodes
        // only (no flux through walls); S_KL = sum_n D_Kn D_Ln / h^2
        Row poisson_row;
        for (int dI = -1; dI <= 1; ++dI)
          for (int dJ = -1; dJ <= 1; ++dJ)
            {
              const Index L = {K.first + dI, K.second + dJ};
              if (!p_dof_at.count(L) && (L.first < 0 || L.first >= nx || L.second < 0 || L.second >= ny))
                continue;
              double s = 0;
              for (const auto &[n1, v1] : fd_divergence(K))
                for (const auto &[n2, v2] : fd_divergence(L))
                  if (n1 == n2 && !cu.is_constrained(n1))
                    s += v1 * v2 / (h * h);
              if (s != 0)
                poisson_row[p_dof_at.at(L)] = s;
            }
        dev_poisson = std::max(dev_poisson, row_deviation(flow.pressure_poisson_matrix(), k, poisson_row));

        // away from the walls: the rotated 5-point stencil (2; -1/2 on the diagonals)
        if (K.first > 0 && K.first < nx - 1 && K.second > 0 && K.second < ny - 1)
          {
            Row stencil;
            stencil[k] = 2.;
            for (const int dI : {-1, 1})
              for (const int dJ : {-1, 1})
                stencil[p_dof_at.at({K.first + dI, K.second + dJ})] = -0.5;
            dev_interior_stencil =
              std::max(dev_interior_stencil, row_deviation(flow.pressure_poisson_matrix(), k, stencil));
            ++interior_rows;
          }
        ++rows;
      }
    report("divergence B = h^2 x half-staggered FD divergence", dev_div, rows);
    report("B M_L^-1 B^T = -h^2 x FD pressure Poisson operator of (55)", dev_poisson, rows);
    report("B M_L^-1 B^T away from walls = (2; -1/2 on the diagonals)", dev_interior_stencil,
           interior_rows);
    out << "pressure null vectors filtered: " << flow.pressure_null_space().size()
        << " (constant and checkerboard)" << std::endl;
  }
}
