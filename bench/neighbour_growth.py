#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Neighbours and cost per particle-step of a compacting porous body, fixed h and per-atom h side by side.

A pumice column (potentials/porous.palpha, alpha0 = 3.571; 160 x 4 x 4 atoms, dx 0.1 mm,
h = 1.3 dx, periodic in y and z) is driven by a 500 m/s piston for 11.5 us. Every 200 steps:
the mean number of neighbours inside the support (compute sph/palpha/atom neighbors) over all
atoms, over the compacted atoms (alpha < 1.1) and over the virgin ones, and the CPU time per
particle-step of the interval, from a second run of the same scene without the neighbour
compute (so the counting does not enter the timing; the least of three such runs per interval).
Settings: h fixed (pair_coeff h), and h variable (h = 1.3 dx (rho_0/rho)^(1/3)) with the cap
h_max at 1.2 and 2 times the initial h (the cap sets the ghost cutoff and the bins: what the
per-atom h costs where it does not shrink), the latter also with neigh_modify binsize h0. The timing runs of the settings alternate, so that
all see the same machine load. Results in bench/results/neighbour_growth.{md,json}, discussed in
doc/lammps/validation.md, "Neighbours under compaction".

    python bench/neighbour_growth.py
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "unittest", "lammps"))

NX, DX, UP, EVERY, T_END = 160, 1.0e-4, 500.0, 200, 11.5e-6
H0 = 1.3 * DX
# label, h_max (0: h fixed), neigh_modify binsize (0: LAMMPS' default, half the list cutoff)
SETTINGS = [("h fixed", 0.0, 0.0), ("h variable, h_max 1.2 h0", 1.2 * H0, 0.0),
            ("h variable, h_max 2 h0", 2.0 * H0, 0.0), ("h variable, h_max 2 h0, binsize h0", 2.0 * H0, H0)]


def scene(count: bool, h_max: float = 0.0, binsize: float = 0.0) -> str:
    hvar = h_max > 0.0
    out = ""
    if count:
        out = f"""compute nb all sph/palpha/atom neighbors alpha
variable comp atom c_nb[2]<1.1
variable virg atom c_nb[2]>3.5
compute nall all reduce ave c_nb[1]
compute ncomp all reduce sum v_comp
compute nvirg all reduce sum v_virg
variable nbc atom c_nb[1]*v_comp
variable nbv atom c_nb[1]*v_virg
compute sc all reduce sum v_nbc
compute sv all reduce sum v_nbv
"""
    cols = "c_nall c_ncomp c_sc c_nvirg c_sv" if count else ""
    return f"""
units si
atom_style {"sphere" if hvar else "atomic"}
boundary s p p
atom_modify map array
lattice sc {DX!r} origin 0.5 0.5 0.5
region box block 0 {NX} 0 4 0 4
create_box 1 box
create_atoms 1 box
{"set type 1 mass" if hvar else "mass 1"} {2327.0 / 3.571 * DX ** 3!r}
region pist block 0 4 0 4 0 4
group piston region pist
neighbor {0.3 * DX!r} bin
neigh_modify every 1 delay 0 check yes {f"binsize {binsize!r}" if binsize > 0.0 else ""}
pair_style sph/tillotson/palpha porosity newton {f"h variable h_max {h_max!r}" if hvar else ""}
pair_coeff * * porous.palpha pumice
pair_coeff * * h {H0!r}
fix integrate all sph/palpha
velocity piston set {UP!r} 0 0 units box
fix drive piston setforce 0 0 0
{out}
variable t equal time
fix stop all halt {EVERY} v_t >= {T_END!r} error continue
thermo_style custom step time cpu atoms {cols}
thermo_modify format float %.10g
thermo {EVERY}
run 100000
"""


def rows(log):
    """Thermo rows (lines of numbers after the Step header; the halt message skipped)."""
    out, ncol = [], 0
    for line in log.splitlines():
        w = line.split()
        if w[:1] == ["Step"]:
            ncol = len(w)
            continue
        if ncol and len(w) == ncol:
            try:
                out.append([float(x) for x in w])
            except ValueError:
                pass
    return np.array(out)


