// SPDX-License-Identifier: GPL-2.0-only
// SPDX-FileCopyrightText: 2026 lammps-palpha developers
// SPH building blocks (sph_kernel.h) against analytic properties: the cubic
// spline integrates to 1 in 1, 2 and 3 dimensions, its derivative matches a
// central difference, and the artificial viscosity acts only on approaching pairs.
#include "physics/smoothing_length_kernel.h"
#include "physics/sph_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace palpha;

namespace {
// integral of W over R^d by composite Simpson on [0, 2h] (W is piecewise cubic:
// exact up to round-off with the break at q = 1 on a node)
double kernel_integral(int dim, double h)
{
  const int n = 2000;    // even, multiple of 2 so that q = 1 is a node
  const double a = 0.0, b = 2.0 * h, dr = (b - a) / n;
  const double pi = 3.14159265358979323846;
  auto f = [&](double r) {
    const double w = cubic_spline_w(dim, r, h);
    if (dim == 1) return 2.0 * w;
    if (dim == 2) return 2.0 * pi * r * w;
    return 4.0 * pi * r * r * w;
  };
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * dr) * (i % 2 ? 4.0 : 2.0);
  return s * dr / 3.0;
}
}    // namespace

TEST(SphKernel, NormalisedInEveryDimension)
{
  // Simpson is exact for the cubic pieces: only round-off remains (1e-12)
  for (int dim = 1; dim <= 3; ++dim)
    for (double h : {1.0e-4, 0.37, 2.0}) EXPECT_NEAR(kernel_integral(dim, h), 1.0, 1e-12) << dim << " " << h;
}

TEST(SphKernel, DerivativeMatchesCentralDifference)
{
  const double h = 1.3e-4;
  for (int dim = 1; dim <= 3; ++dim)
    for (double q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
      const double r = q * h, d = 1e-6 * h;
      const double fd = (cubic_spline_w(dim, r + d, h) - cubic_spline_w(dim, r - d, h)) / (2 * d);
      // central difference error O(d^2 W''') ~ 1e-12 relative, plus cancellation ~1e-10
      EXPECT_NEAR(cubic_spline_dwdr(dim, r, h), fd, 1e-7 * std::fabs(fd) + 1e-9 * cubic_spline_norm(dim, h) / h);
    }
  EXPECT_EQ(cubic_spline_w(3, 2.0 * 1.3e-4, 1.3e-4), 0.0);
  EXPECT_EQ(cubic_spline_dwdr(3, 2.5e-4 * 1.3, 1.3e-4), 0.0);
}

TEST(SphKernel, ViscosityOnlyForApproachingPairs)
{
  const double e2h2 = 0.01 * 1e-4 * 1e-4;    // eps = 0.1
  const ArtificialViscosity recede = monaghan_viscosity(+1.0e-3, 1e-8, 1e-4, e2h2, 5e3, 5e3, 2700, 2700, 1, 2);
  EXPECT_EQ(recede.Pi, 0.0);
  const double vx = -2.0e-2, r2 = 1e-8, h = 1e-4;    // v_ij.x_ij < 0
  const ArtificialViscosity a = monaghan_viscosity(vx, r2, h, e2h2, 4e3, 6e3, 2000, 3000, 1.0, 2.0);
  const double mu = h * vx / (r2 + 0.01 * h * h);
  EXPECT_DOUBLE_EQ(a.mu, mu);
  EXPECT_DOUBLE_EQ(a.Pi, (-1.0 * 5e3 * mu + 2.0 * mu * mu) / 2500.0);
  EXPECT_GT(a.Pi, 0.0);
  // symmetric in i, j (momentum conservation needs Pi_ij = Pi_ji)
  const ArtificialViscosity b = monaghan_viscosity(vx, r2, h, e2h2, 6e3, 4e3, 3000, 2000, 1.0, 2.0);
  EXPECT_EQ(a.Pi, b.Pi);
  // time-step bound: h over the signal speed
  EXPECT_DOUBLE_EQ(1.0 / signal_rate(1.0 / h, 5e3, 0.0, 1.0, 2.0), h / (5e3 * 2.2));
  EXPECT_DOUBLE_EQ(signal_rate(1.0 / h, 5e3, -10.0, 1.0, 2.0), (5e3 * 2.2 + 24.0) / h);
}

