# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Planar compaction (Jutzi, Benz & Michel 2008, §5.1; doc/lammps/validation.md) against our
Rankine-Hugoniot solver, and solver health."""

import pytest

from lammps_palpha import compaction


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for dx in (1.0e-4, 5.0e-5):
        d = tmp_path_factory.mktemp(f"compaction_{dx:g}")
        out[dx] = compaction.run(str(d), dx=dx)
    return out


def test_default_resolution_within_one_percent(runs):
    # the acceptance band: 1 % at the default resolution dx = 0.1 mm
    res, _, _ = runs[1.0e-4]
    for key, err in res.errors().items():
        assert abs(err) < 0.01, (key, err, res.verdict())
    # the precursor carries P_e: the elastic branch is active (else it would run at c_s0)
    assert abs(res.reference.precursor.P - 80e6) < 1e3


def test_precursor_error_shrinks_with_resolution(runs):
    # The precursor is smeared over a few h: its speed error is a resolution
    # error and must shrink when dx halves (h/dx fixed). The plateau values carry
    # the zeroth-order normalisation bias of uncorrected SPH on a compressed
    # lattice (h/spacing changes across the shock), which does not shrink with dx
    # at fixed h/dx; doc/lammps/validation.md reports them.
    coarse = runs[1.0e-4][0].errors()["precursor speed"]
    fine = runs[5.0e-5][0].errors()["precursor speed"]
    assert abs(fine) < abs(coarse)


def test_fine_resolution_within_one_percent(runs):
    res, _, _ = runs[5.0e-5]
    for key, err in res.errors().items():
        assert abs(err) < 0.01, (key, err, res.verdict())


def test_no_failed_solves_and_counter_matches_independent_count(runs):
    res, _, log = runs[1.0e-4]
    assert compaction.failed_solves(log) == 0
    # independent count: every atom is porous and solved once per force
    # evaluation; evaluations = steps + one setup per run command (5 runs)
    natoms = int(__import__("re").search(r"Created (\d+) atoms", log).group(1))
    natoms += int(__import__("re").findall(r"Created (\d+) atoms", log)[1])
    steps = sum(int(s) for s in __import__("re").findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log))
    total = int(float(__import__("re").search(r"solver: total solves (\S+)", log).group(1)))
    assert total == natoms * (steps + 5)


@pytest.mark.parametrize("closure", ["rate", "bisection"])
def test_other_closures_within_one_percent(tmp_path, closure):
    # same scene, same band: the explicit rate closure must compact fully
    # behind the shock (it froze alpha ~2 % above 1 before its substeps were
    # bounded in pressure too), and bisection must give Newton's answer
    res, _, log = compaction.run(str(tmp_path), dx=1.0e-4, closure=closure)
    for key, err in res.errors().items():
        assert abs(err) < 0.01, (closure, key, err, res.verdict())
    assert compaction.failed_solves(log) == 0


def test_partial_compaction_converges(tmp_path):
    """A 100 m/s piston: alpha stays 1.145 behind the wave (lp.hugoniot), the
    partial-compaction regime. The plateau window holds only ~14 particles
    across at dx = 0.2 mm, so the plateau error is large there (measured
    -12.6 %) and must shrink when dx halves (measured -7.4 %: by 1.7x; bound
    1.4x); the shock speed within 2.5 % at 0.1 mm (measured +1.8 %: the front
    is a few h wide in a compacted region 28 particles long at 3.5 us); the
    reference really is partial (alpha > 1.1 behind the shock)."""
    res = {dx: compaction.run(str(tmp_path / f"u100_{dx:g}"), dx=dx, extra_vars={"up": 100.0})[0]
           for dx in (2.0e-4, 1.0e-4)}
    assert res[1.0e-4].reference.shock.alpha > 1.1
    e2, e1 = res[2.0e-4].errors(), res[1.0e-4].errors()
    assert abs(e1["plateau pressure"]) * 1.4 < abs(e2["plateau pressure"]), (e1, e2)
    assert abs(e1["shock speed"]) < 0.025, e1
    assert abs(e1["precursor speed"]) < 0.01, e1


@pytest.fixture(scope="module")
def variable_runs(tmp_path_factory):
    out = {}
    for dx in (1.0e-4, 5.0e-5):
        d = tmp_path_factory.mktemp(f"compaction_vh_{dx:g}")
        out[dx] = compaction.run(str(d), dx=dx, extra_vars={"popts": f"h variable h_max {2.0 * dx!r}"})
    return out


def test_variable_h_within_one_percent(variable_runs):
    """The same scene with per-atom h (pair keyword h variable): h follows the
    compaction (h = 1.3 dx (rho_0/rho)^(1/3): 0.92 of the virgin h behind the
    shock) and every quantity stays in the 1 % band at the default resolution.
    Measured (tier 1): shock +0.27 %, plateau -0.37 %, density -0.01 %,
    precursor -0.75 % (fixed h: +0.27, +0.53, +0.01, -0.72 %)."""
    res, _, log = variable_runs[1.0e-4]
    assert "h variable (h_min 2e-07 m, h_max 0.0002 m, h_init type)" in log    # h_min: the default 1e-3 h_max
    for key, err in res.errors().items():
        assert abs(err) < 0.01, (key, err, res.verdict())
    assert compaction.failed_solves(log) == 0


def test_variable_h_plateau_converges(variable_runs, runs):
    """With h fixed the plateau pressure error grows with resolution (+0.53 %
    at 0.1 mm, +0.93 % at 0.05 mm; -1.17 % at 0.2 mm): behind the shock the
    compacted lattice has h/spacing = 1.3 x 1.275^(1/3), a normalisation bias
    of uncorrected SPH that does not shrink with dx at fixed h/dx. With h
    variable h/spacing stays 1.3 and the error converges: -1.10, -0.37,
    +0.04 % at 0.2, 0.1, 0.05 mm (doc/lammps/validation.md). Bounds: the fine
    error at most half the default one, and below the fixed-h error there."""
    e1 = variable_runs[1.0e-4][0].errors()["plateau pressure"]
    e2 = variable_runs[5.0e-5][0].errors()["plateau pressure"]
    fixed2 = runs[5.0e-5][0].errors()["plateau pressure"]
    assert abs(e2) < 0.5 * abs(e1), (e1, e2)
    assert abs(e2) < abs(fixed2), (e2, fixed2)
    for key, err in variable_runs[5.0e-5][0].errors().items():
        assert abs(err) < 0.01, (key, err)
