/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: physics layer.

   The stiffness split of an SPH pair (pair keyword `split stiffness`) and
   the compacted-material flag of `compacted_viscosity`: the two remedies of
   the ringing behind a compaction front (doc/lammps/validation.md, planar
   compaction, "What the ringing is").

   Why. Across a compaction front a compacted particle (solid branch, bulk
   modulus K ~ 76 GPa for aluminium) has crushing neighbours whose loading
   modulus is ~30 times smaller. The standard pair gives both particles of
   a pair the same share of the pair's approach (rho_i' += m_j v_ij.grad W),
   so the kernel hands part of the crush strain of the porous layers to the
   compacted ones within 2h; at the solid stiffness that share is a
   pressure spike (+40 % over the Rankine-Hugoniot plateau). Two springs in
   series share a displacement in proportion to their compliances 1/K; the
   split does the same with the pair's density rates:
     rho_i' += w_i m_j v_ij . grad_i W_ij,   w_i = 2 K_j / (K_i + K_j)
   (w_i + w_j = 2; w = 1 when K_i = K_j, the standard pair). The pressure
   force and the p dV work take the same weights,
     f_i = -m_i m_j (w_i P_i/rho_i^2 + w_j P_j/rho_j^2 + Pi_ij) grad_i W_ij,
     e_i' += m_j (w_i P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij,
   so the pair still conserves momentum (f_j = -f_i) and total energy
   exactly (the work of the pressure force equals the two p dV terms, for
   any weights), and each particle's internal energy changes by the p dV
   of its own density change. With impedances rho c in place of the moduli
   these are the weights of the interface pressure and velocity of the
   acoustic Riemann problem (Parshikov & Medin 2002, J. Comput. Phys. 180,
   358); for a quasi-static front the moduli are the right measure (doc/
   lammps/pair_sph_tillotson_palpha.rst, "Compaction fronts").

   The split acts on the pairs across the front only (front_pair below).
   K is the adiabatic loading modulus rho dP/drho along the path the state
   follows under compression: on the crush curve the plastic tangent of the
   P-alpha closure (alpha_rate with rho' = 1, e' = P/rho^2), on the elastic
   branch its tangent, at alpha = 1 the matrix rho c_s^2.
------------------------------------------------------------------------- */

#ifndef PALPHA_STIFFNESS_SPLIT_KERNEL_H
#define PALPHA_STIFFNESS_SPLIT_KERNEL_H

#include "alpha_rate_kernel.h"
#include "sph_pair_kernel.h"

