// The paper's random force on each free particle (Section 4.3.2, (86)-(88)):
//
//   F^B = sqrt(2 rho_r S_p K / (Re dt)) Psi,                          (88)
//
// the dimensionless form of F^B = sqrt(2 k_B T xi / dt) Psi (86) with the
// friction xi = K eta and the velocity scale U_c of M U_c^2 = k_B T (87);
// a thermal energy given in the prm replaces rho_r S_p (the single-particle
// comparison with fluctuating hydrodynamics at the same k_B T);
// Psi is a standard Gaussian per component, particle and step. It enters
// the particle equation (52) as an external force, like gravity; the
// torque gets none (the paper's method).
//
// Why counter-based. The numbers are a pure function of (seed, step,
// particle): Philox4x32-10 (Random123) of the counter (step, particle) under
// the key seed, then the Box-Muller transform of its four 32-bit words. A run
// on any number of ranks draws the same forces (no stream to keep in step
// across ranks), and a run resumed from a checkpoint continues the same
// sequence without storing a generator state.
#pragma once

#include <dlmfd/core/parameters.h>

#include <deal.II/base/tensor.h>

#include <cstdint>

namespace dlmfd
{
  using namespace dealii;

  /// A standard Gaussian pair that is a pure function of (seed, stream, a,
  /// b): Philox4x32-10 of the counter (a, b) under the key (seed, stream),
  /// its four words made into two 64-bit uniforms, Box-Muller. The stream
  /// keeps apart the numbers of different uses with the same seed.
  Tensor<1, 2> counter_gaussian_pair(std::uint32_t seed, std::uint32_t stream, std::uint64_t a, std::uint64_t b);
  constexpr std::uint32_t particle_force_stream = 0x42726f77u; // "Brow": (step, particle)
  constexpr std::uint32_t particle_force_stream_z = 0x42726f7au; // "Broz": (step, particle), the third component
  constexpr std::uint32_t fluctuation_stream    = 0x466c7563u; // "Fluc": (step, cell << 8 | pair)

  class BrownianForce
  {
  public:
    BrownianForce(const BrownianParameters &parameters, double reynolds, double density_ratio);

    /// F^B (88) on particle @p particle of area (2D) or volume (3D) @p
    /// volume in step @p step of length @p dt.
    template <int dim = 2>
    Tensor<1, dim> force(std::uint64_t step, std::uint64_t particle, double volume, double dt) const;

    /// The standard Gaussians Psi of (seed, step, particle): in 3D the 2D
    /// pair and a third from its own stream.
    template <int dim = 2>
    static Tensor<1, dim> gaussian(std::uint32_t seed, std::uint64_t step, std::uint64_t particle);

  private:
    std::uint32_t seed;
    double        friction;       // xi = K eta = K / Re
    double        thermal_energy; // k_B T as given; 0: rho_r S_p of each particle (87)
    double        density_ratio;
  };
} // namespace dlmfd
