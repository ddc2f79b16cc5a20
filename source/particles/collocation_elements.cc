#include <dlmfd/particles/collocation_elements.h>

#include <cmath>

namespace dlmfd
{
  CollocationElements::CollocationElements(const std::vector<Particle<2>> &particles,
                                           const ParticleParameters &parameters, const double h)
    : n_boundary_points(parameters.collocation_boundary_points)
  {
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double a   = particles[p].radius;
        const double rho = std::min(parameters.collocation_element_radius * h, a);
        // rings k = 0..K at radii k D up to the outer ring's radius
        const double outer = parameters.collocation_outer_ring == ParticleParameters::CollocationOuterRing::inside ? a - rho : a;
        const unsigned int K = static_cast<unsigned int>(std::ceil(outer / (parameters.collocation_ring_spacing * h) - 1e-9));
        const double       D = K > 0 ? outer / K : 0.;
        radius.push_back(rho);
        auto annulus = [&](const double r0, const double r1) { return M_PI * (r1 * r1 - r0 * r0); };
        element_particle.push_back(p);
        element_offset.emplace_back(0., 0.);
        element_area.push_back(K > 0 ? annulus(0, D / 2) : M_PI * a * a);
        for (unsigned int k = 1; k <= K; ++k)
          {
            // an even count keeps the arrangement symmetric about both axes
            const unsigned int n    = 2 * std::max(1l, std::lround(M_PI * k));
            const double       area = annulus((k - 0.5) * D, k == K ? a : (k + 0.5) * D);
            for (unsigned int e = 0; e < n; ++e)
              {
                // alternate rings are rotated by half an element: no radial alignment
                const double phi = 2 * M_PI * (e + 0.5 * (k % 2)) / n;
                element_particle.push_back(p);
                element_offset.emplace_back(k * D * std::cos(phi), k * D * std::sin(phi));
                element_area.push_back(area / n);
              }
          }
      }
    make_points(particles);
  }

  void CollocationElements::move(const std::vector<Particle<2>> &particles)
  {
    coupling_points.follow(particles);
  }

  void CollocationElements::make_points(const std::vector<Particle<2>> &particles)
  {
    coupling_points.clear();
    const double N = n_boundary_points;
    for (unsigned int e = 0; e < element_particle.size(); ++e)
      {
        const unsigned int p = element_particle[e];
        const auto        &P = particles[p];
        const auto        &r = element_offset[e];
        const Point<2>     centre = P.from_particle_frame(r);
        auto add = [&](const Point<2> &x, const double w) {
          coupling_points.add_point(x, w, p);
          coupling_points.add_shape(2 * e, 0, 1.);
          coupling_points.add_shape(2 * e + 1, 1, 1.);
        };
        // trapezoidal rule on the element: centre weight N/2, boundary points 1 each
        add(centre, element_area[e] * (N / 2) / (1.5 * N));
        // the boundary points start on the element's radial direction, so
        // that every outer element has a point on the particle surface
        const double radial = (r[0] == 0 && r[1] == 0 ? 0. : std::atan2(r[1], r[0])) + P.orientation;
        for (unsigned int b = 0; b < n_boundary_points; ++b)
          {
            const double phi = radial + 2 * M_PI * b / N;
            add(centre + radius[p] * Tensor<1, 2>({std::cos(phi), std::sin(phi)}), element_area[e] / (1.5 * N));
          }
      }
    coupling_points.close(particles);
  }
} // namespace dlmfd
