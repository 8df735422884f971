/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: physics layer.

   Brittle damage (doc/physics.md, '8. Damage'):
   - Weibull flaws n(eps) = k eps^m per unit volume (Grady & Kipp 1980;
     Benz & Asphaug 1994). Each particle of volume V carries the n lowest
     activation thresholds of its own Poisson process of intensity
     d(k V eps^m): u_l = k V eps_l^m are the arrival times of a unit-rate
     process, u_l = u_{l-1} - ln U_l with U_l uniform in (0, 1]. The U_l come
     from a counter-based generator keyed by (seed, atom tag, l), so the
     flaws of an atom do not depend on the MPI decomposition, the rank count
     or the order in which atoms are visited.
   - Local tensile strain eps = sigma_1 / ((1 - D) E) from the largest
     principal stress of the (damaged) stress (Benz & Asphaug 1994).
   - Growth d(D^{1/3})/dt = n_act c_g / R_s, c_g = 0.4 c_L, capped by
     D^{1/3} <= (n_act / n_tot)^{1/3} (Benz & Asphaug 1994).
   - Porous damage D_p = 1 - (alpha_p - 1)/(alpha0 - 1), the form given in
     the miluphcuda documentation (Schaefer et al. 2016 describe the code),
     combined as D = min(1, D_t + D_p).
   - Effects: a negative pressure is scaled by (1 - D); the deviator in the
     force by (1 - D) unless the yield model has a damaged branch (Collins
     et al. 2004), where D acts through the yield surface.
------------------------------------------------------------------------- */

#ifndef PALPHA_DAMAGE_KERNEL_H
#define PALPHA_DAMAGE_KERNEL_H

#include "palpha_macros.h"
#include "palpha_material.h"

namespace palpha {

// ---------------------------------------------------------------------------
// Counter-based random numbers: the splitmix64 finaliser (Steele, Lea &
// Flood 2014) applied to a key built from (seed, tag, index). A pure
// function of its arguments, the same on host and device.
// ---------------------------------------------------------------------------

PALPHA_INLINE unsigned long long splitmix64(unsigned long long z)
{
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Uniform in (0, 1] (never 0, so -ln U is finite): 53 random bits.
PALPHA_INLINE double flaw_uniform(unsigned long long seed, unsigned long long tag, unsigned long long index)
{
  const unsigned long long key = splitmix64(splitmix64(seed) ^ splitmix64(tag * 0x100000001B3ULL + index));
  return (static_cast<double>(key >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

// The n lowest activation strains (ascending) of a particle of volume V:
// eps_l = (u_l / (k V))^{1/m}. Returns the number written (n, or 0 for
// invalid input).
PALPHA_INLINE int weibull_flaws(const WeibullParams &w, double V, unsigned long long seed, unsigned long long tag,
                                int n, double *eps)
{
  if (!(w.k > 0.0) || !(w.m > 0.0) || !(V > 0.0) || n <= 0) return 0;
  const double kv = w.k * V, inv_m = 1.0 / w.m;
  double u = 0.0;
  for (int l = 0; l < n; ++l) {
    u -= p_log(flaw_uniform(seed, tag, static_cast<unsigned long long>(l)));
    eps[l] = p_pow(u / kv, inv_m);
  }
  return n;
}

// Number of flaws active at strain eps: flaws never deactivate, so the count
// only grows from n_old (thresholds ascending).
PALPHA_INLINE int active_flaws(const double *eps_flaw, int n, int n_old, double eps)
{
  int a = n_old < 0 ? 0 : n_old;
  while (a < n && eps_flaw[a] <= eps) ++a;
  return a;
}

// Young's modulus from the bulk and shear moduli, E = 9 K mu / (3 K + mu).
// Without a shear modulus (mu = 0) the function returns E = 3 K, the modulus
// of a Poisson ratio of 0: then sigma/E is the linear strain of hydrostatic
// tension, P/(3K) (the mu -> 0 limit of the formula, E -> 0, would make any
// tension an infinite strain).
PALPHA_INLINE double youngs_modulus(double K, double mu)
{
  return mu > 0.0 ? 9.0 * K * mu / (3.0 * K + mu) : 3.0 * K;
}

// Local tensile strain of Benz & Asphaug (1994): sigma_1 is the largest
// principal stress of the stress that acts (already reduced by D), so the
// division by (1 - D) recovers the strain of the intact matrix. No tension,
// a fully damaged particle or an invalid modulus: 0.
PALPHA_INLINE double local_tensile_strain(double sigma1, double D, double E)
{
  if (!(sigma1 > 0.0) || !(E > 0.0) || !(D < 1.0)) return 0.0;
  const double eps = sigma1 / ((1.0 - D) * E);
  return eps == eps ? eps : 0.0;    // inf/inf: no information, no NaN
}

// Crack growth speed c_g = 0.4 c_L (Benz & Asphaug 1994, after Lawn & Wilshaw).
constexpr double CRACK_SPEED_FACTOR = 0.4;

// d(D^{1/3})/dt = n_act c_g / R_s.
PALPHA_INLINE double damage_rate_cbrt(int n_act, double c_g, double R_s)
{
  return (n_act > 0 && R_s > 0.0) ? n_act * c_g / R_s : 0.0;
}

// Cap of D^{1/3}: (n_act / n_tot)^{1/3}.
PALPHA_INLINE double damage_cap_cbrt(int n_act, int n_tot)
{
  if (n_tot <= 0 || n_act <= 0) return 0.0;
  return n_act >= n_tot ? 1.0 : p_pow(static_cast<double>(n_act) / n_tot, 1.0 / 3.0);
}

// One step of the growth law: the rate is constant while n_act is (it is
// updated once per step), so the step is exact; D^{1/3} never decreases and
// never passes its cap.
PALPHA_INLINE double damage_step_cbrt(double d_cbrt, int n_act, int n_tot, double c_g, double R_s, double dt)
{
  const double cap = damage_cap_cbrt(n_act, n_tot);
  const double next = d_cbrt + damage_rate_cbrt(n_act, c_g, R_s) * dt;
  const double capped = next < cap ? next : cap;
  return capped > d_cbrt ? capped : d_cbrt;
}

// Porous damage from the plastic distension: 0 at alpha0, 1 when fully
// compacted; 0 for a non-porous matrix (alpha0 <= 1).
PALPHA_INLINE double porous_damage(double alpha_p, double alpha0)
{
  if (!(alpha0 > 1.0)) return 0.0;
  const double d = 1.0 - (alpha_p - 1.0) / (alpha0 - 1.0);
  return !(d > 0.0) ? 0.0 : (d > 1.0 ? 1.0 : d);    // NaN (no state): no damage
}

// The damage that acts: tensile and porous damage added, at most 1.
PALPHA_INLINE double total_damage(double D_tensile, double D_porous)
{
  const double d = D_tensile + D_porous;
  return d < 1.0 ? (d > 0.0 ? d : 0.0) : 1.0;
}

// Pressure that acts: tension is carried by the undamaged fraction only.
// (+ 0.0: a fully damaged particle has P = +0, not -0)
PALPHA_INLINE double damaged_pressure(double P, double D) { return P < 0.0 ? (1.0 - D) * P + 0.0 : P; }

// Factor on the deviatoric stress in the force and the energy equation:
// (1 - D), or 1 for the Collins model, whose yield surface carries D.
PALPHA_INLINE double damaged_deviator_factor(const YieldParams &y, double D)
{
  return y.model == YIELD_COLLINS ? 1.0 : 1.0 - D;
}

}    // namespace palpha

#endif
