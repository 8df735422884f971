# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""The planar compaction scene (Jutzi, Benz & Michel 2008, Icarus 198, sec. 5.1) in LAMMPS.

Results and resolution study: doc/lammps/validation.md.

Runs ``examples/planar-compaction/in.planar-compaction`` with the plugin,
reads the profile dumps and measures what the Rankine-Hugoniot solution
(:func:`lammps_palpha.hugoniot`) predicts:

- compaction-shock speed: slope of the position where alpha crosses the
  middle of its jump (precursor state -> 1), least squares over the
  snapshots 1.5 ... 3.5 us (the slope removes the start-up offset);
- elastic-precursor speed: the same for P crossing half the precursor
  pressure P_e/2;
- plateau pressure and density: means over the middle of the compacted
  region (35 % ... 85 % of the way from the piston face to the shock) at the
  last snapshot, away from the piston start-up transient and the shock width.
"""

from __future__ import annotations

import glob
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass

import numpy as np

import lammps_palpha as lp

PISTON_SPEED = 458.0
EXAMPLE = os.path.join("examples", "planar-compaction", "in.planar-compaction")


def example_script() -> str:
    """The input script: the checkout's copy when run from one, else the installed copy."""
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in (os.getcwd(), os.path.join(here, "..", ".."), here):
        path = os.path.join(cand, EXAMPLE)
        if os.path.exists(path):
            return os.path.abspath(path)
    raise FileNotFoundError(f"cannot find {EXAMPLE}")


def read_dump(path: str) -> dict:
    """One-snapshot LAMMPS text dump -> dict of columns plus 'time' and 'step'."""
    with open(path) as f:
        lines = f.read().splitlines()
    out = {}
    i = 0
    while i < len(lines):
        item = lines[i]
        if item.startswith("ITEM: TIMESTEP"):
            out["step"] = int(lines[i + 1])
            i += 2
        elif item.startswith("ITEM: TIME"):
            out["time"] = float(lines[i + 1])
            i += 2
        elif item.startswith("ITEM: ATOMS"):
            cols = item.split()[2:]
            data = np.loadtxt(lines[i + 1:], ndmin=2)
            for k, c in enumerate(cols):
                out[c] = data[:, k]
            break
        else:
            i += 1
    return out


def profile(d: dict, dx: float) -> dict:
    """Cross-section means of the target (type 1) in layers of width dx along x."""
    t = d["type"] == 1
    x = d["x"][t]
    k = np.round(x / dx - 0.5).astype(int)
    layers = np.unique(k)
    def mean(col):
        v = d[col][t]
        return np.array([v[k == j].mean() for j in layers])
    return {"x": mean("x"), "P": mean("c_state[1]"), "alpha": mean("c_state[2]"),
            "rho": mean("c_state[4]"), "vx": mean("vx"), "e": mean("c_state[5]")}


def front(x: np.ndarray, q: np.ndarray, level: float) -> float:
    """Largest x where q crosses `level` from above (linear interpolation)."""
    above = np.nonzero(q >= level)[0]
    if len(above) == 0:
        return float("nan")
    i = above[-1]
    if i + 1 >= len(x):
        return float(x[i])
    q0, q1 = q[i], q[i + 1]
    return float(x[i] + (x[i + 1] - x[i]) * (q0 - level) / (q0 - q1))


@dataclass
class CompactionResult:
    times: np.ndarray
    shock_positions: np.ndarray
    precursor_positions: np.ndarray
    shock_speed: float
    precursor_speed: float
    plateau_pressure: float
    plateau_density: float
    reference: object          # HugoniotResult
    final_profile: dict
    piston_face: float

    def errors(self) -> dict:
        r = self.reference
        return {"shock speed": self.shock_speed / r.shock.U - 1.0,
                "precursor speed": self.precursor_speed / r.precursor.U - 1.0,
                "plateau pressure": self.plateau_pressure / r.shock.P - 1.0,
                "plateau density": self.plateau_density / r.shock.rho - 1.0}

    def verdict(self, limit: float = 0.01) -> str:
        e = self.errors()
        r = self.reference
        worst = max(abs(v) for v in e.values())
        ok = worst <= limit
        return (f"verdict: {'PASS' if ok else 'FAIL'} planar compaction (LAMMPS) vs Rankine-Hugoniot: "
                f"shock {self.shock_speed:.1f} m/s (ref {r.shock.U:.1f}, {100 * e['shock speed']:+.2f} %), "
                f"plateau {self.plateau_pressure / 1e9:.4f} GPa (ref {r.shock.P / 1e9:.4f}, "
                f"{100 * e['plateau pressure']:+.2f} %), density {self.plateau_density:.1f} kg/m3 "
                f"({100 * e['plateau density']:+.2f} %), precursor {self.precursor_speed:.1f} m/s "
                f"(ref {r.precursor.U:.1f}, {100 * e['precursor speed']:+.2f} %); "
                f"largest {100 * worst:.2f} % (limit {100 * limit:.0f} %)")


