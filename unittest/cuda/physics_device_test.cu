// SPDX-License-Identifier: GPL-2.0-only
// SPDX-FileCopyrightText: 2026 lammps-palpha developers
// Device build of the physics layer: one kernel calls every physics
// function; the host evaluates the same functions and compares. Built by
// nvcc in the test suite (physics_nvcc_build_*); the run test needs a GPU
// and reports "skipped" (exit 77) without one.

#include "host/material_io.h"
#include "physics/alpha_rate_kernel.h"
#include "physics/alpha_solver_kernel.h"
#include "physics/artificial_stress_kernel.h"
#include "physics/damage_kernel.h"
#include "physics/kernel_correction_kernel.h"
#include "physics/particle_eos_kernel.h"
#include "physics/smoothing_length_kernel.h"
#include "physics/sph_kernel.h"
#include "physics/sph_pair_kernel.h"
#include "physics/sph_step_kernel.h"
#include "physics/stiffness_split_kernel.h"
#include "physics/strength_kernel.h"

#include <cstdio>
#include <cmath>
#include <cuda_runtime.h>

using namespace palpha;

constexpr int NOUT = 78;

__host__ __device__ void evaluate_all(const Material &m, double rho, double e, double *o)
{
  const EosState r = tillotson_raw(m.eos, rho, e);
  const EosState s = tillotson(m.eos, rho, e);
  o[0] = r.P; o[1] = r.c2; o[2] = s.P; o[3] = tillotson_regime(m.eos, rho, e);
  o[4] = tillotson_input_ok(m.eos, rho, e);
  const double P = 0.5 * (m.por.P_e + m.por.P_s);
  double sl;
  o[5] = crush_alpha(m.por, P); o[6] = crush_slope(m.por, P); o[7] = crush_alpha_cont(m.por, P, sl);
  o[8] = elastic_slope(m.por, 1.2); o[9] = elastic_phi_diff(m.por, 1.2, 1.25);
  o[10] = elastic_alpha(m.por, 1.25, 1e7); o[11] = unloaded_alpha(m.por, 1.2, 1e7, m.por.alpha0);
  o[12] = virgin_alpha(m.por, P); o[13] = porous_sound_speed(m.por, 5000.0, 1.1);
  double dPda;
  o[14] = porous_pressure(m, rho, e, 1.1, dPda).P;
  const AlphaSolve a = solve_alpha(m, rho, e, m.por.alpha0, 0.0, ALPHA_NEWTON, 1e-12, 50);
  const AlphaSolve b = solve_alpha(m, rho, e, m.por.alpha0, 0.0, ALPHA_BISECTION, 1e-12, 50);
  const AlphaSolve c = solve_alpha(m, rho, e, m.por.alpha0, 0.0, ALPHA_PLAIN_NEWTON, 1e-12, 50);
  o[15] = a.alpha; o[16] = b.alpha; o[17] = c.alpha; o[18] = a.iterations;
  const AlphaRate ar = alpha_rate(m, 1.2, rho, e, 1.0, 10.0);
  o[19] = ar.alpha_dot;
  const AlphaRateStep st = alpha_rate_step(m, 1.2, 1.25, rho, e, 10.0, 1e3, 1e-3, 1e-3, 100);
  o[20] = st.alpha; o[21] = st.alpha_p;
  PorosityParams q = m.por;
  derive_porosity(q, m.eos.rho0);
  o[22] = q.alpha_pe; o[23] = p_isfinite(o[15]);
  // the per-particle pass and the per-pair terms of the LAMMPS styles
  ParticleEosIn in;
  in.rho = rho; in.e = e; in.alpha = m.por.alpha0; in.alpha_p = m.por.alpha0; in.rho_s = 0.0; in.alpha_dot = -1e3;
  const ParticleEos pi = particle_eos_update(m, EOS_IMPLICIT, ALPHA_NEWTON, in, 1e-9, 1e-12, 20);
  const ParticleEos pr = particle_eos_update(m, EOS_RATE, ALPHA_NEWTON, in, 1e-9, 1e-12, 20);
  SolveStats st2 = solve_stats_zero();
  solve_stats_add(st2, pi, 1, 7.0);
  SolveStats st3 = solve_stats_zero();
  solve_stats_join(st3, st2);
  o[24] = pi.P; o[25] = pr.P; o[26] = st3.iter_sum;
  const SphPairConst pc = sph_pair_const(3, 1.3e-4, 0.1);
  const SphParticle a1 = {1e-8, pi.alpha * rho / m.por.alpha0, pi.c, pressure_term(pi.P, rho)};
  const SphParticle a2 = {1.1e-8, rho, pr.c, pressure_term(pr.P, rho)};
  const SphPairTerms t = sph_pair_hydro(pc, 1.0e-8, -0.05 * (1.0 + e * 1e-9), a1, a2, 1.0, 2.0);
  o[27] = t.fpair; o[28] = t.drho_i; o[29] = t.de_j; o[30] = t.signal;
  o[31] = signal_step(0.3, t.signal); o[32] = density_step(0.02, rho, t.drho_i);
  o[33] = energy_step(0.2, e, energy_scale(m.eos), t.de_j);
  const double xv[3] = {0.0, 1.0, 2.0};
  o[34] = state_defect(rho, e, xv, xv, &in.alpha, &in.alpha_p);
  o[35] = cubic_spline_w(pc.kern, 1.0e-4);
  // strength
  const double L[9] = {1e3, 2e2 * (1.0 + e * 1e-9), -3e2, 5e1, -2e3, 4e2, 1e2, -6e1, 1.5e3};
  Sym3 eps;
  Skew3 w;
  strain_rate_rotation(L, eps, w);
  const Sym3 S{1e8, -2e8, 1e8, 3e7 * (rho / 2000.0), -1e7, 2e7};
  const Sym3 Sd = hooke_jaumann_rate(2.6e10, sym3_deviator(S), eps, w);
  o[36] = Sd.xx; o[37] = Sd.yz; o[38] = von_mises_stress(S);
  const YieldParams yp{YIELD_COLLINS, 1e7, 3.5e9, 0.0, 1.2, 0.6, 2e6};
  o[39] = yield_strength(yp, pi.P, e, 0.3);
  double fac;
  const Sym3 R = radial_return(sym3_deviator(S), 1e8, fac);
  o[40] = R.xy; o[41] = fac;
  double l1, l2, l3;
  sym3_eigenvalues(S, l1, l2, l3);
  o[42] = l3; o[43] = max_principal_stress(pi.P, S);
  const StrengthParams sp{2.6e10, yp};
  o[44] = yield_update(sp, sym3_deviator(S), pi.P, e, 1.2, 0.0).dplastic;
  o[45] = stress_term(S, rho).xy;
  // artificial stress
  double lam[3], V[9];
  sym3_eigen_jacobi(S, lam, V);
  o[46] = lam[0] + 2.0 * lam[1] + 3.0 * lam[2]; o[47] = V[1];
  const Sym3 Ra = artificial_stress_tensor(-1e8 * (1.0 + e * 1e-9), S, rho, 0.3);
  o[48] = Ra.xx; o[49] = Ra.yz;
  const double sp1 = particle_spacing(3, 1e-8, rho), sp2 = particle_spacing(2, 1e-6, rho);
  o[50] = sp1 + sp2;
  const double fn = artificial_stress_factor(pc.kern, pc.h, 1.2e-4, 1e-4, 1.1e-4, 4);
  o[51] = fn;
  const SphPairArtificialStress pas = sph_pair_artificial_stress(t.gw, 1e-4, 2e-5, -3e-5, 1.0, -2.0, 0.5, 1e-8,
                                                                 1.1e-8, Ra, R, fn);
  o[52] = pas.fy; o[53] = pas.de_j;
  // kernel correction
  Sym3 B = sym3_zero();
  correction_moment_add(B, 1e-8, t.gw, 1e-4, 2e-5, -3e-5);
  correction_moment_add(B, 1.1e-8, t.gw, -2e-5, 1e-4, 4e-5);
  correction_moment_add(B, 0.9e-8, t.gw, 3e-5, -1e-5, 1e-4);
  int ok;
  const Sym3 C = kernel_correction(3, B, rho, ok);
  o[54] = C.xy + ok;
  double det;
  o[55] = sym3_inverse(S, det).xz; o[56] = det;
  const SphPairCorrected pc2 = sph_pair_corrected(t.gw, t.Pi, 1e-4, 2e-5, -3e-5, 1.0, -2.0, 0.5, 1e-8, 1.1e-8,
                                                  a1.prho2, a2.prho2, stress_term(S, rho), sym3_zero(), C, C);
  o[57] = pc2.fx; o[58] = pc2.de_i;
  double Av[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  velocity_gradient_add(Av, 1e-8, 1.0, -2.0, 0.5, pc2.gix, pc2.giy, pc2.giz);
  o[59] = Av[5];
  double Lc[9];
  corrected_gradient(Av, C, 1.0 / rho, Lc);
  o[60] = Lc[2]; o[61] = balsara_factor(L, pi.c, 1.0e4);
  // damage: flaws keyed by a tag derived from the state, growth, effects
  double fl[4];
  const WeibullParams wp{1.0e29, 9.0};
  weibull_flaws(wp, 1e-9 * (1.0 + 1e-4 * e), 20261215ULL, static_cast<unsigned long long>(rho), 4, fl);
  o[62] = fl[0] + fl[3];
  const double E = youngs_modulus(m.eos.A, 2.6e10);
  const double eps_t = local_tensile_strain(max_principal_stress(-1e7, S), 0.2, E);
  const int na = active_flaws(fl, 4, 0, eps_t * 1e3);
  o[63] = eps_t + na;
  o[64] = damage_step_cbrt(0.1, na, 4, CRACK_SPEED_FACTOR * pi.c, 1.3e-4, 1e-9);
  o[65] = total_damage(0.3, porous_damage(1.2, m.por.alpha0 > 1.0 ? m.por.alpha0 : 1.275));
  o[66] = damaged_pressure(-1e7 * (1.0 + e * 1e-9), 0.4);
  o[67] = damaged_deviator_factor(m.str.yield, 0.25) + flaw_uniform(7ULL, 11ULL, 3ULL);
  // growth grady-kipp: the sampler (both branches), the step, the rate bound
  o[68] = poisson_count(0.05 * rho, 20261215ULL, static_cast<unsigned long long>(e), 512) +
      poisson_count(2.5, 3ULL, static_cast<unsigned long long>(rho), 0);
  CrackSums cs{2.0, 1e-6, 1e-12, 1e-18};
  crack_sums_grow(cs, 1e-7);
  double u = flaw_spacing(5ULL, 9ULL, 0), en = flaw_strain(u, wp.k * 1e-12, wp.m);
  o[69] = grady_kipp_step(cs, u, en, wp, 1e-12, 5ULL, static_cast<unsigned long long>(rho), 2e-3 * (1.0 + 1e-6 * e),
                          CRACK_SPEED_FACTOR * pi.c * 1e-9);
  o[70] = cs.n + cs.a3 * 1e18 + en;
  o[71] = grady_kipp_rate_cbrt(cs.n, CRACK_SPEED_FACTOR * pi.c, 1e-12) + grady_kipp_damage(cs.a3, 1e-12);
  // per-atom h (smoothing_length_kernel.h): the law in 2 and 3 dimensions, the pair length, the drift
  const double K3 = smoothing_length_constant(3, 1.3e-4, m.eos.rho0), K2 = smoothing_length_constant_eta(2, 1.3, 2.7e-5);
  o[72] = smoothing_length(3, K3, rho, 1e-5, 2e-4) + smoothing_length(2, K2, rho, 0.0, 1.0);
  o[73] = pair_smoothing_length(o[72], 1.3e-4) + neighbour_drift(1e-6 * e, 2e-6, -3e-6, o[72], 1.3e-4);
  // compaction fronts (stiffness_split_kernel.h): loading modulus, split weights, compacted flag
  const double Kl = loading_modulus(m, pi.alpha, rho, e, pi.P);
  const int fs = front_state(true, pi.alpha, m.por.alpha0);
  const FrontPair fp = front_pair(true, 8.0, fs, FRONT_COMPACTED - fs + FRONT_POROUS, Kl,
                                  m.eos.rho0 * m.por.c_s0 * m.por.c_s0);
  SphPairTerms ts = sph_pair_hydro(pc, 1.0e-8, -0.05, split_particle(a1, fp.w.wi), split_particle(a2, fp.w.wj),
                                   fp.visc, 2.0 * fp.visc);
  split_density_rates(ts.drho_i, ts.drho_j, fp.w);
  o[74] = Kl;
  o[75] = ts.fpair + ts.drho_j + ts.de_i;
  o[76] = fp.w.wi + 2.0 * fs;
  {
    const double S6[6] = {1e8 * (rho / 2000.0), -2e8, 1e8, e * 1e12, -1e7, 2e7};
    o[77] = stress_defect(S6, rho);
  }
}

__global__ void kernel(Material m, const double *rho, const double *e, double *out, int n)
{
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) evaluate_all(m, rho[i], e[i], out + NOUT * i);
}

