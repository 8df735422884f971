# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""fix sph/damage in LAMMPS (doc/lammps/fix_sph_damage.rst).

References are independent of the code under test:
- the flaws of a body against the Weibull law they sample (Kolmogorov-Smirnov
  on each atom's weakest flaw: CDF 1 - exp(-k V eps^m), V = m/rho0);
- the damage history of atoms against the Grady-Kipp update re-computed here
  from the dumped stress (numpy's eigenvalues, our own E and c_g): the strain,
  the flaws it activates, the growth by n c_g/R_s dt up to the cap;
- porous damage against its formula from the dumped alpha_p;
- ranks and restart: the same atom IDs carry the same flaws and damage.
The test material is Tillotson basalt (potentials/solids.palpha) with strength
and flaw parameters of the order of Benz & Asphaug (1999) (test values)."""

import math
import os

import numpy as np
import pytest

from conftest import POTENTIALS, last_thermo
from lammps_palpha import dump

K_W, M_W = 1.0e29, 9.0          # Weibull k (m^-3), m
MU, Y0 = 2.27e10, 3.5e9         # shear modulus, von Mises yield
DX, H = 1.0e-4, 1.3e-4
RHO0 = 2700.0
NFLAW = 16


def material(path, extra=f"  shear_modulus {MU}\n  yield von_mises\n  Y0 {Y0}\n  weibull_k {K_W}\n  weibull_m {M_W}\n"):
    text = open(os.path.join(POTENTIALS, "solids.palpha")).read()
    i = text.index("material basalt")
    block = text[i:text.index("\nend", i)].replace("material basalt", "material basalt_d")
    # the test's own flaw values replace the bundled ones
    block = "\n".join(ln for ln in block.splitlines() if not ln.strip().startswith("weibull_"))
    path.write_text("# DATE: 2026-12-15 UNITS: si CONTRIBUTOR: tests CITATION: Benz & Asphaug (1999) + test values\n"
                    + block + "\n" + extra + "end\n")


def bar(create="create_atoms 1 region body", damage="fix dmg all sph/damage seed 12345", extra="",
        neigh="check yes"):
    """A bar of 200 x 4 x 4 atoms (periodic in y, z) stretched by a linear velocity
    field of +-150 m/s at its ends: uniaxial tension in the middle until the
    release waves from the free ends arrive. The box is fixed and longer than
    the bar (a shrink-wrapped box changes the ghosts' positions by round-off
    after a restart, so restarts would not be bitwise)."""
    return f"""
units si
atom_style atomic
boundary f p p
atom_modify map array sort 0 0.0
lattice sc {DX} origin 0.5 0.5 0.5
region box block -130 130 0 4 0 4
region body block -100 100 0 4 0 4
{"create_box 1 box" if create.startswith("create_atoms") else ""}
{create}
mass 1 {RHO0 * DX ** 3!r}
neighbor {0.4 * DX!r} bin
neigh_modify every 1 delay 0 {neigh}
pair_style sph/tillotson/palpha porosity none
pair_coeff * * basalt.palpha basalt_d
pair_coeff * * h {H!r}
fix integrate all sph/palpha
{damage}
{extra}
"""


STRETCH = "velocity all ramp vx -150 150 x -0.01 0.01 units box\n"
FLAW_COLS = " ".join(f"f_dmg[{6 + k}]" for k in range(NFLAW))


@pytest.fixture(scope="module")
def mat(tmp_path_factory):
    d = tmp_path_factory.mktemp("damage_mat")
    material(d / "basalt.palpha")
    return str(d / "basalt.palpha")


def run_in(lammps, tmp, name, text, mat, nprocs=1):
    d = os.path.join(str(tmp), name)
    os.makedirs(d, exist_ok=True)
    with open(mat) as src, open(os.path.join(d, "basalt.palpha"), "w") as dst:
        dst.write(src.read())
    rc, log = lammps.run(text, d, nprocs=nprocs)
    assert rc == 0, log[-3000:]
    return d, log


def test_flaws_follow_weibull_and_atom_ids(lammps, tmp_path, mat):
    """KS of the weakest flaw per atom against 1 - exp(-k V eps^m) (0.1 % level:
    1.949/sqrt(N)); the flaws are ascending; 1, 2 and 4 ranks give every atom ID
    the same flaws, bit for bit (they depend on seed, ID and volume only)."""
    text = bar() + "run 0\n" + f"write_dump all custom flaws.dump id {FLAW_COLS} modify sort id format float %.17g\n"
    got = {}
    for n in (1, 2, 4):
        d, _ = run_in(lammps, tmp_path, f"np{n}", text, mat, nprocs=n)
        fr = dump.read(os.path.join(d, "flaws.dump"))[0]
        got[n] = np.column_stack([fr[f"f_dmg[{6 + k}]"] for k in range(NFLAW)])
    for n in (2, 4):
        assert np.array_equal(got[1], got[n]), f"flaws differ between 1 and {n} ranks"
    fl = got[1]
    assert np.all(np.diff(fl, axis=1) > 0.0)
    V = DX ** 3    # m/rho at assignment: the bar starts at rho0
    e1 = np.sort(fl[:, 0])
    N = len(e1)
    F = 1.0 - np.exp(-K_W * V * e1 ** M_W)
    ks = max(np.max(np.abs(F - np.arange(N) / N)), np.max(np.abs(F - np.arange(1, N + 1) / N)))
    assert ks < 1.949 / math.sqrt(N), f"KS statistic {ks:.4f} for {N} atoms"


def test_damage_history_matches_grady_kipp_update(lammps, tmp_path, mat):
    """Every step of the stretch, for every atom that takes damage: the strain
    sigma_1/((1 - D) E) from the dumped stress, the flaws it activates, and
    D_t^{1/3} grown by n 0.4 c_L/h dt up to (n/16)^{1/3}, re-computed here."""
    cols = "id c_st[1] c_st[2] c_st[3] c_st[4] c_st[5] c_st[6] c_st[7] c_st[8] c_st[9] " \
           "f_dmg[1] f_dmg[2] f_dmg[4] f_dmg[5] " + FLAW_COLS
    text = bar(extra="compute st all sph/palpha/atom pressure rho sound sxx syy szz sxy sxz syz\n") + STRETCH + f"""
dump d all custom 1 hist.dump {cols}
dump_modify d sort id time yes format float %.17g
run 260
"""
    d, _ = run_in(lammps, tmp_path, "hist", text, mat)
    frs = dump.read(os.path.join(d, "hist.dump"))
    fl = np.column_stack([frs[0][f"f_dmg[{6 + k}]"] for k in range(NFLAW)])
    nat = len(fl)
    dcbrt = np.zeros(nat)
    nact = np.zeros(nat, dtype=int)
    D = np.zeros(nat)
    checked = 0
    for prev, fr in zip(frs[:-1], frs[1:]):
        dt = fr.time - prev.time
        P, rho, c = fr["c_st[1]"], fr["c_st[2]"], fr["c_st[3]"]
        f = 1.0 - D    # von Mises: the deviator that acts is (1 - D) S, D of the step start
        S = np.zeros((nat, 3, 3))
        for (a, b), k in zip([(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)], range(4, 10)):
            S[:, a, b] = S[:, b, a] = f * fr[f"c_st[{k}]"]
        sig1 = np.linalg.eigvalsh(S)[:, -1] - P
        K = rho * c ** 2 - 4.0 * MU / 3.0
        E = 9.0 * K * MU / (3.0 * K + MU)
        with np.errstate(divide="ignore", invalid="ignore"):
            eps = np.where((sig1 > 0) & (D < 1.0), sig1 / ((1.0 - D) * E), 0.0)
        nact = np.maximum(nact, (fl <= eps[:, None]).sum(axis=1))
        cap = np.where(nact > 0, (nact / NFLAW) ** (1.0 / 3.0), 0.0)
        grown = np.minimum(dcbrt + nact * 0.4 * c / H * dt, cap)
        dcbrt = np.maximum(dcbrt, grown)
        D = np.minimum(1.0, dcbrt ** 3)
        # eigenvalues by another algorithm than ours (Smith's trigonometric form):
        # the strain agrees to 1e-7 relative (its stated accuracy for near-double
        # roots; uniaxial strain has two equal lateral stresses), so an atom whose
        # strain lies that close to one of its thresholds may activate a step apart
        np.testing.assert_allclose(fr["f_dmg[5]"], eps, rtol=1e-7, atol=1e-30)
        close = np.any(np.abs(fl - eps[:, None]) <= 1e-7 * fl, axis=1)
        ok = ~close
        assert np.array_equal(fr["f_dmg[4]"][ok].astype(int), nact[ok])
        np.testing.assert_allclose(fr["f_dmg[2]"][ok], dcbrt[ok] ** 3, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(fr["f_dmg[1]"][ok], D[ok], rtol=1e-9, atol=1e-15)
        # carry the code's state forward where the reference cannot decide
        dcbrt[close] = np.cbrt(fr["f_dmg[2]"][close])
        nact[close] = fr["f_dmg[4]"][close].astype(int)
        D = fr["f_dmg[1]"].copy()
        checked += int(np.sum(nact[ok] > 0))
    # the scene damages: many atom-steps with active flaws, some atoms fully damaged
    assert checked > 10000
    assert np.sum(frs[-1]["f_dmg[1]"] >= 1.0) > 100


def test_full_damage_carries_no_tension(lammps, tmp_path, mat):
    """After the stretch: fully damaged atoms carry no tension (P >= 0; the
    deviator that acts, (1 - D) S, is zero by the history test's factor); no
    state is NaN; the compute's damage column is the fix's; the growth stopped
    (the global vector)."""
    text = bar(extra="compute st all sph/palpha/atom pressure damage von_mises\n"
                     "thermo_style custom step time f_dmg[1] f_dmg[2] f_dmg[3]\nthermo 100\n") + STRETCH + """
run 800
write_dump all custom end.dump id x c_st[1] c_st[2] c_st[3] f_dmg[1] f_dmg[2] f_dmg[3] modify sort id format float %.17g
"""
    d, log = run_in(lammps, tmp_path, "full", text, mat)
    fr = dump.read(os.path.join(d, "end.dump"))[0]
    assert all(np.all(np.isfinite(fr[c])) for c in fr.columns)
    full = fr["f_dmg[1]"] >= 1.0
    assert full.sum() > 100
    assert np.all(fr["c_st[1]"][full] >= 0.0)
    np.testing.assert_array_equal(fr["c_st[2]"], fr["f_dmg[1]"])    # the compute reads the fix
    rows = last_thermo(log, ["f_dmg[1]"])
    assert rows[-1]["f_dmg[1]"] == full.sum()
    assert rows[-1]["f_dmg[1]"] == rows[-2]["f_dmg[1]"]    # the released bar takes no more damage
    assert 0.0 < rows[-1]["f_dmg[3]"] < 1.0


@pytest.mark.parametrize("growth", ["", "growth grady-kipp"])
def test_ranks_and_restart(lammps, tmp_path, mat, growth):
    """The same atom IDs (read_data of a file written on one rank) on 1, 2 and 4
    ranks: the damage of every atom agrees to 1e-9 (the stresses differ by
    round-off only, so activations happen on the same steps); run 2N against
    run N + restart + run N: bitwise; a restart file read by the other growth
    law is an error. Both growth laws."""
    d0, _ = run_in(lammps, tmp_path, "data", bar(damage="") + "write_data bar.data\n", mat)
    data = os.path.join(d0, "bar.data")
    # dlimit 0.1: the time step follows the damage growth, and the restart must keep it
    fixline = f"fix dmg all sph/damage seed 12345 dlimit 0.1 {growth}"
    base = lambda: bar(create=f"read_data {data}", neigh="check no", damage=fixline) + STRETCH
    extra = " f_dmg[5] f_dmg[6] f_dmg[11]" if growth else ""
    out = "write_dump all custom {name} id x vx f_dmg[1] f_dmg[2] f_dmg[4]" + extra + \
        " modify sort id format float %.17g\n"
    res = {}
    for n in (1, 2, 4):
        d, _ = run_in(lammps, tmp_path, f"r{n}", base() + "run 300\n" + out.format(name="r.dump"), mat, nprocs=n)
        res[n] = dump.read(os.path.join(d, "r.dump"))[0]
    assert np.sum(res[1]["f_dmg[4]"] > 0) > 500    # damage is under way at step 300
    for n in (2, 4):
        np.testing.assert_allclose(res[n]["f_dmg[1]"], res[1]["f_dmg[1]"], rtol=0, atol=1e-9)
        np.testing.assert_array_equal(res[n]["f_dmg[4]"], res[1]["f_dmg[4]"])
    # restart
    d, _ = run_in(lammps, tmp_path, "split", base() + "run 150\nwrite_restart half.restart\n", mat)
    cont = f"""
units si
atom_modify map array sort 0 0.0
read_restart half.restart
neighbor {0.4 * DX!r} bin
neigh_modify every 1 delay 0 check no
fix integrate all sph/palpha
{fixline}
run 150
"""
    rc, log = lammps.run(cont + out.format(name="c.dump"), d, name="in.cont")
    assert rc == 0, log[-3000:]
    assert "written with seed" not in log
    c = dump.read(os.path.join(d, "c.dump"))[0]
    cols = ["x", "vx", "f_dmg[1]", "f_dmg[2]", "f_dmg[4]"] + (["f_dmg[6]", "f_dmg[11]"] if growth else [])
    for col in cols:
        assert np.array_equal(c[col], res[1][col]), col
    if growth:
        # the cursor (column 6) lies above the strain of every atom (column 5)
        assert np.all(c["f_dmg[6]"] > c["f_dmg[5]"])
    other = "fix dmg all sph/damage seed 12345 dlimit 0.1" + ("" if growth else " growth grady-kipp")
    rc, log = lammps.run(cont.replace(fixline, other), d, name="in.other")
    assert rc != 0 and "the restart file was written with growth" in log, log[-1500:]
    # another seed continues differently: said once, and the run goes on
    rc, log = lammps.run(cont.replace("seed 12345", "seed 777").replace("run 150", "run 5"), d, name="in.seed")
    assert rc == 0, log[-1500:]
    assert "the restart file was written with seed 12345, this fix has seed 777" in log, log[-1500:]
    assert ("every later flaw activation" in log) == bool(growth)


def test_no_damage_scene_bitwise_unchanged(lammps, tmp_path, mat):
    """A compressive scene never activates a flaw: with the fix it is bitwise the
    run without it (nothing else changes when no atom is damaged)."""
    comp = "velocity all ramp vx 150 -150 x -0.01 0.01 units box\n"
    out = "run 200\nwrite_dump all custom o.dump id x vx {cols} modify sort id format float %.17g\n"
    d1, _ = run_in(lammps, tmp_path, "with", bar() + comp + out.format(cols="f_dmg[1] f_dmg[4]"), mat)
    d2, _ = run_in(lammps, tmp_path, "without", bar(damage="") + comp + out.format(cols=""), mat)
    a, b = dump.read(os.path.join(d1, "o.dump"))[0], dump.read(os.path.join(d2, "o.dump"))[0]
    for col in ("x", "vx"):
        assert np.array_equal(a[col], b[col])
    assert np.all(a["f_dmg[4]"] == 0) and np.all(a["f_dmg[1]"] == 0)    # no flaw activated, no damage


def test_porous_damage_follows_distension(lammps, tmp_path):
    """Compaction of porous aluminium: D = D_p = 1 - (alpha_p - 1)/(alpha0 - 1)
    atom by atom (no flaws: the material has no Weibull parameters), 1 where
    fully compacted."""
    text = f"""
units si
atom_style atomic
boundary s p p
atom_modify map array
lattice sc {DX} origin 0.5 0.5 0.5
region box block 0 60 0 4 0 4
create_box 1 box
create_atoms 1 box
mass 1 {2700.0 / 1.275 * DX ** 3!r}
region pist block 0 6 0 4 0 4
group piston region pist
neighbor {0.3 * DX!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity newton
pair_coeff * * porous.palpha porous_aluminium
pair_coeff * * h {H!r}
fix integrate all sph/palpha
fix dmg all sph/damage seed 3
velocity piston set 458 0 0 units box
fix drive piston setforce 0 0 0
compute st all sph/palpha/atom alpha_p damage
run 300
write_dump all custom p.dump id c_st[1] c_st[2] f_dmg[1] f_dmg[2] f_dmg[3] modify sort id format float %.17g
"""
    d = os.path.join(str(tmp_path), "porous")
    rc, log = lammps.run(text, d)
    assert rc == 0, log[-3000:]
    fr = dump.read(os.path.join(d, "p.dump"))[0]
    ref = np.clip(1.0 - (fr["c_st[1]"] - 1.0) / (1.275 - 1.0), 0.0, 1.0)
    np.testing.assert_allclose(fr["f_dmg[3]"], ref, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(fr["f_dmg[1]"], fr["f_dmg[3]"])    # no tensile damage without flaws
    assert np.all(fr["f_dmg[2]"] == 0.0)
    assert np.sum(fr["f_dmg[1]"] == 1.0) > 50 and np.sum(fr["f_dmg[1]"] == 0.0) > 50


BAD = [
    ("fix dmg all sph/damage", "requires the keyword seed"),
    ("fix dmg all sph/damage seed 0", "seed must be a positive integer"),
    ("fix dmg all sph/damage seed -4", "seed must be a positive integer"),
    ("fix dmg all sph/damage seed 1 flaws 0", "flaws must be an integer in [1, 64]"),
    ("fix dmg all sph/damage seed 1 flaws 65", "flaws must be an integer in [1, 64]"),
    ("fix dmg all sph/damage seed 1 dlimit 0", "dlimit must be none or a number in (0, 1]"),
    ("fix dmg all sph/damage seed 1 dlimit 2", "dlimit must be none or a number in (0, 1]"),
    ("fix dmg all sph/damage seed 1 porous maybe", "Fix sph/damage keyword porous: expected yes or no, got 'maybe'"),
    ("fix dmg all sph/damage seed 1 colour red", "Unknown fix sph/damage keyword: colour"),
    ("fix dmg all sph/damage seed 1 growth fast", "growth must be benz-asphaug or grady-kipp, got fast"),
    ("fix dmg all sph/damage seed 1 growth grady-kipp flaws 8", "flaws applies to growth benz-asphaug only"),
    ("fix dmg all sph/damage seed 1 flaws", "Illegal fix sph/damage flaws"),
    ("fix dmg all sph/damage seed 1\nfix dmg2 all sph/damage seed 2", "Only one fix sph/damage"),
]


@pytest.mark.parametrize("line,msg", BAD)
def test_bad_input(lammps, tmp_path, mat, line, msg):
    text = bar(damage=line) + "run 0\n"
    d = os.path.join(str(tmp_path), "bad")
    os.makedirs(d, exist_ok=True)
    with open(mat) as src, open(os.path.join(d, "basalt.palpha"), "w") as dst:
        dst.write(src.read())
    rc, log = lammps.run(text, d)
    assert rc != 0 and msg in log, log[-1500:]


def test_bad_order_and_materials(lammps, tmp_path, mat):
    """The fix before fix sph/palpha; a scene with nothing to damage; half a
    Weibull pair in the material file."""
    d = os.path.join(str(tmp_path), "order")
    os.makedirs(d, exist_ok=True)
    with open(mat) as src, open(os.path.join(d, "basalt.palpha"), "w") as dst:
        dst.write(src.read())
    text = bar(damage="").replace("fix integrate all sph/palpha", "fix dmg all sph/damage seed 1\nfix integrate all sph/palpha")
    rc, log = lammps.run(text + "run 0\n", d)
    assert rc != 0 and "requires fix sph/palpha to be defined before it" in log, log[-1500:]
    material(__import__("pathlib").Path(d) / "basalt.palpha", extra=f"  shear_modulus {MU}\n  yield none\n")
    rc, log = lammps.run(bar() + "run 0\n", d)
    assert rc != 0 and "nothing can be damaged" in log, log[-1500:]
    material(__import__("pathlib").Path(d) / "basalt.palpha", extra="  weibull_k 1e29\n")
    rc, log = lammps.run(bar() + "run 0\n", d)
    assert rc != 0 and "'weibull_k' needs 'weibull_m'" in log, log[-1500:]
    material(__import__("pathlib").Path(d) / "basalt.palpha", extra="  weibull_k 1e29\n  weibull_m 0.5\n")
    rc, log = lammps.run(bar() + "run 0\n", d)
    assert rc != 0 and "weibull_m" in log and "accepted range" in log, log[-1500:]


def test_broken_bar_fragments_compute_against_python(lammps, tmp_path, mat):
    """The stretched bar breaks: compute sph/fragments on 2 ranks and the
    independent Python catalogue (k-d tree + union-find) of the same dump give
    the same fragments (ids, counts, masses); the largest fragment is a
    fraction of the bar."""
    text = bar(extra="compute frag all sph/fragments\n") + STRETCH + """
run 800
write_dump all custom end.dump id x y z vx vy vz f_dmg[1] c_frag modify sort id format float %.17g
dump t all local 1 table.dump c_frag[1] c_frag[2] c_frag[3]
dump_modify t format float %.17g
run 0
"""
    d, log = run_in(lammps, tmp_path, "frag", text, mat, nprocs=2)
    fr = dump.read(os.path.join(d, "end.dump"))[0]
    table = np.loadtxt(os.path.join(d, "table.dump"), skiprows=9, ndmin=2)
    from lammps_palpha import fragments
    cat = fragments.catalogue_from_frame(fr, h=H, mass=RHO0 * DX ** 3, damage="f_dmg[1]")
    assert cat.n == len(table) >= 2
    np.testing.assert_array_equal(cat.fragment_of, fr["c_frag"])
    np.testing.assert_array_equal(cat.ids, table[:, 0])
    np.testing.assert_array_equal(cat.count, table[:, 1])
    np.testing.assert_allclose(cat.mass, table[:, 2], rtol=1e-12)
    assert cat.count.sum() == len(fr["id"])
    assert 0.05 < cat.largest_fraction < 0.95


def test_spall_plane(lammps, tmp_path):
    """examples/spall-plate: a flyer of thickness d on a target of 2d. The target
    layers that reach a mean D of 0.5 first lie within 2h of the distance d from
    the rear face (where the release waves from the flyer's back and the rear
    face meet, at x0 = d); the flyer and the impact plane stay intact."""
    import shutil
    ex = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "spall-plate")
    d = os.path.join(str(tmp_path), "spall")
    shutil.copytree(ex, d, ignore=shutil.ignore_patterns("log.*", "*.dump"))
    rc, log = lammps.run(open(os.path.join(d, "in.spall")).read(), d)
    assert rc == 0, log[-3000:]
    x0 = dump.read(os.path.join(d, "spall.0.dump"))[0]
    layer_of = dict(zip(x0["id"].astype(int), np.round(x0["x"] / DX - 0.5).astype(int)))
    first = {}
    for fr in dump.frames(os.path.join(d, "spall.hist.dump")):
        lay = np.array([layer_of[int(i)] for i in fr["id"]])
        for L in np.unique(lay):
            if L not in first and fr["f_dmg[1]"][lay == L].mean() >= 0.5:
                first[L] = fr.step
    assert first, "no layer failed"
    s0 = min(first.values())
    plane = (np.mean([L for L, s in first.items() if s == s0]) + 0.5) * DX
    assert abs(plane - 20 * DX) <= 2 * H, (plane, sorted(first.items(), key=lambda kv: kv[1])[:8])
    end = dump.read(os.path.join(d, "spall.end.dump"))[0]
    assert np.all(end["f_dmg[1]"][end["type"] == 1] < 0.05)                  # the flyer
    lay_end = np.array([layer_of[int(i)] for i in end["id"]])
    assert end["f_dmg[1]"][(lay_end >= 0) & (lay_end < 5)].mean() < 0.05      # the impact side of the target
    assert "spall: fragments of the target" in log


def test_momentum_and_energy_with_damage(lammps, tmp_path, mat):
    """The stretched bar breaking (no external force): total momentum stays
    at round-off (1e-12 of sum |m v|), and kinetic + internal energy changes
    by less than 3e-4 of the kinetic energy (measured 6.4e-5, the integrator's
    O(dt^2) error; with the deviatoric work of the energy equation left
    undamaged it is 3.8 times the kinetic energy): the force and the energy equation use the
    same damaged stresses, so damage takes no energy out of the books."""
    out = "write_dump all custom {n}.dump id vx vy vz c_st modify sort id format float %.17g\n"
    text = (bar(extra="compute st all sph/palpha/atom e\n") + STRETCH + "run 0\n" + out.format(n="a")
            + "run 800\n" + out.format(n="b"))
    d, log = run_in(lammps, tmp_path, "cons", text, mat)
    a, b = dump.read(os.path.join(d, "a.dump"))[0], dump.read(os.path.join(d, "b.dump"))[0]
    m = RHO0 * DX ** 3
    p_a = m * np.array([a["vx"].sum(), a["vy"].sum(), a["vz"].sum()])
    p_b = m * np.array([b["vx"].sum(), b["vy"].sum(), b["vz"].sum()])
    scale = m * np.abs(a["vx"]).sum()
    assert np.all(np.abs(p_b - p_a) <= 1e-12 * scale)
    ke = lambda f: 0.5 * m * (f["vx"] ** 2 + f["vy"] ** 2 + f["vz"] ** 2).sum()
    E_a, E_b = ke(a) + m * a["c_st"].sum(), ke(b) + m * b["c_st"].sum()
    assert abs(E_b - E_a) < 3e-4 * ke(a), (E_a, E_b, ke(a))


def test_atoms_created_later_get_flaws(lammps, tmp_path, mat):
    """Atoms created between runs (create_atoms after the fix exists) start
    undamaged, get their flaws at the next run, ascending and with the
    statistics' scale, while the old atoms keep theirs."""
    text = bar() + "run 0\n" + f"write_dump all custom a.dump id {FLAW_COLS} modify sort id format float %.17g\n" + f"""
region extra block 105 115 0 4 0 4
create_atoms 1 region extra
run 0
write_dump all custom b.dump id f_dmg[1] f_dmg[4] {FLAW_COLS} modify sort id format float %.17g
"""
    d, _ = run_in(lammps, tmp_path, "later", text, mat)
    a, b = dump.read(os.path.join(d, "a.dump"))[0], dump.read(os.path.join(d, "b.dump"))[0]
    n0 = len(a["id"])
    assert len(b["id"]) == n0 + 10 * 4 * 4
    fa = np.column_stack([a[f"f_dmg[{6 + k}]"] for k in range(NFLAW)])
    fb = np.column_stack([b[f"f_dmg[{6 + k}]"] for k in range(NFLAW)])
    assert np.array_equal(fb[:n0], fa)
    new = fb[n0:]
    assert np.all(np.diff(new, axis=1) > 0.0) and np.all(new[:, 0] > 0.0)
    assert np.all(b["f_dmg[1]"][n0:] == 0.0) and np.all(b["f_dmg[4]"][n0:] == 0.0)
    # k V eps_1^m is Exp(1): over 160 atoms its mean is 1 within 4 sigma (4/sqrt(160))
    assert abs(np.mean(K_W * DX ** 3 * new[:, 0] ** M_W) - 1.0) < 4.0 / math.sqrt(len(new))
