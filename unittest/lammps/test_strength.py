# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Strength in the LAMMPS styles: elastic waves against the analytic speed
and amplitude, conservation with non-central forces, restart and MPI ranks
with the stress fields, and `strength no` equal to a hydrodynamic material.

The materials are written by the tests (the bundled files carry no strength
parameters yet): Tillotson aluminium of potentials/solids.palpha plus a
shear modulus of 26 GPa and, where named, von Mises yield."""

import math
import os

import numpy as np
import pytest

from conftest import POTENTIALS, block_scene, last_thermo, read_dump, restart_pair

RHO0, A, MU = 2700.0, 7.52e10, 2.6e10
# Tillotson at rest: dP/drho = A/rho0, so the bulk modulus is A
C_L = math.sqrt((A + 4.0 * MU / 3.0) / RHO0)


def material(path, name="al_strong", extra="  shear_modulus 2.6e10\n  yield none\n"):
    text = open(os.path.join(POTENTIALS, "solids.palpha")).read()
    i = text.index("material aluminium")
    block = text[i:text.index("\nend", i)].replace("material aluminium", f"material {name}")
    path.write_text("# DATE: 2026-12-15 UNITS: si CONTRIBUTOR: tests CITATION: Melosh (1989) + test values\n"
                    + block + "\n" + extra + "end\n")


BAR = """
units si
atom_style atomic
boundary f p p
atom_modify map array
variable dx equal {dx}
lattice sc ${{dx}} origin 0.5 0.5 0.5
region box block 0 {n} 0 4 0 4
create_box 1 box
create_atoms 1 box
mass 1 $({rho0}*v_dx^3)
region pist block 0 10 0 4 0 4
group piston region pist
neighbor $(0.3*v_dx) bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity none
pair_coeff * * al.palpha {name}
pair_coeff * * h $(1.3*v_dx)
fix integrate all sph/palpha
velocity piston set {up} 0 0 units box
fix drive piston setforce 0 0 0
compute st all sph/palpha/atom pressure sxx
variable t equal time
fix stop all halt 1 v_t >= {t1} error continue
run 100000
write_dump all custom p1.dump id x vx c_st[1] c_st[2] modify sort id time yes format float %.12g
unfix stop
fix stop all halt 1 v_t >= {t2} error continue
run 100000
write_dump all custom p2.dump id x vx c_st[1] c_st[2] modify sort id time yes format float %.12g
"""


def variable_h(text):
    """BAR with per-atom h (the strength tests rerun with h variable, issue 10):
    atom_style sphere, per-atom mass, h_max 1.5 h."""
    text = text.replace("atom_style atomic", "atom_style sphere").replace("mass 1 $(", "set type 1 mass $(")
    return text.replace("pair_style sph/tillotson/palpha porosity none",
                        "pair_style sph/tillotson/palpha porosity none h variable h_max $(1.95*v_dx)")


def profile(path, dx):
    d = read_dump(str(path))
    layer = np.round(d["x"] / dx - 0.5).astype(int)
    ls = np.unique(layer)
    mean = lambda a: np.array([a[layer == k].mean() for k in ls])    # noqa: E731
    return d["time"], mean(d["x"]), mean(d["vx"]), mean(-d["c_st[1]"] + d["c_st[2]"])


def front(xs, v, level):
    """Position where the layer-averaged velocity last falls through `level` (linear interpolation)."""
    i = np.where(v >= level)[0].max()
    return xs[i] + (level - v[i]) * (xs[i + 1] - xs[i]) / (v[i + 1] - v[i])


@pytest.mark.parametrize("hmode", ["fixed", "variable"])
def test_elastic_wave_speed_and_amplitude(lammps, tmp_path, hmode):
    # A piston at 2 m/s into aluminium with a shear modulus and no yield:
    # one elastic wave at c_L = sqrt((K + 4 mu/3)/rho0) carrying
    # sigma_xx = -rho0 c_L u_p (uniaxial strain). The same bands with per-atom h.
    material(tmp_path / "al.palpha")
    up, dx = 2.0, 1.0e-4
    text = BAR.format(dx=dx, n=300, rho0=RHO0, name="al_strong", up=up, t1=1.5e-6, t2=3.0e-6)
    rc, log = lammps.run(variable_h(text) if hmode == "variable" else text, str(tmp_path))
    assert rc == 0, log[-3000:]
    assert "strength yes" in log and "shear modulus 2.6e+10 Pa, yield none (elastic)" in log
    t1, x1, v1, _ = profile(tmp_path / "p1.dump", dx)
    t2, x2, v2, s2 = profile(tmp_path / "p2.dump", dx)
    # the speed from the half-amplitude point at two times (the start-up
    # offset of the front cancels): within 1 % of c_L, the band of the
    # planar-compaction test (uncorrected SPH on a lattice: ~0.6 % here)
    U = (front(x2, v2, 0.5 * up) - front(x1, v1, 0.5 * up)) / (t2 - t1)
    assert abs(U / C_L - 1.0) < 0.01, (U, C_L)
    # amplitude on the plateau behind the front: within 1 % (measured 0.01 %)
    xf = front(x2, v2, 0.5 * up)
    x0 = 10 * dx
    sel = (x2 > x0 + 0.3 * (xf - x0)) & (x2 < x0 + 0.8 * (xf - x0))
    assert abs(s2[sel].mean() / (-RHO0 * C_L * up) - 1.0) < 0.01, (s2[sel].mean(), -RHO0 * C_L * up)
    # no deviatoric stress would give the bulk speed sqrt(A/rho0) instead: 17 % lower
    assert U > 1.1 * math.sqrt(A / RHO0)


def colliding(strength_keys, fix_args="", closure="none", boundary="f p p"):
    text = block_scene(closure=closure, material="aluminium", file="al.palpha", boundary=boundary,
                       velocity="velocity a set 50.0 0.0 0.0 units box\nvelocity b set -50.0 0.0 0.0 units box",
                       fix_args=fix_args)
    return text.replace("pair_coeff * * al.palpha aluminium aluminium", "pair_coeff * * al.palpha al_strong al_strong")


def test_momentum_exact_and_energy_bounded_with_strength(lammps, tmp_path):
    # two aluminium blocks colliding at +-50 m/s, von Mises yield: the
    # stress forces are not central, but each pair's are equal and opposite
    material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n")
    text = colliding("") + """
