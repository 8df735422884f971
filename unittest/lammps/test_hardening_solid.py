# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Hardening of the solid-body styles: inputs and states a user can create
that gave a silently wrong result, an unbounded state, or an error that
named no keyword, atom or cause.

Each test here fails with the plugin of 15 Dec 2026 (commit 06c854e) and
passes now; the behaviour is documented on the style pages
(doc/lammps/fix_sph_palpha.rst "Restrictions", "Invalid states", "Time
step"; pair_sph_tillotson_palpha.rst "h variable"; fix_sph_damage.rst).
References are independent of the code: the wave speeds from the
material's numbers, the box length from L0 (1 + e_dot t), the bounds of a
Newtonian continuum (c, c^2, rho c^2)."""

import math
import os
import re

import pytest

from conftest import POTENTIALS, last_thermo

DX, H = 1.0e-4, 1.3e-4
RHO0, A_TIL = 2700.0, 2.67e10          # basalt (potentials/solids.palpha): Tillotson A is the bulk modulus at rest
MU = 2.27e10                           # test shear modulus (Benz & Asphaug's basalt value, as transcribed)
C_LIGHT = 299792458.0


def material(path, strength=True, flaws=True):
    text = open(os.path.join(POTENTIALS, "solids.palpha")).read()
    i = text.index("material basalt")
    block = text[i:text.index("\nend", i)].replace("material basalt", "material basalt_s")
    if not flaws:
        block = "\n".join(ln for ln in block.splitlines() if not ln.strip().startswith("weibull_"))
    extra = f"  shear_modulus {MU}\n  yield von_mises\n  Y0 3.5e9\n" if strength else ""
    path.write_text("# DATE: 2026-12-22 UNITS: si CONTRIBUTOR: tests CITATION: Benz & Asphaug (1999) + test values\n"
                    + block + "\n" + extra + "end\n")


def block(n=6, boundary="p p p", pair="porosity none", fix="", atom_style="atomic", extra="", shape=None):
    """A cube of n^3 basalt atoms (or a block of shape nx, ny, nz) on a simple cubic lattice, at rest."""
    nx, ny, nz = shape or (n, n, n)
    return f"""
units si
atom_style {atom_style}
boundary {boundary}
atom_modify map array
lattice sc {DX} origin 0.5 0.5 0.5
region box block 0 {nx} 0 {ny} 0 {nz}
create_box 1 box
create_atoms 1 box
{"set type 1 mass" if atom_style == "sphere" else "mass 1"} {RHO0 * DX ** 3!r}
neighbor {0.4 * DX!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha {pair}
pair_coeff * * basalt_s.palpha basalt_s
pair_coeff * * h {H!r}
fix integrate all sph/palpha {fix}
{extra}
"""


@pytest.fixture
def mat(tmp_path):
    material(tmp_path / "basalt_s.palpha")
    return tmp_path


def errors(log):
    return [ln for ln in log.splitlines() if ln.startswith("ERROR")]


# ---------------------------------------------------------------------------
# 1. fixes that assume the time step of init

def test_fix_deform_under_the_adaptive_step_is_refused(lammps, mat):
    # fix deform moves the box by step count times the current dt: with the
    # adaptive step the box ended 8.7 % too long after 500 steps (issue's trial)
    text = block(extra="fix pull all deform 1 x erate 1e5 remap v\nrun 10\n")
    rc, log = lammps.run(text, str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert "fix pull (deform)" in err and "adapt no" in err, log[-2000:]


def test_fix_deform_with_a_fixed_step_gives_the_strain_rate_asked_for(lammps, mat):
    rate, dt, n = 1.0e5, 2.0e-9, 200
    text = block(fix="adapt no", extra=f"""timestep {dt!r}
fix pull all deform 1 x erate {rate!r} remap v
variable L equal lx
thermo_style custom step time lx
thermo_modify format float %.17g
thermo {n}
run {n}
""")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    rows = last_thermo(log, ("Step",))
    L0, L1, t = rows[0]["Lx"], rows[-1]["Lx"], rows[-1]["Time"]
    # erate: L = L0 (1 + e_dot t) exactly in exact arithmetic; round-off of the
    # box update over 200 steps only
    assert math.isclose(L1 / (L0 * (1.0 + rate * t)), 1.0, rel_tol=1e-12), (L0, L1, t)


@pytest.mark.parametrize("style", ["dt/reset 1 NULL NULL 1e-7 units box"])
def test_second_time_step_controller_is_refused(lammps, mat, style):
    rc, log = lammps.run(block(extra=f"fix other all {style}\nrun 1\n"), str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert "fix other (dt/reset)" in err and "adapt no" in err, log[-2000:]


def test_fixed_step_above_the_courant_limit_warns(lammps, mat):
    # adapt no with a step 10 times the Courant limit at Courant number 1
    # (h / (c_L (1 + 1.2 a_av)) ~ 1.3e-4 / (4563 * 2.2) ~ 1.3e-8 s)
    text = block(fix="adapt no", extra="timestep 1.3e-7\nrun 0\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert re.search(r"WARNING: Fix sph/palpha adapt no: the fixed time step 1\.3e-07 exceeds the Courant limit "
                     r"[0-9.e+-]+ \(at Courant number 1; atom \d+\)", log), log[-2000:]


def test_fixed_step_above_the_courant_limit_during_a_run_is_summed_up(lammps, mat):
    # a compression (fix deform) that raises the sound speed until the fixed
    # step exceeds the Courant limit: counted, and reported once at the end
    # of the run, not inside the thermo table
    text = block(fix="adapt no", extra="""timestep 1.1e-8
velocity all ramp vx 300 -300 x 0 6e-4 units box
fix squeeze all deform 1 x erate -1e6 remap v
thermo 5
run 60
""")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert "exceeds the Courant limit" not in log     # not at the start
    m = re.findall(r"WARNING: Fix sph/palpha adapt no: the fixed time step 1\.1e-08 exceeded the Courant limit \(at "
                   r"Courant number 1\) in (\d+) steps of this run, first at step (\d+), by up to ([0-9.]+) times", log)
    assert len(m) == 1, log[-3000:]
    n, first, f = int(m[0][0]), int(m[0][1]), float(m[0][2])
    assert 1 <= n <= 60 and 1 <= first <= 60 and f > 1.0, m
    lines = log.splitlines()
    warn = [k for k, ln in enumerate(lines) if "exceeded the Courant limit" in ln]
    last_row = max(k for k, ln in enumerate(lines) if re.match(r"^\s+60\s", ln))
    assert warn[0] > last_row    # after the thermo table


# ---------------------------------------------------------------------------
# 2. h cannot collapse

def test_eta_that_lets_a_summed_h_collapse_is_refused(lammps, mat):
    # the self term alone gives rho >= m W(0,h) = m / (pi h^3) (3-D cubic
    # spline): eta (m/rho)^(1/3) <= eta pi^(1/3) h, a contraction for
    # eta < pi^(-1/3) = 0.6828
    pair = "porosity none density summation h variable h_max 4e-4 h_init eta {eta}"
    rc, log = lammps.run(block(atom_style="sphere", pair=pair.format(eta=0.1), extra="run 1\n"), str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert "h_init eta 0.1 with density summation makes h collapse" in err, log[-2000:]
    assert f"eta must be > {math.pi ** (-1.0 / 3.0):.4g}" in err, err
    rc, log = lammps.run(block(atom_style="sphere", pair=pair.format(eta=1.2), extra="run 5\n"), str(mat))
    assert rc == 0, log[-2000:]


def test_h_has_a_default_floor_and_a_bad_mass_is_reported(lammps, mat):
    # a mass of 1e-300 kg under h_init eta: h = eta (m/rho)^(1/3) = 8.6e-102 m
    # before; now h stops at the default h_min = 1e-3 h_max and both the start
    # at the bound and the isolated atom are reported
    hmax = 4.0e-4
    text = block(atom_style="sphere", pair=f"porosity none h variable h_max {hmax!r} h_init eta 1.2",
                 extra="""set atom 7 mass 1e-300
compute st all sph/palpha/atom h
group seven id 7
compute h7 seven reduce max c_st
thermo_style custom step dt c_h7
thermo_modify format float %.17g
run 3
""")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert "h_min 4e-07 m" in log, log[-3000:]                       # the default, in the log
    row = last_thermo(log, ("Step",))[-1]
    assert row["c_h7"] == pytest.approx(1e-3 * hmax, rel=1e-15)
    assert "1 atoms start with h at a bound" in log
    assert row["Dt"] > 1e-12, row                                    # not 3.7e-106 s


def test_h_held_at_h_min_during_a_run_is_reported(lammps, mat):
    # h_min just below the initial h, and the block compressed by fix deform:
    # h wants to shrink below h_min
    h0 = 1.2 * DX
    text = block(atom_style="sphere", fix="adapt no",
                 pair=f"porosity none h variable h_min {0.999 * h0!r} h_max 4e-4 h_init eta 1.2",
                 extra="timestep 2e-9\nvelocity all ramp vx 30 -30 x 0 6e-4 units box\n"
                       "fix squeeze all deform 1 x erate -1e5 remap v\nrun 50\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert re.search(r"WARNING: Fix sph/palpha: the h of atom \d+ \(and maybe others\) is held at h_min", log), \
        log[-2000:]


def test_isolated_atoms_are_reported(lammps, mat):
    # h far below the spacing: no atom has a neighbour within 2h
    text = block(extra="pair_coeff * * h 3e-5\nrun 0\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert "216 atoms have no neighbour within their support 2h at the start of this run (smallest ID 1)" in log


def test_dtmin_error_names_the_limit_and_the_atom(lammps, mat):
    rc, log = lammps.run(block(fix="dtmin 1e-6", extra="run 2\n"), str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert re.search(r"fell below dtmin 1e-06 at step 0: the signal \(Courant\) limit binds \(atom \d+\)", err), err


def test_collapsing_step_is_reported_once(lammps, mat):
    # an atom set to 1e7 m/s between runs, toward its neighbour: the Courant
    # step falls from h / (2.2 c_L) to ~ h / (1.2 beta mu) ~ 3e-4 of it
    text = block(extra="thermo_style custom step dt\nthermo_modify format float %.17g\n"
                       "run 5\nset atom 100 vx 1e7\nrun 3\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    warns = re.findall(r"WARNING: Fix sph/palpha: the time step fell to .* below 0\.001 of the step .* the fix "
                       r"started with: the (\w[\w ()/]*) limit binds \((atom \d+|no single atom)\)", log)
    assert len(warns) == 1, log[-3000:]
    rows = last_thermo(log, ("Step",))
    assert rows[-1]["Dt"] < 1e-3 * rows[0]["Dt"], rows


def test_state_changed_between_runs_gets_a_new_step(lammps, mat):
    # a continued run keeps its step (the trajectory of an uninterrupted run)
    # unless the state now needs less than half of it: an atom set to 1e5 m/s
    # would cross several h in the first step of the old size (1e-8 s)
    text = block(extra="thermo_style custom step dt\nthermo_modify format float %.17g\n"
                       "run 5\nset atom 100 vx 1e5\nrun 1\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    assert "this run starts with the new step" in log, log[-2000:]
    rows = last_thermo(log, ("Step",))
    assert rows[-1]["Dt"] < 0.5 * rows[0]["Dt"], rows


# ---------------------------------------------------------------------------
# 3. the state a user can set is bounded

@pytest.mark.parametrize("setting,what", [
    ("set atom 5 d_palpha_sxx 1e300", r"deviatoric stress sxx \(d_palpha_sxx\) = 1e\+300 \(each component must be finite "
                                      r"with \|S_ij\| <= rho c\^2 = 2\.42664e\+20 Pa\)"),
    ("set atom 5 d_palpha_syz -1e21", r"deviatoric stress syz \(d_palpha_syz\) = -1e\+21"),
    ("set atom 5 vx 1e30", r"speed \|v\| = 1e\+30 \(must be <= c = 299792458 m/s"),
    ("set atom 5 vz 3.1e8", r"speed \|v\| = 3\.1e\+08"),
    ("set atom 5 d_palpha_e 1e20", r"specific energy e = 1e\+20 \(\|e\| must be <= c\^2 = 8\.98755e\+16 J/kg"),
])
def test_state_beyond_a_newtonian_continuum_names_atom_and_field(lammps, mat, setting, what):
    rc, log = lammps.run(block(pair="porosity none strength yes", extra=setting + "\nrun 1\n"), str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert re.search(r"atom 5 \(type 1\) has an invalid state at step 0: " + what, err), err


# ---------------------------------------------------------------------------
# 4. typed values name the keyword

@pytest.mark.parametrize("where,args,message", [
    ("pair", "porosity none strength maybe", "Pair style sph/tillotson/palpha keyword strength: expected yes or no, got 'maybe'"),
    ("pair", "porosity none correction maybe", "keyword correction: expected yes or no, got 'maybe'"),
    ("pair", "porosity none balsara maybe", "keyword balsara: expected yes or no, got 'maybe'"),
    ("pair", "porosity none artificial_stress 0.3 4.5", "keyword artificial_stress n: expected an integer, got '4.5'"),
    ("pair", "porosity newton compacted_viscosity nan", "keyword compacted_viscosity: expected a number, got 'nan'"),
    ("pair", "porosity none h variable h_max nan", "keyword h_max: expected a number, got 'nan'"),
    ("pair", "porosity none tol 1e-9x", "keyword tol: expected a number, got '1e-9x'"),
    ("fix", "adapt maybe", "Fix sph/palpha keyword adapt: expected yes or no, got 'maybe'"),
    ("fix", "cfl inf", "Fix sph/palpha keyword cfl: expected a number, got 'inf'"),
    ("damage", "seed 1.5", "Fix sph/damage keyword seed: expected an integer, got '1.5'"),
    ("damage", "seed 7 dlimit nan", "Fix sph/damage keyword dlimit: expected a number, got 'nan'"),
    ("damage", "seed 7 porous maybe", "Fix sph/damage keyword porous: expected yes or no, got 'maybe'"),
    ("damage", "seed 7 flaws 2x", "Fix sph/damage keyword flaws: expected an integer, got '2x'"),
    ("fragments", "link nan", "Compute sph/fragments keyword link: expected a number, got 'nan'"),
    ("coeff", "h 1e-4m", "pair_coeff keyword h: expected a number, got '1e-4m'"),
])
def test_typed_value_errors_name_the_keyword(lammps, mat, where, args, message):
    pair, fix, extra = "porosity none", "", ""
    if where == "pair":
        pair = args
    elif where == "fix":
        fix = args
    elif where == "damage":
        extra = f"fix dmg all sph/damage {args}\n"
    elif where == "fragments":
        extra = f"fix dmg all sph/damage seed 7\ncompute frag all sph/fragments {args}\n"
    elif where == "coeff":
        extra = f"pair_coeff * * {args}\n"
    rc, log = lammps.run(block(pair=pair, fix=fix, extra=extra + "run 0\n"), str(mat))
    assert rc != 0
    err = " ".join(errors(log))
    assert message in err, err
    assert "Expected" not in err    # not LAMMPS' generic message


# ---------------------------------------------------------------------------
# 5. state that would be dropped without a word

def test_unfix_of_damage_warns_that_the_damage_is_dropped(lammps, mat):
    # a stretched block (uniform expansion, periodic): tension activates flaws
    text = block(boundary="s p p", pair="porosity none strength yes", extra="""fix dmg all sph/damage seed 4711
velocity all ramp vx -30 30 x 0 6e-4 units box
compute st all sph/palpha/atom damage
compute dmax all reduce max c_st
thermo_style custom step c_dmax
run 40
thermo_style custom step
uncompute dmax
uncompute st
unfix dmg
run 1
""")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    rows = [r for r in last_thermo(log, ("Step", "c_dmax")) if "c_dmax" in r]
    assert rows and rows[-1]["c_dmax"] > 0.0, "the scene must damage some atoms"
    assert re.search(r"WARNING: Fix sph/palpha: fix sph/damage was removed, and with it the damage of \d+ atoms", log), \
        log[-3000:]


def test_restart_of_a_strength_run_with_strength_no_warns(lammps, mat):
    first = block(boundary="s p p", pair="porosity none strength yes",
                  extra="velocity all ramp vx -20 20 x 0 6e-4 units box\nrun 10\nwrite_restart s.restart\n")
    rc, log = lammps.run(first, str(mat))
    assert rc == 0, log[-2000:]
    second = f"""
units si
read_restart s.restart
neighbor {0.4 * DX!r} bin
pair_style sph/tillotson/palpha porosity none strength no
pair_coeff * * basalt_s.palpha basalt_s
pair_coeff * * h {H!r}
fix integrate all sph/palpha
run 1
"""
    rc, log = lammps.run(second, str(mat), name="in.second")
    assert rc == 0, log[-2000:]
    assert re.search(r"WARNING: Fix sph/palpha: the restart file holds a deviatoric stress or plastic strain for "
                     r"\d+ atoms, but the pair style has strength no", log), log[-2000:]


# ---------------------------------------------------------------------------
# 6. the time step follows the fastest wave

@pytest.mark.parametrize("strength,speed", [
    ("yes", math.sqrt((A_TIL + 4.0 * MU / 3.0) / RHO0)),     # longitudinal c_L = sqrt((K + 4 mu/3)/rho)
    ("no", math.sqrt(A_TIL / RHO0)),                          # bulk c = sqrt(K/rho)
])
def test_courant_step_at_rest_uses_the_fastest_wave(lammps, mat, strength, speed):
    # a body at rest (no pair approaches): the step is cfl h / (c (1 + 1.2 a_av)),
    # c the speed of the fastest wave the material carries
    text = block(pair=f"porosity none strength {strength}",
                 extra="thermo_style custom step dt f_integrate[2] f_integrate[6] f_integrate[7]\n"
                       "thermo_modify format float %.17g\nrun 1\n")
    rc, log = lammps.run(text, str(mat))
    assert rc == 0, log[-2000:]
    row = last_thermo(log, ("Step",))[-1]
    expect = 0.3 * H / (speed * (1.0 + 1.2 * 1.0))
    # the speeds from the EOS at rest: a few ulp of round-off
    assert math.isclose(row["f_integrate[2]"], expect, rel_tol=1e-12), (row, expect)
    assert row["f_integrate[6]"] == 1 and row["f_integrate[7]"] == 1    # signal binds; all equal: smallest ID


# ---------------------------------------------------------------------------
# 8. the flaws of create_atoms bodies on any number of ranks

def test_flaws_are_rank_independent_after_reset_atoms_sort(lammps, mat):
    # create_atoms numbers atoms rank by rank; reset_atoms id sort yes (the
    # hint of the fix sph/damage page) renumbers them spatially: the same
    # position gets the same ID, hence the same flaws, on 1 and 2 ranks
    # (a block long in x, so that 2 ranks split it where create_atoms' own
    # numbering differs)
    text = block(shape=(12, 5, 5), boundary="s s s", extra="""reset_atoms id sort yes
fix dmg all sph/damage seed 4711 flaws 4
run 0
write_dump all custom flaws.dump id x y z f_dmg[6] f_dmg[7] modify sort id format float %.17g
""")
    out = {}
    for n in (1, 2):
        d = mat / f"r{n}"
        d.mkdir()
        (d / "basalt_s.palpha").write_text((mat / "basalt_s.palpha").read_text())
        rc, log = lammps.run(text, str(d), nprocs=n)
        assert rc == 0, log[-2000:]
        out[n] = (d / "flaws.dump").read_text().split("ITEM: ATOMS")[1]
    assert out[1] == out[2]
