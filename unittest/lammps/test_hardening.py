# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""States a user can create that used to give silent NaN or a wrong time step.

Each test here failed with the plugin of 12 Dec 2026 (commit 083e432) and
passes now; doc/lammps/fix_sph_palpha.rst ("Invalid states", "Output info")
documents the behaviour checked.
"""

import math
import re

import numpy as np
import pytest

from conftest import block_scene, last_thermo, read_dump

DX = 2.0e-4
RHO0, ALPHA0 = 2700.0, 1.275          # porous_aluminium (potentials/porous.palpha)
C_E = 4110.0                           # its elastic wave speed at alpha0
H = 1.3 * DX                           # block_scene's smoothing length
STATE = "id type x y z vx vy vz d_palpha_rho d_palpha_e d_palpha_alpha d_palpha_alpha_p"


def dump_cmd(name):
    return f"write_dump all custom {name} {STATE} modify sort id format float %.17g\n"


def all_finite(d):
    return all(np.all(np.isfinite(d[k])) for k in STATE.split())


# ---------------------------------------------------------------------------
# atoms created after the fix get the material's rest state

# Every path LAMMPS has for adding atoms to a running scene calls the fix's
# set_arrays() only when the fix declares create_attribute; without it the new
# atoms' state is whatever the grown arrays held (rho ~ 1e248 was seen).
ADD = {
    "create_atoms": "region c block {a} {b} 0 {w} 0 {w} units box\ncreate_atoms 1 region c\n",
    "read_data add": ("write_data blk.data nocoeff\n"
                      "read_data blk.data add append shift {s} 0 0\n"),
    "fix deposit": ("region c block {a} {b} 0 {w} 0 {w} units box\n"
                    "fix dep all deposit 6 1 1 4711 region c near {near} id max\n"),
}


@pytest.mark.parametrize("how", sorted(ADD))
def test_atoms_added_after_the_fix_start_at_rest_state(lammps, tmp_path, how):
    n = (6, 3, 3)
    base = block_scene(n=n)
    text = base + "write_dump all custom before.dump id modify sort id\n"
    nx, ny = n[0], n[1]
    # the empty right third of the box: x in [nx dx, 2 nx dx)
    text += ADD[how].format(a=(nx + 0.5) * DX, b=(2 * nx - 0.5) * DX, w=ny * DX, s=nx * DX,
                            near=2.5 * DX)
    steps = 12 if how == "fix deposit" else 0
    text += f"run {steps}\n" + dump_cmd("added.dump") + "run 20\n" + dump_cmd("later.dump")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-2500:]
    before = set(read_dump(str(tmp_path / "before.dump"))["id"].tolist())
    d = read_dump(str(tmp_path / "added.dump"))
    new = np.array([i not in before for i in d["id"]])
    assert new.sum() >= (6 if how == "fix deposit" else 1), (how, new.sum())
    if how == "fix deposit":
        # deposited one by one and integrated since: finite, near the rest
        # state (isolated atoms in the empty region barely interact), on the
        # crush-curve side of the state space
        assert np.all(np.abs(d["d_palpha_rho"][new] / (RHO0 / ALPHA0) - 1.0) < 0.05)
        assert np.all((d["d_palpha_alpha"][new] >= 1.0) & (d["d_palpha_alpha"][new] <= ALPHA0))
    else:
        # before any step: exactly the documented rest state
        assert np.all(d["d_palpha_rho"][new] == RHO0 / ALPHA0), d["d_palpha_rho"][new][:5]
        assert np.all(d["d_palpha_e"][new] == 0.0)
        assert np.all(d["d_palpha_alpha"][new] == ALPHA0)
        assert np.all(d["d_palpha_alpha_p"][new] == ALPHA0)
    later = read_dump(str(tmp_path / "later.dump"))
    assert all_finite(later), how
    assert later["id"].size == d["id"].size, "atoms were lost"


# ---------------------------------------------------------------------------
# invalid states: the run stops with an error naming the atom


@pytest.mark.parametrize("value,shown", [("0.0", "0"), ("1.0e-170", "1e-170"), ("-1000.0", "-1000")])
def test_invalid_density_stops_the_run_naming_the_atom(lammps, tmp_path, value, shown):
    text = block_scene() + f"set atom 7 d_palpha_rho {value}\nrun 10\n"
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0, log[-2000:]
    assert re.search(r"ERROR: Fix sph/palpha: atom 7 \(type \d\) has an invalid state at step 0: "
                     rf"density rho = {re.escape(shown)} \(must be finite and >= 1e-100 kg/m\^3\)", log), log[-2000:]
    # stopped before the first step, not after it went backwards in time
    assert "Lost atoms" not in log and "Loop time" not in log


def test_blown_up_integration_stops_at_the_first_bad_atom(lammps, tmp_path):
    # a fixed step ~100x the Courant limit of the piston-driven bar: the
    # integration diverges; the run must stop with our error, at the end of
    # the step that produced the bad state, not run on with NaN thermo
    text = block_scene(n=(24, 4, 4), boundary="p p p", fix_args="adapt no",
                       velocity="velocity a set 458.0 0.0 0.0 units box") + \
        "timestep 1.0e-6\nthermo 1\nthermo_style custom step time f_integrate[2]\nrun 300\n"
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0, log[-2000:]
    m = re.search(r"ERROR: Fix sph/palpha: atom (\d+) \(type \d\) has an invalid state at step (\d+)", log)
    assert m, log[-2500:]
    assert int(m.group(2)) < 300
    assert "nan" not in log.lower().split("error")[0].split("Step")[-1], "NaN reached the thermo output"


def test_rejected_eos_state_is_contained_to_its_atom(lammps, tmp_path):
    # omega <= 0 (e far below -E0): finite, but outside the EOS. The run goes
    # on with the documented defined state (P = 0 for that atom), is counted,
    # and the neighbours stay finite: P/rho^2 of a rejected state is 0.
    # Run on 2 ranks: the report must still come once.
    text = block_scene() + """
