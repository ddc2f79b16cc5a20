#include <dlmfd/particles/particle.h>
#include <dlmfd/particles/thin_gap_resistance.h>

#include <array>
#include <cmath>

namespace dlmfd
{
  namespace
  {
    /// The film's force on (p, q) for the velocities V (thin_gap_resistance.h), 2D:
    /// (U_x, U_y, omega) of p, then of q.
    std::array<double, 6> film_force(const double l_p, const double l_q, const Tensor<1, 2> &n, const double c_n,
                                     const double c_s, const std::array<double, 6> &V)
    {
      const bool         wall = !std::isfinite(l_p);
      const Tensor<1, 2> t({n[1], -n[0]});
      const Tensor<1, 2> U_p({V[0], V[1]}), U_q({V[3], V[4]});
      const double       w_p = V[2], w_q = V[5];
      const double       v_c = wall ? U_q * t : (l_q * (U_p * t) + l_p * (U_q * t)) / (l_p + l_q);
      // surface velocities at c: p's (at X_p + l_p n) is U_p - l_p w_p t, q's (at X_q - l_q n) is U_q + l_q w_q t
      const double u_1 = U_p * t - (wall ? 0. : l_p * w_p) - v_c;
      const double u_2 = U_q * t + l_q * w_q - v_c;
      const double asymmetry = wall ? 1. : (l_p - l_q) / (l_p + l_q);
      const double F_t       = c_s * (asymmetry * (u_1 + u_2) + u_1 - u_2);
      const double F_n       = -c_n * ((U_q - U_p) * n);
      const Tensor<1, 2> F_q = F_t * t + F_n * n;
      return {{-F_q[0], -F_q[1], wall ? 0. : 2. * l_p * c_s * u_1, F_q[0], F_q[1], -2. * l_q * c_s * u_2}};
    }

    /// 3D: (U, omega) of p, then of q (12 numbers).
    std::array<double, 12> film_force(const double l_p, const double l_q, const Tensor<1, 3> &n, const double c_n,
                                      const double c_s, const std::array<double, 12> &V)
    {
      const bool   wall = !std::isfinite(l_p);
      auto         vec  = [&](const unsigned int first) { return Tensor<1, 3>({V[first], V[first + 1], V[first + 2]}); };
      const auto   U_p = vec(0), w_p = vec(3), U_q = vec(6), w_q = vec(9);
      auto         tangential = [&](const Tensor<1, 3> &v) { return v - (v * n) * n; };
      // the contact point's velocity; the surfaces' velocities at it in its frame
      const Tensor<1, 3> v_c = wall ? U_q : (l_q * U_p + l_p * U_q) / (l_p + l_q);
      const Tensor<1, 3> u_p = tangential((wall ? Tensor<1, 3>() : U_p + cross(w_p, l_p * n)) - v_c);
      const Tensor<1, 3> u_q = tangential(U_q + cross(w_q, -l_q * n) - v_c);
      // -(1/2) dPhi/du of the two surfaces
      const Tensor<1, 3> f_p = -c_s * (-2. * (u_q - u_p) + 1.2 * (u_q + u_p));
      const Tensor<1, 3> f_q = -c_s * (2. * (u_q - u_p) + 1.2 * (u_q + u_p));
      // through v_c, each body's translation carries a share of both surfaces' forces
      const double       share_q = wall ? 1. : l_p / (l_p + l_q);
      const Tensor<1, 3> F_n     = -c_n * ((U_q - U_p) * n) * n;
      const Tensor<1, 3> F_q     = f_q - share_q * (f_p + f_q) + F_n;
      const Tensor<1, 3> F_p     = wall ? Tensor<1, 3>() : f_p - (1. - share_q) * (f_p + f_q) - F_n;
      const Tensor<1, 3> T_p     = wall ? Tensor<1, 3>() : moment(l_p * n, f_p);
      const Tensor<1, 3> T_q     = moment(-l_q * n, f_q);
      std::array<double, 12> F;
      for (unsigned int k = 0; k < 3; ++k)
        {
          F[k]     = F_p[k];
          F[3 + k] = T_p[k];
          F[6 + k] = F_q[k];
          F[9 + k] = T_q[k];
        }
      return F;
    }
  } // namespace

  template <int dim>
  FullMatrix<double> thin_gap_resistance(const double l_p, const double l_q, const Tensor<1, dim> &n, const double c_n,
                                         const double c_s)
  {
    constexpr unsigned int modes = n_rigid_modes(dim);
    const bool             wall  = !std::isfinite(l_p);
    const unsigned int     m     = wall ? modes : 2 * modes, first = wall ? modes : 0;
    FullMatrix<double>     R(m, m);
    for (unsigned int j = 0; j < m; ++j)
      {
        std::array<double, 2 * modes> V{};
        V[first + j] = 1.;
        const auto F = film_force(l_p, l_q, n, c_n, c_s, V);
        for (unsigned int i = 0; i < m; ++i)
          R(i, j) = -F[first + i];
      }
    return R;
  }

  template FullMatrix<double> thin_gap_resistance<2>(double, double, const Tensor<1, 2> &, double, double);
  template FullMatrix<double> thin_gap_resistance<3>(double, double, const Tensor<1, 3> &, double, double);
} // namespace dlmfd
