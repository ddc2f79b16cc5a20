// The lubrication resistance of the thin film between two bodies (or a
// body and a plane wall) near contact, in the frame of the contact point
// (doc/method.md, "Lubrication"), for the rigid-body velocities of the two
// bodies: F = -R V, V = (U_p, omega_p, U_q, omega_q), n_rigid_modes(dim)
// unknowns per body; a wall is p with the moment arm l_p = infinity, and
// then R acts on q's velocity relative to the wall's (3 x 3 or 6 x 6).
//
// The moment arms l_p, l_q run from the centres to the contact point and add
// up to the centre distance, so that the torques balance the moment of the
// pair forces exactly: momentum and angular momentum are conserved. The
// contact point moves tangentially with v_c = (l_q U_p + l_p U_q)/(l_p + l_q)
// (with the body for a wall), and u_p, u_q are the surfaces' tangential
// velocities at it in that frame.
//
// - normal (both dimensions): F_q = -c_n ((U_q - U_p).n) n, F_p = -F_q.
// - 2D, cylinders: the tangential force of the film with c_s, the shear
//   form pi mu (2R/g)^{1/2} (../shared/reference/lubrication_2d.md):
//   F_q.t = c_s [(l_p - l_q)/(l_p + l_q) (u_p + u_q) + u_p - u_q], T_q = -2 l_q c_s u_q,
//   T_p = 2 l_p c_s u_p.
// - 3D, spheres: the logarithmic terms of the tangential resistance of
//   Goldman, Cox & Brenner (1967) and O'Neill & Stewartson (1967) for a
//   wall, of Jeffrey & Onishi (1984) for two spheres, are those of the
//   dissipation
//     Phi = c_s [2 |u_q - u_p|^2 + 6/5 |u_q + u_p|^2],   c_s = pi mu R ln(1/g) + const
//   (R the reduced radius): the shearing of the film by the sliding u_q - u_p
//   and the pressure the film builds where both surfaces drag fluid into
//   the gap. F = -(1/2) dPhi/dV: for a wall the sphere translating past it
//   meets (16/5) c_s U (Goldman et al.: 6 pi mu a (8/15) ln(a/g)), turning it
//   (16/5) c_s a^2 omega ((8 pi mu a^3) (2/5) ln), the coupling (4/5) c_s a;
//   for two equal spheres Jeffrey & Onishi's Y^A_11 = 1/6, Y^B_11 = -1/4,
//   Y^C_11 = 1/5, Y^C_12 = 1/20 (of ln(1/xi)), and for unequal ones their
//   Y^A_11 = 4 beta (2 + beta + 2 beta^2) / (15 (1 + beta)^3) (unit.ThinGapResistance checks these).
//   R is symmetric positive semi-definite and vanishes on the rigid motions of the pair.
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>

namespace dlmfd
{
  using namespace dealii;

  /// The film's resistance with the squeeze and shear coefficients @p c_n, @p c_s (above);
  /// n the unit vector from p (or the wall) towards q.
  template <int dim>
  FullMatrix<double> thin_gap_resistance(double l_p, double l_q, const Tensor<1, dim> &n, double c_n, double c_s);
} // namespace dlmfd