TEST(SphKernel, PrecomputedConstantsGiveTheSameKernel)
{
  const CubicSpline k = cubic_spline(3, 1.3e-4);
  for (double q : {0.0, 0.3, 1.0, 1.7, 2.0, 2.5}) {
    const double r = q * 1.3e-4;
    EXPECT_DOUBLE_EQ(cubic_spline_dwdr(k, r), cubic_spline_dwdr(3, r, 1.3e-4));
    EXPECT_DOUBLE_EQ(cubic_spline_w(k, r), cubic_spline_w(3, r, 1.3e-4));
  }
}

// ---------------------------------------------------------------------------
// The pair terms (sph_pair_kernel.h) against the SPH equations written out
// here independently, in long double, from the formulas of
// doc/lammps/pair_sph_tillotson_palpha.rst ("Description").

#include "physics/sph_pair_kernel.h"
#include "physics/sph_step_kernel.h"

namespace {
struct Expect {
  long double f, drho_i, drho_j, de_i, de_j, signal;
};

Expect by_hand(long double h, long double eps, long double r, long double vdotx, long double mi, long double mj,
               long double rhoi, long double rhoj, long double ci, long double cj, long double Pi_, long double Pj,
               long double a, long double b)
{
  const long double pi = 3.14159265358979323846264338327950288L;
  const long double q = r / h, sig = 1.0L / (pi * h * h * h);    // 3-D M4 spline
  const long double dwdq = q < 1 ? sig * (-3.0L * q + 2.25L * q * q) : (q < 2 ? -0.75L * sig * (2 - q) * (2 - q) : 0);
  const long double gw = dwdq / h / r;
  long double Pi = 0, mu = 0;
  if (vdotx < 0) {
    mu = h * vdotx / (r * r + eps * eps * h * h);
    Pi = (-a * 0.5L * (ci + cj) * mu + b * mu * mu) / (0.5L * (rhoi + rhoj));
  }
  const long double ti = Pi_ / (rhoi * rhoi), tj = Pj / (rhoj * rhoj);
  Expect x;
  x.f = -mi * mj * (ti + tj + Pi) * gw;
  x.drho_i = mj * vdotx * gw;
  x.drho_j = mi * vdotx * gw;
  x.de_i = mj * (ti + 0.5L * Pi) * vdotx * gw;
  x.de_j = mi * (tj + 0.5L * Pi) * vdotx * gw;
  x.signal = mu < 0 ? ((ci > cj ? ci : cj) * (1 + 1.2L * a) + 1.2L * b * -mu) / h : 0;
  return x;
}
}    // namespace

TEST(SphPairTerms, MatchTheEquationsWrittenOut)
{
  // both kernel pieces (q < 1 and 1 <= q < 2), approaching and receding pairs
  const double h = 1.3e-4, eps = 0.1;
  const SphPairConst pc = sph_pair_const(3, h, eps);
  for (double q : {0.4, 0.95, 1.3, 1.9})
    for (double vdotx : {-3.0e-3, 2.0e-3}) {
      const double r = q * h;
      const SphParticle a = {1.2e-8, 2117.6, 4110.0, pressure_term(3.0e8, 2117.6)};
      const SphParticle b = {0.9e-8, 2300.0, 4600.0, pressure_term(-1.0e7, 2300.0)};
      const SphPairTerms t = sph_pair_hydro(pc, r * r, vdotx, a, b, 1.0, 2.0);
      const Expect x = by_hand(h, eps, r, vdotx, a.m, b.m, a.rho, b.rho, a.c, b.c, 3.0e8, -1.0e7, 1.0, 2.0);
      // same formulas in another order and precision: a few ulp of double
      const double tol = 1e-13;
      EXPECT_NEAR(t.fpair, static_cast<double>(x.f), tol * std::fabs(static_cast<double>(x.f))) << q;
      EXPECT_NEAR(t.drho_i, static_cast<double>(x.drho_i), tol * std::fabs(static_cast<double>(x.drho_i))) << q;
      EXPECT_NEAR(t.drho_j, static_cast<double>(x.drho_j), tol * std::fabs(static_cast<double>(x.drho_j))) << q;
      EXPECT_NEAR(t.de_i, static_cast<double>(x.de_i), tol * std::fabs(static_cast<double>(x.de_i))) << q;
      EXPECT_NEAR(t.de_j, static_cast<double>(x.de_j), tol * std::fabs(static_cast<double>(x.de_j))) << q;
      EXPECT_NEAR(t.signal, static_cast<double>(x.signal), tol * std::fabs(static_cast<double>(x.signal))) << q;
    }
}

