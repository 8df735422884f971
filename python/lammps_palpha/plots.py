# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Diagnostic plots of a material (``lammps-palpha plots FILE NAME --out DIR``).

write_all(mat, outdir, piston=None) writes, for a material ``mat`` (a
lammps_palpha.Material) into the directory ``outdir``:

* ``<name>_isotherms.png``: Tillotson matrix pressure P(rho) at several
  specific energies (line style = regime), next to the regime map in the
  (rho, e) plane, so that the boundaries eta = 1, e = E_iv and e = E_cv are
  visible (Tillotson 1962; doc/physics.md §1). Raw Tillotson (no cut-offs), symlog pressure axis.
* ``<name>_crush.png`` (porous materials only): the plastic crush curve
  alpha_c(P), the first-loading path virgin_alpha(P) with its elastic part,
  and an unloading line from a partly compacted state; with two zoomed panels,
  since the elastic distension changes are ~1e-3 (doc/physics.md §2, elastic branch).
* ``<name>_hugoniot.png`` (porous only): Rankine-Hugoniot precursor and
  compaction-shock speeds and pressures for piston speeds 50..3000 m/s from
  lammps_palpha.hugoniot (the planar compaction test of Jutzi, Benz &
  Michel 2008, Icarus 198, sec. 5.1); ``piston`` is marked if given.

Returns the list of the paths written. Uses matplotlib with the Agg backend.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import lammps_palpha as lp  # noqa: E402

__all__ = ["write_all", "plot_isotherms", "plot_crush", "plot_hugoniot", "PISTON_SPEEDS"]

#: piston speeds (m/s) of the Hugoniot sweep
PISTON_SPEEDS = np.geomspace(50.0, 3000.0, 48)

_REGIME_STYLE = {0: "-", 1: "--", 2: "-.", 3: ":"}
_REGIME_COLOURS = ["#9ecae1", "#c7e9c0", "#fdd0a2", "#fcbba1"]
_MPA = 1e-6
_GPA = 1e-9


def _fmt_energy(e):
    if e == 0.0:
        return "0"
    return f"{e / 1e6:.3g} MJ/kg"


def _runs(mask):
    """(start, stop) index pairs of the runs of equal values in an int array."""
    edges = np.flatnonzero(np.diff(mask)) + 1
    starts = np.concatenate([[0], edges])
    stops = np.concatenate([edges, [len(mask)]])
    return list(zip(starts, stops))


# ---------------------------------------------------------------------------
# isotherms
# ---------------------------------------------------------------------------

