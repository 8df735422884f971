/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: plain-old-data parameter blocks passed by value or const
   reference to every physics function (host, Kokkos, CUDA, Python).
   Filled and validated on the host by src/PALPHA/host/material_io.h.
------------------------------------------------------------------------- */

#ifndef PALPHA_MATERIAL_H
#define PALPHA_MATERIAL_H

namespace palpha {

// Tillotson (1962) matrix EOS, SI units, names as in Melosh (1989) App. II and
// doc/physics.md, '1. Tillotson EOS' (alpha multiplies chi^2, beta chi).
// Cut-offs are explicit parameters; defaults are set by the host parser
// (doc/physics.md: eta_min = 0 off, P_min = -1e300 off,
// c_min = 0.01 sqrt(A/rho0)).
struct TillotsonParams {
  double rho0, A, B, E0, E_iv, E_cv, a, b, alpha, beta;
  double eta_min;    // tension limit: P < 0 is set to 0 for rho/rho0 < eta_min
  double P_min;      // pressure floor (Pa)
  double c_min;      // sound-speed floor (m/s)
};

enum CrushType : int { CRUSH_NONE = 0, CRUSH_QUADRATIC = 1, CRUSH_STEEP = 2 };

// P-alpha porosity (Jutzi et al. 2008, 2009). The last block holds
// quantities derived once on the host (palpha::derive_porosity) so that the
// per-particle kernels never recompute them.
struct PorosityParams {
  int crush;
  double alpha0, P_e, P_t, P_s, alpha_e, alpha_t, n1, n2, c_s0, c_e;
  // derived
  double K_s0;        // rho0 c_s0^2
  double h_slope;     // dh/dalpha of the elastic branch, (c_e - c_s0)/(c_s0 (alpha0 - 1))
  double alpha_pe;    // alpha_c(P_e): start of the plastic branch
  int elastic;        // 1 when c_e < c_s0 (elastic compaction branch active)
  int n1i, n2i;       // n1, n2 when they are integers in [1, 64] (then powers by multiplication), else 0
  double inv_dse, inv_dte;    // 1/(P_s - P_e), 1/(P_t - P_e)
  double inv_K_s0;            // 1/K_s0
  double phi_r, phi_lin, phi_b, phi_c;    // elastic potential constants (palpha_kernel.h)
};

// Yield of the matrix (strength_kernel.h: yield_strength). Y is a von
// Mises (uniaxial) stress, compared with sqrt(3 J2).
enum YieldModel : int { YIELD_NONE = 0, YIELD_VON_MISES = 1, YIELD_DRUCKER_PRAGER = 2, YIELD_COLLINS = 3 };

struct YieldParams {
  int model;        // YieldModel
  double Y0;        // von Mises: the yield stress; DP, Collins: the cohesion at P = 0 (Pa)
  double Y_M;       // DP, Collins: the limiting strength (Pa)
  double mu_f;      // Drucker-Prager friction coefficient
  double mu_i;      // Collins: intact friction coefficient
  double mu_d;      // Collins: damaged friction coefficient
  double E_melt;    // melt energy (J/kg), <= 0: no melt weakening
};

// Strength of the matrix: shear modulus and yield. mu = 0: hydrodynamic.
struct StrengthParams {
  double mu;           // shear modulus of the matrix (Pa)
  YieldParams yield;
};

// Weibull flaw distribution of the matrix (damage_kernel.h): n(eps) = k eps^m
// flaws per m^3 with an activation strain below eps. k = 0: no tensile damage.
struct WeibullParams {
  double k;    // m^-3
  double m;    // dimensionless, > 0
};

struct Material {
  TillotsonParams eos;
  PorosityParams por;
  StrengthParams str;
  WeibullParams weibull;
};

}    // namespace palpha

#endif