compute st all sph/palpha/atom von_mises yielded
compute vm all reduce max c_st[1]
compute ny all reduce sum c_st[2]
variable px equal mass(all)*vcm(all,x)
variable eint atom mass*d_palpha_e
compute eint all reduce sum v_eint
thermo 50
thermo_style custom step time ke c_eint v_px c_vm c_ny
thermo_modify format float %.15g
run 400
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    rows = last_thermo(log, ("Step",))
    first, last = rows[0], rows[-1]
    pscale = first["KinEng"] * 2.0 / 50.0    # sum |p_i| = 2 KE / |v|
    # round-off of ~1e3 steps: 1e-12 of sum |p_i|, as the hydrodynamic test
    assert abs(last["v_px"] - first["v_px"]) <= 1e-12 * pscale, (first["v_px"], last["v_px"])
    # the impact stress (~rho c_L du ~ 8.6e8 Pa) exceeds Y0: the material yielded,
    # and the von Mises stress never exceeds Y0 after the return (round-off)
    assert max(r["c_vm"] for r in rows) <= 2.76e8 * (1.0 + 1e-12)
    assert max(r["c_ny"] for r in rows) > 0
    # total energy: the stress work and the S:eps_dot/rho heating balance up to
    # the time-integration error (second order, like the hydrodynamic test:
    # < 2e-3 of the initial kinetic energy there)
    e0 = first["KinEng"] + first["c_eint"]
    assert abs(last["KinEng"] + last["c_eint"] - e0) < 5e-3 * first["KinEng"], (first, last)