namespace palpha {

// A loading modulus below this fraction of the material's Tillotson A (its
// linear bulk modulus) is raised to it: the crush tangent is never 0 for the
// closures of palpha_kernel.h, but a non-finite or non-positive value
// (rejected state, tension) must not give a weight of 0 or NaN.
constexpr double LOADING_MODULUS_FLOOR = 1.0e-4;

// How far below the crush curve (in alpha) a state still counts as on it.
// Elastic states lie below the curve, plastic ones on it; the implicit
// solve ends within F' tol of it on either side (F' = dF/dalpha ~ 30 for
// porous aluminium: 3e-9 below it with bisection at tol 1e-10, 3e-7 at tol
// 1e-8), the rate closure lags above it. A state within 1e-6 of the curve
// yields under any further compression, so its loading tangent is the
// plastic one.
constexpr double CRUSH_CURVE_MARGIN = 1.0e-6;

// Adiabatic loading modulus K = rho dP/drho of a particle in the state
// (alpha, rho, e) with pressure P: the rate form of the closure
// (alpha_rate) with rho' = 1, e' = P/rho^2, from the crush curve when the
// state lies on it (within CRUSH_CURVE_MARGIN).
PALPHA_INLINE double loading_modulus(const Material &m, double alpha, double rho, double e, double P)
{
  const double floor = LOADING_MODULUS_FLOOR * p_max(m.eos.A, 0.0);
  if (!(rho >= RHO_TINY) || !p_isfinite(rho) || !p_isfinite(e) || !p_isfinite(P) || !(alpha >= 1.0)) return floor;
  double a = alpha;
  if (P > m.por.P_e) {
    const double ac = crush_alpha(m.por, P);
    if (a < ac && a >= ac - CRUSH_CURVE_MARGIN) a = ac;
  }
  const AlphaRate r = alpha_rate(m, a, rho, e, 1.0, P / (rho * rho));
  const double K = rho * r.P_dot;
  return (p_isfinite(K) && K > floor) ? K : floor;
}

struct SplitWeights {
  double wi, wj;
};

// w_i = 2 K_j / (K_i + K_j), w_j = 2 K_i / (K_i + K_j); (1, 1) without a
// usable pair of moduli.
PALPHA_INLINE SplitWeights stiffness_split_weights(double Ki, double Kj)
{
  SplitWeights w;
  const double s = Ki + Kj;
  if (!(Ki >= 0.0 && Kj >= 0.0 && s > 0.0) || !p_isfinite(s)) {
    w.wi = w.wj = 1.0;
    return w;
  }
  w.wi = 2.0 * Kj / s;
  w.wj = 2.0 * Ki / s;
  return w;
}

// The particles' pair terms with the split: the particle's pressure term
// P/rho^2 carries its weight (force and p dV work), and so does its
// density rate. w = 1 is the standard pair.
PALPHA_INLINE SphParticle split_particle(SphParticle p, double w)
{
  p.prho2 *= w;
  return p;
}

PALPHA_INLINE void split_density_rates(double &drho_i, double &drho_j, const SplitWeights &w)
{
  drho_i *= w.wi;
  drho_j *= w.wj;
}

// Where a particle stands with respect to a compaction front: not porous
// (a solid type, or porosity off), porous and not compacted (elastic or
// crushing), or compacted: in the last COMPACTED_FRACTION of its crush,
// alpha - 1 <= 0.05 (alpha0 - 1). The fraction includes the particles that
// are about to reach alpha = 1, where the crush tangent already stiffens
// towards the matrix modulus (quadratic crush curve: d alpha/dP -> 0 at
// P_s); in the planar compaction any fraction from 0.02 to 0.1 gives the
// same envelope within 2 points, alpha = 1 alone 5 points more
// (doc/lammps/validation.md).
constexpr double COMPACTED_FRACTION = 0.05;

enum FrontState : int { FRONT_SOLID = 0, FRONT_POROUS = 1, FRONT_COMPACTED = 2 };

PALPHA_INLINE int front_state(bool porous, double alpha, double alpha0)
{
  if (!porous) return FRONT_SOLID;
  return alpha - 1.0 <= COMPACTED_FRACTION * (alpha0 - 1.0) + 1.0e-12 ? FRONT_COMPACTED : FRONT_POROUS;
}

// Which pairs the two keywords act on. The split: pairs of a compacted and
// a porous, not compacted particle, i.e. across the front, where the solid
// branch meets the crush. Elsewhere the tangent modulus is no measure of a
// pair's compliance: an elastic precursor sits at P_e, on the kink of the
// closure, stiff just below it and soft just above, and a split there
// holds the precursor particles back from crushing (measured: a partial
// compaction at 150 m/s, whose material never compacts, slows by 5 %); and
// a solid type (an impactor, a piston) is no part of the front. The
// viscosity factor: pairs of two compacted particles, behind the front.
struct FrontPair {
  SplitWeights w;
  double visc;    // factor on both viscosity coefficients
};

PALPHA_INLINE FrontPair front_pair(bool split, double visc_factor, int state_i, int state_j, double Ki, double Kj)
{
  FrontPair p;
  p.w.wi = p.w.wj = 1.0;
  const bool across = (state_i == FRONT_COMPACTED && state_j == FRONT_POROUS) ||
      (state_i == FRONT_POROUS && state_j == FRONT_COMPACTED);
  if (split && across) p.w = stiffness_split_weights(Ki, Kj);
  p.visc = (state_i == FRONT_COMPACTED && state_j == FRONT_COMPACTED) ? visc_factor : 1.0;
  return p;
}

}    // namespace palpha

#endif
