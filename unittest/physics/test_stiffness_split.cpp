// SPDX-License-Identifier: GPL-2.0-only
// SPDX-FileCopyrightText: 2026 lammps-palpha developers
// The stiffness split of the SPH pair (stiffness_split_kernel.h): the
// loading modulus against finite differences of the implicit P-alpha solve
// (an independent path: the solver never uses the rate form), the weights,
// and the pair's exact conservation with any weights.

#include "host/material_io.h"
#include "physics/alpha_solver_kernel.h"
#include "physics/kernel_correction_kernel.h"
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
    const double K = loading_modulus(m, alpha, rho, e, s.P);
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
    const double K = loading_modulus(m, 1.0, rho, e, P);
    // central difference: O(d^2) = 1e-10 relative, and the round-off of P (1e-16) over
    // d = 1e-5 gives 1e-11: 1e-9 relative (seen: 2e-12)
    EXPECT_NEAR(K, Kfd, 1e-9 * Kfd) << eta;
  }
}

TEST(LoadingModulus, SolvedStatesTakeThePlasticTangent)
{
  // the production path: alpha from the implicit solve, which ends a little below the crush
  // curve (measured: 3.5e-10 with Newton, 3.3e-9 with bisection at tol 1e-10); within
  // CRUSH_CURVE_MARGIN the modulus is the plastic one, not the elastic one (~25 times larger)
  const Material m = load("porous_aluminium");
  for (double tol : {1e-10, 1e-8})
    for (int method : {ALPHA_NEWTON, ALPHA_BISECTION})
      for (double P : {2.0e8, 4.0e8, 6.0e8}) {
        const double alpha = crush_alpha(m.por, P), e = 2.0e4;
        const double rho = rho_at(m, alpha, e, P);
        const double alpha_p = unloaded_alpha(m.por, alpha, P, m.por.alpha0);
        const AlphaSolve s = solve_alpha(m, rho, e, alpha_p, alpha_p, method, tol, 20);
        ASSERT_TRUE(s.converged) << method << " " << P;
        ASSERT_LT(std::fabs(s.alpha - crush_alpha(m.por, s.P)), CRUSH_CURVE_MARGIN) << method << " " << tol;
        const double K = loading_modulus(m, s.alpha, rho, e, s.P);
        const double Kfd = loading_modulus_fd(m, rho, e, alpha_p, 1e-6);
        // the solve's error in alpha (<= 3e-7) moves the tangent by about as much relative
        // (the crush slope is smooth away from P_s); the difference's own error is below 1e-6
        EXPECT_NEAR(K, Kfd, 1e-5 * Kfd) << method << " tol " << tol << " P = " << P;
      }
  // a state below the crush curve by more than the margin is elastic: the stiff tangent
  const double P = 4.0e8, e = 2.0e4, ac = crush_alpha(m.por, P);
  const double below = ac - 1e-4, near = ac - 0.5 * CRUSH_CURVE_MARGIN;
  EXPECT_GT(loading_modulus(m, below, rho_at(m, below, e, P), e, P),
            5.0 * loading_modulus(m, near, rho_at(m, near, e, P), e, P));
}

