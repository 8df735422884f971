# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""The Sedov-Taylor blast with per-atom h and density summation
(doc/lammps/pair_sph_tillotson_palpha.rst, "Density"; doc/validation.md,
"Sedov-Taylor blast").

A point energy E in a cold gas of density rho0 drives a spherical shock at
R(t) = xi (E t^2 / rho0)^(1/5) (Sedov 1959; Taylor 1950). The gas is a
test-only Tillotson material in its ideal-gas limit: b = 0, B = 0, A at the
smallest accepted value, so that P = a rho e with gamma = 1 + a = 5/3 in
every branch (A mu is below 1e-4 of the blast pressures here).

References, independent of the code under test:
- xi from the self-similar equations, integrated here with scipy
  (`sedov_xi`), and checked against the published value (Kamm & Timmes
  2007, LA-UR-07-2849: xi = 1.1517 for gamma = 5/3, 1.0328 for gamma = 1.4);
- the density summation of a uniform lattice: the lattice sum of the cubic
  spline (Monaghan 1992), written anew in Python;
- ranks and restart: the same run on 1 and 2 ranks, and through a restart.
"""

import math
import os
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import POTENTIALS, block_scene, read_dump, restart_pair, thermo_rows

GAMMA = 5.0 / 3.0


def sedov_rhs(lam, y, g):
    """d/dlam of (U, G, Pi), v = Rdot U, rho = rho0 G, P = rho0 Rdot^2 Pi, lam = r/R,
    from mass, momentum and entropy conservation with R ~ t^(2/5)."""
    U, G, P = y
    a = U - lam
    M = np.array([[G, a, 0.0], [a, 0.0, 1.0 / G], [0.0, -a * g / G, a / P]])
    return np.linalg.solve(M, [-2.0 * G * U / lam, 1.5 * U, 3.0])


def sedov_xi(g):
    """xi of R = xi (E t^2/rho0)^(1/5): the strong-shock jump at lam = 1, the
    equations integrated inwards, and E = 4 pi rho0 Rdot^2 R^3 I (Rdot = 2R/5t)."""
    s = solve_ivp(sedov_rhs, (1.0, 1e-6), [2 / (g + 1), (g + 1) / (g - 1), 2 / (g + 1)], args=(g,),
                  rtol=1e-12, atol=1e-14, dense_output=True, method="DOP853")
    lam = np.linspace(1.0, 1e-6, 200001)
    U, G, P = s.sol(lam)
    I = -np.trapezoid((0.5 * G * U ** 2 + P / (g - 1)) * lam ** 2, lam)
    return (1.0 / (0.64 * math.pi * I)) ** 0.2


def test_reference_matches_the_published_constant():
    # Kamm & Timmes (2007) give xi to 4-5 digits
    assert abs(sedov_xi(5.0 / 3.0) - 1.1517) < 1e-4
    assert abs(sedov_xi(1.4) - 1.0328) < 1e-4


GAS = """material sedov_gas
  rho0   1000
  A      1.0e4
  B      0
  E0     1.0e10
  E_iv   1
  E_cv   2
  a      0.6666666666666666
  b      0
  alpha  5
  beta   5
  crush  none
end
"""

E_BLAST, RHO0, T_END = 1.0e8, 1000.0, 1.1e-4    # R(T_END) = 0.30 m in a 1 m periodic box


def sedov_scene(n, density="summation"):
    # fix sph/palpha de 1e6: the energy limit of the step scales with |e| + 1e-3 A/rho0
    # = 0.01 J/kg, made for cold solids; here the front heats a gas at e = 0 by 1e5 J/kg
    # per crossing and would stop the run, while the signal bound already resolves it
    dx = 1.0 / n
    h0 = 1.3 * dx
    m = RHO0 * dx ** 3
    r_dep = 2.0 * h0
    g = (np.arange(n) + 0.5) * dx - 0.5
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    n_dep = int(np.sum(X ** 2 + Y ** 2 + Z ** 2 < r_dep ** 2))
    return f"""