TEST(SphPairTerms, RejectedStateContributesNoPressureAndSwapIsAntisymmetric)
{
  // pressure_term of a rejected state (P = 0) is 0 even for rho = 0 (no 0/0)
  EXPECT_EQ(pressure_term(0.0, 0.0), 0.0);
  const SphPairConst pc = sph_pair_const(3, 1.0e-4, 0.1);
  const SphParticle a = {1e-8, 2000.0, 4000.0, pressure_term(1e8, 2000.0)};
  const SphParticle b = {2e-8, 2500.0, 4500.0, pressure_term(2e8, 2500.0)};
  // swapping i and j reverses x_ij (same r2, same v_ij.x_ij): the force on
  // each particle is the same vector, so fpair is unchanged, and the
  // continuity and energy terms exchange places
  const SphPairTerms ab = sph_pair_hydro(pc, 1.2e-8, -1e-3, a, b, 1.0, 2.0);
  const SphPairTerms ba = sph_pair_hydro(pc, 1.2e-8, -1e-3, b, a, 1.0, 2.0);
  EXPECT_EQ(ab.fpair, ba.fpair);
  EXPECT_EQ(ab.drho_i, ba.drho_j);
  EXPECT_EQ(ab.de_i, ba.de_j);
  EXPECT_EQ(ab.signal, ba.signal);
}

TEST(SphStep, LimitsAndAbsentLimits)
{
  EXPECT_EQ(signal_step(0.3, 0.0), P_HUGE);
  EXPECT_DOUBLE_EQ(signal_step(0.3, 2.0e8), 0.3 / 2.0e8);
  EXPECT_EQ(density_step(0.02, 2000.0, 0.0), P_HUGE);
  EXPECT_DOUBLE_EQ(density_step(0.02, 2000.0, -4.0e9), 0.02 * 2000.0 / 4.0e9);
  TillotsonParams p{};
  p.rho0 = 2700.0;
  p.A = 7.52e10;
  EXPECT_DOUBLE_EQ(energy_scale(p), 1e-3 * 7.52e10 / 2700.0);
  EXPECT_DOUBLE_EQ(energy_step(0.2, -1.0e4, 2.0e4, 3.0e10), 0.2 * 3.0e4 / 3.0e10);
  EXPECT_EQ(distension_step(0.02, 0.0), P_HUGE);
  const double x[3] = {0, 0, 0}, bad[3] = {0, NAN, 0};
  const double a = 1.2, ap = 1.25, anan = NAN;
  EXPECT_EQ(state_defect(2000.0, 0.0, x, x, &a, &ap), STATE_OK);
  EXPECT_EQ(state_defect(0.0, 0.0, x, x, nullptr, nullptr), STATE_RHO);
  EXPECT_EQ(state_defect(1e-101, 0.0, x, x, nullptr, nullptr), STATE_RHO);
  EXPECT_EQ(state_defect(-5.0, 0.0, x, x, nullptr, nullptr), STATE_RHO);
  EXPECT_EQ(state_defect(2000.0, INFINITY, x, x, nullptr, nullptr), STATE_E);
  EXPECT_EQ(state_defect(2000.0, 0.0, bad, x, nullptr, nullptr), STATE_X);
  EXPECT_EQ(state_defect(2000.0, 0.0, x, bad, nullptr, nullptr), STATE_V);
  EXPECT_EQ(state_defect(2000.0, 0.0, x, x, &anan, &ap), STATE_ALPHA);
  // the Newtonian bounds: |v| <= c (also a component whose square overflows), |e| <= c^2
  const double c = 299792458.0;
  const double vc[3] = {0.6 * c, 0.0, 0.79 * c}, vfast[3] = {0.6 * c, 0.0, 0.81 * c}, vbig[3] = {1e200, 0, 0};
  EXPECT_EQ(state_defect(2000.0, 0.0, x, vc, nullptr, nullptr), STATE_OK);
  EXPECT_EQ(state_defect(2000.0, 0.0, x, vfast, nullptr, nullptr), STATE_V);
  EXPECT_EQ(state_defect(2000.0, 0.0, x, vbig, nullptr, nullptr), STATE_V);
  EXPECT_EQ(state_defect(2000.0, -0.99 * c * c, x, x, nullptr, nullptr), STATE_OK);
  EXPECT_EQ(state_defect(2000.0, 1.01 * c * c, x, x, nullptr, nullptr), STATE_E);
  // deviatoric stress: each component within rho c^2, finite
  double S[6] = {1e12, -1e12, 0.0, 3e11, 0.0, -2e11};
  EXPECT_EQ(stress_defect(S, 2000.0), -1);
  S[4] = -1.01 * 2000.0 * c * c;
  EXPECT_EQ(stress_defect(S, 2000.0), 4);
  S[4] = 0.0;
  S[0] = 1e300;
  EXPECT_EQ(stress_defect(S, 2000.0), 0);
  S[0] = 0.0;
  S[5] = NAN;
  EXPECT_EQ(stress_defect(S, 2000.0), 5);
}