def plot_isotherms(mat, path):
    p = mat.params
    rho0, E_iv, E_cv = p["rho0"], p["E_iv"], p["E_cv"]
    eta = np.linspace(0.3, 2.0, 700)
    rho = eta * rho0
    energies = [0.0, 0.5 * E_iv, E_iv, 0.5 * (E_iv + E_cv), E_cv, 3.0 * E_cv]
    labels = ["0", "E_iv/2", "E_iv", "(E_iv+E_cv)/2", "E_cv", "3 E_cv"]

    fig, (ax, axr) = plt.subplots(1, 2, figsize=(13.5, 5.6), gridspec_kw={"width_ratios": [1.35, 1]})
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(energies)))
    for e, lab, col in zip(energies, labels, colours):
        P, _, _, _ = lp.tillotson(mat, rho, np.full_like(rho, e), raw=True)
        reg = lp.tillotson_regime(mat, rho, np.full_like(rho, e))
        for i0, i1 in _runs(reg):
            j1 = min(i1 + 1, len(rho))    # close the gap at a regime change
            ax.plot(rho[i0:j1], P[i0:j1] * _GPA, color=col, ls=_REGIME_STYLE[int(reg[i0])], lw=1.8)
        ax.plot([], [], color=col, lw=1.8, label=f"e = {lab} ({_fmt_energy(e)})")
    ax.axvline(rho0, color="k", lw=0.8, alpha=0.6)
    ax.annotate(r"$\rho_0$ ($\eta$ = 1)", xy=(rho0, 0.0), xytext=(6, 8), textcoords="offset points",
                fontsize=9)
    ax.axhline(0.0, color="k", lw=0.5)
    # symlog: tension of order -A and compression to ~10 A in one view
    lin = 10.0 ** np.floor(np.log10(max(1e-3 * p["A"] * _GPA, 1e-4)))
    ax.set_yscale("symlog", linthresh=lin, linscale=0.6)
    lo, hi = ax.get_ylim()
    dec = [10.0 ** k for k in range(int(np.log10(lin)), 5)]
    ticks = [-d for d in dec[::-1] if -d >= lo * 1.5] + [0.0] + [d for d in dec if d <= hi * 1.5]
    ax.set_yticks(ticks)
    ax.set_yticklabels(["0" if t == 0 else f"{t:g}" for t in ticks])
    ax.set_xlabel(r"matrix density $\rho$ (kg/m$^3$)")
    ax.set_ylabel("pressure P (GPa, symlog)")
    ax.set_title(f"Tillotson isotherms of {mat.name} (raw, no cut-offs)")
    leg1 = ax.legend(loc="lower right", fontsize=8, title="specific energy", title_fontsize=8)
    ax.add_artist(leg1)
    style_handles = [Line2D([], [], color="0.3", ls=_REGIME_STYLE[k], label=lp.REGIMES[k]) for k in range(4)]
    ax.legend(handles=style_handles, loc="center right", fontsize=8, title="regime (line style)",
              title_fontsize=8)
    ax.grid(True, which="major", alpha=0.3)

    # regime map in (rho, e)
    e_grid = np.geomspace(max(1e-3 * E_iv, 1.0), 20.0 * E_cv, 400)
    R, E = np.meshgrid(rho, e_grid)
    reg = lp.tillotson_regime(mat, R, E)
    cmap = ListedColormap(_REGIME_COLOURS)
    axr.pcolormesh(R, E / 1e6, reg, cmap=cmap, norm=BoundaryNorm([-0.5, 0.5, 1.5, 2.5, 3.5], 4),
                   shading="auto")
    axr.set_yscale("log")
    axr.axvline(rho0, color="k", lw=1.0)
    for val, name in ((E_iv, "E_iv"), (E_cv, "E_cv")):
        axr.plot([rho[0], rho0], [val / 1e6, val / 1e6], color="k", lw=1.0)
        axr.annotate(f"{name} = {val / 1e6:.3g} MJ/kg", xy=(rho[0], val / 1e6), xytext=(4, 3),
                     textcoords="offset points", fontsize=8)
    for e, col in zip(energies[1:], colours[1:]):
        axr.axhline(e / 1e6, color=col, lw=0.8, ls="--")
    axr.set_xlabel(r"matrix density $\rho$ (kg/m$^3$)")
    axr.set_ylabel("specific internal energy e (MJ/kg)")
    axr.set_title("regimes (dashed: the isotherms)")
    patches = [matplotlib.patches.Patch(color=_REGIME_COLOURS[k], label=lp.REGIMES[k]) for k in range(4)]
    axr.legend(handles=patches, loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------
# crush curve
# ---------------------------------------------------------------------------

def _yield_pressure(mat):
    from .hugoniot import yield_pressure
    return yield_pressure(mat)


def plot_crush(mat, path):
    p = mat.params
    a0, Pe, Ps = p["alpha0"], p["P_e"], p["P_s"]
    Py = _yield_pressure(mat)
    steep = p["crush"] == "steep"
    elastic = bool(mat.derived["elastic"])
    logx = Ps / max(Pe, 1.0) > 50.0    # steep pumice-like curves: most action at a few P_e

    P_hi = 1.25 * Ps
    if logx:
        P = np.concatenate([np.linspace(0.0, 0.01 * Pe, 20, endpoint=False), np.geomspace(0.01 * Pe, P_hi, 1500)])
    else:
        P = np.linspace(0.0, P_hi, 1500)
    P = np.union1d(P, [Pe, Py, Ps])
    ac = lp.crush_curve(mat, P)
    av = lp.virgin_alpha(mat, P)
    ael = lp.elastic_alpha(mat, np.full_like(P, a0), P)

    # unloading from a partly compacted state on the first-loading path
    P_u = Pe + 0.4 * (Ps - Pe) if not steep else 4.0 * Py
    P_u = max(P_u, 1.05 * Py)
    a_u = float(lp.virgin_alpha(mat, P_u))
    a_p = float(lp.unloaded_alpha(mat, a_u, P_u))
    P_un = np.linspace(0.0, P_u, 300)
    a_un = lp.elastic_alpha(mat, np.full_like(P_un, a_p), P_un)

    x = P * _MPA
    fig, axs = plt.subplots(1, 3, figsize=(16, 5.2), gridspec_kw={"width_ratios": [1.4, 1, 1]})
    ax = axs[0]
    ax.plot(x, av, color="k", lw=2.2, label="first loading from alpha0 (virgin_alpha)")
    el = P <= Py
    ax.plot(x[el], av[el], color="tab:blue", lw=3.5, alpha=0.7, label="elastic part of first loading")
    ax.plot(x, ac, color="tab:red", ls="--", lw=1.5, label=r"crush curve $\alpha_c(P)$ (plastic branch)")
    ax.plot(P_un * _MPA, a_un, color="tab:green", lw=1.8, label="unloading (elastic, reversible)")
    ax.plot([P_u * _MPA], [a_u], "o", color="tab:green", ms=6)
    for val, name in [(Pe, "P_e"), (Ps, "P_s")] + ([(p["P_t"], "P_t")] if steep else []):
        ax.axvline(val * _MPA, color="0.5", lw=0.8, ls=":")
        ax.annotate(name, xy=(val * _MPA, 1.0), xytext=(3, 3), textcoords="offset points", fontsize=8)
    ax.axhline(a0, color="0.5", lw=0.6, ls=":")
    ax.annotate(f"alpha0 = {a0:g}", xy=(x[-1], a0), xytext=(-80, 4), textcoords="offset points", fontsize=8)
    if logx:
        ax.set_xscale("symlog", linthresh=max(Pe * _MPA, 1e-3))
    ax.set_xlim(0.0, x[-1])
    top = max(float(np.max(ac)), a0)
    ax.set_ylim(0.97, top + 0.04 * (top - 1.0) + 0.01)
    ax.set_xlabel("bulk pressure P (MPa" + (", symlog)" if logx else ")"))
    ax.set_ylabel(r"distension $\alpha = \rho_s/\rho$")
    ax.set_title(f"P-alpha crush curve of {mat.name} ({p['crush']})")
    ax.legend(fontsize=8, loc="lower left" if not logx else "center left")
    ax.grid(True, alpha=0.3)

    # zoom 1: elastic part of first loading up to past the yield point
    ax = axs[1]
    Pz = np.linspace(0.0, 1.3 * Py, 600)
    ax.plot(Pz * _MPA, lp.virgin_alpha(mat, Pz), color="k", lw=2.2, label="first loading")
    ax.plot(Pz * _MPA, lp.elastic_alpha(mat, np.full_like(Pz, a0), Pz), color="tab:blue", lw=1.2, ls="--",
            label="elastic curve through alpha0")
    Pzc = Pz[Pz > Pe]
    ax.plot(Pzc * _MPA, lp.crush_curve(mat, Pzc), color="tab:red", ls="--", lw=1.5, label=r"$\alpha_c(P)$")
    ax.axvline(Py * _MPA, color="0.4", lw=0.8, ls=":")
    ax.annotate(f"yield {Py * _MPA:.3g} MPa", xy=(Py * _MPA, a0), xytext=(4, -12), textcoords="offset points",
                fontsize=8)
    a_lo = float(lp.elastic_alpha(mat, a0, 1.3 * Py))    # the crush curve leaves through the bottom
    span = a0 - a_lo if a0 - a_lo > 1e-9 else 1e-3 * a0    # elastic branch off: flat
    ax.set_ylim(a_lo - 0.6 * span, a0 + 0.15 * span)
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.set_xlabel("bulk pressure P (MPa)")
    ax.set_ylabel(r"distension $\alpha$")
    ax.set_title("zoom: elastic compaction up to yield" if elastic else "zoom: elastic branch off (c_e = c_s0)")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)

    # zoom 2: unloading from the compacted state
    ax = axs[2]
    Pw = np.linspace(0.0, 1.15 * P_u, 600)
    ax.plot(Pw * _MPA, lp.virgin_alpha(mat, Pw), color="k", lw=2.2, label="first loading")
    ax.plot(P_un * _MPA, a_un, color="tab:green", lw=2.0, label=f"unloading to alpha_p = {a_p:.5f}")
    ax.plot([P_u * _MPA], [a_u], "o", color="tab:green", ms=6)
    ax.annotate(f"unload from {P_u * _MPA:.3g} MPa", xy=(P_u * _MPA, a_u), xytext=(-30, 14),
                textcoords="offset points", fontsize=8)
    span = a_p - a_u if a_p - a_u > 1e-9 else 1e-3 * a_u    # elastic branch off: flat
    ax.set_ylim(a_u - 1.5 * span, a_p + 1.0 * span)
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.set_xlabel("bulk pressure P (MPa)")
    ax.set_ylabel(r"distension $\alpha$")
    ax.set_title("zoom: unloading keeps the plastic distension")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------