FIELDS = ("x", "vx", "d_palpha_rho", "d_palpha_e", "d_palpha_sxx", "d_palpha_sxy", "d_palpha_eps_p")
DUMP = "write_dump all custom {name} id " + " ".join(FIELDS) + " modify sort id time yes format float %.17g\n"


def test_restart_continues_bitwise_with_strength(lammps, tmp_path):
    material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n")
    base = colliding("").replace("neigh_modify every 1 delay 0 check yes", "neigh_modify every 1 delay 0 check no")
    base = base.replace("atom_modify map array", "atom_modify map array sort 0 0.0")
    a, b = restart_pair(lammps, base, 100, str(tmp_path), DUMP, files=(str(tmp_path / "al.palpha"),))
    assert np.max(np.abs(a["d_palpha_sxx"])) > 1e7    # the stress is really there
    for f in FIELDS:
        assert np.array_equal(a[f], b[f]), (f, np.max(np.abs(a[f] - b[f])))


def test_ranks_agree_with_strength(lammps, tmp_path):
    material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n")
    res = {}
    for n in (1, 2):
        d = tmp_path / f"np{n}"
        d.mkdir()
        (d / "al.palpha").write_text((tmp_path / "al.palpha").read_text())
        text = (colliding("") + "write_dump all custom start.dump id x y z modify sort id format float %.17g\n"
                + "run 150\n" + DUMP.format(name="end.dump"))
        rc, log = lammps.run(text, str(d), nprocs=n)
        assert rc == 0, log[-2000:]
        s = read_dump(str(d / "start.dump"))
        e = read_dump(str(d / "end.dump"))
        site = np.round(np.stack([s["x"], s["y"], s["z"]], axis=1) / 2.0e-4, 3)
        order = np.lexsort(site.T[::-1])
        res[n] = {f: e[f][order] for f in FIELDS}
    for f in FIELDS:
        a, b = res[1][f], res[2][f]
        # the shear components are round-off noise in this planar collision
        # (~1e-6 Pa): they are compared on the scale of the stress, not their own
        ref = res[1]["d_palpha_sxx"] if f in ("d_palpha_sxy",) else a
        scale = max(np.max(np.abs(ref)), 1e-30)
        # summation order only (ghost S sent, velocity-gradient sums returned): 1e-9 of the field
        assert np.max(np.abs(a - b)) <= 1e-9 * scale, (f, np.max(np.abs(a - b)), scale)


def test_strength_no_is_the_hydrodynamic_material(lammps, tmp_path):
    # `strength no` with a shear modulus in the file runs the same arithmetic
    # as a file without one: bitwise equal, and no stress fields exist
    material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n")
    plain = tmp_path / "plain"
    plain.mkdir()
    material(plain / "al.palpha", extra="")
    off = tmp_path / "off"
    off.mkdir()
    (off / "al.palpha").write_text((tmp_path / "al.palpha").read_text())
    dump = "write_dump all custom end.dump id x vx d_palpha_rho d_palpha_e modify sort id format float %.17g\n"
    rc, log = lammps.run(colliding("") + "run 100\n" + dump, str(plain))
    assert rc == 0, log[-2000:]
    text = colliding("").replace("pair_style sph/tillotson/palpha porosity none",
                                 "pair_style sph/tillotson/palpha porosity none strength no")
    rc, log2 = lammps.run(text + "run 100\n" + dump, str(off))
    assert rc == 0, log2[-2000:]
    assert "strength off" in log2
    a, b = read_dump(str(plain / "end.dump")), read_dump(str(off / "end.dump"))
    for f in ("x", "vx", "d_palpha_rho", "d_palpha_e"):
        assert np.array_equal(a[f], b[f]), f
    rc, log3 = lammps.run(text + "run 0\nwrite_dump all custom s.dump id d_palpha_sxx\n", str(off))
    assert rc != 0 and "d_palpha_sxx" in log3