units si
atom_style sphere
boundary p p p
atom_modify map array
lattice sc {dx!r} origin 0.5 0.5 0.5
region box block {-n / 2} {n / 2} {-n / 2} {n / 2} {-n / 2} {n / 2}
create_box 1 box
create_atoms 1 box
set type 1 mass {m!r}
neighbor {0.3 * dx!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity none h variable h_max {2.5 * h0!r} density {density}
pair_coeff * * gas.palpha sedov_gas
pair_coeff * * h {h0!r}
fix integrate all sph/palpha de 1.0e6
region hot sphere 0 0 0 {r_dep!r} units box
group hot region hot
set group hot d_palpha_e {E_BLAST / (n_dep * m)!r}
compute st all sph/palpha/atom rho e h
compute ke all ke
compute ie all reduce sum c_st[2]
compute rmin all reduce min c_st[1]
variable etot equal c_ke+{m!r}*c_ie
variable tt equal time
thermo_style custom step time dt v_etot c_rmin
thermo_modify format float %.15g
thermo 50
fix stop all halt 1 v_tt > {T_END!r} error continue
run 100000
write_dump all custom end.dump id x y z c_st[1] c_st[3] modify sort id format float %.17g
"""


def blast(lammps, tmp_path, n):
    d = tmp_path / f"n{n}"
    d.mkdir()
    (d / "gas.palpha").write_text(GAS)
    rc, log = lammps.run(sedov_scene(n), str(d), nprocs=2)
    assert rc == 0, log[-3000:]
    # the thermo rows (the line of fix halt interrupts the table)
    rows = np.array([[float(x) for x in ln.split()] for ln in log.splitlines()
                     if re.fullmatch(r"\s*\d+(\s+[-+0-9.eE]+){4}\s*", ln)])
    # the time of the dump: the halt fires at the end of the first step past T_END
    t = float(re.findall(r"condition for fix-id stop met on step \d+ with value (\S+)", log)[-1])
    a = np.loadtxt(d / "end.dump", skiprows=9)
    r = np.linalg.norm(a[:, 1:4], axis=1)
    rho, h = a[:, 4], a[:, 5]
    top = rho >= np.quantile(rho, 0.99)    # the densest 1 %: the shell behind the front
    return dict(t=t, rows=rows, r_top=r[top].mean(), h_top=h[top].mean(), rho_top=rho[top].mean())


def test_sedov_shock_radius(lammps, tmp_path):
    xi = sedov_xi(GAMMA)
    res = {n: blast(lammps, tmp_path, n) for n in (30, 40)}
    lag = {}
    for n, b in res.items():
        R = xi * (E_BLAST * b["t"] ** 2 / RHO0) ** 0.2
        lag[n] = (R - b["r_top"]) / b["h_top"]
        rows = b["rows"]
        # total energy: the integrator's error at CFL 0.3 (measured 1.5e-4)
        assert np.all(np.abs(rows[:, 3] / E_BLAST - 1.0) < 1e-3), rows[:, 3]
        # summation keeps rho > 0 through the evacuated centre (continuity, measured:
        # at n = 40 one centre atom's rho goes to 0 and the step collapses to 1e-20 s)
        assert np.all(rows[:, 4] > 0.02 * RHO0), rows[:, 4]
        # the dense shell lies behind the jump by the smoothing: a jump to 4 rho0
        # followed by the steep fall of the Sedov profile, seen through a kernel of
        # width 2h, peaks about h/2 behind it (measured 0.54 h at n = 30 and 0.55 h at 40)
        assert 0.0 < lag[n] < 1.0, (n, lag[n], R, b["r_top"], b["h_top"])
    # the shell sharpens with resolution: higher and closer to R
    assert res[40]["rho_top"] > res[30]["rho_top"]
    # the radius extrapolated to h -> 0 at first order in h (the lag is a fixed number
    # of h, above): within 2 % of xi (E t^2/rho0)^(1/5) (measured -0.1 %)
    (b1, b2) = res[30], res[40]
    R1 = xi * (E_BLAST * b1["t"] ** 2 / RHO0) ** 0.2
    R2 = xi * (E_BLAST * b2["t"] ** 2 / RHO0) ** 0.2
    # both runs stop at the first step past T_END: scale each to its own R(t)
    q1, q2 = b1["r_top"] / R1, b2["r_top"] / R2
    q0 = q2 + (q2 - q1) * b2["h_top"] / (b1["h_top"] - b2["h_top"])
    print(f"sedov: r_top/R - 1 = {q1 - 1:+.4f} (n 30), {q2 - 1:+.4f} (n 40), extrapolated {q0 - 1:+.4f}; "
          f"lag/h {lag[30]:.3f}, {lag[40]:.3f}; rho_top {b1['rho_top']:.0f}, {b2['rho_top']:.0f}")
    assert abs(q0 - 1.0) < 0.02, (q1, q2, q0)


# ---------------------------------------------------------------------------
# density summation on a lattice, ranks, restart, bad input
# ---------------------------------------------------------------------------

def lattice_density(h_over_dx, rho0):
    """rho0 dx^3 sum_j W(r_j) over a simple-cubic lattice (3D M4 cubic spline)."""
    g = np.arange(-5, 6)
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    q = np.sqrt(X ** 2 + Y ** 2 + Z ** 2).ravel() / h_over_dx
    w = np.where(q < 1.0, 1.0 - 1.5 * q ** 2 + 0.75 * q ** 3, np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))
    return rho0 * np.sum(w) / (math.pi * h_over_dx ** 3)


def summed(text, h_max=None):
    text = text.replace("pair_style sph/tillotson/palpha porosity newton",
                        "pair_style sph/tillotson/palpha porosity newton density summation")
    if h_max is None:
        return text
    m = text.split("\nmass * ")[1].split()[0]
    text = text.replace("atom_style atomic", "atom_style sphere").replace(f"mass * {m}", f"set group all mass {m}")
    return text.replace("density summation", f"density summation h variable h_max {h_max!r}")


@pytest.mark.parametrize("hmode", ["fixed", "variable"])
def test_summation_of_a_uniform_lattice(lammps, tmp_path, hmode):
    dx, h, rho0 = 1.0e-4, 1.3e-4, 2700.0
    extra = " h variable h_max 2.6e-4" if hmode == "variable" else ""
    text = f"""
units si
atom_style sphere
boundary p p p
atom_modify map array
lattice sc {dx!r} origin 0.5 0.5 0.5
region box block 0 8 0 8 0 8
create_box 1 box
create_atoms 1 box
set type 1 mass {rho0 * dx ** 3!r}
neighbor {0.3 * dx!r} bin
pair_style sph/tillotson/palpha porosity none density summation{extra}
pair_coeff * * solids.palpha basalt
pair_coeff * * h {h!r}
fix integrate all sph/palpha
compute st all sph/palpha/atom rho
compute lo all reduce min c_st
compute hi all reduce max c_st
thermo_style custom step c_lo c_hi
thermo_modify format float %.17g
run 0
"""
    (tmp_path / "solids.palpha").write_text(open(os.path.join(POTENTIALS, "solids.palpha")).read())
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-3000:]
    assert "density summation" in log
    row = thermo_rows(log)[-1]
    expect = lattice_density(h / dx, rho0)
    # every atom sees the same periodic lattice: the sum to round-off
    assert abs(row[1] / expect - 1.0) < 1e-12 and abs(row[2] / expect - 1.0) < 1e-12, (row, expect)


FIELDS = ("x", "vx", "d_palpha_rho", "d_palpha_e", "d_palpha_alpha")
DUMP = "write_dump all custom {name} id " + " ".join(FIELDS) + " modify sort id time yes format float %.17g\n"


def bar(h_max=None):
    return summed(block_scene(dx=2.0e-4, n=(24, 4, 4),
                              velocity="velocity a set 458.0 0.0 0.0 units box\nfix drive a setforce 0.0 0.0 0.0"),
                  h_max)


@pytest.mark.parametrize("hmode", ["fixed", "variable"])
def test_summation_ranks_agree(lammps, tmp_path, hmode):
    h_max = None if hmode == "fixed" else 3.0e-4
    res = {}
    for n in (1, 2, "2 newton off"):
        np_ = 2 if isinstance(n, str) else n
        d = tmp_path / f"np{n}".replace(" ", "_")
        text = ("newton off\n" if isinstance(n, str) else "") + bar(h_max) + \
            "write_dump all custom start.dump id x y z modify sort id format float %.17g\nrun 300\n" + \
            DUMP.format(name="end.dump")
        rc, log = lammps.run(text, str(d), nprocs=np_)
        assert rc == 0, log[-3000:]
        s, e = read_dump(str(d / "start.dump")), read_dump(str(d / "end.dump"))
        site = np.round(np.stack([s["x"], s["y"], s["z"]], axis=1) / 2.0e-4, 3)
        order = np.lexsort(site.T[::-1])
        res[n] = {f: e[f][order] for f in FIELDS}
    # the piston compacted the bar (summation follows it)
    assert np.max(res[1]["d_palpha_rho"]) > 1.1 * np.min(res[1]["d_palpha_rho"])
    for n in (2, "2 newton off"):
        for f in FIELDS:
            a, b = res[1][f], res[n][f]
            # round-off of different summation orders
            assert np.max(np.abs(a - b)) <= 1e-9 * np.max(np.abs(a)), (n, f)


def test_summation_restart_continues_bitwise(lammps, tmp_path):
    base = bar(3.0e-4).replace("neigh_modify every 1 delay 0 check yes", "neigh_modify every 1 delay 0 check no")
    base = base.replace("atom_modify map array", "atom_modify map array sort 0 0.0")
    a, b = restart_pair(lammps, base, 150, str(tmp_path), DUMP, extra_fixes="fix drive a setforce 0.0 0.0 0.0")
    assert a["step"] == b["step"] == 300
    for f in FIELDS:
        assert np.array_equal(a[f], b[f]), (f, np.max(np.abs(a[f] - b[f])))


def test_unknown_density_mode_is_named(lammps, tmp_path):
    text = block_scene().replace("pair_style sph/tillotson/palpha porosity newton",
                                 "pair_style sph/tillotson/palpha porosity newton density summed")
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0
    assert "unknown density 'summed' (allowed: continuity, summation)" in log, log[-1500:]
