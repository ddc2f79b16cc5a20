#include <dlmfd/particles/lagrangian_mesh.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <cmath>

namespace dlmfd
{
  namespace
  {
    /// The surface of each particle's disk, a polygon of N segments
    /// inscribed in the circle, N chosen so that a segment is about
    /// element_size * h long (at least 8).
    void make_surface_mesh(Triangulation<1, 2> &tria, const std::vector<Particle<2>> &particles,
                           const double element_size_h)
    {
      std::vector<Point<2>>    vertices;
      std::vector<CellData<1>> cells;
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const auto        &P  = particles[p];
          const unsigned int N  = std::max(8u, static_cast<unsigned int>(std::lround(2 * M_PI * P.radius / element_size_h)));
          const unsigned int v0 = vertices.size();
          for (unsigned int k = 0; k < N; ++k)
            {
              const double theta = P.orientation + 2 * M_PI * k / N;
              vertices.emplace_back(P.center[0] + P.radius * std::cos(theta), P.center[1] + P.radius * std::sin(theta));
            }
          for (unsigned int k = 0; k < N; ++k)
            {
              CellData<1> c;
              c.vertices[0] = v0 + k;
              c.vertices[1] = v0 + (k + 1) % N;
              c.material_id = p;
              cells.push_back(c);
            }
        }
      tria.create_triangulation(vertices, cells, SubCellData());
    }

    /// The mean cell size (measure / cells)^(1/dim) of @p tria of measure
    /// @p measure refined until it is nearest (in ratio; a refinement halves
    /// it) to @p size. A multiplier mesh coarser than the fluid mesh keeps
    /// the Uzawa iteration well conditioned, one as fine as the fluid mesh
    /// does not.
    template <int dim, int spacedim>
    void refine_to_size(Triangulation<dim, spacedim> &tria, const double measure, const double size)
    {
      auto mean_size = [&]() {
        const double m = measure / tria.n_active_cells();
        return dim == 2 ? std::sqrt(m) : std::cbrt(m);
      };
      while (mean_size() > std::sqrt(2.) * size && tria.n_levels() < 12)
        tria.refine_global(1);
    }