@pytest.mark.parametrize("extra,pattern", [
    ("  yield von_mises\n  Y0 1e8\n", r"parameter 'yield' needs a shear modulus"),
    ("  shear_modulus 2.6e10\n  yield tresca\n", r"'tresca' is not one of none, von_mises, drucker_prager, collins"),
    ("  shear_modulus 2.6e10\n  yield collins\n  Y0 1e8\n  mu_i 1.2\n  mu_d 0.6\n  Y_M 5e7\n", r"parameter 'Y_M': must be > Y0"),
    ("  shear_modulus 2.6e10\n  yield von_mises\n  Y0 1e8\n  mu_f 0.5\n", r"parameter 'mu_f' is not used with yield von_mises"),
    ("  shear_modulus 2.6e10\n  poisson 0.3\n", r"give either shear_modulus or poisson, not both"),
    ("  shear_modulus 2.6e30\n", r"parameter 'shear_modulus': 2.6e\+30 Pa is outside the accepted range"),
    ("  shear_modulus 2.6e10\n  yield drucker_prager\n  Y0 1e7\n  Y_M 2e9\n", r"missing required parameter 'mu_f'"),
])
def test_bad_strength_parameters_are_named(lammps, tmp_path, extra, pattern):
    import re
    material(tmp_path / "al.palpha", extra=extra)
    rc, log = lammps.run(colliding("") + "run 1\n", str(tmp_path))
    assert rc != 0, log[-1500:]
    assert re.search(pattern, log), log[-1500:]


def strength_hugoniot(up, Y0, path):
    """Our Rankine-Hugoniot solver with strength (lammps_palpha.hugoniot,
    elastic precursor + plastic wave, written separately from the SPH code)."""
    import lammps_palpha as lp
    h = lp.hugoniot(lp.load_material(str(path), "al_strong"), up)
    assert h.two_wave
    return dict(S1=h.precursor.P, u1=h.precursor.u, U1=h.precursor.U, S2=h.shock.P, U2=h.shock.U)


@pytest.mark.parametrize("hmode", ["fixed", "variable"])
def test_elastic_plastic_two_wave_structure(lammps, tmp_path, hmode):
    # 100 m/s into aluminium with von Mises Y0 = 276 MPa: an elastic
    # precursor at the Hugoniot elastic limit, sigma_HEL ~ Y0 (K + 4 mu/3)/(2 mu),
    # then a slower plastic wave to the piston state. A planar 2 x 2
    # lattice cross-section (periodic) keeps it cheap: every layer is uniform.
    Y0, up, dx = 2.76e8, 100.0, 1.0e-4
    material(tmp_path / "al.palpha", extra=f"  shear_modulus 2.6e10\n  yield von_mises\n  Y0 {Y0}\n")
    text = BAR.format(dx=dx, n=600, rho0=RHO0, name="al_strong", up=up, t1=4.0e-6, t2=8.0e-6)
    text = text.replace("region box block 0 600 0 4 0 4", "region box block 0 600 0 2 0 2")
    text = text.replace("region pist block 0 10 0 4 0 4", "region pist block 0 10 0 2 0 2")
    rc, log = lammps.run(variable_h(text) if hmode == "variable" else text, str(tmp_path))
    assert rc == 0, log[-3000:]
    ref = strength_hugoniot(up, Y0, tmp_path / "al.palpha")
    hel_linear = Y0 * (A + 4.0 * MU / 3.0) / (2.0 * MU)
    # the nonlinear precursor state lies ~1.1 % above the linear-elastic HEL
    # formula (the B mu^2 term of Tillotson and the logarithmic strain): 2 %
    assert abs(ref["S1"] / hel_linear - 1.0) < 0.02, (ref["S1"], hel_linear)
    t, xs, v, s = profile(tmp_path / "p2.dump", dx)
    xe = front(xs, v, 0.5 * ref["u1"])             # elastic front
    xp = front(xs, v, 0.5 * (ref["u1"] + up))      # plastic front
    assert xe - xp > 30 * dx, "no separate precursor"
    # precursor amplitude midway between the fronts: 2 % (the band;
    # measured +1.3 % at dx = 0.1 mm, the smeared plastic front still rising into it)
    S_pre = -np.interp(0.5 * (xe + xp), xs, s)
    assert abs(S_pre / ref["S1"] - 1.0) < 0.02, (S_pre, ref["S1"])
    assert abs(S_pre / hel_linear - 1.0) < 0.02, (S_pre, hel_linear)
    # plastic state on the plateau behind the plastic front: 1 %
    x0 = 10 * dx + up * t
    sel = (xs > x0 + 0.2 * (xp - x0)) & (xs < x0 + 0.8 * (xp - x0))
    S_pl = -s[sel].mean()
    assert abs(S_pl / ref["S2"] - 1.0) < 0.01, (S_pl, ref["S2"])
    # wave speeds from the two dumps: elastic ~ c_L, plastic ~ U2 (2 %: the
    # half-amplitude points of smeared fronts)
    t1, x1, v1, _ = profile(tmp_path / "p1.dump", dx)
    Ue = (xe - front(x1, v1, 0.5 * ref["u1"])) / (t - t1)
    Up = (xp - front(x1, v1, 0.5 * (ref["u1"] + up))) / (t - t1)
    assert abs(Ue / ref["U1"] - 1.0) < 0.02, (Ue, ref["U1"])
    assert abs(Up / ref["U2"] - 1.0) < 0.02, (Up, ref["U2"])


