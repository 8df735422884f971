/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: physics layer.

   Time-step criteria of the SPH integration and the validity of a
   particle state (doc/lammps/fix_sph_palpha.rst, "Time step", "Invalid
   states"). Each limit returns P_HUGE when it does not apply, so that the
   caller takes the minimum of all of them.
------------------------------------------------------------------------- */

#ifndef PALPHA_SPH_STEP_KERNEL_H
#define PALPHA_SPH_STEP_KERNEL_H

#include "palpha_macros.h"
#include "palpha_material.h"

namespace palpha {

// Courant limit from the largest signal rate of the last evaluation.
PALPHA_INLINE double signal_step(double cfl, double rate_max)
{
  return rate_max > 0.0 ? cfl * (1.0 / rate_max) : P_HUGE;
}

// Relative change of the density per step at most frac.
PALPHA_INLINE double density_step(double frac, double rho, double drho)
{
  return drho != 0.0 ? frac * rho / p_fabs(drho) : P_HUGE;
}

// Scale of e for cold material (e = 0 at rest), per material: 1e-3 A/rho0.
PALPHA_INLINE double energy_scale(const TillotsonParams &p) { return 1.0e-3 * p.A / p.rho0; }

// Change of e per step at most frac (|e| + escale).
PALPHA_INLINE double energy_step(double frac, double e, double escale, double de)
{
  return de != 0.0 ? frac * (p_fabs(e) + escale) / p_fabs(de) : P_HUGE;
}

// Change of alpha per step at most dalpha_max, from the largest rate of the last step.
PALPHA_INLINE double distension_step(double dalpha_max, double alpha_rate_max)
{
  return alpha_rate_max > 0.0 ? dalpha_max / alpha_rate_max : P_HUGE;
}

// Bounds of a Newtonian continuum, far beyond any state of the model (an
// impact at 100 km/s has e ~ 5e9 J/kg and stresses ~ 1e13 Pa): the speed of
// light for |v|, its square for |e| (the rest-mass energy per unit mass) and
// rho c^2 for each deviatoric stress component (the rest-mass energy per
// unit volume). A state beyond them is not physics but a blown-up
// integration or a value set by hand (1e300), and carried on it would
// overflow the forces before any finite check saw it.
constexpr double C_LIGHT = 299792458.0;    // m/s
constexpr double C_LIGHT2 = C_LIGHT * C_LIGHT;

// What is wrong with a particle state: 0 valid, 1 density (not finite or
// below RHO_TINY), 2 energy (not finite or |e| > c^2), 3 position (not
// finite), 4 velocity (not finite or |v| > c), 5 distension (not finite),
// 6 deviatoric stress (stress_defect).
enum StateDefect : int { STATE_OK = 0, STATE_RHO, STATE_E, STATE_X, STATE_V, STATE_ALPHA, STATE_S };

PALPHA_INLINE int state_defect(double rho, double e, const double *x, const double *v, const double *alpha,
                               const double *alpha_p)
{
  if (!p_isfinite(rho) || !(rho >= RHO_TINY)) return STATE_RHO;
  if (!(p_fabs(e) <= C_LIGHT2)) return STATE_E;
  if (!p_isfinite(x[0] + x[1] + x[2])) return STATE_X;
  // (a component above 1e154 overflows v.v to inf, which fails too)
  if (!(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] <= C_LIGHT2)) return STATE_V;
  if (alpha && !(p_isfinite(*alpha) && p_isfinite(*alpha_p))) return STATE_ALPHA;
  return STATE_OK;
}

// The deviatoric stress of a valid density: -1 if every component is finite
// with |S_ij| <= rho c^2, else the index of the first one that is not
// (xx yy zz xy xz yz).
PALPHA_INLINE int stress_defect(const double *S6, double rho)
{
  const double bound = rho * C_LIGHT2;
  for (int k = 0; k < 6; ++k)
    if (!(p_fabs(S6[k]) <= bound)) return k;
  return -1;
}

}    // namespace palpha

#endif