    /// The surface of each particle's sphere: the six-cell hyper_sphere,
    /// refined until its mean cell size is nearest to element_size_h.
    void make_surface_mesh(Triangulation<2, 3> &tria, const std::vector<Particle<3>> &particles,
                           const double element_size_h)
    {
      std::vector<Triangulation<2, 3>>          spheres(particles.size());
      std::vector<const Triangulation<2, 3> *> pointers;
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          Triangulation<2, 3> sphere;
          GridGenerator::hyper_sphere(sphere, Point<3>(), particles[p].radius);
          refine_to_size(sphere, particles[p].surface(), element_size_h);
          // placed at the centre in the particle's orientation
          GridGenerator::flatten_triangulation(sphere, spheres[p]);
          GridTools::transform([&](const Point<3> &x) { return particles[p].from_particle_frame(x); }, spheres[p]);
          for (const auto &cell : spheres[p].active_cell_iterators())
            cell->set_material_id(p);
          pointers.push_back(&spheres[p]);
        }
      if (pointers.size() == 1)
        tria.copy_triangulation(spheres[0]);
      else
        GridGenerator::merge_triangulations(pointers, tria, 1e-12, /*copy_manifold_ids=*/false);
    }

    /// A balanced ball per particle (12 cells in 2D, 32 in 3D) refined until
    /// its mean cell size is nearest to element_size_h, flattened and merged
    /// into one mesh.
    template <int dim>
    void make_ball_mesh(Triangulation<dim, dim> &tria, const std::vector<Particle<dim>> &particles,
                        const double element_size_h)
    {
      std::vector<Triangulation<dim>>          balls(particles.size());
      std::vector<const Triangulation<dim> *> pointers;
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          Triangulation<dim> ball;
          GridGenerator::hyper_ball_balanced(ball, particles[p].center, particles[p].radius);
          refine_to_size(ball, particles[p].volume(), element_size_h);
          GridGenerator::flatten_triangulation(ball, balls[p]);
          if constexpr (dim == 3)
            // in the particle's orientation (the 2D disk is placed at angle 0:
            // its vertices' offsets are read in the particle frame)
            GridTools::transform(
              [&](const Point<3> &x) { return particles[p].from_particle_frame(x - particles[p].center); }, balls[p]);
          for (const auto &cell : balls[p].active_cell_iterators())
            cell->set_material_id(p);
          pointers.push_back(&balls[p]);
        }
      if (pointers.size() == 1)
        tria.copy_triangulation(balls[0]);
      else
        GridGenerator::merge_triangulations(pointers, tria, 1e-12, /*copy_manifold_ids=*/false);
    }
  } // namespace

  template <int dim, int spacedim>
  LagrangianMesh<dim, spacedim>::LagrangianMesh(const std::vector<Particle<spacedim>> &particles,
                                                const ParticleParameters    &parameters, const double h,
                                                const unsigned int n_components, const Geometry geometry,
                                                const unsigned int degree)
    : geometry(geometry)
    , n_particle(particles.size())
  {
    if constexpr (dim == spacedim - 1)
      make_surface_mesh(tria, particles, parameters.surface_element_size * h);
    else
      make_ball_mesh(tria, particles, parameters.disk_element_size * h);
    if (geometry == Geometry::curved)
      {
        // the particle surface: manifold id p on the surface cells or on the
        // boundary faces of the ball cells of particle p (with their edges in
        // 3D: the MappingQ(2) places a face's edge points by the edges' own
        // manifold; the cells' interior points it interpolates from their
        // perimeter)
        for (const auto &cell : tria.active_cell_iterators())
          if constexpr (dim == spacedim - 1)
            cell->set_all_manifold_ids(cell->material_id());
          else
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                cell->face(f)->set_all_manifold_ids(cell->material_id());
        attach_surface_manifolds(particles);
        cell_mapping = std::make_unique<MappingQ<dim, spacedim>>(2);
      }
    else
      cell_mapping = std::make_unique<MappingQ1<dim, spacedim>>();

    AssertThrow(degree == 1 || degree == 2, ExcMessage("Lagrangian mesh: element degree 1 or 2"));
    finite_element = std::make_unique<FESystem<dim, spacedim>>(FE_Q<dim, spacedim>(degree), n_components);
    dofs.reinit(tria);
    dofs.distribute_dofs(*finite_element);
    // the nodal rule (one shape per point: a diagonal multiplier mass) or Gauss
    if (parameters.quadrature == ParticleParameters::MultiplierQuadrature::trapezoidal)
      rule = degree == 1 ? Quadrature<dim>(QTrapezoid<dim>()) : Quadrature<dim>(QGaussLobatto<dim>(3));
    else
      rule = QGauss<dim>(degree + 1);

    dof_particle.assign(dofs.n_dofs(), 0);
    dof_component.assign(dofs.n_dofs(), 0);
    std::vector<types::global_dof_index> local(finite_element->n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        cell->get_dof_indices(local);
        for (unsigned int k = 0; k < local.size(); ++k)
          {
            dof_particle[local[k]]  = cell->material_id();
            dof_component[local[k]] = finite_element->system_to_component_index(k).first;
          }
      }

    // each vertex in its particle's frame
    vertex_particle.assign(tria.n_vertices(), 0);
    vertex_offset.assign(tria.n_vertices(), Tensor<1, spacedim>());
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        {
          vertex_particle[cell->vertex_index(v)] = cell->material_id();
          vertex_offset[cell->vertex_index(v)]   = particles[cell->material_id()].to_particle_frame(cell->vertex(v));
        }
    make_points(particles);
  }

  template <int dim, int spacedim>
  void LagrangianMesh<dim, spacedim>::move(const std::vector<Particle<spacedim>> &particles)
  {
    // the vertices (for the solid temperature and the output) ...
    std::vector<bool> moved(tria.n_vertices(), false);
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        if (const unsigned int k = cell->vertex_index(v); !moved[k])
          {
            cell->vertex(v) = particles[vertex_particle[k]].from_particle_frame(vertex_offset[k]);
            moved[k]        = true;
          }
    if (geometry == Geometry::curved)
      attach_surface_manifolds(particles);
    // ... and the coupling points: a rigid motion carries the mapped
    // quadrature points along and leaves JxW and the shape values as they
    // were, so no FEValues pass is needed
    coupling_points.follow(particles);
  }

  template <int dim, int spacedim>
  void LagrangianMesh<dim, spacedim>::attach_surface_manifolds(const std::vector<Particle<spacedim>> &particles)
  {
    for (unsigned int p = 0; p < particles.size(); ++p)
      tria.set_manifold(p, SphericalManifold<dim, spacedim>(particles[p].center));
  }

  template <int dim, int spacedim>
  void LagrangianMesh<dim, spacedim>::make_points(const std::vector<Particle<spacedim>> &particles)
  {
    coupling_points.clear();
    FEValues<dim, spacedim>   values(*cell_mapping, *finite_element, rule,
                                   update_values | update_quadrature_points | update_JxW_values);
    std::vector<types::global_dof_index> local(finite_element->n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        values.reinit(cell);
        cell->get_dof_indices(local);
        for (unsigned int q = 0; q < rule.size(); ++q)
          {
            coupling_points.add_point(values.quadrature_point(q), values.JxW(q), cell->material_id());
            // the Q2 shapes at the other nodes are 0 only to round-off
            for (unsigned int j = 0; j < local.size(); ++j)
              if (const double psi = values.shape_value(j, q); std::abs(psi) > 1e-13)
                coupling_points.add_shape(local[j], finite_element->system_to_component_index(j).first, psi);
          }
      }
    coupling_points.close(particles);
  }

  template class LagrangianMesh<1, 2>;
  template class LagrangianMesh<2, 2>;
  template class LagrangianMesh<2, 3>;
  template class LagrangianMesh<3, 3>;
} // namespace dlmfd
