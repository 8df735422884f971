# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Per-atom smoothing length: pair_style sph/tillotson/palpha ... h variable
(doc/lammps/pair_sph_tillotson_palpha.rst, "Variable smoothing length";
doc/physics.md, "Variable smoothing length").

h = K rho^(-1/d) per atom, pairs interact with h_ij = (h_i + h_j)/2, the
neighbour list is LAMMPS' size list (radius = h) and fix sph/palpha rebuilds
it before any pair within h_i + h_j can be missing.

References, all independent of the code under test:
- uniform compression and expansion of a periodic box: the box volume V(t)
  (fix deform erate) gives the geometric law h = h_0 (V/V_0)^(1/3); the
  lattice sum of the SPH continuity equation for a linear velocity field
  (written here in Python, `lattice_moment`) gives the exact discrete law;
- missed pairs: a brute-force k-d tree search (scipy) over the dumped
  positions and h, against the pairs the pair style evaluated (compute pair);
- conservation: momentum to round-off, energy second order in dt;
- ranks and restart: the same run on 1, 2, 4 ranks, and through a restart file.
"""

import math
import os

import numpy as np
import pytest
from scipy.spatial import cKDTree

from conftest import POTENTIALS, block_scene, read_dump, restart_pair, thermo_rows


def variable(text, h_max, extra=""):
    """A block_scene text with per-atom h (atom_style sphere, per-atom mass)."""
    m = text.split("\nmass * ")[1].split()[0]
    text = text.replace("atom_style atomic", "atom_style sphere").replace(f"mass * {m}", f"set group all mass {m}")
    return text.replace("pair_style sph/tillotson/palpha porosity newton",
                        f"pair_style sph/tillotson/palpha porosity newton h variable h_max {h_max!r} {extra}")


# ---------------------------------------------------------------------------
# 1. uniform compression and expansion
# ---------------------------------------------------------------------------

DX, H0, N = 1.0e-4, 1.3e-4, 8


def dwdr(r, h):
    """dW/dr of the 3D M4 cubic spline (Monaghan 1992, eq. 2.6), written anew here."""
    q = r / h
    s = 1.0 / (math.pi * h ** 4)
    return np.where(q < 1.0, s * q * (-3.0 + 2.25 * q), np.where(q < 2.0, -s * 0.75 * (2.0 - q) ** 2, 0.0))


def lattice_moment(h_over_dx):
    """lambda = -(dx^3/3) sum_j r_j W'(r_j) over a simple-cubic lattice: the SPH
    continuity sum for a linear velocity field is drho/dt = lambda drho_geo/dt
    (1 in the continuum; 0.9935 at h = 1.3 dx)."""
    g = np.arange(-4, 5)
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    r = np.sqrt(X ** 2 + Y ** 2 + Z ** 2).ravel()
    r = r[r > 0]
    return -np.sum(r * dwdr(r, h_over_dx)) / 3.0


def discrete_law(L_end, rho0, steps=4000):
    """h at box scale L_end of the continuity-integrated density, lambda following h/dx."""
    L = np.linspace(1.0, L_end, steps + 1)
    rho = rho0
    for k in range(steps):
        lm = 0.5 * (L[k] + L[k + 1])
        h = H0 * (rho0 / rho) ** (1.0 / 3.0)
        rho += lattice_moment(h / (DX * lm)) * (rho0 / L[k + 1] ** 3 - rho0 / L[k] ** 3)
    return H0 * (rho0 / rho) ** (1.0 / 3.0)


def uniform_scene(R, e0, dt, nsteps):
    c = N * DX / 2
    return f"""
