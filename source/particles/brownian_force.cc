#include <dlmfd/particles/brownian_force.h>

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>

#include <cmath>

namespace dlmfd
{
  BrownianForce::BrownianForce(const BrownianParameters &parameters, const double reynolds, const double density_ratio)
    : seed(parameters.seed)
    , friction(parameters.friction_constant / reynolds)
    , thermal_energy(parameters.thermal_energy)
    , density_ratio(density_ratio)
  {}

  template <int dim>
  Tensor<1, dim> BrownianForce::force(const std::uint64_t step, const std::uint64_t particle, const double volume,
                                      const double dt) const
  {
    // (86) with xi = K eta = K/Re; k_B T of (87) is rho_r S_p unless given
    const double k_B_T = thermal_energy > 0. ? thermal_energy : density_ratio * volume;
    return std::sqrt(2. * k_B_T * friction / dt) * gaussian<dim>(seed, step, particle);
  }

  template <int dim>
  Tensor<1, dim> BrownianForce::gaussian(const std::uint32_t seed, const std::uint64_t step, const std::uint64_t particle)
  {
    const Tensor<1, 2> pair = counter_gaussian_pair(seed, particle_force_stream, step, particle);
    if constexpr (dim == 2)
      return pair;
    else
      return Tensor<1, 3>({pair[0], pair[1], counter_gaussian_pair(seed, particle_force_stream_z, step, particle)[0]});
  }

  template Tensor<1, 2> BrownianForce::force(std::uint64_t, std::uint64_t, double, double) const;
  template Tensor<1, 3> BrownianForce::force(std::uint64_t, std::uint64_t, double, double) const;
  template Tensor<1, 2> BrownianForce::gaussian(std::uint32_t, std::uint64_t, std::uint64_t);
  template Tensor<1, 3> BrownianForce::gaussian(std::uint32_t, std::uint64_t, std::uint64_t);

  Tensor<1, 2> counter_gaussian_pair(const std::uint32_t seed, const std::uint32_t stream, const std::uint64_t a,
                                     const std::uint64_t b)
  {
    using Generator = r123::Philox4x32;
    const Generator::ctr_type counter = {{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32),
                                          static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32)}};
    const Generator::key_type key     = {{seed, stream}};
    const Generator::ctr_type bits    = Generator()(counter, key);
    // two 64-bit uniforms from the four words, one Gaussian pair from them
    const std::uint64_t u0 = (static_cast<std::uint64_t>(bits[0]) << 32) | bits[1];
    const std::uint64_t u1 = (static_cast<std::uint64_t>(bits[2]) << 32) | bits[3];
    const r123::double2 psi = r123::boxmuller(u0, u1);
    return Tensor<1, 2>({psi.x, psi.y});
  }
} // namespace dlmfd