compute sv all sph/palpha/solver
compute st all sph/palpha/atom pressure
set atom 7 d_palpha_e -1.0e9
thermo_style custom step c_sv[6] c_sv[7]
run 30
""" + dump_cmd("end.dump") + "write_dump all custom p.dump id c_st modify sort id format float %.17g\n"
    rc, log = lammps.run(text, str(tmp_path), nprocs=2)
    assert rc == 0, log[-2000:]
    # reported once from rank 0 when it first happens, and the run's total at its end
    assert log.count("WARNING: Pair sph/tillotson/palpha: porosity/EOS evaluation failed at step 0 "
                     "(smallest atom ID 7)") == 1, log[-3000:]
    assert "WARNING: Pair sph/tillotson/palpha: 31 porosity/EOS evaluations failed in this run" in log
    row = last_thermo(log, ("Step",))[-1]
    assert row["c_sv[6]"] == 1 and row["c_sv[7]"] == 31    # one atom, each of the 31 evaluations
    d = read_dump(str(tmp_path / "end.dump"))
    assert all_finite(d)
    p = read_dump(str(tmp_path / "p.dump"))
    assert p["c_st"][p["id"] == 7][0] == 0.0


# ---------------------------------------------------------------------------
# time step: never <= 0, never "infinite", and the binding limit is reported

EMPTY = """
units si
atom_style atomic
boundary f f f
lattice sc 2.0e-4
region box block 0 10 0 10 0 10
create_box 1 box
mass 1 1.0e-8
pair_style sph/tillotson/palpha
pair_coeff * * porous.palpha porous_aluminium
pair_coeff * * h 2.6e-4
fix integrate all sph/palpha {args}
"""


def test_no_atoms_and_no_dtmax_is_an_error(lammps, tmp_path):
    rc, log = lammps.run(EMPTY.format(args="") + "run 5\n", str(tmp_path))
    assert rc != 0, log[-2000:]
    assert "Fix sph/palpha: no time-step limit at step 0" in log and "set dtmax" in log, log[-2000:]


def test_no_atoms_run_0_is_fine(lammps, tmp_path):
    # an evaluation-only run takes no step: no limit is needed
    rc, log = lammps.run(EMPTY.format(args="") + "run 0\n", str(tmp_path))
    assert rc == 0, log[-2000:]


def test_fixed_step_must_be_positive(lammps, tmp_path):
    rc, log = lammps.run(block_scene(fix_args="adapt no") + "timestep 0.0\nrun 1\n", str(tmp_path))
    assert rc != 0
    assert "Fix sph/palpha adapt no: the time step of the timestep command must be > 0, got 0" in log, log[-2000:]


def test_no_atoms_with_dtmax_runs_at_dtmax(lammps, tmp_path):
    rc, log = lammps.run(EMPTY.format(args="dtmax 1.0e-9") +
                         "thermo_style custom step time dt f_integrate[6]\nrun 5\n", str(tmp_path))
    assert rc == 0, log[-2000:]
    row = last_thermo(log, ("Step",))[-1]
    assert row["Step"] == 5 and row["Dt"] == 1.0e-9
    assert math.isclose(row["Time"], 5.0e-9, rel_tol=1e-12)   # 5 steps of 1e-9, summed in double
    assert row["f_integrate[6]"] == 5                          # binding: dtmax


def test_all_atoms_lost_is_an_error_not_time_1e300(lammps, tmp_path):
    # two atoms leave a fixed boundary at 1 km/s; with `lost ignore` nothing
    # is left to limit the step
    text = EMPTY.format(args="") + """
create_atoms 1 single 9.5 5 5
create_atoms 1 single 9.6 5 5
velocity all set 2000.0 0 0 units box
thermo_modify lost ignore
neighbor 1.0e-5 bin
neigh_modify every 1 delay 0 check yes
run 500
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0, log[-2000:]
    assert "no time-step limit" in log, log[-2000:]
    assert "1e+300" not in log and "3e+299" not in log


