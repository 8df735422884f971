#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""The pair keywords split stiffness and compacted_viscosity on partial compactions.

examples/planar-compaction/in.planar-compaction (closure newton, dx 1e-4 m by default) at piston
speeds whose Rankine-Hugoniot final distension (lammps_palpha.hugoniot) lies well above, just
above and just below the keywords' "compacted" threshold alpha - 1 <= 0.05 (alpha0 - 1)
(front_state, src/PALPHA/physics/stiffness_split_kernel.h), and at full compaction (458 m/s),
each with the standard pair and with `split stiffness compacted_viscosity 8`. For every run: the
errors of lammps_palpha.compaction.analyse against Rankine-Hugoniot (shock speed, plateau
pressure); the mean pressure of the layers between 35 % and 70 % of the way from the piston
face to the shock at 3.5 us (the middle of the compacted region, clear of the front's tail,
which the analysis window reaches at these slow shocks); and the target particles that are
ever flagged compacted (alpha dumped every 10 steps), split into those within 3 dx of the
piston face at the end and the others. Findings in doc/lammps/validation.md ("Partial
compaction", the keywords) and the pair page ("Compaction fronts").

    .venv/bin/python bench/compaction_partial.py                  # 8 runs, a few minutes
    .venv/bin/python bench/compaction_partial.py --speeds 220 --dx 2e-4
    .venv/bin/python bench/compaction_partial.py --speeds 220 --popts "split stiffness" "compacted_viscosity 8"
    .venv/bin/python bench/compaction_partial.py --speeds 220 --popts "" --fix-opts "cfl 0.0625"
Benchmark, not a test (unittest/lammps/test_compaction_front.py checks the statement).
"""

from __future__ import annotations

import argparse
import glob
import os
import subprocess
import tempfile
import time

import numpy as np

import lammps_palpha.compaction as cp

FRONT = "split stiffness compacted_viscosity 8"
ALPHA0 = 1.275
THRESHOLD = 1.0 + 0.05 * (ALPHA0 - 1.0)    # front_state: COMPACTED_FRACTION = 0.05
SPEEDS = (210.0, 220.0, 230.0, 458.0)


def flagged_input(every: int = 10) -> str:
    """The example with a dump of alpha every `every` steps from the start (for the particles
    that are flagged compacted at any time) before its snapshot loop."""
    text = open(cp.example_script()).read()
    k = text.index("variable    snap index")
    return text[:k] + f"dump ah all custom {every} alpha.dump id type c_state[2]\n" + text[k:]


def interior_plateau(res, lo=0.35, hi=0.70) -> float:
    """Mean layer pressure between lo and hi of the way from the piston face to the shock."""
    pr = res.final_profile
    xs = res.shock_positions[-1]
    a, b = res.piston_face + lo * (xs - res.piston_face), res.piston_face + hi * (xs - res.piston_face)
    sel = (pr["x"] >= a) & (pr["x"] <= b)
    return float(pr["P"][sel].mean())


def run_case(workdir: str, up: float, popts: str, dx: float, every: int = 10, fix_opts: str = "") -> dict:
    os.makedirs(workdir, exist_ok=True)
    for old in glob.glob(os.path.join(workdir, "*.dump")):
        os.remove(old)
    text = flagged_input(every)
    if fix_opts:
        text = text.replace("fix         integrate all sph/palpha", "fix         integrate all sph/palpha " + fix_opts)
    with open(os.path.join(workdir, "in.partial"), "w") as f:
        f.write(text)
    cmd = cp.lmp_command(1) + ["-in", "in.partial", "-var", "dx", repr(dx), "-var", "up", repr(up),
                               "-var", "popts", popts, "-log", "log.lammps", "-nocite", "-screen", "none"]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=cp._lmp_env())
    wall = time.perf_counter() - t0
    log = open(os.path.join(workdir, "log.lammps")).read()
    if p.returncode != 0:
        raise RuntimeError(log[-3000:])
    res = cp.analyse(glob.glob(os.path.join(workdir, "profile.*.dump")), dx, piston_speed=up)
    frames = cp.read_frames(os.path.join(workdir, "alpha.dump"))
    ids = frames[0]["id"]
    target = frames[0]["type"] == 1
    amin = np.min([f["c_state[2]"] for f in frames], axis=0)
    last = cp.read_dump(os.path.join(workdir, "profile.3.5e-6.dump"))
    order = np.argsort(last["id"])
    x_end = last["x"][order][np.searchsorted(last["id"][order], ids)]
    near_face = x_end < res.piston_face + 3.0 * dx
    ever = (amin <= THRESHOLD + 1e-12) & target
    e = res.errors()
    ref = res.reference.shock
    return {"up": up, "popts": popts, "dx": dx, "wall": wall, "shock": e["shock speed"],
            "plateau": e["plateau pressure"], "interior": interior_plateau(res) / ref.P - 1.0,
            "alpha_rh": ref.alpha, "frac_rh": (ref.alpha - 1.0) / (ALPHA0 - 1.0),
            "n_target": int(target.sum()), "ever_face": int((ever & near_face).sum()),
            "ever_other": int((ever & ~near_face).sum()), "failed": cp.failed_solves(log)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--speeds", type=float, nargs="+", default=SPEEDS)
    ap.add_argument("--dx", type=float, default=1.0e-4)
    ap.add_argument("--popts", nargs="+", default=None,
                    help="pair settings to run (default: the standard pair and FRONT)")
    ap.add_argument("--fix-opts", default="", help="more fix sph/palpha keywords, e.g. 'cfl 0.0625'")
    ap.add_argument("--out", default=None, help="work directory (default: a temporary one)")
    args = ap.parse_args()
    work = args.out or tempfile.mkdtemp(prefix="compaction_partial_")
    print(f"| piston (m/s) | R-H (alpha-1)/(alpha0-1) | pair | shock speed | plateau P (analyse) | "
          f"plateau P (35-70 %) | flagged: face / elsewhere | wall (s) |")
    print("| ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: |")
    for up in args.speeds:
        for n, popts in enumerate(args.popts if args.popts is not None else ("", FRONT)):
            r = run_case(os.path.join(work, f"{up:g}_{n}"), up, popts, args.dx, fix_opts=args.fix_opts)
            print(f"| {up:g} | {r['frac_rh']:.3f} | {popts or 'standard'} | {100 * r['shock']:+.2f} % | "
                  f"{100 * r['plateau']:+.2f} % | {100 * r['interior']:+.2f} % | "
                  f"{r['ever_face']} / {r['ever_other']} (of {r['n_target']}) | {r['wall']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
