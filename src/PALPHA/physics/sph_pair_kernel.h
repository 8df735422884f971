/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: physics layer.

   The terms one SPH pair (i, j) adds to both particles: the body of the
   pair loop of every pair style (CPU and Kokkos), which only gathers the
   two particles' state, calls sph_pair_hydro() and scatters the result.

   With v_ij = v_i - v_j, x_ij = x_i - x_j, grad_i W_ij = W'(r) x_ij / r
   (antisymmetric) and Pi_ij the artificial viscosity (sph_kernel.h):
     f_i  = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij = fpair x_ij,  f_j = -f_i
     rho_i' += m_j v_ij . grad_i W_ij,        rho_j' += m_i v_ij . grad_i W_ij
     e_i'   += m_j (P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij   (and i <-> j)
   (Libersky & Petschek 1991; Benz & Asphaug 1994; the equations are
   written out in doc/lammps/pair_sph_tillotson_palpha.rst, "Description").
------------------------------------------------------------------------- */

#ifndef PALPHA_SPH_PAIR_KERNEL_H
#define PALPHA_SPH_PAIR_KERNEL_H

#include "sph_kernel.h"
#include "strength_kernel.h"

namespace palpha {

// Constants of one type pair, computed once per run.
struct SphPairConst {
  CubicSpline kern;    // 1/h and the kernel normalisations
  double h;            // smoothing length h_ij
  double eps2h2;       // (eps h)^2 of the viscosity denominator
};

PALPHA_INLINE SphPairConst sph_pair_const(int dim, double h, double eps)
{
  SphPairConst c;
  c.kern = cubic_spline(dim, h);
  c.h = h;
  c.eps2h2 = eps * eps * h * h;
  return c;
}

// What the pair adds. The force is central in the hydrodynamic case:
// f_i = fpair x_ij (f_j = -f_i).
struct SphPairTerms {
  double fpair;
  double drho_i, drho_j;    // continuity
  double de_i, de_j;        // energy
  double signal;            // signal rate 1/dt of the pair (0 unless it approaches)
  double gw;                // grad_i W_ij = gw x_ij (for the strength terms)
  double r;                 // |x_ij|
  double Pi;                // artificial viscosity Pi_ij
};

// State of one particle as the pair terms need it.
struct SphParticle {
  double m, rho, c;
  double prho2;    // P/rho^2 (pressure_term)
};

PALPHA_INLINE SphPairTerms sph_pair_hydro(const SphPairConst &pc, double r2, double vdotx,
                                          const SphParticle &pi, const SphParticle &pj, double a_av,
                                          double b_av)
{
  SphPairTerms t;
  const double r = p_sqrt(r2);
  const double gw = cubic_spline_dwdr(pc.kern, r) / r;    // grad_i W = gw x_ij
  const ArtificialViscosity av =
      monaghan_viscosity(vdotx, r2, pc.h, pc.eps2h2, pi.c, pj.c, pi.rho, pj.rho, a_av, b_av);
  t.fpair = -pi.m * pj.m * (pi.prho2 + pj.prho2 + av.Pi) * gw;
  const double cont = vdotx * gw;
  t.drho_i = pj.m * cont;
  t.de_i = pj.m * (pi.prho2 + 0.5 * av.Pi) * cont;
  t.drho_j = pi.m * cont;
  t.de_j = pi.m * (pj.prho2 + 0.5 * av.Pi) * cont;
  t.signal = av.mu < 0.0 ? signal_rate(pc.kern.h_inv, p_max(pi.c, pj.c), av.mu, a_av, b_av) : 0.0;
  t.gw = gw;
  t.r = r;
  t.Pi = av.Pi;
  return t;
}

// S/rho^2 of one particle, the factor of its deviatoric stress in the pair
// force; like pressure_term, a density outside the valid states (below
// RHO_TINY, or not finite) contributes nothing instead of Inf.
PALPHA_INLINE Sym3 stress_term(const Sym3 &S, double rho)
{
  if (!(rho >= RHO_TINY && p_isfinite(rho))) return sym3_zero();
  return sym3_scale(S, 1.0 / (rho * rho));
}

// The deviatoric part of the pair (strength): with T_k = S_k/rho_k^2,
//   f_i += m_i m_j (T_i + T_j) . grad_i W_ij        (f_j = -f_i)
// and the velocity-gradient sum of both particles,
//   A_i += m_j (v_j - v_i) (x) grad_i W_ij,  A_j += m_i (the same),
// from which L_i = A_i / rho_i (the form of the continuity equation:
// drho_i/dt = -rho_i tr L_i exactly), so that the work of these forces is
// balanced exactly by the energy term S_i : eps_dot_i / rho_i.
struct SphPairStrength {
  double fx, fy, fz;    // extra force on i
  double outer[9];      // (v_j - v_i) (x) grad_i W, row-major: [3 a + b] = dv_a gradW_b
};

PALPHA_INLINE SphPairStrength sph_pair_strength(double gw, double dx, double dy, double dz, double dvx,
                                                double dvy, double dvz, double mimj, const Sym3 &Ti,
                                                const Sym3 &Tj)
{
  SphPairStrength s;
  const double gx = gw * dx, gy = gw * dy, gz = gw * dz;    // grad_i W
  const double txx = Ti.xx + Tj.xx, tyy = Ti.yy + Tj.yy, tzz = Ti.zz + Tj.zz;
  const double txy = Ti.xy + Tj.xy, txz = Ti.xz + Tj.xz, tyz = Ti.yz + Tj.yz;
  s.fx = mimj * (txx * gx + txy * gy + txz * gz);
  s.fy = mimj * (txy * gx + tyy * gy + tyz * gz);
  s.fz = mimj * (txz * gx + tyz * gy + tzz * gz);
  // dv = v_j - v_i
  s.outer[0] = dvx * gx;
  s.outer[1] = dvx * gy;
  s.outer[2] = dvx * gz;
  s.outer[3] = dvy * gx;
  s.outer[4] = dvy * gy;
  s.outer[5] = dvy * gz;
  s.outer[6] = dvz * gx;
  s.outer[7] = dvz * gy;
  s.outer[8] = dvz * gz;
  return s;
}

}    // namespace palpha

#endif
