#include <dlmfd/particles/contact_law.h>

#include <cmath>

namespace dlmfd
{
  template <int dim>
  ContactLaw<dim>::ContactLaw(const double restitution, const double duration, const double friction)
    : stiffness_per_mass((M_PI * M_PI + std::log(restitution) * std::log(restitution)) / (duration * duration))
    , damping_per_mass(-2. * std::log(restitution) / duration)
    , friction(friction)
  {}

  template <int dim>
  typename ContactLaw<dim>::Force ContactLaw<dim>::force(const double overlap, const Tensor<1, dim> &n,
                                                         const Tensor<1, dim> &v, const double m_n,
                                                         const double m_t, const Tensor<1, dim> &spring) const
  {
    Force              f;
    const double       v_n = v * n;
    const Tensor<1, dim> v_t = v - v_n * n;
    const double       F_n = normal_stiffness(m_n) * overlap - normal_damping(m_n) * v_n;
    f.normal               = F_n * n;
    const Tensor<1, dim> trial = -normal_stiffness(m_t) * spring - normal_damping(m_t) * v_t;
    const double       limit = friction * std::abs(F_n);
    const double       size  = trial.norm();
    if (size > limit)
      {
        f.sliding    = true;
        f.tangential = size > 0. ? (limit / size) * trial : trial;
      }
    else
      f.tangential = trial;
    return f;
  }

  template <int dim>
  Tensor<1, dim> ContactLaw<dim>::advance_spring(const Tensor<1, dim> &spring, const Force &f, const Tensor<1, dim> &n,
                                                 const Tensor<1, dim> &v, const double m_t, const double dt) const
  {
    const Tensor<1, dim> v_t = v - (v * n) * n;
    if (f.sliding) // the spring that, with the dashpot, carries the Coulomb force
      return -(f.tangential + normal_damping(m_t) * v_t) / normal_stiffness(m_t);
    return spring + dt * v_t;
  }

  template <int dim>
  Tensor<1, dim> ContactLaw<dim>::turn_into_tangent_plane(const Tensor<1, dim> &spring, const Tensor<1, dim> &n)
  {
    const double   length = spring.norm();
    Tensor<1, dim> s      = spring - (spring * n) * n;
    const double   turned = s.norm();
    return turned > 0. ? Tensor<1, dim>((length / turned) * s) : s;
  }

  template class ContactLaw<2>;
  template class ContactLaw<3>;
} // namespace dlmfd