# Hugoniot
# ---------------------------------------------------------------------------

def plot_hugoniot(mat, path, piston=None):
    speeds = np.array(PISTON_SPEEDS, dtype=float)
    if piston is not None:
        speeds = np.union1d(speeds, [float(piston)])
    res = lp.hugoniot(mat, speeds)
    up = np.array([r.piston_speed for r in res])
    two = np.array([r.two_wave for r in res])
    U_s = np.array([float(r.shock.U) for r in res])
    P_s = np.array([float(r.shock.P) for r in res])
    U_p = np.array([float(r.precursor.U) if r.precursor is not None else np.nan for r in res])
    P_p = np.array([float(r.precursor.P) if r.precursor is not None else np.nan for r in res])

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13.5, 5.2))
    a1.plot(up[two], U_p[two], color="tab:blue", lw=2, label="elastic precursor")
    a1.plot(up[two], U_s[two], color="tab:red", lw=2, label="compaction shock (two-wave)")
    if np.any(~two):
        a1.plot(up[~two], U_s[~two], color="tab:purple", lw=2, ls="--", label="single shock")
    a1.set_xlabel("piston speed $u_p$ (m/s)")
    a1.set_ylabel("wave speed U (m/s, lab frame)")
    a1.set_title(f"Rankine-Hugoniot wave speeds, {mat.name}")
    a1.grid(True, alpha=0.3)

    a2.plot(up[two], P_p[two] * _MPA, color="tab:blue", lw=2, label="behind precursor")
    a2.plot(up[two], P_s[two] * _MPA, color="tab:red", lw=2, label="behind compaction shock")
    if np.any(~two):
        a2.plot(up[~two], P_s[~two] * _MPA, color="tab:purple", lw=2, ls="--", label="behind single shock")
    a2.set_yscale("log")
    a2.axhline(mat["P_s"] * _MPA, color="0.5", lw=0.8, ls=":")
    a2.annotate("P_s (full compaction)", xy=(up[0], mat["P_s"] * _MPA), xytext=(2, 3),
                textcoords="offset points", fontsize=8)
    a2.set_xlabel("piston speed $u_p$ (m/s)")
    a2.set_ylabel("pressure P (MPa)")
    a2.set_title("pressures behind the waves")
    a2.grid(True, which="both", alpha=0.3)

    if piston is not None:
        r = res[int(np.argmin(np.abs(up - float(piston))))]
        for ax in (a1, a2):
            ax.axvline(r.piston_speed, color="k", lw=1.0, ls="--")
        txt = [f"piston {r.piston_speed:g} m/s:"]
        if r.precursor is not None:
            a1.plot([r.piston_speed], [r.precursor.U], "o", color="tab:blue")
            a2.plot([r.piston_speed], [r.precursor.P * _MPA], "o", color="tab:blue")
            txt.append(f"precursor U = {r.precursor.U:.0f} m/s, P = {r.precursor.P * _MPA:.4g} MPa")
        a1.plot([r.piston_speed], [r.shock.U], "o", color="tab:red")
        a2.plot([r.piston_speed], [r.shock.P * _MPA], "o", color="tab:red")
        txt.append(f"shock U = {r.shock.U:.0f} m/s, P = {r.shock.P * _GPA:.4g} GPa")
        txt.append(f"rho = {r.shock.rho:.1f} kg/m$^3$, alpha = {r.shock.alpha:.4f}")
        a1.text(0.98, 0.03, "\n".join(txt), transform=a1.transAxes, ha="right", va="bottom", fontsize=8,
                bbox=dict(boxstyle="round", fc="white", ec="0.6"))
        a1.plot([], [], color="k", ls="--", lw=1.0, label=f"piston {r.piston_speed:g} m/s")
    a1.legend(fontsize=8, loc="upper left")
    a2.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_all(mat, outdir, piston=None):
    """Write the diagnostic PNGs of `mat` into `outdir`; returns the paths written."""
    os.makedirs(outdir, exist_ok=True)
    name = mat.name
    out = []
    path = os.path.join(outdir, f"{name}_isotherms.png")
    plot_isotherms(mat, path)
    out.append(path)
    if mat.crush != "none":
        path = os.path.join(outdir, f"{name}_crush.png")
        plot_crush(mat, path)
        out.append(path)
        path = os.path.join(outdir, f"{name}_hugoniot.png")
        plot_hugoniot(mat, path, piston=piston)
        out.append(path)
    return out


