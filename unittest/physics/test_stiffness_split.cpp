// SPDX-License-Identifier: GPL-2.0-only
// SPDX-FileCopyrightText: 2026 lammps-palpha developers
// The stiffness split of the SPH pair (stiffness_split_kernel.h): the
// loading modulus against finite differences of the implicit P-alpha solve
// (an independent path: the solver never uses the rate form), the weights,
// and the pair's exact conservation with any weights.

#include "host/material_io.h"
#include "physics/alpha_solver_kernel.h"
#include "physics/sph_pair_kernel.h"
#include "physics/stiffness_split_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace palpha;

namespace {

Material load(const std::string &name)
{
  io::NamedMaterial nm;
  const std::string err = io::read_material(PALPHA_POTENTIALS_DIR "/porous.palpha", name, nm);
  EXPECT_TRUE(err.empty()) << err;
  return nm.mat;
}

// Bulk density at which the state (alpha, e) has bulk pressure P: bisection
// on P_s(alpha rho, e)/alpha, increasing in rho on the states used here.
double rho_at(const Material &m, double alpha, double e, double P)
{
  double lo = 0.5 * m.eos.rho0 / alpha, hi = 2.0 * m.eos.rho0 / alpha;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    double dPda;
    (porous_pressure(m, mid, e, alpha, dPda).P < P ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// rho dP/drho along the adiabat (de = P/rho^2 drho) by a forward difference
// of the implicit solve from the plastic distension alpha_p: compression
// from a state on the crush curve stays on it, so this is the loading path.
// Richardson on steps d and 2d removes the O(d) term.
double loading_modulus_fd(const Material &m, double rho, double e, double alpha_p, double d)
{
  auto P_at = [&](double dr) {
    const double r = rho * (1.0 + dr);
    const double PP = solve_alpha(m, rho, e, alpha_p, alpha_p, ALPHA_NEWTON, 1e-14, 100).P;
    const double en = e + PP / (rho * rho) * (r - rho);    // first-order adiabat: the O(d^2) term is in P's d^2
    return solve_alpha(m, r, en, alpha_p, alpha_p, ALPHA_NEWTON, 1e-14, 100).P;
  };
  const double P0 = P_at(0.0);
  const double k1 = (P_at(d) - P0) / d, k2 = (P_at(2.0 * d) - P0) / (2.0 * d);
  return 2.0 * k1 - k2;    // rho dP/drho = dP/d(dr)
}

}    // namespace

TEST(LoadingModulus, CrushCurveMatchesTheImplicitSolve)
{
  const Material m = load("porous_aluminium");
  int n = 0;
  for (double P : {1.5e8, 3.0e8, 5.0e8, 6.5e8}) {
    const double alpha = crush_alpha(m.por, P), e = 2.0e4;
    const double rho = rho_at(m, alpha, e, P);
    // the plastic distension of that state: its elastic curve unloaded to P = 0
    const double alpha_p = unloaded_alpha(m.por, alpha, P, m.por.alpha0);
    const AlphaSolve s = solve_alpha(m, rho, e, alpha_p, alpha, ALPHA_NEWTON, 1e-14, 100);
    ASSERT_NEAR(s.alpha, alpha, 1e-10) << P;    // the state lies on the crush curve
    const double K = loading_modulus(m, alpha, rho, e, s.P, 4000.0);
    const double Kfd = loading_modulus_fd(m, rho, e, alpha_p, 1e-6);
    // Richardson leaves O(d^2) = 1e-12 relative; the solve's 1e-14 in alpha, amplified by
    // 1/d = 1e6 in the difference, up to ~1e-7 of K: 1e-6 relative (seen: at most 5e-8)
    EXPECT_NEAR(K, Kfd, 1e-6 * Kfd) << "P = " << P;
    // the crush curve is far softer than the matrix (why the split exists):
    // at mid-crush below a tenth of rho_s0 c_s0^2
    if (P < 5.5e8) {
      EXPECT_LT(K, 0.1 * m.eos.rho0 * m.por.c_s0 * m.por.c_s0) << P;
    }
    ++n;
  }
  EXPECT_EQ(n, 4);
}

TEST(LoadingModulus, SolidMatrixIsTheAdiabaticModulus)
{
  const Material m = load("porous_aluminium");
  for (double eta : {1.0, 1.02, 1.1}) {
    const double rho = eta * m.eos.rho0, e = 1.0e5;
    const double P = tillotson(m.eos, rho, e).P;
    // central difference of the Tillotson P along the adiabat (no porosity at alpha = 1)
    const double d = 1e-5 * rho;
    auto Pt = [&](double dr) { return tillotson(m.eos, rho + dr, e + P / (rho * rho) * dr).P; };
    const double Kfd = rho * (Pt(d) - Pt(-d)) / (2.0 * d);
    const double K = loading_modulus(m, 1.0, rho, e, P, 5000.0);
    // central difference: O(d^2) = 1e-10 relative, and the round-off of P (1e-16) over
    // d = 1e-5 gives 1e-11: 1e-9 relative (seen: 2e-12)
    EXPECT_NEAR(K, Kfd, 1e-9 * Kfd) << eta;
  }
}

TEST(LoadingModulus, InvalidStatesGetTheFloor)
{
  const Material m = load("porous_aluminium");
  const double c = 4000.0, rho = 2000.0;
  const double floor = LOADING_MODULUS_FLOOR * rho * c * c;
  EXPECT_EQ(loading_modulus(m, 0.5, rho, 1e4, 1e8, c), floor);              // alpha < 1
  EXPECT_EQ(loading_modulus(m, 1.2, rho, std::nan(""), 1e8, c), floor);      // e not finite
  EXPECT_EQ(loading_modulus(m, 1.2, 0.0, 1e4, 1e8, c), 0.0);                 // rho = 0: floor 0
  EXPECT_GT(loading_modulus(m, 1.2, rho, 1e4, 1e8, c), floor);
}

TEST(SplitWeights, SumsLimitsAndGuards)
{
  SplitWeights w = stiffness_split_weights(3.0e10, 3.0e10);
  EXPECT_EQ(w.wi, 1.0);
  EXPECT_EQ(w.wj, 1.0);
  w = stiffness_split_weights(7.6e10, 2.5e9);    // compacted i, crushing j (ratio 30)
  EXPECT_NEAR(w.wi + w.wj, 2.0, 1e-15);
  EXPECT_NEAR(w.wi, 2.0 * 2.5e9 / (7.6e10 + 2.5e9), 1e-15);
  EXPECT_LT(w.wi, 0.07);
  w = stiffness_split_weights(0.0, 1.0);
  EXPECT_EQ(w.wi, 2.0);
  EXPECT_EQ(w.wj, 0.0);
  for (double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    w = stiffness_split_weights(bad, 1e10);
    EXPECT_EQ(w.wi, 1.0) << bad;
    EXPECT_EQ(w.wj, 1.0) << bad;
  }
  w = stiffness_split_weights(0.0, 0.0);
  EXPECT_EQ(w.wi, 1.0);
}

TEST(SplitPair, ConservesEnergyAndMomentumAndSendsStrainToTheSoftSide)
{
  const SphPairConst pc = sph_pair_const(3, 1.3e-4, 0.1);
  const SphParticle a = {1.2e-8, 2750.0, 5500.0, pressure_term(2.0e9, 2750.0)};    // compacted
  const SphParticle b = {1.2e-8, 2400.0, 4700.0, pressure_term(3.0e8, 2400.0)};    // crushing
  for (double vdotx : {-4.0e-2, 3.0e-2})
    for (double Ka : {7.6e10, 2.0e10, 2.5e9}) {
      const SplitWeights w = stiffness_split_weights(Ka, 2.5e9);
      SphPairTerms t = sph_pair_hydro(pc, 1.0e-8, vdotx, split_particle(a, w.wi), split_particle(b, w.wj), 1.0, 2.0);
      split_density_rates(t.drho_i, t.drho_j, w);
      // energy: the power of the pair force, f_i . v_i + f_j . v_j = fpair x_ij . v_ij, against
      // the internal energy it puts into the two particles; round-off of the sum of terms of
      // size |fpair vdotx|: 1e-14 of it
      const double power = t.fpair * vdotx, heat = a.m * t.de_i + b.m * t.de_j;
      EXPECT_NEAR(power + heat, 0.0, 1e-14 * std::fabs(power)) << vdotx << " " << Ka;
      // each particle's p dV is its own: de_i - Pi/2 term = (w_i P_i/rho_i^2)(drho_i / w_i) ...
      // i.e. the pressure part of de_i is P_i/rho_i^2 times its (weighted) density rate
      const double visc = 0.5 * t.Pi * b.m * vdotx * t.gw;
      EXPECT_NEAR(t.de_i - visc, a.prho2 * t.drho_i, 1e-13 * std::fabs(a.prho2 * t.drho_i)) << Ka;
      // equal moduli: the standard pair, bitwise
      if (Ka == 2.5e9) {
        const SphPairTerms s = sph_pair_hydro(pc, 1.0e-8, vdotx, a, b, 1.0, 2.0);
        EXPECT_EQ(s.fpair, t.fpair);
        EXPECT_EQ(s.drho_i, t.drho_i);
        EXPECT_EQ(s.de_j, t.de_j);
      }
      // the stiff side takes the compliance share of the pair's approach
      if (Ka == 7.6e10) {
        EXPECT_NEAR(t.drho_i / t.drho_j, w.wi / w.wj, 1e-13);
        EXPECT_LT(std::fabs(t.drho_i), 0.07 * std::fabs(t.drho_j));
      }
    }
}

TEST(Compacted, LastFractionOfTheCrush)
{
  const double a0 = 1.275;
  EXPECT_TRUE(is_compacted(true, 1.0, a0));
  EXPECT_TRUE(is_compacted(true, 1.0 + 0.049 * (a0 - 1.0), a0));
  EXPECT_FALSE(is_compacted(true, 1.0 + 0.051 * (a0 - 1.0), a0));
  EXPECT_FALSE(is_compacted(false, 1.0, a0));    // a solid type is never "compacted"
}

TEST(FrontPair, SplitAcrossTheFrontViscosityBehindIt)
{
  const double Kc = 7.6e10, Kp = 2.5e9;
  // across the front: split, no viscosity factor
  FrontPair p = front_pair(true, 8.0, true, false, Kc, Kp);
  EXPECT_EQ(p.w.wi, stiffness_split_weights(Kc, Kp).wi);
  EXPECT_EQ(p.visc, 1.0);
  // behind it: the factor, no split (two compacted particles: the standard share)
  p = front_pair(true, 8.0, true, true, Kc, 0.9 * Kc);
  EXPECT_EQ(p.w.wi, 1.0);
  EXPECT_EQ(p.visc, 8.0);
  // ahead of it (crushing and elastic precursor particles): neither
  p = front_pair(true, 8.0, false, false, 3.6e10, Kp);
  EXPECT_EQ(p.w.wi, 1.0);
  EXPECT_EQ(p.w.wj, 1.0);
  EXPECT_EQ(p.visc, 1.0);
  // split off
  p = front_pair(false, 8.0, true, false, Kc, Kp);
  EXPECT_EQ(p.w.wi, 1.0);
}
