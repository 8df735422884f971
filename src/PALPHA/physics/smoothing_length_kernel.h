/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: physics layer.

   Per-particle smoothing length (pair_style ... h variable).

   h follows the particle's bulk density in d dimensions,
     dh/dt = -(h / (d rho)) drho/dt                       (Benz 1990; Monaghan 1992, sec. 9)
   whose exact integral along the particle's path is
     h = K rho^(-1/d),   K = h_0 rho_0^(1/d),             (the relation h = eta (m/rho)^(1/d)
                                                           with K = eta m^(1/d); Monaghan 2005)
   so that h is set from the integrated rho at every step instead of being
   integrated itself: no drift between h and rho, no time-step error of its
   own, and a clamp to [h_min, h_max] that is undone when rho returns
   (compaction, then release). A pair interacts with the mean
     h_ij = (h_i + h_j) / 2,
   a symmetric length, so grad_i W_ij(h_ij) stays antisymmetric and the pair
   forces conserve momentum exactly (doc/physics.md, "Variable smoothing
   length"); the support 2 h_ij = h_i + h_j is a sum of per-particle radii,
   which is what LAMMPS' size neighbour lists test (radius_i + radius_j + skin).
------------------------------------------------------------------------- */

#ifndef PALPHA_SMOOTHING_LENGTH_KERNEL_H
#define PALPHA_SMOOTHING_LENGTH_KERNEL_H

#include "palpha_macros.h"

namespace palpha {

// x^(1/d) for d = 1, 2, 3
PALPHA_INLINE double dim_root(int dim, double x)
{
  if (dim == 1) return x;
  if (dim == 2) return p_sqrt(x);
  return p_cbrt(x);
}

// K = h rho^(1/d) of a particle with smoothing length h at density rho
PALPHA_INLINE double smoothing_length_constant(int dim, double h, double rho)
{
  return h * dim_root(dim, rho);
}

// K = eta m^(1/d): h = eta (m/rho)^(1/d), eta times the particle spacing
PALPHA_INLINE double smoothing_length_constant_eta(int dim, double eta, double m)
{
  return eta * dim_root(dim, m);
}

// h = K rho^(-1/d) clamped to [h_min, h_max]. A density or constant
// outside the valid states (rho < RHO_TINY, non-finite, K <= 0) gives
// h_max, a defined length: fix sph/palpha stops a run whose density is
// invalid, and nothing here returns NaN into the neighbour list.
PALPHA_INLINE double smoothing_length(int dim, double K, double rho, double h_min, double h_max)
{
  if (!(rho >= RHO_TINY) || !p_isfinite(rho) || !(K > 0.0) || !p_isfinite(K)) return h_max;
  const double h = K / dim_root(dim, rho);
  if (!(h < h_max)) return h_max;    // also h = +Inf
  return h > h_min ? h : h_min;
}

// the smoothing length of a pair (its support is 2 h_ij = h_i + h_j)
PALPHA_INLINE double pair_smoothing_length(double hi, double hj) { return 0.5 * (hi + hj); }

// How far a particle has eaten into the skin of the neighbour list since
// the list was built: its displacement plus the growth of its radius h.
// A pair with r < h_i + h_j is in a size list built with radii h_b and
// skin s as long as drift_i + drift_j + (change of the periodic images) <= s
// (triangle inequality on r and h_k <= h_b,k + max(0, h_k - h_b,k)).
PALPHA_INLINE double neighbour_drift(double dx, double dy, double dz, double h, double h_build)
{
  const double grow = h - h_build;
  return p_sqrt(dx * dx + dy * dy + dz * dz) + (grow > 0.0 ? grow : 0.0);
}

}    // namespace palpha

#endif
