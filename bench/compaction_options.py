#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Work-precision of the accuracy settings on the planar compaction scene.

examples/planar-compaction/in.planar-compaction (closure newton) at dx = 2e-4, 1e-4, 5e-5 m with
each setting of SETTINGS (pair keywords through the example's `popts`, or h/dx through `hfac`;
`h variable` with h_max = 1.2 h0).
For every run: the errors against the Rankine-Hugoniot solution (lammps_palpha.compaction:
shock speed, precursor speed, plateau pressure and density), the peak of the layer-averaged
pressure in the half of the compacted region next to the front (layers of width dx of
lammps_palpha.compaction.profile, up to where alpha has fallen 90 % of its jump) at 3.5 us
against the plateau (the ringing, one snapshot: bench/compaction_ringing.py measures its
envelope over time; the half next to the piston is left out, it holds the start-up transient
and the viscous heating of the piston face), the front
width (10-90 % of the alpha jump, in h) and LAMMPS's Loop time (1 rank, summed over the runs of
the example). One run per case: errors are deterministic, times are of this machine and this
run only (compare within the table).

    .venv/bin/python bench/compaction_options.py            # 21 runs, a few minutes
    .venv/bin/python bench/compaction_options.py --quick    # dx 2e-4 and 1e-4 only
Writes bench/results/compaction_options.{md,json} and doc/figures/compaction_options.png (or
--out DIR); --replot redraws the figure from the .json.
Benchmark, not a test.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

import lammps_palpha.compaction as cp  # noqa: E402

SETTINGS = [    # label, popts, hfac
    ("default", "", 1.3),
    ("balsara yes", "balsara yes", 1.3),
    ("correction yes", "correction yes", 1.3),
    ("viscosity 2 2", "viscosity 2 2", 1.3),
    ("viscosity 3 3", "viscosity 3 3", 1.3),
    ("h = 1.6 dx", "", 1.6),
    # per-atom h, capped at 1.2 h0 (h only shrinks in this scene; the cap sets the ghost shell)
    ("h variable", "h variable h_max {hmax!r}", 1.3),
    # the remedy of the ringing (pair page, "Compaction fronts")
    ("split stiffness + compacted_viscosity 8", "split stiffness compacted_viscosity 8", 1.3),
]
DXS = (2.0e-4, 1.0e-4, 5.0e-5)
ALPHA0 = 1.275


def ringing(res, hfac, dx):
    """(peak P behind the front / plateau - 1, front width in h) of the last profile."""
    return cp.front_peak_and_width(res, hfac, dx, ALPHA0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=None)
    ap.add_argument("--replot", action="store_true", help="redraw the figure from the saved results")
    args = ap.parse_args()
    dxs = DXS[:2] if args.quick else DXS
    md = os.path.join(args.out or os.path.join(ROOT, "bench", "results"), "compaction_options.md")
    png = os.path.join(args.out or os.path.join(ROOT, "doc", "figures"), "compaction_options.png")
    os.makedirs(os.path.dirname(md), exist_ok=True)
    os.makedirs(os.path.dirname(png), exist_ok=True)
    saved = os.path.splitext(md)[0] + ".json"
    if args.replot:
        with open(saved) as f:
            rows = [tuple(r) for r in json.load(f)]
        plot(rows, png)
        return
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for label, popts, hfac in SETTINGS:
            for dx in dxs:
                # popts as one argument (LAMMPS takes it as one value with a space); the
                # example's default is empty
                extra = dict({"popts": popts.format(hmax=1.2 * hfac * dx)} if popts else {}, hfac=hfac)
                res, wall, log = cp.run(os.path.join(work, f"{label}-{dx}".replace(" ", "_")), dx=dx,
                                        extra_vars=extra)
                loop = sum(float(t) for t in re.findall(r"Loop time of (\S+)", log))
                e = res.errors()
                peak, width = ringing(res, hfac, dx)
                worst = max(abs(v) for v in e.values())
                rows.append((label, dx, loop, e, worst, peak, width))
                print(f"{label:16s} dx {dx:.0e}  loop {loop:7.2f} s  max|err| {100 * worst:5.2f} %  "
                      f"plateau {100 * e['plateau pressure']:+.2f} %  shock {100 * e['shock speed']:+.2f} %  "
                      f"peak {100 * peak:+.1f} %  front {width:.1f} h", flush=True)
    with open(saved, "w") as f:
        json.dump(rows, f, indent=0)
    with open(md, "w") as f:
        f.write("| setting | dx (m) | Loop time (s) | shock speed | precursor speed | plateau P | plateau ρ | "
                "largest | peak P behind the front | front width |\n")
        f.write("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n")
        for label, dx, loop, e, worst, peak, width in rows:
            f.write(f"| {label} | {dx:.0e} | {loop:.2f} | {100 * e['shock speed']:+.2f} % | "
                    f"{100 * e['precursor speed']:+.2f} % | {100 * e['plateau pressure']:+.2f} % | "
                    f"{100 * e['plateau density']:+.3f} % | {100 * worst:.2f} % | {100 * peak:+.1f} % | "
                    f"{width:.1f} h |\n")
    plot(rows, png)
    print(f"wrote {md}, {saved} and {png}")


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter, ScalarFormatter
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for label, _, _ in SETTINGS:
        r = [x for x in rows if x[0] == label]
        ax1.loglog([x[2] for x in r], [100 * x[4] for x in r], "o-", label=label)
        ax2.semilogx([x[2] for x in r], [100 * x[5] for x in r], "o-", label=label)
    ax1.set_xlabel("LAMMPS Loop time (s, 1 rank)")
    ax1.set_ylabel("largest error: shock, precursor, plateau P, ρ (%)")
    ax2.set_xlabel("LAMMPS Loop time (s, 1 rank)")
    ax2.set_ylabel("peak P behind the front over the plateau (%)")
    ax1.legend(fontsize=7)
    ax1.set_title("planar compaction: error vs cost (dx 0.2, 0.1, 0.05 mm)")
    ax2.set_title("ringing (snapshot at 3.5 µs) vs cost")
    for ax in (ax1, ax2):
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