def analyse(dumps: list[str], dx: float, material=None, piston_speed: float = PISTON_SPEED) -> CompactionResult:
    mat = material or lp.load_material("porous.palpha", "porous_aluminium")
    ref = lp.hugoniot(mat, piston_speed)
    a_mid = 0.5 * (ref.precursor.alpha + ref.shock.alpha)
    p_mid = 0.5 * ref.precursor.P
    snaps = sorted((read_dump(p) for p in dumps), key=lambda d: d["time"])
    t = np.array([d["time"] for d in snaps])
    xs, xp = [], []
    for d in snaps:
        pr = profile(d, dx)
        xs.append(front(pr["x"], -pr["alpha"], -a_mid))   # alpha rises through the front
        xp.append(front(pr["x"], pr["P"], p_mid))
    xs, xp = np.array(xs), np.array(xp)
    us = np.polyfit(t, xs, 1)[0]
    up = np.polyfit(t, xp, 1)[0]
    last = snaps[-1]
    pr = profile(last, dx)
    face = float(last["x"][last["type"] == 2].max())
    lo, hi = face + 0.35 * (xs[-1] - face), face + 0.85 * (xs[-1] - face)
    sel = (pr["x"] >= lo) & (pr["x"] <= hi)
    return CompactionResult(t, xs, xp, float(us), float(up), float(pr["P"][sel].mean()),
                            float(pr["rho"][sel].mean()), ref, pr, face)


def lmp_command(nprocs: int = 1) -> list[str]:
    """The tier-1 ``lmp`` of this Python environment (under MPICH's mpiexec for nprocs > 1),
    or the tier-2 wrapper named by $PALPHA_LMP (with $PALPHA_MPIRUN for nprocs > 1)."""
    env_lmp = os.environ.get("PALPHA_LMP")
    if env_lmp:
        if nprocs > 1:
            mpirun = os.environ.get("PALPHA_MPIRUN", "mpirun --allow-run-as-root --oversubscribe").split()
            return mpirun + ["-np", str(nprocs), env_lmp]
        return [env_lmp]
    bindir = os.path.dirname(sys.executable)
    lmp = os.path.join(bindir, "lmp")
    if not os.path.exists(lmp):
        lmp = shutil.which("lmp") or "lmp"
    if nprocs > 1:
        return [os.path.join(bindir, "mpiexec"), "-n", str(nprocs), lmp]
    return [lmp]


def run(workdir: str, dx: float = 1.0e-4, closure: str = "newton", nprocs: int = 1,
        extra_vars: dict | None = None, timeout: float = 1800,
        lmp_args: tuple = ()) -> tuple[CompactionResult, float, str]:
    """Run the example in `workdir`; returns (result, wall seconds, log text)."""
    os.makedirs(workdir, exist_ok=True)
    for old in glob.glob(os.path.join(workdir, "profile.*.dump")):
        os.remove(old)
    script = example_script()
    cmd = lmp_command(nprocs) + ["-in", script, "-var", "dx", repr(dx), "-var", "closure", closure,
                                 "-log", "log.lammps", "-nocite", *lmp_args]
    for k, v in (extra_vars or {}).items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ)
    if os.environ.get("PALPHA_LMP") and os.environ.get("PALPHA_PLUGIN_DIR"):
        # tier 2: its own plugin build only (the tier-1 one would be refused)
        env["LAMMPS_PLUGIN_PATH"] = os.environ["PALPHA_PLUGIN_DIR"]
    env.setdefault("LAMMPS_POTENTIALS", lp.potentials_dir())
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=env)
    wall = time.perf_counter() - t0
    log = p.stdout + p.stderr
    if p.returncode != 0:
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}):\n{log[-3000:]}")
    dumps = glob.glob(os.path.join(workdir, "profile.*.dump"))
    # the piston speed of the run (the example's variable up), for the reference
    up = float((extra_vars or {}).get("up", PISTON_SPEED))
    return analyse(dumps, dx, piston_speed=up), wall, log


def failed_solves(log: str) -> int:
    m = re.findall(r"solver: total solves (\S+) failed (\S+)", log)
    if not m:
        raise ValueError("no solver summary line in the log")
    return int(float(m[-1][1]))
