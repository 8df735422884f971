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

The run and the analysis are lammps_palpha.compaction.run_ringing / ringing_envelope (also used
by unittest/lammps/test_compaction_front.py).
"""
import argparse
import tempfile

import numpy as np

import lammps_palpha.compaction as cp


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=1e-4)
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--popts", default="")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        rows, dt_dump, _ = cp.run_ringing(work, dx=args.dx, popts=args.popts, every=args.every)
    print(f"dx {args.dx:g} m, popts '{args.popts}', {len(rows)} layers, dump interval {dt_dump:.3e} s")
    print(f"largest P/P_RH - 1 of a layer after it crushed: median {np.median(rows[:, 1]):+.3f} "
          f"(layers {rows[:, 1].min():+.3f} .. {rows[:, 1].max():+.3f})")
    wl = rows[:, 3][np.isfinite(rows[:, 3])]
    print("Lagrangian wavelength of the train: " +
          (f"{np.median(wl):.2f} original layers" if len(wl) else "none (no oscillation about the plateau)"))


if __name__ == "__main__":
    main()