int main()
{
  io::NamedMaterial nm;
  const std::string err = io::read_material(PALPHA_POTENTIALS_DIR "/porous.palpha", "porous_aluminium", nm);
  if (!err.empty()) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  const int n = 64;
  double rho[n], e[n], host[n * NOUT], dev[n * NOUT];
  for (int i = 0; i < n; ++i) {
    rho[i] = 1500.0 + 40.0 * i;
    e[i] = 1e3 * i * i;
    evaluate_all(nm.mat, rho[i], e[i], host + NOUT * i);
  }
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0) {
    std::printf("physics headers compiled and linked for the device; no CUDA device here, "
                "kernel launch skipped\n");
    return 77;
  }
  double *drho, *de, *dout;
  cudaMalloc(&drho, sizeof rho);
  cudaMalloc(&de, sizeof e);
  cudaMalloc(&dout, sizeof dev);
  cudaMemcpy(drho, rho, sizeof rho, cudaMemcpyHostToDevice);
  cudaMemcpy(de, e, sizeof e, cudaMemcpyHostToDevice);
  kernel<<<1, n>>>(nm.mat, drho, de, dout, n);
  if (cudaDeviceSynchronize() != cudaSuccess) {
    std::printf("kernel failed: %s\n", cudaGetErrorString(cudaGetLastError()));
    return 1;
  }
  cudaMemcpy(dev, dout, sizeof dev, cudaMemcpyDeviceToHost);
  int bad = 0;
  for (int k = 0; k < n * NOUT; ++k) {
    // device FMA contraction and libm differ from the host by a few ulp;
    // iteration counts and flags must agree exactly
    const double tol = 1e-11 * std::fabs(host[k]) + 1e-300;
    if (!(std::fabs(dev[k] - host[k]) <= tol)) {
      if (++bad < 10) std::printf("mismatch at %d/%d: host %.17g device %.17g\n", k / NOUT, k % NOUT, host[k], dev[k]);
    }
  }
  std::printf("%d of %d device values differ from the host\n", bad, n * NOUT);
  return bad ? 1 : 0;
}