units si
atom_style sphere
boundary p p p
atom_modify map array
lattice sc {DX!r} origin 0.5 0.5 0.5
region box block 0 {N} 0 {N} 0 {N}
create_box 1 box
create_atoms 1 box
set type 1 mass {2700.0 * DX ** 3!r}
neighbor {0.4 * DX!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity none h variable h_max {2.2 * DX!r}
pair_coeff * * solids.palpha basalt
pair_coeff * * h {H0!r}
fix integrate all sph/palpha adapt no
set type 1 d_palpha_e {e0!r}
variable vx atom {R!r}*(x-{c!r})
variable vy atom {R!r}*(y-{c!r})
variable vz atom {R!r}*(z-{c!r})
velocity all set v_vx v_vy v_vz
fix box all deform 1 x erate {R!r} y erate {R!r} z erate {R!r} remap v
compute st all sph/palpha/atom h neighbors
compute hm all reduce ave c_st[1]
compute hn all reduce min c_st[1] c_st[2]
compute hx all reduce max c_st[1] c_st[2]
timestep {dt!r}
thermo_style custom step time c_hm c_hn[1] c_hx[1] c_hn[2] c_hx[2]
thermo_modify format float %.15g
thermo {nsteps // 10}
run {nsteps}
"""


# (true strain rate at t = 0, initial e, final box scale): basalt compressed to
# 0.6 of its size (rho x 4.6), and a hot basalt (e = 3e7 J/kg, P > 0 all the
# way: a gas, no tension) expanded to 1.6 (rho / 4.1)
UNIFORM = {"compression": (-2.0e5, 0.0, 0.6), "expansion": (3.0e5, 3.0e7, 1.6)}


@pytest.mark.parametrize("case", sorted(UNIFORM))
def test_h_follows_the_density_law(lammps, tmp_path, case):
    R, e0, L_end = UNIFORM[case]
    t_end = (L_end - 1.0) / R
    res = {}
    for n in (1000, 2000):
        d = tmp_path / f"n{n}"
        d.mkdir()
        (d / "solids.palpha").write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())
        rc, log = lammps.run(uniform_scene(R, e0, t_end / n, n), str(d))
        assert rc == 0, log[-3000:]
        res[n] = thermo_rows(log)
    rows = res[2000]
    # the neighbour number stays in a band: on this lattice 80 while 2h/dx stays
    # between the shells sqrt(6) and sqrt(8) (fixed h would reach 80 / 0.6^3 = 370
    # or 80 / 1.6^3 = 20)
    assert rows[:, 5].min() >= 76 and rows[:, 6].max() <= 84, rows[:, 5:7]
    # uniform: every atom has the same h, up to the one-step lag of the periodic
    # images behind the box (fix deform changes the box at the end of a step);
    # measured 1e-4 (compression) and 2e-3 (expansion of the gas)
    assert np.all((rows[:, 4] - rows[:, 3]) / rows[:, 2] < 5e-3), rows[:, 2:5]
    h1, h2 = res[1000][-1, 2], rows[-1, 2]
    # the geometric law h_0 (V/V_0)^(1/3) within 1 %: what separates the two is
    # the lattice moment of the kernel (lambda = 0.9935 at h = 1.3 dx), 0.2 to 0.5 %
    geo = H0 * L_end
    assert abs(h2 / geo - 1.0) < 1e-2, (h2, geo)
    # the discrete law (continuity sum on the lattice, independent Python) within
    # 2e-4 after removing the first-order error of the box lag by Richardson
    # extrapolation over dt and dt/2 (raw errors 3e-4 and 1.5e-4 in compression)
    h_inf = 2.0 * h2 - h1
    law = discrete_law(L_end, 2700.0)
    assert abs(h_inf / law - 1.0) < 2e-4, (h1, h2, h_inf, law)


# ---------------------------------------------------------------------------
# 2. no pair within h_i + h_j is ever missing from the list
# ---------------------------------------------------------------------------

NB = 10


def flow_scene(hvar, skin_dx=0.05, nsteps=300, every=1):
    """A jittered periodic block of basalt under a sinusoidal velocity field:
    compaction and expansion side by side (v_x = 2000 sin(2 pi x / L) m/s).
    LAMMPS' own rebuilds are off (every 10^6, check no): only fix sph/palpha's
    trigger keeps the list valid."""
    L = NB * DX
    hmode = f"h variable h_max {2.0 * H0!r}" if hvar else ""
    style = "sphere" if hvar else "atomic"
    mass = f"set type 1 mass {2700.0 * DX ** 3!r}" if hvar else f"mass 1 {2700.0 * DX ** 3!r}"
    hcol = "c_st" if hvar else ""
    return f"""
units si
atom_style {style}
boundary p p p
atom_modify map array
lattice sc {DX!r} origin 0.5 0.5 0.5
region box block 0 {NB} 0 {NB} 0 {NB}
create_box 1 box
create_atoms 1 box
displace_atoms all random {0.1 * DX!r} {0.1 * DX!r} {0.1 * DX!r} 4821 units box
{mass}
neighbor {skin_dx * DX!r} bin
neigh_modify every 1000000 delay 0 check no
pair_style sph/tillotson/palpha porosity none {hmode}
pair_coeff * * solids.palpha basalt
pair_coeff * * h {H0!r}
fix integrate all sph/palpha cfl 0.3
variable vx atom 2000.0*sin(2*PI*x/{L!r})
velocity all set v_vx 0.0 0.0
compute st all sph/palpha/atom h
compute p all pair sph/tillotson/palpha
thermo_style custom step c_p[1]
thermo_modify format float %.17g
thermo {every}
dump d all custom {every} flow.dump id x y z {hcol}
dump_modify d format float %.17g sort id
run {nsteps}
"""


def brute_force_pairs(d, L, h, lo=0.0):
    """Unique pairs with r < h_i + h_j in the periodic box of side(s) L from lo (k-d tree)."""
    L = np.asarray(L, dtype=float) * np.ones(3)
    pos = np.mod(np.stack([d["x"], d["y"], d["z"]], axis=1) - lo, L)
    tree = cKDTree(pos, boxsize=L)
    pairs = tree.query_pairs(r=2.0 * h.max() * (1 + 1e-12), output_type="ndarray")
    dv = pos[pairs[:, 0]] - pos[pairs[:, 1]]
    dv -= L * np.round(dv / L)
    r = np.sqrt(np.sum(dv * dv, axis=1))
    s = h[pairs[:, 0]] + h[pairs[:, 1]]
    # a pair within 1e-12 of its support could fall either way in the pair's
    # arithmetic (its r^2 and (h_i + h_j)^2 are rounded differently): counted
    # separately, expected to be none on a jittered lattice
    return int(np.sum(r < s * (1 - 1e-12))), int(np.sum(np.abs(r - s) <= 1e-12 * s))


def dump_frames(path):
    frames, lines = [], open(path).read().splitlines()
    k = 0
    while k < len(lines):
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        bounds = np.array([[float(v) for v in lines[k + 5 + a].split()[:2]] for a in range(3)])
        head = lines[k + 8].split()[2:]
        data = np.array([[float(v) for v in ln.split()] for ln in lines[k + 9:k + 9 + n]])
        frame = {c: data[:, i] for i, c in enumerate(head)}
        frame["lo"], frame["box"] = bounds[:, 0], bounds[:, 1] - bounds[:, 0]
        frames.append((step, frame))
        k += 9 + n
    return frames


@pytest.mark.parametrize("nprocs", [1, 2])
def test_no_pair_is_missed(lammps, tmp_path, nprocs):
    (tmp_path / "solids.palpha").write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())
    rc, log = lammps.run(flow_scene(True), str(tmp_path), nprocs=nprocs)
    assert rc == 0, log[-3000:]
    L = NB * DX
    evaluated = {int(r[0]): r[1] for r in thermo_rows(log)}
    frames = dump_frames(str(tmp_path / "flow.dump"))
    assert len(frames) == 301    # every step: a list that is short of a pair for a single step shows
    h0 = frames[0][1]["c_st"]
    for step, d in frames:
        n, edge = brute_force_pairs(d, L, d["c_st"])
        assert edge == 0
        assert evaluated[step] == n, (step, evaluated[step], n)
    # the test has teeth: h and the positions moved by more than the skin
    # (0.05 dx), so a list built once would have missed pairs
    hs = np.array([d["c_st"] for _, d in frames])
    assert np.max(np.abs(hs - h0)) > 2 * 0.05 * DX
    assert hs.min() < 0.95 * H0 and hs.max() > 1.05 * H0    # compaction and expansion (0.88 and 1.19 H0)
    builds = int(log.split("Neighbor list builds =")[1].split()[0])
    assert 3 <= builds < 300, builds    # rebuilt when needed, not at every step


def test_no_pair_is_missed_when_only_the_box_moves(lammps, tmp_path):
    # the box term of the trigger alone: atoms at rest, the periodic box
    # shrinking under fix deform remap none (the images approach, the atoms
    # barely move at first), LAMMPS' own rebuilds off
    (tmp_path / "solids.palpha").write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())
    text = flow_scene(True, nsteps=200).replace("velocity all set v_vx 0.0 0.0",
                                                "fix box all deform 1 x final 0.0 $(0.9*lx) units box remap none")
    text = text.replace("fix integrate all sph/palpha cfl 0.3", "fix integrate all sph/palpha adapt no\ntimestep 5e-9")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    evaluated = {int(r[0]): r[1] for r in thermo_rows(log)}
    frames = dump_frames(str(tmp_path / "flow.dump"))
    assert len(frames) == 201
    for k, (step, d) in enumerate(frames):
        # the evaluation of a step sees the box of the step before: fix deform
        # changes it at the end of the step, after the forces (and the dump
        # shows the changed box)
        prev = frames[max(k - 1, 0)][1]
        n, edge = brute_force_pairs(d, prev["box"], d["c_st"], lo=prev["lo"])
        assert edge == 0
        assert evaluated[step] == n, (step, evaluated[step], n)
    L0, L1 = frames[0][1]["box"][0], frames[-1][1]["box"][0]
    assert L1 < L0 - 2 * 0.05 * DX    # the images moved by more than the skin


def test_missed_pairs_are_detected_without_the_trigger(lammps, tmp_path):
    # negative control of the counting: fixed h and no rebuild at all (LAMMPS'
    # check off) loses pairs, and the brute-force count sees it
    (tmp_path / "solids.palpha").write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())
    rc, log = lammps.run(flow_scene(False), str(tmp_path))
    assert rc == 0, log[-3000:]
    evaluated = {int(r[0]): r[1] for r in thermo_rows(log)}
    _, d = dump_frames(str(tmp_path / "flow.dump"))[-1]
    n, _ = brute_force_pairs(d, NB * DX, np.full(len(d["x"]), H0))
    assert evaluated[300] < n, (evaluated[300], n)


# ---------------------------------------------------------------------------
# 3. conservation, ranks, restart
# ---------------------------------------------------------------------------

def collide_text(cfl):
    base = block_scene(velocity="velocity a set 300.0 0.0 0.0 units box\nvelocity b set -300.0 0.0 0.0 units box",
                       fix_args=f"cfl {cfl}")
    return variable(base, 4.0e-4) + """
variable t equal time
fix stop all halt 1 v_t >= 2.0e-6 error continue
run 0
write_dump all custom start.dump id mass x vx vy vz d_palpha_e d_palpha_h modify sort id time yes
run 100000
write_dump all custom end.dump id mass x vx vy vz d_palpha_e d_palpha_h modify sort id time yes
"""


def totals(d):
    m = d["mass"]
    p = np.array([np.sum(m * d[k]) for k in ("vx", "vy", "vz")])
    return p, 0.5 * np.sum(m * (d["vx"] ** 2 + d["vy"] ** 2 + d["vz"] ** 2)) + np.sum(m * d["d_palpha_e"])


def test_conservation(lammps, tmp_path):
    out = {}
    for cfl in (0.3, 0.15):
        rc, log = lammps.run(collide_text(cfl), str(tmp_path / f"c{cfl}"))
        assert rc == 0, log[-3000:]
        out[cfl] = (read_dump(str(tmp_path / f"c{cfl}" / "start.dump")), read_dump(str(tmp_path / f"c{cfl}" / "end.dump")))
    s, e = out[0.3]
    # the collision compacted the porous blocks: h really varied
    assert np.min(e["d_palpha_h"]) < 0.95 * np.min(s["d_palpha_h"])
    scale = np.sum(s["mass"] * np.abs(s["vx"]))
    # momentum: h_ij is symmetric, so the pair forces stay antisymmetric term by
    # term; round-off over ~1e3 steps of ~50-term sums, 1e-12 of the scale
    dp = totals(e)[0] - totals(s)[0]
    assert np.all(np.abs(dp) <= 1e-12 * scale), (dp, scale)
    # energy: exact in the space-discrete equations (symmetric h_ij), O(dt^2) in
    # time: same bounds as the fixed-h test (test_conservation.py)
    ke0 = 0.5 * np.sum(s["mass"] * s["vx"] ** 2)
    err = {c: abs(totals(b)[1] - totals(a)[1]) / ke0 for c, (a, b) in out.items()}
    assert err[0.3] < 2e-3, err
    assert err[0.15] < 0.5 * err[0.3], err


FIELDS = ("x", "vx", "d_palpha_rho", "d_palpha_e", "d_palpha_alpha", "d_palpha_h")
DUMP = "write_dump all custom {name} id " + " ".join(FIELDS) + " modify sort id time yes format float %.17g\n"


def bar():
    # the piston-driven porous bar of test_parallel_restart.py with per-atom h
    return variable(block_scene(dx=2.0e-4, n=(24, 4, 4),
                                velocity="velocity a set 458.0 0.0 0.0 units box\nfix drive a setforce 0.0 0.0 0.0"),
                    3.0e-4)


def test_ranks_agree_to_round_off(lammps, tmp_path):
    res = {}
    for n in (1, 2, 4, "2 newton off"):
        np_ = 2 if isinstance(n, str) else n
        text = ("newton off\n" if isinstance(n, str) else "") + bar() + \
            "write_dump all custom start.dump id x y z modify sort id format float %.17g\nrun 300\n" + \
            DUMP.format(name="end.dump")
        rc, log = lammps.run(text, str(tmp_path / f"np{n}".replace(" ", "_")), nprocs=np_)
        assert rc == 0, log[-3000:]
        assert f"{np_} by 1 by 1 MPI processor grid" in log
        s = read_dump(str(tmp_path / f"np{n}".replace(" ", "_") / "start.dump"))
        e = read_dump(str(tmp_path / f"np{n}".replace(" ", "_") / "end.dump"))
        site = np.round(np.stack([s["x"], s["y"], s["z"]], axis=1) / 2.0e-4, 3)
        order = np.lexsort(site.T[::-1])
        res[n] = {f: e[f][order] for f in FIELDS}
    # compacted (alpha0 = 1.275): h down to 0.92 of the virgin h
    assert np.min(res[1]["d_palpha_h"]) < 0.95 * np.max(res[1]["d_palpha_h"])
    for n in (2, 4, "2 newton off"):
        for f in FIELDS:
            a, b = res[1][f], res[n][f]
            # round-off of different summation orders, as for fixed h (newton off: the
            # half size list without newton, every cross-rank pair on both ranks)
            assert np.max(np.abs(a - b)) <= 1e-9 * np.max(np.abs(a)), (n, f)


def test_restart_continues_bitwise(lammps, tmp_path):
    base = bar().replace("neigh_modify every 1 delay 0 check yes", "neigh_modify every 1 delay 0 check no")
    base = base.replace("atom_modify map array", "atom_modify map array sort 0 0.0")
    a, b = restart_pair(lammps, base, 150, str(tmp_path), DUMP, extra_fixes="fix drive a setforce 0.0 0.0 0.0")
    assert a["step"] == b["step"] == 300
    for f in FIELDS:
        assert np.array_equal(a[f], b[f]), (f, np.max(np.abs(a[f] - b[f])))


# ---------------------------------------------------------------------------
# 4. bad input
# ---------------------------------------------------------------------------

GOOD = variable(block_scene(), 4.0e-4)


def bad(old, new):
    assert old in GOOD, old
    return GOOD.replace(old, new, 1)


BAD = {
    "no h_max": (bad("h variable h_max 0.0004", "h variable"), r"h variable needs h_max VALUE"),
    "unknown h mode": (bad("h variable", "h adaptive"), r"unknown h mode 'adaptive' \(allowed: fixed, variable\)"),
    "h_min above h_max": (bad("h_max 0.0004", "h_max 0.0004 h_min 0.001"), r"h_min 0.001 must be smaller than h_max 0.0004"),
    "h_max with h fixed": (bad("h variable h_max 0.0004", "h_max 0.0004"), r"keyword h_max needs h variable"),
    "bad h_max": (bad("h_max 0.0004", "h_max -1"), r"h_max must be > 0 \(m\), got -1"),
    "bad eta": (bad("h_max 0.0004", "h_max 0.0004 h_init eta 0"), r"h_init eta must be in \[0.1, 100\]"),
    "unknown h_init": (bad("h_max 0.0004", "h_max 0.0004 h_init mass"), r"unknown h_init 'mass' \(allowed: type, eta VALUE\)"),
    "atom_style atomic": (bad("atom_style sphere", "atom_style atomic").replace(
        "set group all mass", "mass *") + "run 1\n", r"h variable needs atom_style sphere"),
    "cross-type h": (GOOD + "pair_coeff 1 1 h 2.4e-4\npair_coeff 2 2 h 2.8e-4\npair_coeff 1 2 h 2.7e-4\nrun 1\n", r"pair_coeff 1 2 h 0.00027 differs from the mean 0.00026 of the types' h"),
    "type h above h_max": (bad("h_max 0.0004", "h_max 0.0002") + "run 1\n", r"is outside \[h_min, h_max\]"),
    "fix for fixed h": (GOOD.replace("fix integrate all sph/palpha \n", "").replace(
        "h variable h_max 0.0004", "") + "fix integrate all sph/palpha\npair_style sph/tillotson/palpha porosity newton h variable h_max 4e-4\n"
        "pair_coeff * * porous.palpha porous_aluminium porous_aluminium\npair_coeff * * h 2.6e-4\nrun 1\n",
        r"defined with h fixed but the pair style now has h variable"),
    "neighbors before the first run": (GOOD + "compute nb all sph/palpha/atom neighbors\n"
                                       "write_dump all custom x.dump id c_nb\n",
                                       # LAMMPS stops it first; ours is the guard behind it
                                       r"cannot be invoked before initialization by a run|"
                                       r"the per-atom h \(h variable\) is set at the start of the first run"),
}


def test_fix_moving_atoms_after_the_check_is_named(lammps, tmp_path):
    # fix wall/reflect moves atoms in post_integrate: defined after fix sph/palpha
    # it would escape the rebuild check, and the log says so
    text = GOOD.replace("boundary f p p", "boundary f p p") + "fix wall all wall/reflect xlo EDGE xhi EDGE\nrun 5\n"
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-2000:]
    assert "fix wall (wall/reflect) acts in post_integrate after it" in log, log[-2000:]
    text = GOOD.replace("fix integrate all sph/palpha", "fix wall all wall/reflect xlo EDGE xhi EDGE\n"
                        "fix integrate all sph/palpha") + "run 5\n"
    rc, log = lammps.run(text, str(tmp_path / "before"))
    assert rc == 0, log[-2000:]
    assert "acts in post_integrate after it" not in log


def test_a_cap_far_above_h_is_named(lammps, tmp_path):
    rc, log = lammps.run(bad("h_max 0.0004", "h_max 0.002") + "run 1\n", str(tmp_path))
    assert rc == 0, log[-2000:]
    assert "h_max 0.002 is 7.7 times the largest initial h 0.00026" in log, log[-2000:]


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_names_the_problem(lammps, tmp_path, name):
    import re
    text, pattern = BAD[name]
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0, log[-1500:]
    assert "ERROR" in log and re.search(pattern, log), (name, log[-1500:])


# ---------------------------------------------------------------------------
# 5. with the other options of the pair
# ---------------------------------------------------------------------------

OPTIONS = {
    "rate closure": ("porous_aluminium", "porosity rate", ""),
    "correction and balsara": ("porous_aluminium", "porosity newton correction yes balsara yes", ""),
    "artificial stress": ("porous_aluminium", "porosity newton artificial_stress 0.3 4", ""),
    "strength and damage": ("al_strong", "porosity none", "fix dmg all sph/damage seed 3 growth grady-kipp\n"),
}


@pytest.mark.parametrize("name", sorted(OPTIONS))
def test_options_with_variable_h(lammps, tmp_path, name):
    # every per-pair option reads h_ij and every per-particle one h_i: a
    # collision with h variable conserves momentum to round-off and energy to
    # the integrator's order with each of them (the bounds of test_conservation)
    mat, popts, extra = OPTIONS[name]
    if mat == "al_strong":
        from test_strength import material
        material(tmp_path / "al.palpha", extra="  shear_modulus 2.6e10\n  yield von_mises\n  Y0 2.76e8\n"
                                              "  weibull_k 1e29\n  weibull_m 9\n")
        base = block_scene(closure="none", material="aluminium", file="al.palpha",
                           velocity="velocity a set 100.0 0.0 0.0 units box\nvelocity b set -100.0 0.0 0.0 units box")
        base = base.replace("pair_coeff * * al.palpha aluminium aluminium", "pair_coeff * * al.palpha al_strong al_strong")
        base = base.replace("porosity none", "porosity newton")
    else:
        base = block_scene(velocity="velocity a set 300.0 0.0 0.0 units box\nvelocity b set -300.0 0.0 0.0 units box")
    text = variable(base, 4.0e-4).replace("porosity newton", popts, 1) + extra + """
variable eint atom mass*d_palpha_e
compute eint all reduce sum v_eint
compute hh all sph/palpha/atom h
compute hmin all reduce min c_hh
compute hmax all reduce max c_hh
variable px equal mass(all)*vcm(all,x)
thermo 50
thermo_style custom step ke c_eint v_px c_hmin c_hmax
thermo_modify format float %.15g
run 300
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    rows = thermo_rows(log)
    first, last = rows[0], rows[-1]
    pscale = 2.0 * first[1] / (100.0 if mat == "al_strong" else 300.0)    # sum |p_i| = 2 KE / |v|
    assert abs(last[3] - first[3]) <= 1e-12 * pscale, (first[3], last[3], pscale)
    assert abs(last[1] + last[2] - first[1] - first[2]) < 5e-3 * first[1], (first, last)
    assert rows[:, 4].min() < (1.0 - 1e-3) * rows[1:, 5].max()    # h moved (0.6 % in the solid aluminium)