// Balsara switch: the formula written out, and its two limits
TEST(Balsara, ShearCompressionAndRotation)
{
  const double c = 5000.0, hinv = 1.0 / 1.3e-4;
  // simple shear v_x = gamma y: div v = 0, |curl v| = gamma -> f = 0
  double L[9] = {0, 1.0e4, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(balsara_factor(L, c, hinv), 0.0);
  // rigid rotation about z: v = w x r -> L = [[0, -w, 0], [w, 0, 0], [0, 0, 0]]
  const double R[9] = {0, -3.0e3, 0, 3.0e3, 0, 0, 0, 0, 0};
  EXPECT_EQ(balsara_factor(R, c, hinv), 0.0);
  // isotropic compression L = -a I: f = 3a / (3a + eps c/h) -> 1
  // (a compression rate far above eps c/h ~ 4e3 1/s, the usual case in a shock)
  const double a = 1.0e6;
  const double Cmp[9] = {-a, 0, 0, 0, -a, 0, 0, 0, -a};
  EXPECT_DOUBLE_EQ(balsara_factor(Cmp, c, hinv), 3.0 * a / (3.0 * a + BALSARA_EPS * c * hinv));
  EXPECT_GT(balsara_factor(Cmp, c, hinv), 0.998);
  // uniaxial compression plus shear: |div| / (|div| + |curl| + eps c/h)
  const double M[9] = {-2.0e4, 3.0e4, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(balsara_factor(M, c, hinv), 2.0e4 / (2.0e4 + 3.0e4 + BALSARA_EPS * c * hinv));
  // at rest the eps term decides: f = 0; without information (c = 0, L = 0): full viscosity
  const double Z[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(balsara_factor(Z, c, hinv), 0.0);
  EXPECT_EQ(balsara_factor(Z, 0.0, hinv), 1.0);
  double N[9] = {NAN, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(balsara_factor(N, c, hinv), 1.0);
}

// Per-atom h (smoothing_length_kernel.h): h = K rho^(-1/d) is the exact
// integral of dh/dt = -(h/(d rho)) drho/dt. Checked against an RK4 solution
// of that ODE in long double along a density history that compresses 5x and
// expands 10x, in 1, 2 and 3 dimensions; the clamp is undone when rho returns.
TEST(SmoothingLength, ExactIntegralOfTheContinuityLaw)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double h0 = 1.3e-4, rho0 = 2700.0;
    const double K = palpha::smoothing_length_constant(dim, h0, rho0);
    EXPECT_NEAR(palpha::smoothing_length(dim, K, rho0, 0.0, 1.0), h0, 1e-18);
    // rho(t) = rho0 (1 + 4 sin^2(t)) then rho0 / (1 + 9 t'), integrated in t
    auto rho = [&](long double t) {
      return t < 1.0L ? rho0 * (1.0L + 4.0L * sinl(1.5L * t) * sinl(1.5L * t)) : rho0 * (1.0L + 4.0L * sinl(1.5L) * sinl(1.5L)) / (1.0L + 9.0L * (t - 1.0L));
    };
    auto drho = [&](long double t) {
      const long double e = 1e-7L;
      return (rho(t + e) - rho(t - e)) / (2.0L * e);
    };
    auto f = [&](long double t, long double h) { return -h / (dim * rho(t)) * drho(t); };
    long double h = h0, t = 0.0L;
    const int n = 20000;
    const long double dt = 2.0L / n;
    for (int k = 0; k < n; ++k, t += dt) {
      if (std::fabs(static_cast<double>(t - 1.0L)) < 0.5 * static_cast<double>(dt)) t = 1.0L;
      const long double k1 = f(t, h), k2 = f(t + dt / 2, h + dt / 2 * k1), k3 = f(t + dt / 2, h + dt / 2 * k2),
                        k4 = f(t + dt, h + dt * k3);
      h += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const double got = palpha::smoothing_length(dim, K, static_cast<double>(rho(2.0L)), 0.0, 1.0);
    // RK4 at 1e-4 steps of a smooth history (the central difference of rho
    // carries ~1e-9): 1e-8 relative
    EXPECT_NEAR(got / static_cast<double>(h), 1.0, 1e-8) << dim;
  }
  // h = eta (m/rho)^(1/d): eta times the particle spacing
  EXPECT_NEAR(palpha::smoothing_length(3, palpha::smoothing_length_constant_eta(3, 1.3, 2.7e-9), 2700.0, 0.0, 1.0),
              1.3e-4, 1e-16);
  EXPECT_NEAR(palpha::smoothing_length(2, palpha::smoothing_length_constant_eta(2, 1.2, 2.7e-5), 2700.0, 0.0, 1.0),
              1.2e-4, 1e-16);
}

TEST(SmoothingLength, BoundsAndInvalidStates)
{
  const double K = palpha::smoothing_length_constant(3, 1e-4, 1000.0);
  const double lo = 0.5e-4, hi = 2e-4;
  // compressed 27x: h/3 is below h_min; expanded 27x: 3h is above h_max
  EXPECT_EQ(palpha::smoothing_length(3, K, 27000.0, lo, hi), lo);
  EXPECT_EQ(palpha::smoothing_length(3, K, 1000.0 / 27.0, lo, hi), hi);
  // and back: the clamp leaves no trace (h is a function of rho)
  EXPECT_NEAR(palpha::smoothing_length(3, K, 1000.0, lo, hi), 1e-4, 1e-18);
  const double inf = HUGE_VAL, nan = std::nan("");
  for (double rho : {0.0, -1.0, 1e-300, nan, inf})
    EXPECT_EQ(palpha::smoothing_length(3, K, rho, lo, hi), hi) << rho;
  for (double k : {0.0, -1.0, nan, inf}) EXPECT_EQ(palpha::smoothing_length(3, k, 1000.0, lo, hi), hi) << k;
  EXPECT_EQ(palpha::pair_smoothing_length(1.0, 3.0), 2.0);
  // drift: displacement plus growth only (a shrinking h needs no rebuild)
  EXPECT_DOUBLE_EQ(palpha::neighbour_drift(3.0, 4.0, 0.0, 1.5, 1.0), 5.5);
  EXPECT_DOUBLE_EQ(palpha::neighbour_drift(3.0, 4.0, 0.0, 0.5, 1.0), 5.0);
}
