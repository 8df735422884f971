# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""Tier 2 only (skipped, with the reason, on tier 1): the same input
runs with `-k on -sf kk` (Kokkos atom style atomic/kk, our CPU styles on the
host) and gives the same particle states."""

import glob
import os

import numpy as np
import pytest

from conftest import TIER
from lammps_palpha import compaction

if TIER != 2:
    pytest.skip("tier-2 test (KOKKOS): set PALPHA_LMP, PALPHA_MPIRUN and PALPHA_PLUGIN_DIR to a tier-2 "
                "build, as tools/run_tests.sh does", allow_module_level=True)


def test_same_input_with_kokkos_suffix(tmp_path):
    plain, _, _ = compaction.run(str(tmp_path / "plain"), dx=2.0e-4)
    kk, _, log = compaction.run(str(tmp_path / "kk"), dx=2.0e-4, lmp_args=("-k", "on", "t", "1", "-sf", "kk"))
    assert "atomic/kk" in log or "KOKKOS mode" in log, log[-2000:]
    a = compaction.read_dump(sorted(glob.glob(str(tmp_path / "plain" / "profile.3.5e-6.dump")))[0])
    b = compaction.read_dump(sorted(glob.glob(str(tmp_path / "kk" / "profile.3.5e-6.dump")))[0])
    assert a["step"] == b["step"]
    for col in ("x", "vx", "c_state[1]", "c_state[2]", "c_state[4]"):
        # the dumps print 10 digits; the arithmetic is the same host code
        np.testing.assert_allclose(a[col], b[col], rtol=1e-8, atol=1e-8 * np.max(np.abs(a[col])), err_msg=col)
    assert plain.verdict() == kk.verdict()
    assert os.path.exists(tmp_path / "kk" / "log.lammps")


def test_strength_scene_with_kokkos_suffix(lammps, tmp_path):
    # the strength path (stress fields private to the fix under KOKKOS, read
    # through the compute) gives the same elastic wave with -sf kk
    from test_strength import BAR, RHO0, material
    out = {}
    for label, args in (("plain", ()), ("kk", ("-k", "on", "t", "1", "-sf", "kk"))):
        d = tmp_path / label
        d.mkdir()
        material(d / "al.palpha")
        rc, log = lammps.run(BAR.format(dx=2.0e-4, n=150, rho0=RHO0, name="al_strong", up=2.0, t1=1.0e-6, t2=2.0e-6),
                             str(d), args=args)
        assert rc == 0, log[-3000:]
        out[label] = compaction.read_dump(str(d / "p2.dump"))
    a, b = out["plain"], out["kk"]
    assert a["step"] == b["step"]
    for col in ("x", "vx", "c_st[1]", "c_st[2]"):
        # the dumps print 12 digits; the arithmetic is the same host code
        np.testing.assert_allclose(a[col], b[col], rtol=1e-9, atol=1e-9 * np.max(np.abs(a[col])), err_msg=col)
    assert np.max(np.abs(a["c_st[2]"])) > 1e6    # the deviatoric stress is really there


def test_accuracy_options_with_kokkos_suffix(lammps, tmp_path):
    # the cantilever example (correction, artificial stress, 2-d) runs
    # unchanged with -sf kk and traces the same tip motion
    from test_accuracy import EXAMPLE
    import shutil
    out = {}
    for label, args in (("plain", ()), ("kk", ("-k", "on", "t", "1", "-sf", "kk"))):
        d = tmp_path / label
        d.mkdir()
        shutil.copy(os.path.join(EXAMPLE, "rubber_plate.palpha"), str(d))
        text = open(os.path.join(EXAMPLE, "in.cantilever")).read()
        rc, log = lammps.run(text, str(d), name="in.cantilever", args=("-var", "tend", "0.02", *args))
        assert rc == 0, log[-3000:]
        assert "correction yes" in log
        out[label] = np.loadtxt(str(d / "tip.txt"), comments="#")
    a, b = out["plain"], out["kk"]
    assert a.shape == b.shape
    # fix print writes 15 significant digits of the same host arithmetic
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=0.0)


def test_damage_and_fragments_with_kokkos_suffix(lammps, tmp_path):
    # the spall example (fix sph/damage, compute sph/fragments) runs unchanged
    # with -sf kk on 2 ranks and breaks the target the same way
    import shutil
    ex = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "spall-plate")
    out = {}
    for label, args in (("plain", ()), ("kk", ("-k", "on", "t", "1", "-sf", "kk"))):
        d = str(tmp_path / label)
        shutil.copytree(ex, d, ignore=shutil.ignore_patterns("log.*", "*.dump"))
        rc, log = lammps.run(open(os.path.join(d, "in.spall")).read(), d, nprocs=2, args=args)
        assert rc == 0, log[-3000:]
        out[label] = compaction.read_dump(os.path.join(d, "spall.end.dump"))
    a, b = out["plain"], out["kk"]
    assert a["step"] == b["step"]
    for col in ("x", "vx", "f_dmg[1]"):
        # the dumps print 10 digits; the same host code on the same decomposition
        np.testing.assert_allclose(a[col], b[col], rtol=1e-8, atol=1e-8 * np.max(np.abs(a[col])), err_msg=col)
    assert np.sum(a["f_dmg[1]"] >= 1.0) > 50


def test_variable_h_with_kokkos_suffix(lammps, tmp_path):
    # per-atom h under KOKKOS (atom_style sphere/kk: the radius carries h into
    # the host size list of our CPU pair; the fix's rebuild trigger works there);
    # the state is private to the fix under KOKKOS: read through the compute
    from test_variable_h import bar
    from conftest import read_dump
    cols = ("x", "vx", "c_st[1]", "c_st[2]", "c_st[3]", "c_st[4]")
    dump = ("compute st all sph/palpha/atom rho e alpha h\nrun 300\nwrite_dump all custom end.dump id "
            + " ".join(cols) + " modify sort id format float %.17g\n")
    out = {}
    for label, args in (("plain", ()), ("kk", ("-k", "on", "t", "1", "-sf", "kk"))):
        rc, log = lammps.run(bar() + dump, str(tmp_path / label), args=args)
        assert rc == 0, log[-3000:]
        if label == "kk":
            assert "sphere/kk" in log or "KOKKOS mode" in log, log[-2000:]
        out[label] = read_dump(str(tmp_path / label / "end.dump"))
    for f in cols:
        # the same host arithmetic; 17-digit dumps
        np.testing.assert_allclose(out["plain"][f], out["kk"][f], rtol=1e-9,
                                   atol=1e-9 * np.max(np.abs(out["plain"][f])), err_msg=f)
    assert np.min(out["kk"]["c_st[4]"]) < 0.95 * np.max(out["kk"]["c_st[4]"])    # h really varied