def run(binary, env, work, text):
    with open(os.path.join(work, "in.nb"), "w") as fh:
        fh.write(text)
    p = subprocess.run([binary, "-in", "in.nb", "-nocite", "-log", "none"], cwd=work, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]
    builds = int(p.stdout.split("Neighbor list builds =")[1].split()[0])
    return rows(p.stdout), builds


def main():
    import lammps_cost
    binary, env = lammps_cost.lmp_env()
    counts, timing, builds = {}, {k: [] for k, _, _ in SETTINGS}, {}
    with tempfile.TemporaryDirectory() as work:
        for label, hm, bs in SETTINGS:
            counts[label], _ = run(binary, env, work, scene(True, hm, bs))
        for _ in range(3):
            for label, hm, bs in SETTINGS:    # alternating: all settings see the same load
                r, builds[label] = run(binary, env, work, scene(False, hm, bs))
                timing[label].append(r)
    lines = ["# Neighbours and cost per particle-step, pumice column compacted by a 500 m/s piston: h fixed and h variable", "",
             "Command: `python bench/neighbour_growth.py` (160 x 4 x 4 atoms, dx 0.1 mm, h 1.3 dx = h0; h variable: "
             "h = h0 (rho_0/rho)^(1/3); 11.5 us of piston drive; the timing from runs without the neighbour compute, "
             "the least of three per interval, the settings alternating; one rank).", "",
             "| setting | steps | wall to 11.5 us (s) | ratio to h fixed | neighbour-list builds | mean neighbours at the end: "
             "all | compacted | virgin |", "|---|---|---|---|---|---|---|---|"]
    data = {}
    wall0 = None
    for label, hm, bs in SETTINGS:
        a = counts[label]
        n = min(len(b) for b in timing[label])
        cost = np.min([np.diff(b[:n, 2]) / (b[1:n, 3] * EVERY) * 1e6 for b in timing[label]], axis=0)
        wall = min(b[-1, 2] for b in timing[label])
        wall0 = wall0 or wall
        rows = []
        for k in range(len(a)):
            nc, nv = a[k, 5], a[k, 7]
            rows.append([a[k, 0], a[k, 1] * 1e6, nc, a[k, 4], a[k, 6] / nc if nc > 0 else float("nan"),
                         a[k, 8] / nv if nv > 0 else float("nan"),
                         cost[k - 1] if 0 < k <= len(cost) else float("nan")])
        data[label] = {"h_max": hm, "binsize": bs, "steps": int(a[-1, 0]), "wall_s": wall, "builds": builds[label], "rows": rows}
        last = rows[-1]
        lines.append(f"| {label} | {int(a[-1, 0])} | {wall:.2f} | {wall / wall0:.2f} | {builds[label]} | "
                     f"{last[3]:.1f} | {last[4]:.1f} | {last[5]:.1f} |")
    for label, _, _ in SETTINGS:
        lines += ["", f"## {label}", "", "| step | time (us) | compacted atoms | mean neighbours: all | compacted | virgin | "
                  "cost of the interval before (us per particle-step) |", "|---|---|---|---|---|---|---|"]
        for r in data[label]["rows"]:
            lines.append(f"| {int(r[0])} | {r[1]:.3f} | {int(r[2])} | {r[3]:.1f} | {r[4]:.1f} | {r[5]:.1f} | "
                         + (f"{r[6]:.2f}" if r[6] == r[6] else "–") + " |")
    out = os.path.join(HERE, "results", "neighbour_growth")
    with open(out + ".md", "w") as fh:
        fh.write("\n".join(lines) + "\n")
    with open(out + ".json", "w") as fh:
        json.dump({"columns": ["step", "time_us", "compacted", "mean_all", "mean_compacted", "mean_virgin",
                               "us_per_particle_step"], "settings": data}, fh, indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
