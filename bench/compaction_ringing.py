#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""The pressure oscillations behind the planar compaction shock, per particle layer and over time.

Runs examples/planar-compaction/in.planar-compaction (its set-up, not its snapshot loop) to
t = 1.5 us, then dumps every `--every` steps up to 3.5 us, and reports for the layers crushed in
that window (alpha < 1.0001 reached at least 40 dumps before the end):
  * the envelope: each layer's largest layer-averaged pressure in the 40 dumps after it crushed,
    relative to the Rankine-Hugoniot plateau (lammps_palpha.hugoniot);
  * the Lagrangian wavelength of the train (in original layers): the shock speed times the
    period of the oscillation of one layer (zero crossings of P - plateau).
A steady tail (same envelope for every layer) is a property of the scheme, a decaying one a
start-up transient. Findings: doc/lammps/validation.md, planar compaction, "What controls the ringing".

    python bench/compaction_ringing.py [--dx 1e-4] [--every 10] [--popts "viscosity 2 2"]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "planar-compaction", "in.planar-compaction")


def history_input(every: int) -> str:
    text = open(EXAMPLE).read()
    text = text[: text.index("variable    snap index")]
    return text + f"""
fix       stop all halt 1 v_t >= 1.5e-6 error continue
run       1000000
unfix     stop
dump      d all custom {every} history.dump id type x vx c_state[1] c_state[2]
dump_modify d sort id format float %.10g
fix       stop all halt 1 v_t >= 3.5e-6 error continue
run       1000000
"""


def read_frames(path: str):
    frames = []
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: NUMBER OF ATOMS"):
                n = int(next(f))
            elif line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                a = np.loadtxt([next(f) for _ in range(n)])
                frames.append({c: a[:, k] for k, c in enumerate(cols)})
    return frames


def analyse(frames, plateau: float, us: float, dx: float, dt_dump: float, window: int = 40):
    x0 = frames[0]["x"]
    target = frames[0]["type"] == 1
    P = np.array([f["c_state[1]"] for f in frames])
    al = np.array([f["c_state[2]"] for f in frames])
    layers = np.unique(np.round(x0[target] / dx * 2.0))    # half-dx bins: one per lattice plane
    rows = []
    for key in layers:
        sel = (np.round(x0 / dx * 2.0) == key) & target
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=1e-4)
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--popts", default="")
    args = ap.parse_args()
    sys.path.insert(0, HERE)
    import lammps_cost    # the real lmp binary and its environment
    import lammps_palpha as lp
    binary, env = lammps_cost.lmp_env()
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, "in.history"), "w") as f:
            f.write(history_input(args.every))
        cmd = [binary, "-in", "in.history", "-var", "dx", repr(args.dx), "-var", "popts", args.popts,
               "-log", "log.lammps", "-nocite", "-screen", "none"]
        subprocess.run(cmd, cwd=work, env=env, check=True)
        log = open(os.path.join(work, "log.lammps")).read()
        dts = [float(m) for m in re.findall(r"^\s+\d+\s+\S+\s+(\S+)\s", log, re.M) if re.match(r"[\d.]+e", m)]
        frames = read_frames(os.path.join(work, "history.dump"))
    ref = lp.hugoniot(lp.load_material("porous.palpha", "porous_aluminium"), 458.0).shock
    dt_dump = args.every * float(np.median(dts))
    rows = analyse(frames, ref.P, ref.U, args.dx, dt_dump)
    print(f"dx {args.dx:g} m, popts '{args.popts}', {len(rows)} layers, dump interval {dt_dump:.3e} s")
    print(f"largest P/P_RH - 1 of a layer after it crushed: median {np.median(rows[:, 1]):+.3f} "
          f"(layers {rows[:, 1].min():+.3f} .. {rows[:, 1].max():+.3f})")
    print(f"Lagrangian wavelength of the train: {np.nanmedian(rows[:, 3]):.2f} original layers")


if __name__ == "__main__":
    main()