def test_per_atom_virial_sums_to_the_global_virial(lammps, tmp_path):
    # non-central stress forces are tallied as vectors: the per-atom virial
    # (compute stress/atom) summed over atoms equals -P_virial V for each
    # component (LAMMPS's definition), also for the off-diagonal ones
    material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n")
    text = colliding("").replace("velocity a set 50.0 0.0 0.0 units box",
                                 "velocity a set 50.0 20.0 -10.0 units box") + """
compute sa all stress/atom NULL virial
compute ssum all reduce sum c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]
compute pv all pressure NULL virial
variable vol equal vol
thermo 20
thermo_style custom step c_ssum[1] c_ssum[2] c_ssum[3] c_ssum[4] c_ssum[5] c_ssum[6] c_pv[1] c_pv[2] c_pv[3] c_pv[4] c_pv[5] c_pv[6] v_vol
thermo_modify format float %.15g
run 60
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    row = last_thermo(log, ("Step",))[-1]
    scale = max(abs(row[f"c_pv[{k}]"]) for k in range(1, 4)) * row["v_vol"]
    assert scale > 0
    for k in range(1, 7):
        # sums over 384 atoms of the same pair terms: round-off, 1e-9 of the diagonal scale
        assert abs(row[f"c_ssum[{k}]"] + row[f"c_pv[{k}]"] * row["v_vol"]) <= 1e-9 * scale, (k, row)


def test_extreme_impact_and_tension_with_strength_stay_finite(lammps, tmp_path):
    # the stiff/extreme suite with strength: blocks at +-5 km/s (a 10 km/s
    # impact) with Collins yield, then free expansion into tension; no NaN,
    # no failed evaluation, the von Mises stress never above the intact limit
    material(tmp_path / "al.palpha",
             extra="  shear_modulus 2.6e10\n  yield collins\n  Y0 1e7\n  mu_i 1.2\n  mu_d 0.6\n  Y_M 3.5e8\n  E_melt 1e6\n")
    # shrink-wrapped in x: the splash leaves the original box
    text = colliding("", boundary="s p p").replace("50.0 0.0 0.0", "5000.0 0.0 0.0")
    text = text.replace("-50.0 0.0 0.0", "-5000.0 0.0 0.0")
    text += """
compute st all sph/palpha/atom von_mises
compute vm all reduce max c_st
compute sv all sph/palpha/solver
thermo 50
thermo_style custom step time c_vm c_sv[7]
run 400
""" + DUMP.format(name="end.dump")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    rows = last_thermo(log, ("Step",))
    assert all(r["c_sv[7]"] == 0 for r in rows)
    assert max(r["c_vm"] for r in rows) <= 3.5e8 * (1.0 + 1e-12)
    d = read_dump(str(tmp_path / "end.dump"))
    for f in FIELDS:
        assert np.all(np.isfinite(d[f])), f
