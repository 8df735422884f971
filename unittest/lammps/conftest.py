# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""LAMMPS-level tests of the plugin, the same suite for both tiers.

Tier 1 (default): the PyPI wheel's ``lmp`` in this Python environment; the
plugin is found through the ``lammps.plugins`` entry point.
Tier 2: set PALPHA_LMP to the tier-2 ``lmp`` wrapper (tools/tier2/lmp),
PALPHA_MPIRUN to its mpirun prefix and PALPHA_PLUGIN_DIR to the directory
of the tier-2 palphaplugin.so (tools/run_tests.sh does this).
"""

import os
import re
import subprocess
import sys

import numpy as np
import pytest

import lammps_palpha as lp
from lammps_palpha import compaction

TIER = 2 if os.environ.get("PALPHA_LMP") else 1
POTENTIALS = lp.potentials_dir()


class Lammps:
    """Runs an input text with the tier's lmp in a directory; returns (returncode, log text)."""

    def __init__(self):
        self.env = dict(os.environ)
        self.env.setdefault("LAMMPS_POTENTIALS", POTENTIALS)
        if TIER == 2:
            self.env["LAMMPS_PLUGIN_PATH"] = os.environ["PALPHA_PLUGIN_DIR"]

    def run(self, text, cwd, nprocs=1, name="in.test", timeout=900, args=(), cite=False):
        os.makedirs(cwd, exist_ok=True)
        path = os.path.join(cwd, name)
        with open(path, "w") as fh:
            fh.write(text)
        cite_args = ["-cite", "cite.txt"] if cite else ["-nocite"]
        cmd = compaction.lmp_command(nprocs) + ["-in", name, *cite_args, "-log", "log.lammps", *args]
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=self.env)
        return p.returncode, p.stdout + p.stderr


@pytest.fixture(scope="session")
def lammps():
    return Lammps()


def block_scene(closure="newton", dx=2.0e-4, n=(12, 4, 4), material="porous_aluminium",
                file="porous.palpha", velocity=None, extra_pair="", fix_args="", boundary="f p p"):
    """Two blocks of one material on a simple cubic lattice (type 1 and 2), no forcing."""
    nx, ny, nz = n
    rho_bulk = {"porous_aluminium": 2700.0 / 1.275, "aluminium": 2700.0}[material]
    m = rho_bulk * dx ** 3
    vel = velocity or ""
    return f"""
units si
atom_style atomic
boundary {boundary}
atom_modify map array
lattice sc {dx} origin 0.5 0.5 0.5
region box block {-nx * dx} {2 * nx * dx} 0 {ny * dx} 0 {nz * dx} units box
create_box 2 box
region a block {-nx * dx} 0 0 {ny * dx} 0 {nz * dx} units box
region b block 0 {nx * dx} 0 {ny * dx} 0 {nz * dx} units box
create_atoms 1 region a
create_atoms 2 region b
group a type 1
group b type 2
mass * {m!r}
neighbor {0.2 * dx!r} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/tillotson/palpha porosity {closure} {extra_pair}
pair_coeff * * {file} {material} {material}
pair_coeff * * h {1.3 * dx!r}
fix integrate all sph/palpha {fix_args}
{vel}
"""


def read_dump(path):
    return compaction.read_dump(path)


def run_by_site(lammps, text, workdir, nprocs, fields, steps=300, dx=2.0e-4):
    """Run `text`, `steps` steps and a dump of `fields`; returns the final fields in the order of
    the atoms' initial lattice sites (spacing dx), which does not depend on the number of ranks."""
    dump = "write_dump all custom end.dump id " + " ".join(fields) + " modify sort id time yes format float %.17g\n"
    text += ("write_dump all custom start.dump id x y z modify sort id format float %.17g\n"
             + f"run {steps}\n" + dump)
    rc, log = lammps.run(text, str(workdir), nprocs=nprocs)
    assert rc == 0, log[-2000:]
    s, e = read_dump(os.path.join(str(workdir), "start.dump")), read_dump(os.path.join(str(workdir), "end.dump"))
    site = np.round(np.stack([s["x"], s["y"], s["z"]], axis=1) / dx, 3)
    order = np.lexsort(site.T[::-1])
    return {f: e[f][order] for f in fields}


def restart_pair(lammps, base, n, workdir, dump, extra_fixes="", files=()):
    """Run `base` for 2n steps, and for n steps + write_restart, then
    read_restart + n steps; returns the two final dumps (the second read
    back through the restart file). Bitwise comparisons need the same
    neighbour order in both: `base` should re-neighbour every step and not
    sort atoms (atom_modify sort 0 0.0), and `dump` names the file {name}.
    `files` are copied into both run directories (material files)."""
    full, split = os.path.join(workdir, "full"), os.path.join(workdir, "split")
    for d in (full, split):
        os.makedirs(d, exist_ok=True)
        for f in files:
            with open(f) as src, open(os.path.join(d, os.path.basename(f)), "w") as dst:
                dst.write(src.read())
    rc, log = lammps.run(base + f"run {2 * n}\n" + dump.format(name="full.dump"), full)
    assert rc == 0, log[-2000:]
    rc, log = lammps.run(base + f"run {n}\nwrite_restart half.restart\n", split)
    assert rc == 0, log[-2000:]
    cont = f"""
units si
atom_modify map array sort 0 0.0
read_restart half.restart
neighbor {0.2 * 2.0e-4!r} bin
neigh_modify every 1 delay 0 check no
fix integrate all sph/palpha
{extra_fixes}
run {n}
""" + dump.format(name="cont.dump")
    rc, log = lammps.run(cont, split, name="in.cont")
    assert rc == 0, log[-2000:]
    return read_dump(os.path.join(full, "full.dump")), read_dump(os.path.join(split, "cont.dump"))


def thermo_rows(log):
    """All rows of the thermo tables of a log, as an array (one table layout)."""
    rows, on = [], False
    for line in log.splitlines():
        if line.strip().startswith("Step"):
            on = True
            continue
        if line.startswith("Loop"):
            on = False
        if on:
            rows.append([float(x) for x in line.split()])
    return np.array(rows)


def last_thermo(log, keys):
    """Values of the last thermo line whose header contains `keys`."""
    lines = log.splitlines()
    header = None
    rows = []
    for ln in lines:
        w = ln.split()
        if w and w[0] == "Step":
            header = w
            continue
        if header and len(w) == len(header):
            try:
                rows.append(dict(zip(header, map(float, w))))
            except ValueError:
                header = None if not re.match(r"^-?\d", w[0]) else header
    if not rows:
        raise ValueError("no thermo output")
    return rows


def pytest_sessionfinish(session, exitstatus):
    """Under tools/run_tests.sh (PALPHA_STRICT=1) a skipped test counts as a
    failure: the setup installs every dependency, and the tier-specific files
    are selected by the script, so nothing may skip there. A user's plain
    ``pytest unittest/lammps`` may skip the other tier's tests (with a reason)."""
    if os.environ.get("PALPHA_STRICT") != "1":
        return
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None and reporter.stats.get("skipped") and exitstatus == 0:
        print("\nconftest: tests were skipped under PALPHA_STRICT=1 (tools/run_tests.sh): failing the run")
        session.exitstatus = 1
