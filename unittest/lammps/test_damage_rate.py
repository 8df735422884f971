# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Dynamic strength of a uniformly stretched body: fix sph/damage growth grady-kipp
(doc/lammps/fix_sph_damage.rst; doc/physics.md, "8. Damage").

A periodic box of 8^3 basalt atoms expands at the true strain rate R in all three
directions (fix deform erate with remap v and the matching linear velocity field:
no wave, every atom sees the same strain). The peak of the mean tensile stress is
measured at five rates over two decades, 1e5 to 1e7 /s.

References, both independent of the code under test:
- Grady & Kipp (1980): with flaws n(eps) = k eps^m and cracks that relieve spheres
  of radius c_g t, the peak stress of a body stretched at a constant rate scales as
  R^{3/(m+3)} (also Melosh, Ryan & Asphaug 1992). The log-log slope of the measured
  peaks must be within 10 % of 3/(m+3) (the test of issue 9).
- The expected damage of the Grady-Kipp law, summed here over the activation steps
  (E[D_n] = (4 pi/3) sum_s k d(eps_s^m) a(s, n)^3, a(s, n) = sum of 0.4 c dt from
  step s to n), with the strain eps = -P/(3 rho c^2) of the same expansion without
  the damage fix (the load history: the EOS is tested elsewhere; what is tested here
  is the flaw process, the growth law and the stress they leave). The measured peak
  must match sigma_u (1 - E[D]) at its peak within 1 % at every rate (D of the
  step before: the pair reads the damage in its force evaluation).

The default growth benz-asphaug fails this test (bench/damage_rate.py: slopes 0.08 to
0.68 between neighbouring rates, 0.47 fitted over the same rates; its 16-flaw cap
saturates; doc/lammps/validation.md, "Dynamic strength")."""

import math
import os

import numpy as np
import pytest

from conftest import POTENTIALS, thermo_rows

K_W, M_W = 4.0e35, 9.0       # Weibull k (m^-3) and m of the bundled basalt (potentials/solids.palpha)
DX, H, N = 1.0e-4, 1.3e-4, 8
RHO0, A_TIL = 2700.0, 2.67e10
RATES = [float(r) for r in np.logspace(5.0, 7.0, 5)]
STEPS_PER_TP = 400          # dt = t_p / 400: the activation lag (at most one step)
                            # changes the peak by < 0.1 % (radii ~ c t_p / 4 >> c dt)


def gk_peak_time(R):
    """Grady & Kipp's closed form for a linear strain R t and a constant c_g:
    D = 8 pi c_g^3 k R^m t^(m+3) / ((m+1)(m+2)(m+3)), peak of t (1 - D) at
    D = 1/(m+4). Used only to choose the time step and the run length."""
    cg = 0.4 * math.sqrt(A_TIL / RHO0)
    alpha = 8.0 * math.pi * cg ** 3 * K_W / ((M_W + 1) * (M_W + 2) * (M_W + 3))
    return (1.0 / (alpha * R ** M_W * (M_W + 4))) ** (1.0 / (M_W + 3))


def material(path):
    """The bundled basalt as it is: Tillotson and Weibull values of Benz & Asphaug (1999)."""
    path.write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())


def scene(R, dt, nsteps, damage, growth="grady-kipp", seed=777):
    c = N * DX / 2
    dmg = f"fix dmg all sph/damage seed {seed} growth {growth}" if damage else ""
    dcol = "f_dmg[3]" if damage else "c_pm[2]"
    return f"""