def crush_loading(mat, P, alpha, tol=1e-3):
    """Which particle states (P, alpha) sit on the plastic crush curve, i.e. are compacting
    now (loading): P above the elastic limit and alpha within tol * (alpha0 - 1) of
    alpha_c(P). The others are elastic (P below the elastic limit), unloaded (below the
    curve: compacted further at a higher pressure than they carry now) or fully compacted."""
    P = np.asarray(P, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    a0 = mat.params["alpha0"]
    on = np.abs(alpha - lp.crush_curve(mat, P)) <= tol * (a0 - 1.0)
    return on & (P > mat.params["P_e"]) & (alpha > 1.0 + tol * (a0 - 1.0))


def plot_crush_scatter(mat, P, alpha, path, title=None, tol=1e-3):
    """Every particle's (P, alpha) over the theoretical crush curve: on the curve (loading,
    crush_loading) and off it (elastic, unloaded, compacted) in two colours. Returns the
    counts (loading, other)."""
    P = np.asarray(P, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    load = crush_loading(mat, P, alpha, tol)
    p = mat.params
    Pmax = max(1.25 * p["P_s"], float(np.nanmax(P)) if P.size else 0.0)
    Pc = np.linspace(min(0.0, float(np.nanmin(P)) if P.size else 0.0), Pmax, 1500)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(Pc / 1e6, lp.virgin_alpha(mat, np.maximum(Pc, 0.0)), "k-", lw=1.2, label="first loading (crush curve)")
    ax.scatter(P[~load] / 1e6, alpha[~load], s=6, c="tab:blue", alpha=0.6,
               label=f"off the curve: elastic, unloaded, compacted ({int((~load).sum())})")
    ax.scatter(P[load] / 1e6, alpha[load], s=6, c="tab:red", alpha=0.8, label=f"on the crush curve ({int(load.sum())})")
    ax.set_xlabel("P (MPa)")
    ax.set_ylabel("distension alpha")
    ax.set_title(title or "particle states over the crush curve")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return int(load.sum()), int((~load).sum())
