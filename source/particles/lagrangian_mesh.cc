#include <dlmfd/particles/lagrangian_mesh.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>

#include <cmath>

namespace dlmfd
{
  namespace
  {
    /// A polygon of N segments inscribed in each particle's circle, N chosen
    /// so that a segment is about element_size * h long (at least 8).
    void make_surface_mesh(Triangulation<1, 2> &tria, const std::vector<Particle> &particles,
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

    /// A 12-cell balanced ball per particle refined until its mean cell size
    /// is nearest to element_size_h, flattened and merged into one mesh.
    void make_disk_mesh(Triangulation<2, 2> &tria, const std::vector<Particle> &particles,
                        const double element_size_h)
    {
      std::vector<Triangulation<2>> disks(particles.size());
      std::vector<const Triangulation<2> *> pointers;
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          Triangulation<2> ball;
          GridGenerator::hyper_ball_balanced(ball, particles[p].center, particles[p].radius);
          // refine to the mean cell size sqrt(area / cells) nearest to
          // element_size_h (in ratio; a refinement halves it): a multiplier
          // mesh coarser than the fluid mesh keeps the Uzawa iteration well
          // conditioned, one as fine as the fluid mesh does not
          const double area = M_PI * particles[p].radius * particles[p].radius;
          while (std::sqrt(area / ball.n_active_cells()) > std::sqrt(2.) * element_size_h && ball.n_levels() < 12)
            ball.refine_global(1);
          GridGenerator::flatten_triangulation(ball, disks[p]);
          for (const auto &cell : disks[p].active_cell_iterators())
            cell->set_material_id(p);
          pointers.push_back(&disks[p]);
        }
      if (pointers.size() == 1)
        tria.copy_triangulation(disks[0]);
      else
        GridGenerator::merge_triangulations(pointers, tria, 1e-12, /*copy_manifold_ids=*/false);
    }
  } // namespace

  template <int dim, int spacedim>
  LagrangianMesh<dim, spacedim>::LagrangianMesh(const std::vector<Particle> &particles,
                                                const ParticleParameters    &parameters, const double h,
                                                const unsigned int n_components, const Geometry geometry,
                                                const unsigned int degree)
    : geometry(geometry)
    , n_particle(particles.size())
  {
    if constexpr (dim == 1)
      make_surface_mesh(tria, particles, parameters.surface_element_size * h);
    else
      make_disk_mesh(tria, particles, parameters.disk_element_size * h);
    if (geometry == Geometry::curved)
      {
        // the particle surface: manifold id p on the surface cells (dim = 1) or
        // on the boundary edges of the disk cells (dim = 2) of particle p
        for (const auto &cell : tria.active_cell_iterators())
          if constexpr (dim == 1)
            cell->set_manifold_id(cell->material_id());
          else
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                cell->face(f)->set_manifold_id(cell->material_id());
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
  void LagrangianMesh<dim, spacedim>::move(const std::vector<Particle> &particles)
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
  void LagrangianMesh<dim, spacedim>::attach_surface_manifolds(const std::vector<Particle> &particles)
  {
    for (unsigned int p = 0; p < particles.size(); ++p)
      tria.set_manifold(p, SphericalManifold<dim, spacedim>(particles[p].center));
  }

  template <int dim, int spacedim>
  void LagrangianMesh<dim, spacedim>::make_points(const std::vector<Particle> &particles)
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
} // namespace dlmfd
