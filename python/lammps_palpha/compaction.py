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
from lammps_palpha import dump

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


def _lmp_env() -> dict:
    env = dict(os.environ)
    if os.environ.get("PALPHA_LMP") and os.environ.get("PALPHA_PLUGIN_DIR"):
        # tier 2: its own plugin build only (the tier-1 one would be refused)
        env["LAMMPS_PLUGIN_PATH"] = os.environ["PALPHA_PLUGIN_DIR"]
    env.setdefault("LAMMPS_POTENTIALS", lp.potentials_dir())
    return env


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
    env = _lmp_env()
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


def front_peak_and_width(res: CompactionResult, hfac: float, dx: float, alpha0: float = 1.275):
    """(peak P behind the front / plateau - 1, front width in h) of the last profile.

    The peak is the largest layer-averaged pressure in the half of the compacted region next
    to the front (the half next to the piston holds the start-up transient and the viscous
    heating of the piston face); the width is the distance between the 90 % and 10 % points of
    the alpha jump (alpha0 -> 1), in units of h = hfac dx."""
    pr = res.final_profile
    x, P, a = pr["x"], pr["P"], pr["alpha"]

    def cross(level):
        k = int(np.argmax(a > level))
        return x[k - 1] + (level - a[k - 1]) / (a[k] - a[k - 1]) * (x[k] - x[k - 1])
    x10, x90 = cross(1 + 0.9 * (alpha0 - 1)), cross(1 + 0.1 * (alpha0 - 1))
    behind = (x > res.piston_face + 0.5 * (x90 - res.piston_face)) & (x < x90)
    return float(P[behind].max() / res.reference.shock.P - 1.0), float((x10 - x90) / (hfac * dx))


# ---------------------------------------------------------------------------
# The ringing behind the front, per particle layer and over time
# ---------------------------------------------------------------------------

def ringing_input(every: int, t_start: float = 1.5e-6, t_end: float = 3.5e-6) -> str:
    """The example's set-up (not its snapshot loop), run to t_start, then a dump of every
    atom every `every` steps up to t_end."""
    text = open(example_script()).read()
    text = text[: text.index("variable    snap index")]
    return text + f"""
fix       stop all halt 1 v_t >= {t_start!r} error continue
run       1000000
unfix     stop
dump      d all custom {every} history.dump id type x vx c_state[1] c_state[2]
dump_modify d sort id format float %.10g
fix       stop all halt 1 v_t >= {t_end!r} error continue
run       1000000
"""


def read_frames(path: str) -> list[dict]:
    """Every frame of a LAMMPS text dump as a dict of columns (lammps_palpha.dump)."""
    return [fr.data for fr in dump.frames(path)]


def ringing_envelope(frames: list[dict], plateau: float, us: float, dx: float, dt_dump: float,
                     window: int = 40) -> np.ndarray:
    """Per lattice plane of the target that crushes (alpha < 1.0001) in the dumps with `window`
    dumps left: (x0, largest P/plateau - 1, smallest, Lagrangian wavelength of the oscillation
    in original layers: shock speed us times its period from the zero crossings of
    P - plateau). A steady tail gives the same envelope for every layer."""
    x0 = frames[0]["x"]
    target = frames[0]["type"] == 1
    P = np.array([f["c_state[1]"] for f in frames])
    al = np.array([f["c_state[2]"] for f in frames])
    keys = np.round(x0 / dx * 2.0)    # half-dx bins: one per lattice plane
    rows = []
    for key in np.unique(keys[target]):
        sel = (keys == key) & target
        a, p = al[:, sel].mean(1), P[:, sel].mean(1)
        if a[0] < 1.01 or not (a < 1.0001).any():
            continue    # crushed before the window, or not yet
        k = int(np.argmax(a < 1.0001))
        if k + window >= len(frames):
            continue
        seg = p[k:k + window] / plateau - 1.0
        s = np.sign(seg)
        crossings = np.nonzero(s[1:] != s[:-1])[0]
        period = 2.0 * np.mean(np.diff(crossings)) * dt_dump if len(crossings) > 2 else float("nan")
        rows.append((key * dx / 2.0, seg.max(), seg.min(), us * period / dx))
    return np.array(rows)


def run_ringing(workdir: str, dx: float = 1.0e-4, popts: str = "", every: int = 10, nprocs: int = 1,
                timeout: float = 1800) -> tuple[np.ndarray, float, str]:
    """Run the history of the example in `workdir` (piston at PISTON_SPEED); returns
    (ringing_envelope rows, dump interval in s, log text)."""
    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "in.history"), "w") as f:
        f.write(ringing_input(every))
    cmd = lmp_command(nprocs) + ["-in", "in.history", "-var", "dx", repr(dx), "-var", "popts", popts,
                                 "-log", "log.lammps", "-nocite", "-screen", "none"]
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=_lmp_env())
    log = open(os.path.join(workdir, "log.lammps")).read() if os.path.exists(os.path.join(workdir, "log.lammps")) else ""
    if p.returncode != 0:
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}):\n{(p.stdout + p.stderr + log)[-3000:]}")
    # the time step of the dumped run: the thermo column dt (the example's thermo_style)
    dts = [float(m) for m in re.findall(r"^\s+\d+\s+\S+\s+(\S+)\s", log, re.M) if re.match(r"[\d.]+e", m)]
    frames = read_frames(os.path.join(workdir, "history.dump"))
    ref = lp.hugoniot(lp.load_material("porous.palpha", "porous_aluminium"), PISTON_SPEED).shock
    dt_dump = every * float(np.median(dts))
    return ringing_envelope(frames, ref.P, ref.U, dx, dt_dump), dt_dump, log