units si
atom_style atomic
boundary p p p
atom_modify map array
lattice sc {DX!r} origin 0.5 0.5 0.5
region box block 0 {N} 0 {N} 0 {N}
create_box 1 box
create_atoms 1 box
mass 1 {RHO0 * DX ** 3!r}
neighbor {0.4 * DX!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity none
pair_coeff * * basalt.palpha basalt
pair_coeff * * h {H!r}
fix integrate all sph/palpha adapt no
{dmg}
variable vx atom {R!r}*(x-{c!r})
variable vy atom {R!r}*(y-{c!r})
variable vz atom {R!r}*(z-{c!r})
velocity all set v_vx v_vy v_vz
fix box all deform 1 x erate {R!r} y erate {R!r} z erate {R!r} remap v
compute st all sph/palpha/atom pressure rho sound
compute pm all reduce ave c_st[1] c_st[2] c_st[3]
compute pr all reduce max c_st[1]
compute pn all reduce min c_st[1]
timestep {dt!r}
thermo_style custom step time c_pm[1] c_pm[2] c_pm[3] {dcol} c_pr c_pn
thermo_modify format float %.15g
thermo 1
run {nsteps}
"""


def expected_damage(P_u, rho, c, dt):
    """E[D_n] of the Grady-Kipp law over the steps: the flaws passed in step s
    (k d(eps^m) per unit volume) grow from step s on by 0.4 c dt per step."""
    eps = np.maximum.accumulate(np.maximum(-P_u / (3.0 * rho * c * c), 0.0))
    dlam = np.diff(K_W * eps ** M_W, prepend=0.0)
    grow = 0.4 * c * dt
    out = np.empty_like(eps)
    for n in range(len(eps)):
        a = np.cumsum(grow[: n + 1][::-1])[::-1]    # a(s, n) for s = 0..n
        out[n] = 4.0 * math.pi / 3.0 * np.sum(dlam[: n + 1] * a ** 3)
    return out


@pytest.fixture(scope="module")
def runs(lammps, tmp_path_factory):
    base = tmp_path_factory.mktemp("damage_rate")
    material(base / "basalt.palpha")
    out = {}
    for R in RATES:
        tp = gk_peak_time(R)
        dt = tp / STEPS_PER_TP
        n = int(1.3 * STEPS_PER_TP)
        for damage in (True, False):
            d = base / f"R{R:.3g}_{'d' if damage else 'u'}"
            d.mkdir()
            (d / "basalt.palpha").write_text((base / "basalt.palpha").read_text())
            rc, log = lammps.run(scene(R, dt, n, damage), str(d))
            assert rc == 0, log[-3000:]
            out[(R, damage)] = (thermo_rows(log), dt)
    return out


def test_expansion_is_uniform(runs):
    """Under fix deform remap v every atom has the same pressure (the images
    across the periodic boundaries carry the box's velocity: without it the
    relative spread was 47)."""
    for R in RATES:
        a, _ = runs[(R, False)]
        spread = np.max(np.abs(a[1:, 6] - a[1:, 7]) / np.abs(a[1:, 2]))
        assert spread < 1e-3, f"R = {R:.3g}: pressure spread {spread:.2e} of the mean"


def test_peak_stress_follows_grady_kipp(runs):
    peaks, refs = [], []
    for R in RATES:
        a, dt = runs[(R, True)]
        u, _ = runs[(R, False)]
        assert len(a) == len(u)
        sigma = -a[:, 2]
        i = int(np.argmax(sigma))
        assert 0 < i < len(a) - 1, f"R = {R:.3g}: no peak inside the run"
        ED = expected_damage(u[:, 2], u[:, 3], u[:, 4], dt)    # P, rho, c
        # the pressure of step n acts with the damage of step n - 1 (the pair reads
        # D in the force evaluation, the fix updates it at the end of the step)
        sigma_ref = -u[:, 2] * (1.0 - np.concatenate(([0.0], ED[:-1])))
        j = int(np.argmax(sigma_ref))
        peaks.append(sigma[i])
        refs.append(sigma_ref[j])
        # 1 %: the spread of the peak over flaw seeds is 0.25 % at the lowest rate
        # (5 seeds), the energy of the damaged run changes P_u by < 0.1 %
        assert sigma[i] == pytest.approx(sigma_ref[j], rel=0.01), f"R = {R:.3g}"
        # the mean damage at the peak against E[D] there (sampling spread of the
        # 512 atoms' damage: 1.3 % over seeds; Grady-Kipp's D at the peak is
        # 1/(m+4) = 0.077 for a linear load)
        assert a[i, 5] == pytest.approx(ED[i], rel=0.05), f"R = {R:.3g}"
    slope = np.polyfit(np.log(RATES), np.log(peaks), 1)[0]
    slope_ref = np.polyfit(np.log(RATES), np.log(refs), 1)[0]
    theory = 3.0 / (M_W + 3.0)
    print(f"slope {slope:.4f}, reference {slope_ref:.4f}, Grady-Kipp {theory:.4f}")
    assert abs(slope / theory - 1.0) < 0.10
    # below 3/(m+3) by the Tillotson softening in tension (the peak strain grows
    # from 0.36 % to 1.1 %, c_L falls); the independent sum has it too
    assert slope == pytest.approx(slope_ref, rel=0.01)
