# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""The ringing behind a compaction front and its remedy, the pair keywords split stiffness and
compacted_viscosity (doc/lammps/validation.md, planar compaction, "What the ringing is"): the
pressure each particle layer reaches after it crushes, against the Rankine-Hugoniot plateau
(lammps_palpha.hugoniot); the front width; conservation, ranks and restart with both keywords
on colliding porous blocks; bad input."""

import re

import numpy as np
import pytest

from conftest import block_scene, last_thermo, restart_pair, run_by_site
from lammps_palpha import compaction

FRONT = "split stiffness compacted_viscosity 8"


@pytest.fixture(scope="module")
def envelopes(tmp_path_factory):
    out = {}
    for popts in ("", FRONT):
        d = tmp_path_factory.mktemp("ringing")
        rows, _, log = compaction.run_ringing(str(d), dx=1.0e-4, popts=popts)
        out[popts] = (rows, log)
    return out


def test_ringing_envelope_below_five_percent(envelopes):
    off, _ = envelopes[""]
    on, log = envelopes[FRONT]
    assert "split stiffness, compacted_viscosity 8" in log
    # the measurement sees the ringing of the standard pair: each layer swings to
    # +42 ... +49 % over the plateau (median +47 %)
    assert len(off) >= 10 and np.median(off[:, 1]) > 0.30, off[:, 1]
    # with both keywords: the band, 5 %, for every layer crushed from 1.5 to 3.5 us
    # (measured: median +0.3 %, at most +0.7 %)
    assert len(on) >= 10
    assert np.median(on[:, 1]) < 0.05, on[:, 1]
    assert on[:, 1].max() < 0.05, on[:, 1]


def test_front_stays_sharp_and_errors_within_one_percent(tmp_path):
    res, _, log = compaction.run(str(tmp_path), dx=1.0e-4, extra_vars={"popts": FRONT})
    assert compaction.failed_solves(log) == 0
    # the 1 % band of the default scene holds with both keywords (measured: shock +0.19 %,
    # precursor -0.73 %, plateau +0.90 %)
    for key, err in res.errors().items():
        assert abs(err) < 0.01, (key, err, res.verdict())
    peak, width = compaction.front_peak_and_width(res, 1.3, 1.0e-4)
    # "a few h": the standard pair's front is 3.0 h wide, with both keywords 2.7 h; viscosity
    # 6 3, which also brings the peak near 3 %, widens it to 13 h (measured peak: +1.2 %)
    assert width < 4.0, width
    assert peak < 0.05, peak


def colliding(extra_pair, speed=400.0, nprocs=1):
    # two porous aluminium blocks at +-speed: the contact compacts them fully (alpha = 1). On 2
    # ranks the cut between them is put at the contact (x = 0, a third of the box), so that the
    # pairs across the front and the compacted pairs straddle it and use ghost K and states
    text = block_scene(extra_pair=extra_pair,
                       velocity=f"velocity a set {speed} 0.0 0.0 units box\nvelocity b set {-speed} 0.0 0.0 units box")
    return text + ("balance 1.0 x 0.3333333333\n" if nprocs == 2 else "")


STATE = """
compute st all sph/palpha/atom alpha
variable compacted atom c_st<=1.01375
compute ncomp all reduce sum v_compacted
variable px equal mass(all)*vcm(all,x)
variable eint atom mass*d_palpha_e
compute eint all reduce sum v_eint
thermo 50
thermo_style custom step time ke c_eint v_px c_ncomp
thermo_modify format float %.15g
"""


@pytest.mark.parametrize("nprocs,newton", [(1, "on"), (2, "off")])
def test_momentum_exact_and_energy_conserved(lammps, tmp_path, nprocs, newton):
    # the split changes how a pair's pressure force and density rates are shared, never
    # their balance: momentum is exact, total energy drifts only by the time integration
    text = f"newton {newton}\n" + colliding(FRONT, nprocs=nprocs) + STATE + "run 400\n"
    rc, log = lammps.run(text, str(tmp_path), nprocs=nprocs)
    assert rc == 0, log[-3000:]
    rows = last_thermo(log, ("Step",))
    first, last = rows[0], rows[-1]
    # compacted particles exist (alpha within the last 5 % of the crush): compacted_viscosity
    # acts (160 of them at the end)
    assert last["c_ncomp"] > 20, last
    pscale = first["KinEng"] * 2.0 / 400.0    # sum |p_i| = 2 KE / |v|
    # round-off of a few hundred steps: 1e-12 of sum |p_i|
    assert abs(last["v_px"] - first["v_px"]) <= 1e-12 * pscale
    # the integrator's error over 400 steps of a strong compaction: measured 1.6e-4 of the
    # kinetic energy with both keywords, -1.7e-4 with the standard pair; bound 2e-3
    e0 = first["KinEng"] + first["c_eint"]
    assert abs(last["KinEng"] + last["c_eint"] - e0) < 2e-3 * first["KinEng"], (first, last)


FIELDS = ("x", "vx", "d_palpha_rho", "d_palpha_e", "d_palpha_alpha")
DUMP = "write_dump all custom {name} id " + " ".join(FIELDS) + " modify sort id time yes format float %.17g\n"


@pytest.mark.parametrize("newton", ["on", "off"])
def test_ranks_agree_and_the_keywords_act(lammps, tmp_path, newton):
    res = {}
    for n, popts in ((1, FRONT), (2, FRONT), (1, "")):
        d = tmp_path / f"np{n}{'front' if popts else 'plain'}"
        d.mkdir()
        res[(n, popts)] = run_by_site(lammps, f"newton {newton}\n" + colliding(popts, nprocs=n), d, n, FIELDS)
    for f in FIELDS:
        a, b = res[(1, FRONT)][f], res[(2, FRONT)][f]
        scale = max(np.max(np.abs(a)), 1e-30)
        # summation order only (the ghosts' loading modulus and compacted flag are sent
        # with their state): 1e-9 of the field
        assert np.max(np.abs(a - b)) <= 1e-9 * scale, (f, np.max(np.abs(a - b)), scale)
    # and the keywords change the result (else the comparison above could not fail on them)
    d = res[(1, FRONT)]["d_palpha_rho"] - res[(1, "")]["d_palpha_rho"]
    assert np.max(np.abs(d)) > 1e-3 * np.max(res[(1, "")]["d_palpha_rho"])


def test_restart_keeps_both_keywords_bitwise(lammps, tmp_path):
    # the continuation does not repeat pair_style: both keywords come from the restart file
    base = colliding(FRONT).replace("neigh_modify every 1 delay 0 check yes", "neigh_modify every 1 delay 0 check no")
    base = base.replace("atom_modify map array", "atom_modify map array sort 0 0.0")
    a, b = restart_pair(lammps, base, 150, str(tmp_path), DUMP)
    log = open(str(tmp_path / "split" / "log.lammps")).read()
    assert "split stiffness, compacted_viscosity 8" in log
    for f in FIELDS:
        assert np.array_equal(a[f], b[f]), (f, np.max(np.abs(a[f] - b[f])))


@pytest.mark.parametrize("args,pattern", [
    ("split", r"Illegal pair_style sph/tillotson/palpha split command: missing argument"),
    ("split harmonic", r"unknown split 'harmonic' \(allowed: symmetric, stiffness\)"),
    ("compacted_viscosity 0.5", r"compacted_viscosity must be in \[1, 1000\] \(a factor on both viscosity "
                                r"coefficients\), got 0.5"),
    ("compacted_viscosity", r"Illegal pair_style sph/tillotson/palpha compacted_viscosity command: missing argument"),
    ("split stiffness density summation", r"split stiffness needs density continuity"),
    ("porosity none compacted_viscosity 4", r"compacted_viscosity needs a porosity closure"),
    ("porosity none split stiffness", r"split stiffness needs a porosity closure"),
])
def test_bad_front_keywords_are_named(lammps, tmp_path, args, pattern):
    rc, log = lammps.run(colliding(args) + "run 1\n", str(tmp_path))
    assert rc != 0, log[-1500:]
    assert re.search(pattern, log), log[-1500:]


# -- partial compaction: where the keywords act (pair page, "Compaction fronts"; validation.md,
# "Partial compaction"; bench/compaction_partial.py) --------------------------------------------

PARTIAL_UP = 220.0       # Rankine-Hugoniot final alpha - 1 = 0.064 (alpha0 - 1): just above the threshold
COMPACTED = 0.05         # COMPACTED_FRACTION of front_state (stiffness_split_kernel.h)


def run_partial(workdir, popts, dx=2.0e-4, every=10):
    """The example at PARTIAL_UP with alpha dumped every `every` steps; (analyse result, ids of
    the target particles ever flagged compacted, their x at 3.5 us, the piston face)."""
    import glob
    import os
    import subprocess
    text = open(compaction.example_script()).read()
    k = text.index("variable    snap index")
    text = text[:k] + f"dump ah all custom {every} alpha.dump id type c_state[2]\n" + text[k:]
    (workdir / "in.partial").write_text(text)
    cmd = compaction.lmp_command(1) + ["-in", "in.partial", "-var", "dx", repr(dx), "-var", "up", repr(PARTIAL_UP),
                                       "-var", "popts", popts, "-log", "log.lammps", "-nocite", "-screen", "none"]
    p = subprocess.run(cmd, cwd=str(workdir), capture_output=True, text=True, env=compaction._lmp_env(), timeout=600)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    res = compaction.analyse(glob.glob(os.path.join(str(workdir), "profile.*.dump")), dx, piston_speed=PARTIAL_UP)
    frames = compaction.read_frames(str(workdir / "alpha.dump"))
    ids, target = frames[0]["id"], frames[0]["type"] == 1
    amin = np.min([f["c_state[2]"] for f in frames], axis=0)
    last = compaction.read_dump(str(workdir / "profile.3.5e-6.dump"))
    order = np.argsort(last["id"])
    x_end = last["x"][order][np.searchsorted(last["id"][order], ids)]
    ever = target & (amin - 1.0 <= COMPACTED * (1.275 - 1.0) + 1e-12)
    return res, x_end[ever], res.piston_face


def test_partial_compaction_keywords_act_at_the_piston_face_only(tmp_path):
    import lammps_palpha as lp
    ref = lp.hugoniot(lp.load_material("porous.palpha", "porous_aluminium"), PARTIAL_UP).shock
    # the scene of the statement: the Rankine-Hugoniot plateau keeps pores just above the threshold
    assert 0.05 < (ref.alpha - 1.0) / 0.275 < 0.07, ref.alpha
    out = {}
    for name, popts in (("plain", ""), ("front", FRONT)):
        d = tmp_path / name
        d.mkdir()
        out[name] = run_partial(d, popts)
    dx = 2.0e-4
    for name, (res, x_flagged, face) in out.items():
        # no particle of the plateau or of the front is ever flagged compacted (alpha dumped every
        # 10 steps): only the target's first layer (16 particles), crushed to alpha ~ 1 by the
        # impulsive start of the piston, within 3 dx of its face
        assert 0 < len(x_flagged) <= 16, (name, len(x_flagged))
        assert np.all(x_flagged < face + 3.0 * dx), (name, x_flagged - face)
        # the shock speed against Rankine-Hugoniot: within 1 % with either pair (measured +0.57 %
        # standard, -0.24 % with both keywords)
        assert abs(res.errors()["shock speed"]) < 0.01, (name, res.verdict())
    plain, front = out["plain"][0], out["front"][0]
    # what the split at the piston face changes (documented: at dx 0.2 mm shock -0.81 points,
    # plateau of analyse -1.45 points; at 0.1 mm -0.28 and +1.28 points): bounds 1.2 and 2
    # points, the measured shifts with a margin for platform round-off in the start-up at the
    # face. These bounds do not tell a keyword acting in the plateau from one acting at the face
    # (at 230 m/s, whose plateau is compacted, the shift is -0.92 points at 0.2 mm); the flag
    # count above does (at 230 m/s: 32 flagged particles away from the face at 0.2 mm, 352 at 0.1)
    ds = front.errors()["shock speed"] - plain.errors()["shock speed"]
    dp = front.errors()["plateau pressure"] - plain.errors()["plateau pressure"]
    assert abs(ds) < 0.012, (ds, plain.verdict(), front.verdict())
    assert abs(dp) < 0.02, (dp, plain.verdict(), front.verdict())
