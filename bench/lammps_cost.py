#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Cost per particle-step of pair sph/tillotson/palpha + fix sph/palpha against LAMMPS's own SPH styles.

Same scene for every style (bench/lammps_cost/*.in): a periodic simple-cubic lattice of n^3
particles (default 30^3 = 27000), spacing dx = 1e-4 m, the same kernel support 2h = 2.6 dx (so the
same neighbour list: "Ave neighs/atom" is recorded to prove it), the same initial velocity field (a
standing compression wave of 50 m/s plus 1 m/s noise), a fixed time step of 2 ns, 200 steps, units
si, 1 MPI rank, 1 OpenMP thread. Styles:

    taitwater   pair_style sph/taitwater + fix sph           (SPH package, atom_style sph)
    ulsph       pair_style smd/ulsph + fix smd/integrate_ulsph (MACHDYN package, atom_style smd)
    palpha:*    pair_style sph/tillotson/palpha porosity {none,newton,bisection,rate}
                + fix sph/palpha adapt no (atom_style atomic): `none` is solid Tillotson aluminium
                (potentials/solids.palpha), the others porous_aluminium (potentials/porous.palpha)

All styles run with `newton off` (smd/ulsph has no reverse communication, so it needs it); our
style and taitwater are also run with `newton on`, their default.

Measurements
  1. timing: LAMMPS "Loop time" / (atoms x steps), repeats interleaved (every repeat runs every
     variant once, in a shuffled order), medians; ratios against taitwater are taken within a
     repeat and then medianed. Per-rank memory from "Per MPI rank memory allocation".
  2. callgrind (valgrind): instruction counts inside Verlet::run (--toggle-collect), inclusive
     per function: the EOS pass PairSPHTillotsonPalpha::eos_pass() as a share of the whole step.
     Repeatable on a noisy machine, but instructions are not cycles.
  3. perf (cpu-clock sampling with DWARF call graphs, if perf is usable): time share of eos_pass
     in Verlet::run, on the lattice and on the planar compaction example (dx 1e-4 m).

Outputs (default paths; --out DIR writes them into DIR):
    bench/results/lammps_cost.csv            one row per variant (timing + callgrind + perf)
    bench/results/lammps_cost_raw.csv        one row per timed run
    bench/results/lammps_cost_callgrind.csv  inclusive instruction counts per variant
    bench/results/lammps_cost_perf.csv       perf time shares (lattice and compaction scene)
    bench/results/lammps_cost.md             tables (for doc/lammps_benchmarks.md)
    doc/figures/lammps_cost.png              ns per particle-step per variant

Usage (from the repository root, with the package installed in .venv):
    .venv/bin/python bench/lammps_cost.py                      # 3 repeats + callgrind + perf, ~4-5 min
    .venv/bin/python bench/lammps_cost.py --repeats 5
    .venv/bin/python bench/lammps_cost.py --quick --out /tmp/lc   # smoke: 12^3 lattice, 40 steps
    .venv/bin/python bench/lammps_cost.py --no-callgrind --no-perf
Benchmark, not a test: nothing here asserts on time.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import os
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
INPUTS = os.path.join(HERE, "lammps_cost")
sys.path.insert(0, HERE)

from compaction_work_precision import git_state, machine_info, plugin_sha256  # noqa: E402

ALPHA0 = 1.275                       # porous_aluminium
RHO_SOLID = 2700.0
C0 = 5350.0                          # reference sound speed of the Tait baselines (c_s0 of Al)
EOS_TARGET = 0.05                    # issue target: EOS pass <= 5 % of the step

POROUS = {"file": "porous.palpha", "mat": "porous_aluminium", "rho": RHO_SOLID / ALPHA0}
SOLID = {"file": "solids.palpha", "mat": "aluminium", "rho": RHO_SOLID}
# the same aluminium with a shear modulus and von Mises yield (the example's material)
STRENGTH = {"file": os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples",
                                 "elastic-plastic-impact", "aluminium_strength.palpha"),
            "mat": "aluminium_vm", "rho": RHO_SOLID}


def variants():
    v = [
        ("taitwater", "in.taitwater", {"rho": RHO_SOLID, "c0": C0}, "off"),
        ("ulsph", "in.ulsph", {"rho": RHO_SOLID, "c0": C0}, "off"),
        ("palpha:none", "in.palpha", dict(SOLID, clos="none"), "off"),
        ("palpha:newton", "in.palpha", dict(POROUS, clos="newton"), "off"),
        ("palpha:bisection", "in.palpha", dict(POROUS, clos="bisection"), "off"),
        ("palpha:rate", "in.palpha", dict(POROUS, clos="rate"), "off"),
        ("palpha:strength", "in.palpha", dict(STRENGTH, clos="none"), "off"),
        ("palpha:none+corr", "in.palpha", dict(SOLID, clos="none", corr="yes"), "off"),
        ("palpha:none+balsara", "in.palpha", dict(SOLID, clos="none", bal="yes"), "off"),
        ("palpha:none+sum", "in.palpha", dict(SOLID, clos="none", dens="summation"), "off"),
        ("palpha:strength+corr", "in.palpha", dict(STRENGTH, clos="none", corr="yes"), "off"),
        ("palpha:strength+as", "in.palpha", dict(STRENGTH, clos="none", **{"as": 0.3}), "off"),
        ("palpha:strength+corr+as", "in.palpha", dict(STRENGTH, clos="none", corr="yes", **{"as": 0.3}), "off"),
        ("taitwater", "in.taitwater", {"rho": RHO_SOLID, "c0": C0}, "on"),
        ("palpha:none", "in.palpha", dict(SOLID, clos="none"), "on"),
        ("palpha:newton", "in.palpha", dict(POROUS, clos="newton"), "on"),
    ]
    return [{"name": n, "input": i, "vars": d, "newton": nw, "key": f"{n} (newton {nw})"}
            for n, i, d, nw in v]


PHYSICS = {
    "taitwater": "Tait EOS (gamma 7), Lucy kernel, Monaghan viscosity (linear), continuity density",
    "ulsph": "Tait EOS (7), spiky kernel, velocity-gradient pre-loop, continuity density, no strength",
    "palpha:none": "Tillotson EOS (solid Al), cubic spline, Monaghan viscosity (alpha 1, beta 2)",
    "palpha:newton": "Tillotson + P-alpha, implicit alpha by safeguarded Newton",
    "palpha:bisection": "Tillotson + P-alpha, implicit alpha by bisection",
    "palpha:rate": "Tillotson + P-alpha, explicit rate closure (alpha update in fix final_integrate)",
    "palpha:strength": "Tillotson (solid Al) + deviatoric stress (Hooke, Jaumann, von Mises), velocity-gradient sums",
    "palpha:none+corr": "palpha:none with the kernel gradient correction (extra pair pass, C to ghosts)",
    "palpha:none+balsara": "palpha:none with the Balsara switch (velocity-gradient pre-pass, f to ghosts)",
    "palpha:none+sum": "palpha:none with density summation (density pre-pass, sums back from the ghosts)",
    "palpha:strength+corr": "palpha:strength with the kernel gradient correction",
    "palpha:strength+as": "palpha:strength with artificial stress 0.3 4 (Jacobi per tensile atom, W ratio per pair)",
    "palpha:strength+corr+as": "palpha:strength with correction and artificial stress",
}


# ---------------------------------------------------------------------------
# running LAMMPS

def lmp_env() -> tuple[str, dict]:
    """The real lmp binary of the wheel and the environment its console-script wrapper sets up
    (MPICH library path, plugin path, potentials path): valgrind and perf must see the binary."""
    import lammps.executable as le    # sets LD_LIBRARY_PATH, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = "1"
    return os.path.join(le.ROOT_DIR, "lmp"), env


def lmp_args(v: dict, geo: dict) -> list[str]:
    args = ["-in", os.path.join(INPUTS, v["input"]), "-var", "dir", INPUTS, "-nocite", "-log", "none"]
    allv = dict(geo, newt=v["newton"], **v["vars"])
    for k, val in allv.items():
        args += ["-var", k, repr(val) if isinstance(val, float) else str(val)]
    return args


def run_lmp(prefix: list[str], v: dict, geo: dict, workdir: str, env: dict, timeout=1800) -> str:
    binary = env["_LMP"]
    p = subprocess.run(prefix + [binary] + lmp_args(v, geo), cwd=workdir, env=env, capture_output=True,
                       text=True, timeout=timeout)
    log = p.stdout + p.stderr
    if p.returncode != 0 or "ERROR" in log:
        raise RuntimeError(f"LAMMPS failed for {v['key']}:\n{log[-3000:]}")
    return log


SECTION = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$", re.M)


def parse_log(log: str) -> dict:
    m = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
    if not m:
        raise ValueError("no Loop time line")
    out = {"loop_s": float(m.group(1)), "steps": int(m.group(3)), "natoms": int(m.group(4))}
    for name, rest in SECTION.findall(log):
        cols = [c.strip() for c in rest.split("|")]
        if name == "Other":
            out["t_other"] = float(cols[1])
            out["pct_other"] = float(cols[-1])
        else:
            out["t_" + name.lower()] = float(cols[1])
            out["pct_" + name.lower()] = float(cols[-1])
    nb = re.search(r"Ave neighs/atom = (\S+)", log)
    out["ave_neighs"] = float(nb.group(1)) if nb else float("nan")
    mem = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes", log)
    out["mem_mb"] = float(mem.group(1)) if mem else float("nan")
    d = re.search(r"diag: (.*)", log)
    if d:
        toks = d.group(1).split()
        out["diag"] = {toks[i]: float(toks[i + 1]) for i in range(0, len(toks) - 1, 2)}
    ver = re.search(r"LAMMPS \((.*?)\)", log)
    out["lammps"] = ver.group(1) if ver else "?"
    return out


# ---------------------------------------------------------------------------
# 1. timing

def timing(vs, geo, repeats, env, workdir, seed=27000):
    rng = random.Random(seed)
    raw = []
    for rep in range(repeats):
        order = vs[:]
        rng.shuffle(order)
        for k, v in enumerate(order):
            rec = parse_log(run_lmp([], v, geo, workdir, env))
            rec.update(repeat=rep, order=k, key=v["key"])
            rec["ns"] = 1e9 * rec["loop_s"] / (rec["natoms"] * rec["steps"])
            raw.append(rec)
            print(f"  repeat {rep + 1}/{repeats}  {v['key']:32s} loop {rec['loop_s']:7.3f} s  "
                  f"{rec['ns']:7.0f} ns/particle-step  neighs {rec['ave_neighs']:.2f}  "
                  f"mem {rec['mem_mb']:.2f} MB", flush=True)
    return raw


def summarise_timing(vs, raw):
    # taitwater with the same newton setting is the reference of each variant
    ref = {(r["repeat"], r["key"].split("(")[1]): r["ns"] for r in raw if r["key"].startswith("taitwater")}
    none_ref = {}
    for r in raw:
        if r["key"].startswith("palpha:none"):
            none_ref[(r["repeat"], r["key"].split("(")[1])] = r["ns"]
    rows = []
    for v in vs:
        rs = [r for r in raw if r["key"] == v["key"]]
        ns = [r["ns"] for r in rs]
        ratio = [r["ns"] / ref[(r["repeat"], r["key"].split("(")[1])] for r in rs
                 if (r["repeat"], r["key"].split("(")[1]) in ref]
        nref = [r["ns"] / none_ref[(r["repeat"], r["key"].split("(")[1])] for r in rs
                if (r["repeat"], r["key"].split("(")[1]) in none_ref]
        last = rs[-1]
        row = {"variant": v["name"], "newton_pair": v["newton"], "key": v["key"],
               "natoms": last["natoms"], "steps": last["steps"], "repeats": len(rs),
               "ave_neighs": last["ave_neighs"], "ns_median": statistics.median(ns), "ns_min": min(ns),
               "ns_all": ";".join(f"{x:.1f}" for x in ns),
               "ratio_vs_taitwater": statistics.median(ratio) if ratio else float("nan"),
               "ratio_vs_palpha_none": statistics.median(nref) if nref and v["name"].startswith("palpha")
               else float("nan"),
               "pct_pair": statistics.median(r.get("pct_pair", float("nan")) for r in rs),
               "pct_modify": statistics.median(r.get("pct_modify", float("nan")) for r in rs),
               "pct_comm": statistics.median(r.get("pct_comm", float("nan")) for r in rs),
               "mem_mb": last["mem_mb"], "mem_bytes_per_atom": last["mem_mb"] * 1048576 / last["natoms"],
               "physics": PHYSICS[v["name"]]}
        dg = last.get("diag")
        if dg:
            row.update(alpha_min=dg.get("alpha_min"), P_min=dg.get("Pmin"), P_max=dg.get("Pmax"),
                       mean_iter_last=dg.get("mean_iter_last"), solves_total=dg.get("solves_total"),
                       failed_total=dg.get("failed_total"))
        rows.append(row)
    return rows


# ---------------------------------------------------------------------------
# 2. callgrind

CG_FUNCS = {
    "run": r"^LAMMPS_NS::Verlet::run\(int\)$",
    "pair": r"^LAMMPS_NS::(PairSPHTillotsonPalpha|PairSPHTaitwater|PairULSPH)::compute\(int, int\)$",
    "eos_pass": r"^LAMMPS_NS::PairSPHTillotsonPalpha::eos_pass\(\)$",
    "solve_alpha": r"^palpha::solve_alpha\(",
    "ev_tally": r"^LAMMPS_NS::Pair::ev_tally(_xyz)?\(",
    "neigh": r"^LAMMPS_NS::Neighbor::build\(int\)$",
    "modify_initial": r"^LAMMPS_NS::Modify::initial_integrate\(int\)$",
    "modify_final": r"^LAMMPS_NS::Modify::final_integrate\(\)$",
    "modify_end": r"^LAMMPS_NS::Modify::end_of_step\(\)$",
    "fix_final": r"^LAMMPS_NS::FixSPHPalpha::final_integrate\(\)$",
}


def callgrind_inclusive(outfile: str) -> dict:
    txt = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", outfile],
                         capture_output=True, text=True).stdout
    got = {k: 0 for k in CG_FUNCS}
    for line in txt.splitlines():
        m = re.match(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$", line)
        if not m:
            continue
        rest = re.sub(r"\s+\[[^\]]*\]\s*$", "", m.group(2))
        fn = rest.split(":", 1)[1] if ":" in rest else rest
        n = int(m.group(1).replace(",", ""))
        for k, pat in CG_FUNCS.items():
            if re.search(pat, fn):
                got[k] += n
    return got


def callgrind(vs, geo, env, workdir):
    rows = []
    for v in vs:
        out = os.path.join(workdir, "cg." + re.sub(r"[^A-Za-z0-9]+", "_", v["key"]))
        prefix = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                  "--toggle-collect=LAMMPS_NS::Verlet::run(int)"]
        log = run_lmp(prefix, v, geo, workdir, env, timeout=3600)
        rec = parse_log(log)
        ir = callgrind_inclusive(out)
        # The thermo output on the last step makes LAMMPS tally energy and virial in that one step
        # (Pair::ev_tally per pair): a thermo-interval artefact, excluded from the "step" below.
        tot = ir["run"] - ir["ev_tally"]
        ps = rec["natoms"] * rec["steps"]
        row = {"key": v["key"], "natoms": rec["natoms"], "steps": rec["steps"], "ave_neighs": rec["ave_neighs"],
               "ir_per_particle_step": tot / ps,
               "ir_pair_per_neigh": (ir["pair"] - ir["eos_pass"] - ir["ev_tally"]) / (ps * rec["ave_neighs"])}
        for k in CG_FUNCS:
            row["ir_" + k] = ir[k]
        row["ir_step"] = tot
        row["ir_eos_per_particle_step"] = ir["eos_pass"] / ps
        row["eos_share"] = ir["eos_pass"] / tot if tot else float("nan")
        row["eos_share_incl_ev_tally"] = ir["eos_pass"] / ir["run"] if ir["run"] else float("nan")
        row["ev_tally_share"] = ir["ev_tally"] / ir["run"] if ir["run"] else float("nan")
        rows.append(row)
        print(f"  callgrind {v['key']:32s} {row['ir_per_particle_step']:9.0f} Ir/particle-step  "
              f"EOS pass {100 * row['eos_share']:5.1f} %  fix final_integrate {ir['fix_final'] / tot * 100:5.1f} %  "
              f"(last-step ev_tally {100 * row['ev_tally_share']:.1f} %)", flush=True)
    # the rate closure advances alpha in fix final_integrate: its closure cost is that minus
    # the final_integrate of the implicit closures
    base = {r["key"]: r for r in rows}
    for r in rows:
        newton_twin = base.get(r["key"].replace("palpha:rate", "palpha:newton"))
        if r["key"].startswith("palpha:rate") and newton_twin:
            extra = r["ir_fix_final"] - newton_twin["ir_fix_final"]
            r["closure_share"] = (r["ir_eos_pass"] + extra) / r["ir_step"]
        elif r["key"].startswith("palpha"):
            r["closure_share"] = r["eos_share"]
    return rows


# ---------------------------------------------------------------------------
# 3. perf

PERF_FUNCS = {"run": "LAMMPS_NS::Verlet::run", "eos_pass": "LAMMPS_NS::PairSPHTillotsonPalpha::eos_pass",
              "pair": "LAMMPS_NS::PairSPHTillotsonPalpha::compute", "ev_tally": "LAMMPS_NS::Pair::ev_tally",
              "fix_final": "LAMMPS_NS::FixSPHPalpha::final_integrate", "neigh": "LAMMPS_NS::Neighbor::build"}


def perf_usable() -> bool:
    if not shutil.which("perf"):
        return False
    p = subprocess.run(["perf", "record", "-e", "cpu-clock", "-o", os.devnull, "true"], capture_output=True)
    return p.returncode == 0


def perf_shares(datafile: str) -> dict:
    txt = subprocess.run(["perf", "report", "-i", datafile, "--children", "--sort", "symbol", "--stdio",
                          "-g", "none"], capture_output=True, text=True).stdout
    got = {k: 0.0 for k in PERF_FUNCS}
    for line in txt.splitlines():
        m = re.match(r"^\s*([\d.]+)%\s+([\d.]+)%\s+\[\.\]\s+(.*)$", line)
        if not m:
            continue
        sym = re.split(r"\s{2,}", m.group(3).strip())[0]    # drop the trailing IPC columns
        for k, name in PERF_FUNCS.items():
            if sym == name:
                got[k] += float(m.group(1))
    return got


def perf_record(cmd: list[str], cwd: str, env: dict, out: str) -> str:
    p = subprocess.run(["perf", "record", "-e", "cpu-clock", "-F", "2000", "--call-graph", "dwarf,16384",
                        "-o", out] + cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=3600)
    if p.returncode != 0:
        raise RuntimeError(f"perf record failed: {p.stderr[-2000:]}")
    return p.stdout + p.stderr


def perf_runs(vs, geo, env, workdir, scene_dx):
    rows = []
    for v in vs:
        out = os.path.join(workdir, "perf." + re.sub(r"[^A-Za-z0-9]+", "_", v["key"]))
        perf_record([env["_LMP"]] + lmp_args(v, geo), workdir, env, out)
        s = perf_shares(out)
        rows.append({"scene": f"lattice {geo['n']}^3", "key": v["key"], **{"pct_" + k: s[k] for k in s},
                     "eos_share": s["eos_pass"] / s["run"] if s["run"] else float("nan")})
        print(f"  perf {v['key']:32s} EOS pass {100 * rows[-1]['eos_share']:5.1f} % of Verlet::run", flush=True)
    script = os.path.join(ROOT, "examples", "planar-compaction", "in.planar-compaction")
    for clos in ("newton", "bisection", "rate"):
        wd = os.path.join(workdir, f"scene_{clos}")
        os.makedirs(wd, exist_ok=True)
        out = os.path.join(wd, "perf.data")
        log = perf_record([env["_LMP"], "-in", script, "-var", "dx", repr(scene_dx), "-var", "closure", clos,
                           "-nocite", "-log", "none"], wd, env, out)
        s = perf_shares(out)
        loops = [float(x) for x in re.findall(r"Loop time of (\S+)", log)]
        rows.append({"scene": f"planar compaction dx {scene_dx:g}", "key": f"palpha:{clos} (newton on)",
                     **{"pct_" + k: s[k] for k in s},
                     "eos_share": s["eos_pass"] / s["run"] if s["run"] else float("nan"),
                     "loop_s": sum(loops)})
        print(f"  perf planar compaction dx {scene_dx:g} {clos:9s} EOS pass {100 * rows[-1]['eos_share']:5.1f} %"
              f"  ev_tally {s['ev_tally'] / s['run'] * 100 if s['run'] else 0:4.1f} %", flush=True)
    return rows


# ---------------------------------------------------------------------------
# outputs

def write_csv(path, rows, columns=None):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    if columns is None:
        columns = []
        for r in rows:
            for k in r:
                if k not in columns and k != "diag":
                    columns.append(k)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def plot(rows, path, note):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 4.5))
    labels = [r["key"] for r in rows]
    vals = [r["ns_median"] for r in rows]
    colors = ["tab:gray" if not r["variant"].startswith("palpha") else "tab:green" for r in rows]
    y = range(len(rows))
    ax.barh(list(y), vals, color=colors)
    for i, r in enumerate(rows):
        ax.text(r["ns_median"], i, f" {r['ns_median']:.0f} ns ({r['ratio_vs_taitwater']:.2f}x taitwater)",
                va="center", fontsize=8)
    ax.set_yticks(list(y))
    ax.set_yticklabels(labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, 1.35 * max(vals))
    ax.set_xlabel("ns per particle-step (LAMMPS Loop time, median)\n"
                  "ratio: median of per-repeat ratios to taitwater with the same newton setting", fontsize=9)
    nb = {r["newton_pair"]: r["ave_neighs"] for r in rows}
    ax.set_title(f"{rows[0]['natoms']} particles, {rows[0]['steps']} steps; neighbours/atom "
                 + ", ".join(f"{v:.2f} (newton {k})" for k, v in nb.items()), fontsize=9)
    fig.suptitle(note, fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=130)


def markdown(rows, cg, pf, meta):
    m = meta["machine"]
    L = [f"Machine: {m['nproc']} cores, CPU \"{m['cpu']}\" (family {m['cpu_family']}, model {m['cpu_model']}); "
         f"LAMMPS {meta['lammps']}; plugin sha256 {meta['plugin']}; git {meta['git']}; {meta['date']}; "
         f"{meta['geo']}; {meta['repeats']} interleaved repeats.", "",
         "| variant | newton | atoms | neighs/atom | ns/particle-step (median) | min | x taitwater (same newton) | x palpha:none "
         "| Pair % | Modify % | memory MB | bytes/atom |",
         "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        xn = r["ratio_vs_palpha_none"]
        L.append(f"| {r['variant']} | {r['newton_pair']} | {r['natoms']} | {r['ave_neighs']:.2f} | "
                 f"{r['ns_median']:.0f} | {r['ns_min']:.0f} | {r['ratio_vs_taitwater']:.2f} | "
                 f"{'' if xn != xn else f'{xn:.2f}'} | {r['pct_pair']:.1f} | {r['pct_modify']:.1f} | "
                 f"{r['mem_mb']:.2f} | {r['mem_bytes_per_atom']:.0f} |")
    diag = [r for r in rows if "alpha_min" in r]
    if diag:
        L += ["", "| variant | newton | alpha min | P min (MPa) | P max (MPa) | mean iter (last step) | "
              "solves | failed |", "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for r in diag:
            L.append(f"| {r['variant']} | {r['newton_pair']} | {r['alpha_min']:.4f} | {r['P_min'] / 1e6:.0f} | "
                     f"{r['P_max'] / 1e6:.0f} | {r['mean_iter_last']:.2f} | {r['solves_total']:.0f} | "
                     f"{r['failed_total']:.0f} |")
    if cg:
        L += ["", f"callgrind ({cg[0]['natoms']} atoms, {cg[0]['steps']} steps; instructions inside Verlet::run "
              "without the energy/virial tally of the last (thermo) step, whose share of Verlet::run is the last "
              "column):", "",
              "| variant | Ir/particle-step | Ir/neighbour (pair loop) | EOS pass Ir/particle | EOS pass % | closure % | "
              "solve_alpha % | fix final_integrate % | neighbour build % | last-step ev_tally % |",
              "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for r in cg:
            t = r["ir_step"]
            cs = r.get("closure_share")
            L.append(f"| {r['key']} | {r['ir_per_particle_step']:.0f} | {r['ir_pair_per_neigh']:.0f} | "
                     f"{r['ir_eos_per_particle_step']:.0f} | {100 * r['eos_share']:.1f} | {'' if cs is None else f'{100 * cs:.1f}'} | "
                     f"{100 * r['ir_solve_alpha'] / t:.1f} | {100 * r['ir_fix_final'] / t:.1f} | "
                     f"{100 * r['ir_neigh'] / t:.1f} | {100 * r['ev_tally_share']:.1f} |")
    if pf:
        L += ["", "perf (cpu-clock samples with call graphs; shares of the samples inside Verlet::run):", "",
              "| scene | variant | EOS pass % | pair compute % (incl. EOS) | ev_tally % | fix final_integrate % |",
              "| --- | --- | ---: | ---: | ---: | ---: |"]
        for r in pf:
            run = r["pct_run"] or float("nan")
            L.append(f"| {r['scene']} | {r['key']} | {100 * r['eos_share']:.1f} | {100 * r['pct_pair'] / run:.1f} | "
                     f"{100 * r['pct_ev_tally'] / run:.1f} | {100 * r['pct_fix_final'] / run:.1f} |")
    L += ["", f"Target of the issue: EOS pass <= {100 * EOS_TARGET:.0f} % of the step."]
    return "\n".join(L) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3, help="interleaved timing repeats (default 3)")
    ap.add_argument("--n", type=int, default=30, help="lattice n (n^3 particles, default 30)")
    ap.add_argument("--steps", type=int, default=200, help="time steps per run (default 200)")
    ap.add_argument("--cg-n", type=int, default=20, help="lattice n for callgrind and perf (default 20)")
    ap.add_argument("--cg-steps", type=int, default=20, help="steps for callgrind (default 20)")
    ap.add_argument("--perf-steps", type=int, default=200, help="steps for perf on the lattice (default 200)")
    ap.add_argument("--scene-dx", type=float, default=1.0e-4, help="dx of the planar compaction perf run")
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--no-perf", action="store_true")
    ap.add_argument("--quick", action="store_true", help="smoke: 12^3 lattice, 40 steps, 1 repeat, small "
                    "callgrind, perf scene at dx 2e-4")
    ap.add_argument("--out", default=None, help="write csv, md and png into this directory")
    ap.add_argument("--replot", action="store_true", help="only redraw the figure from the written CSV")
    args = ap.parse_args(argv)
    if args.quick:
        args.n, args.steps, args.repeats, args.cg_n, args.cg_steps, args.perf_steps = 12, 40, 1, 10, 5, 40
        args.scene_dx = 2.0e-4
    res_dir, fig_dir = ((args.out, args.out) if args.out else
                        (os.path.join(ROOT, "bench", "results"), os.path.join(ROOT, "doc", "figures")))

    if args.replot:
        with open(os.path.join(res_dir, "lammps_cost.csv")) as f:
            rows = list(csv.DictReader(f))
        for r in rows:
            for k in ("ns_median", "ratio_vs_taitwater", "ave_neighs"):
                r[k] = float(r[k])
        md_path = os.path.join(res_dir, "lammps_cost.md")
        note = open(md_path).readline().strip().removeprefix("Machine: ") if os.path.exists(md_path) else ""
        plot(rows, os.path.join(fig_dir, "lammps_cost.png"), "\n".join(textwrap.wrap(note, 150)))
        return 0

    binary, env = lmp_env()
    env["_LMP"] = binary
    vs = variants()
    geo = {"n": args.n, "dx": 1.0e-4, "nsteps": args.steps, "dt": 2.0e-9, "V": 50.0, "noise": 1.0,
           "hfac": 1.3}
    workdir = tempfile.mkdtemp(prefix="palpha_cost_")
    plugin_before = plugin_sha256()
    print(f"lattice {args.n}^3, {args.steps} steps, {args.repeats} interleaved repeats; work dir {workdir}",
          flush=True)
    raw = timing(vs, geo, args.repeats, env, workdir)
    rows = summarise_timing(vs, raw)

    cg = []
    if not args.no_callgrind:
        if shutil.which("valgrind") and shutil.which("callgrind_annotate"):
            cg = callgrind(vs, dict(geo, n=args.cg_n, nsteps=args.cg_steps), env, workdir)
        else:
            print("valgrind/callgrind_annotate not found: no instruction counts", file=sys.stderr)
    pf = []
    if not args.no_perf:
        if perf_usable():
            pv = [v for v in vs if v["name"].startswith("palpha")]
            pf = perf_runs(pv, dict(geo, n=args.cg_n, nsteps=args.perf_steps), env, workdir, args.scene_dx)
        else:
            print("perf not usable here: no sampled time shares", file=sys.stderr)
    plugin_after = plugin_sha256()

    bykey = {r["key"]: r for r in cg}
    for r in rows:
        c = bykey.get(r["key"])
        if c:
            r["cg_ir_per_particle_step"] = c["ir_per_particle_step"]
            r["cg_eos_share"] = c["eos_share"]
            r["cg_closure_share"] = c.get("closure_share", float("nan"))
        p = [x for x in pf if x["key"] == r["key"] and x["scene"].startswith("lattice")]
        if p:
            r["perf_eos_share"] = p[0]["eos_share"]

    meta = {"machine": machine_info(), "lammps": raw[0]["lammps"], "plugin": plugin_before, "git": git_state(),
            "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), "repeats": args.repeats,
            "geo": (f"{args.n}^3 sc lattice, dx 1e-4 m, h 1.3 dx, dt 2 ns, {args.steps} steps, "
                    f"1 MPI rank x 1 thread")}
    if plugin_after != plugin_before:
        print(f"WARNING: the installed plugin changed during the run ({plugin_before} -> {plugin_after})",
              file=sys.stderr)
        meta["plugin"] += f" -> {plugin_after} (CHANGED DURING THE RUN)"
    write_csv(os.path.join(res_dir, "lammps_cost.csv"), rows)
    write_csv(os.path.join(res_dir, "lammps_cost_raw.csv"),
              [{k: v for k, v in r.items() if k != "diag"} for r in raw])
    if cg:
        write_csv(os.path.join(res_dir, "lammps_cost_callgrind.csv"), cg)
    if pf:
        write_csv(os.path.join(res_dir, "lammps_cost_perf.csv"), pf)
    md = markdown(rows, cg, pf, meta)
    with open(os.path.join(res_dir, "lammps_cost.md"), "w") as f:
        f.write(md)
    plot([r for r in rows if r["newton_pair"] == "off"] + [r for r in rows if r["newton_pair"] == "on"],
         os.path.join(fig_dir, "lammps_cost.png"),
         "\n".join(textwrap.wrap(md.splitlines()[0].removeprefix("Machine: "), 150)))
    print()
    print(md)
    shutil.rmtree(workdir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
