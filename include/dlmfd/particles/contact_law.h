// The soft contact of two rigid bodies whose surfaces overlap by delta > 0
// (or of a body and a wall): the linear spring-dashpot of Cundall & Strack
// in the form of the resolved-particle codes (Kempe & Froehlich, JFM 2012;
// Costa et al., PRE 2015; Biegert et al., JCP 2017):
//
//   F_n = (k_n delta - eta_n v.n) n,
//   F_t = -k_t xi - eta_t v_t, limited to |F_t| <= mu_c |F_n| (Coulomb),
//
// on the body q, -F on p; n the unit normal from p to q, v the velocity of
// q's surface relative to p's at the contact point, v_t its tangential part,
// xi the tangential spring (the tangential displacement accumulated over the
// contact, kept in the tangent plane). The two physical parameters of a dry
// collision set the normal spring and dashpot: a linear oscillator of mass
// m_n with contact duration T_c and restitution coefficient e has
//
//   k_n = m_n (pi^2 + ln^2 e) / T_c^2,   eta_n = -2 m_n ln(e) / T_c,
//
// and the tangential pair takes the same with the tangential effective mass
// m_t (the contact point's inertia to a tangential impulse, rotation
// included), so that the tangential oscillation has the normal one's period
// and a sticking contact reverses its slip with the factor e. Nothing here
// depends on the dimension: rotation enters only through m_t and through
// the caller's moment arms.
#pragma once

#include <deal.II/base/tensor.h>

namespace dlmfd
{
  using namespace dealii;

  template <int dim>
  class ContactLaw
  {
  public:
    /// @p restitution e in (0, 1], @p duration T_c (time) > 0, @p friction mu_c >= 0.
    ContactLaw(double restitution, double duration, double friction);

    double normal_stiffness(double mass) const { return stiffness_per_mass * mass; }
    double normal_damping(double mass) const { return damping_per_mass * mass; }

    struct Force
    {
      Tensor<1, dim> normal;     // on q, along n
      Tensor<1, dim> tangential; // on q, in the tangent plane
      bool           sliding = false;
      Tensor<1, dim> total() const { return normal + tangential; }
    };

    /// The force on q at the overlap @p overlap (> 0), relative surface
    /// velocity @p v and tangential spring @p spring; @p m_n, @p m_t the
    /// normal and tangential effective masses.
    Force force(double overlap, const Tensor<1, dim> &n, const Tensor<1, dim> &v, double m_n, double m_t,
                const Tensor<1, dim> &spring) const;

    /// The tangential spring after a time @p dt in which the contact had the
    /// force @p f at the relative velocity @p v: stretched by v_t dt while it
    /// sticks, set to the length that carries the Coulomb force while it
    /// slides (Costa et al.).
    Tensor<1, dim> advance_spring(const Tensor<1, dim> &spring, const Force &f, const Tensor<1, dim> &n,
                                  const Tensor<1, dim> &v, double m_t, double dt) const;
    /// @p spring turned into the tangent plane of the normal @p n, its length
    /// kept (the contact turns as the bodies roll).
    static Tensor<1, dim> turn_into_tangent_plane(const Tensor<1, dim> &spring, const Tensor<1, dim> &n);

  private:
    double stiffness_per_mass; // (pi^2 + ln^2 e) / T_c^2
    double damping_per_mass;   // -2 ln(e) / T_c
    double friction;
  };
} // namespace dlmfd