def test_binding_limit_reported_and_equals_courant_bound_at_rest(lammps, tmp_path):
    # At rest the only limit is the particle signal speed: dt = cfl h / (c (1 + 1.2 a_av))
    # with c = c_e at alpha0 (linear porous sound speed) and a_av = 1 (defaults).
    text = block_scene() + ("thermo_style custom step dt f_integrate[1] f_integrate[2] f_integrate[3] "
                            "f_integrate[4] f_integrate[5] f_integrate[6] f_integrate[7]\n"
                            "thermo_modify format float %.17g\nrun 2\n")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-2000:]
    row = last_thermo(log, ("Step",))[-1]
    expect = 0.3 * H / (C_E * (1.0 + 1.2 * 1.0))
    # c is evaluated from the EOS at rest: round-off of a few ulp only
    assert math.isclose(row["f_integrate[2]"], expect, rel_tol=1e-12), (row, expect)
    assert row["Dt"] == row["f_integrate[1]"] == row["f_integrate[2]"]
    assert row["f_integrate[3]"] == 0.0 and row["f_integrate[4]"] == 0.0    # no rho, e change at rest
    # signal binds; every atom has the same rate at rest: the smallest ID names it
    assert row["f_integrate[6]"] == 1 and row["f_integrate[7]"] == 1


def test_density_limit_binds_and_names_an_atom(lammps, tmp_path):
    # colliding blocks with a tiny allowed density change per step: the
    # density limit must bind and name an existing atom
    text = block_scene(fix_args="drho 1.0e-5",
                       velocity="velocity a set 300.0 0.0 0.0 units box\nvelocity b set -300.0 0.0 0.0 units box") + \
        ("thermo_style custom step dt f_integrate[2] f_integrate[3] f_integrate[6] f_integrate[7] atoms\n"
         "thermo_modify format float %.17g\nrun 20\n")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-2000:]
    row = last_thermo(log, ("Step",))[-1]
    assert row["f_integrate[6]"] == 2, row
    assert row["f_integrate[3]"] < row["f_integrate[2]"]
    assert 1 <= row["f_integrate[7]"] <= row["Atoms"]


def test_run_style_respa_is_rejected(lammps, tmp_path):
    rc, log = lammps.run(block_scene() + "run_style respa 2 2\nrun 1\n", str(tmp_path))
    assert rc != 0, log[-2000:]
    assert "Fix sph/palpha does not support run_style respa: use run_style verlet" in log, log[-2000:]


def test_closure_change_names_the_closures(lammps, tmp_path):
    text = block_scene() + """
pair_style sph/tillotson/palpha porosity rate
pair_coeff * * porous.palpha porous_aluminium porous_aluminium
pair_coeff * * h 2.6e-4
run 1
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0
    assert ("Fix sph/palpha was defined for porosity closure newton or bisection but the pair "
            "style now uses porosity rate: define the fix after the final pair_style") in log, log[-2000:]


# ---------------------------------------------------------------------------
# what the log tells


def two_h_scene(mix=""):
    text = block_scene()
    old = [ln for ln in text.splitlines() if ln.startswith("pair_coeff * * h")]
    assert len(old) == 1
    return text.replace(old[0], "pair_coeff 1 1 h 2.0e-4\npair_coeff 2 2 h 4.0e-4" + (f"\npair_modify mix {mix}" if mix else ""))


@pytest.mark.parametrize("mix,h12", [("", 3.0e-4), ("arithmetic", 3.0e-4), ("geometric", math.sqrt(8.0e-8))])
def test_mixing_rule_in_log_is_the_one_used(lammps, tmp_path, mix, h12):
    rc, log = lammps.run(two_h_scene(mix) + "run 0\n", str(tmp_path))
    assert rc == 0, log[-2000:]
    rule = mix or "arithmetic"
    assert f"Generated 1 of 1 mixed pair_coeff terms from {rule} mixing rule" in log, log[-3000:]
    m = re.search(r"h of type pairs: 1-2 (\S+) \((\w+)\)", log)
    assert m and m.group(2) == rule, log[-3000:]
    assert math.isclose(float(m.group(1)), h12, rel_tol=1e-5)    # printed with 6 digits


def test_log_summarises_the_run_and_cites_the_papers(lammps, tmp_path):
    rc, log = lammps.run(block_scene() + "run 0\n", str(tmp_path), cite=True)
    assert rc == 0, log[-2000:]
    assert "pair sph/tillotson/palpha: porosity newton (tol 1e-10, maxiter 20)" in log, log[-3000:]
    assert re.search(r"type 1: porous_aluminium, crush quadratic, alpha0 1\.275, initial rho 2117\.65 kg/m\^3, h 0\.00026 m", log), log[-3000:]
    cite = (tmp_path / "cite.txt").read_text()
    assert "pair sph/tillotson/palpha command" in cite and "Jutzi2008" in cite and "Icarus" in cite
