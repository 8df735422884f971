#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Cost of `density summation` against the integrated density, side by side in one run.

The lattice scene of bench/lammps_cost.py (n^3 solid aluminium, a random velocity field, newton
off), variants palpha:none and palpha:none+sum, run interleaved in a shuffled order `repeats`
times with the installed plugin; prints the median ns/particle-step of each and the per-repeat
median ratio. Result and command: doc/lammps_benchmarks.md, "Density summation".

    .venv/bin/python bench/density_cost.py [--repeats 6] [--n 30] [--steps 200]
Benchmark, not a test.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import lammps_cost as lc  # noqa: E402

KEYS = ("palpha:none (newton off)", "palpha:none+sum (newton off)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=6)
    ap.add_argument("--n", type=int, default=30)
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args(argv)
    binary, env = lc.lmp_env()
    env["_LMP"] = binary
    geo = {"n": args.n, "dx": 1.0e-4, "nsteps": args.steps, "dt": 2.0e-9, "V": 50.0, "noise": 1.0, "hfac": 1.3}
    vs = [v for v in lc.variants() if v["key"] in KEYS]
    raw = lc.timing(vs, geo, args.repeats, env, tempfile.mkdtemp(prefix="palpha_dens_"))
    ns = {k: {r["repeat"]: r["ns"] for r in raw if r["key"] == k} for k in KEYS}
    ratio = statistics.median(ns[KEYS[1]][k] / ns[KEYS[0]][k] for k in ns[KEYS[0]])
    print()
    print("| variant | ns/particle-step (median) |")
    print("| --- | ---: |")
    for k in KEYS:
        print(f"| {k} | {statistics.median(ns[k].values()):.0f} |")
    print(f"\nsummation / continuity (per-repeat median): {ratio:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
