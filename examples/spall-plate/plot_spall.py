#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Damage of the spall example against the initial position, and the fragment mass distribution.

    python plot_spall.py [--dx 1e-4] [--d 20] [--out ../../doc/figures/spall_damage.png]

Reads spall.0.dump (initial positions), spall.hist.dump (damage every 2 steps),
spall.end.dump and spall.fragments.dump written by in.spall. Prints the verdict: the layers
that reach a mean damage of 0.5 first lie within 2h of the distance d from the target's rear
face, where the two release waves meet."""
import argparse

import numpy as np

from lammps_palpha import dump, fragments


def first_failure(x0, hist, dx, level=0.5):
    """Initial layer index of every target atom and, per layer, the first dump step at which the
    layer's mean damage reaches `level` (None if never)."""
    ids0 = x0["id"]
    layer_of = dict(zip(ids0.astype(int), np.round(x0["x"] / dx - 0.5).astype(int)))
    first = {}
    for fr in hist:
        lay = np.array([layer_of[int(i)] for i in fr["id"]])
        for L in np.unique(lay):
            if L not in first and fr["f_dmg[1]"][lay == L].mean() >= level:
                first[L] = fr.step
    return first


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dx", type=float, default=1e-4)
    ap.add_argument("--d", type=int, default=20)
    ap.add_argument("--hfac", type=float, default=1.3)
    ap.add_argument("--out", default="../../doc/figures/spall_damage.png")
    a = ap.parse_args()
    x0 = dump.read("spall.0.dump")[0]
    hist = dump.read("spall.hist.dump")
    first = first_failure(x0, hist, a.dx)
    if not first:
        print("spall: no layer of the target failed")
        return 1
    s0 = min(first.values())
    earliest = [L for L, s in first.items() if s == s0]
    plane = (np.mean(earliest) + 0.5) * a.dx           # initial position of the first failure
    expect = (2 * a.d - a.d) * a.dx                     # distance d from the rear face at 2d
    ok = abs(plane - expect) <= 2 * a.hfac * a.dx
    print(f"spall: first failure at step {s0} in layers {sorted(int(L) for L in earliest)}: x0 = {plane * 1e3:.3f} mm, "
          f"expected {expect * 1e3:.3f} mm (d from the rear face), |diff| = {abs(plane - expect) / a.dx:.2f} dx "
          f"(bound 2h = {2 * a.hfac:.1f} dx): {'PASS' if ok else 'FAIL'}")
    end = dump.read("spall.end.dump")[0]
    tab = np.loadtxt("spall.fragments.dump", skiprows=9, ndmin=2)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    order = np.argsort(x0["id"])
    xi = x0["x"][order]
    De = end["f_dmg[1]"][np.argsort(end["id"])]
    L = np.round(xi / a.dx - 0.5).astype(int)
    layers = np.unique(L)
    ax1.plot((layers + 0.5) * a.dx * 1e3, [De[L == k].mean() for k in layers], "o-", ms=3, label="D at the end")
    ax1.axvline(expect * 1e3, color="k", ls="--", label="d from the rear face")
    ax1.axvspan((expect - 2 * a.hfac * a.dx) * 1e3, (expect + 2 * a.hfac * a.dx) * 1e3, color="0.85", label="± 2h")
    ax1.axvline(0.0, color="0.5", lw=0.8)
    ax1.set_xlabel("initial position x0 (mm): flyer < 0 < target")
    ax1.set_ylabel("layer-mean damage D")
    ax1.legend(fontsize=8)
    ax1.set_title(f"spall: first failure at x0 = {plane * 1e3:.2f} mm")
    f, N = fragments.cumulative_distribution(tab[:, 2])
    ax2.step(f, N, where="post")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("m / M_target")
    ax2.set_ylabel("N(> m)")
    ax2.set_title(f"{len(tab)} fragments of the target (compute sph/fragments)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