TEST(LoadingModulus, InvalidStatesGetTheFloor)
{
  const Material m = load("porous_aluminium");
  const double rho = 2000.0;
  const double floor = LOADING_MODULUS_FLOOR * m.eos.A;    // never 0: the weights stay in (0, 2)
  EXPECT_GT(floor, 0.0);
  EXPECT_EQ(loading_modulus(m, 0.5, rho, 1e4, 1e8), floor);              // alpha < 1
  EXPECT_EQ(loading_modulus(m, 1.2, rho, std::nan(""), 1e8), floor);      // e not finite
  EXPECT_EQ(loading_modulus(m, 1.2, 0.0, 1e4, 1e8), floor);               // rho = 0
  EXPECT_EQ(loading_modulus(m, 1.2, rho, 1e4, HUGE_VAL), floor);          // P not finite
  EXPECT_GT(loading_modulus(m, 1.2, rho, 1e4, 1e8), floor);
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

TEST(FrontState, LastFractionOfTheCrush)
{
  const double a0 = 1.275;
  EXPECT_EQ(front_state(true, 1.0, a0), FRONT_COMPACTED);
  EXPECT_EQ(front_state(true, 1.0 + 0.049 * (a0 - 1.0), a0), FRONT_COMPACTED);
  EXPECT_EQ(front_state(true, 1.0 + 0.051 * (a0 - 1.0), a0), FRONT_POROUS);
  EXPECT_EQ(front_state(false, 1.0, a0), FRONT_SOLID);    // a solid type is never part of a front
}

TEST(FrontPair, SplitAcrossTheFrontViscosityBehindIt)
{
  const double Kc = 7.6e10, Kp = 2.5e9, Ks = 1.6e11;
  // across the front (compacted - porous, either order): split, no viscosity factor
  for (int swap : {0, 1}) {
    const FrontPair p = swap ? front_pair(true, 8.0, FRONT_POROUS, FRONT_COMPACTED, Kp, Kc)
                             : front_pair(true, 8.0, FRONT_COMPACTED, FRONT_POROUS, Kc, Kp);
    const SplitWeights w = swap ? stiffness_split_weights(Kp, Kc) : stiffness_split_weights(Kc, Kp);
    EXPECT_EQ(p.w.wi, w.wi);
    EXPECT_EQ(p.w.wj, w.wj);
    EXPECT_NE(p.w.wi, 1.0);
    EXPECT_EQ(p.visc, 1.0);
  }
  // behind it: the factor, no split (two compacted particles: the standard share)
  FrontPair p = front_pair(true, 8.0, FRONT_COMPACTED, FRONT_COMPACTED, Kc, 0.9 * Kc);
  EXPECT_EQ(p.w.wi, 1.0);
  EXPECT_EQ(p.visc, 8.0);
  // ahead of it (crushing and elastic precursor particles), and a solid type against compacted
  // or porous material (an impactor): neither
  for (int sj : {FRONT_POROUS, FRONT_COMPACTED, FRONT_SOLID}) {
    p = front_pair(true, 8.0, sj == FRONT_POROUS ? FRONT_POROUS : FRONT_SOLID, sj, Ks, Kp);
    EXPECT_EQ(p.w.wi, 1.0) << sj;
    EXPECT_EQ(p.w.wj, 1.0) << sj;
    EXPECT_EQ(p.visc, 1.0) << sj;
  }
  // split off
  p = front_pair(false, 8.0, FRONT_COMPACTED, FRONT_POROUS, Kc, Kp);
  EXPECT_EQ(p.w.wi, 1.0);
}

TEST(SplitPair, CorrectedBranchConservesEnergyToo)
{
  // the kernel-correction pair (sph_pair_corrected) with the weighted pressure terms and
  // density rates, as the pair style calls it: force power + both particles' heat = 0, and each
  // particle's p dV is its own, for non-symmetric C_i != C_j and an oblique pair
  const SphPairConst pc = sph_pair_const(3, 1.3e-4, 0.1);
  const double dx = 9.0e-5, dy = 2.0e-5, dz = -3.0e-5, vx = -30.0, vy = 4.0, vz = 2.5;
  const double r2 = dx * dx + dy * dy + dz * dz, vdotx = vx * dx + vy * dy + vz * dz;
  const SphParticle a = {1.2e-8, 2750.0, 5500.0, pressure_term(2.0e9, 2750.0)};
  const SphParticle b = {1.1e-8, 2400.0, 4700.0, pressure_term(3.0e8, 2400.0)};
  const Sym3 Ci{1.1, 0.95, 1.02, 0.04, -0.03, 0.02}, Cj{0.9, 1.05, 0.97, -0.02, 0.05, 0.01};
  const SplitWeights w = stiffness_split_weights(7.6e10, 2.5e9);
  const SphParticle aw = split_particle(a, w.wi), bw = split_particle(b, w.wj);
  const SphPairTerms t = sph_pair_hydro(pc, r2, vdotx, aw, bw, 1.0, 2.0);
  SphPairCorrected c = sph_pair_corrected(t.gw, t.Pi, dx, dy, dz, vx, vy, vz, a.m, b.m, aw.prho2, bw.prho2,
                                          sym3_zero(), sym3_zero(), Ci, Cj);
  split_density_rates(c.drho_i, c.drho_j, w);
  const double power = c.fx * vx + c.fy * vy + c.fz * vz, heat = a.m * c.de_i + b.m * c.de_j;
  EXPECT_NEAR(power + heat, 0.0, 1e-14 * std::fabs(power));    // round-off of terms of size |power|
  const double visc = 0.5 * t.Pi * vdotx * t.gw;
  EXPECT_NEAR(c.de_i - b.m * visc, a.prho2 * c.drho_i, 1e-13 * std::fabs(a.prho2 * c.drho_i));
  EXPECT_NEAR(c.de_j - a.m * visc, b.prho2 * c.drho_j, 1e-13 * std::fabs(b.prho2 * c.drho_j));
}
