# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""compute sph/fragments on constructed cases with known answers
(doc/lammps/compute_sph_fragments.rst): separated blocks, a block cut by a
fully damaged plane, one damaged atom inside a block; every atom in exactly
one fragment (counts add up exactly, masses to round-off); the same catalogue
on 1, 2 and 4 ranks. Damage is prescribed through the porous damage of
fix sph/damage: an atom set to alpha_p = 1 (fully compacted) has D = 1."""

import os

import numpy as np
import pytest

from lammps_palpha import dump

# a power of two: the lattice positions (i + 1/2) DX are exact, so equidistant
# neighbours are exactly equidistant and the tie rule is what decides
DX = 2.0 ** -12
H = 1.3 * DX
M = 2700.0 / 1.275 * DX ** 3


def scene(regions, damaged="", extra="", link=""):
    """Blocks of porous aluminium at rest (lattice units of DX), `damaged` a
    region whose atoms get alpha = alpha_p = 1 (so D = 1)."""
    blocks = "\n".join(f"region b{k} block {r} units lattice\ncreate_atoms 1 region b{k}"
                       for k, r in enumerate(regions))
    dam = (f"region dam block {damaged} units lattice\ngroup dam region dam\n"
           "set group dam d_palpha_alpha 1.0\nset group dam d_palpha_alpha_p 1.0\n"
           f"set group dam d_palpha_rho 2700.0\n") if damaged else ""
    return f"""
units si
atom_style atomic
boundary f f f
atom_modify map array
lattice sc {DX} origin 0.5 0.5 0.5
region box block -2 40 -2 12 -2 12
create_box 1 box
{blocks}
mass 1 {M!r}
neighbor {0.2 * DX!r} bin
pair_style sph/tillotson/palpha porosity newton
pair_coeff * * porous.palpha porous_aluminium
pair_coeff * * h {H!r}
fix integrate all sph/palpha
fix dmg all sph/damage seed 1
{dam}
compute frag all sph/fragments {link}
thermo_style custom step c_frag[1] c_frag[2] c_frag[3] c_frag[4] c_frag[5]
{extra}
dump d all custom 1 atoms.dump id c_frag f_dmg[1]
dump_modify d sort id
dump t all local 1 table.dump c_frag[1] c_frag[2] c_frag[3] c_frag[4] c_frag[5] c_frag[6] c_frag[7] c_frag[8] c_frag[9]
dump_modify t format float %.17g
run 0
"""


def run(lammps, tmp, name, text, nprocs=1):
    d = os.path.join(str(tmp), name)
    rc, log = lammps.run(text, d, nprocs=nprocs)
    assert rc == 0, log[-3000:]
    atoms = dump.read(os.path.join(d, "atoms.dump"))[0]
    table = np.loadtxt(os.path.join(d, "table.dump"), skiprows=9, ndmin=2)
    return atoms, table, log


def check_accounting(atoms, table):
    """Every atom in one fragment: the table's counts add up to the atoms
    exactly, its masses to the total to round-off (sums of one value), and the
    per-atom ids are the table's ids (smallest atom ID of each fragment)."""
    assert int(table[:, 1].sum()) == len(atoms["id"])
    assert abs(table[:, 2].sum() - M * len(atoms["id"])) <= 1e-12 * M * len(atoms["id"])
    ids, counts = np.unique(atoms["c_frag"], return_counts=True)
    assert set(ids) == set(table[:, 0])
    for fid, n in zip(ids, counts):
        assert fid == atoms["id"][atoms["c_frag"] == fid].min()
        assert table[table[:, 0] == fid, 1][0] == n


def test_two_separated_blocks(lammps, tmp_path):
    # 10 x 10 x 10 and 8 x 10 x 10, a gap of 5 DX (> 2h)
    atoms, table, log = run(lammps, tmp_path, "two", scene(["0 10 0 10 0 10", "15 23 0 10 0 10"]))
    assert len(table) == 2
    check_accounting(atoms, table)
    np.testing.assert_array_equal(table[:, 1], [1000, 800])
    # centre of mass of each block, and at rest
    np.testing.assert_allclose(table[0, 3:6], [5 * DX, 5 * DX, 5 * DX], rtol=1e-12)
    np.testing.assert_allclose(table[1, 3:6], [19 * DX, 5 * DX, 5 * DX], rtol=1e-12)
    assert np.all(table[:, 6:9] == 0.0)


def test_block_cut_by_damaged_plane(lammps, tmp_path):
    """A 20-layer block with layer 10 fully damaged: two fragments, the damaged
    layer joins its nearest intact neighbours (equidistant: the smaller ID)."""
    atoms, table, log = run(lammps, tmp_path, "cut", scene(["0 20 0 10 0 10"], damaged="10 11 0 10 0 10"))
    assert np.sum(atoms["f_dmg[1]"] == 1.0) == 100
    assert len(table) == 2
    check_accounting(atoms, table)
    # layer 10 is exactly 1 DX from layers 9 and 11: the tie goes to the smaller fragment ID (the left)
    np.testing.assert_array_equal(table[:, 1], [1100, 900])
    # with link 2 (the kernel support 2h = 2.6 DX) the intact layers 9 and 11 link
    # across the damaged one: one fragment, as the pair forces between them are intact
    atoms, table, log = run(lammps, tmp_path, "cut2", scene(["0 20 0 10 0 10"], damaged="10 11 0 10 0 10",
                                                           link="link 2"))
    assert len(table) == 1
    # without damage the block is one fragment
    atoms, table, log = run(lammps, tmp_path, "whole", scene(["0 20 0 10 0 10"]))
    assert len(table) == 1 and table[0, 1] == 2000


def test_one_damaged_atom_inside(lammps, tmp_path):
    atoms, table, log = run(lammps, tmp_path, "one", scene(["0 10 0 10 0 10"], damaged="5 6 5 6 5 6"))
    assert np.sum(atoms["f_dmg[1]"] == 1.0) == 1
    assert len(table) == 1 and table[0, 1] == 1000
    check_accounting(atoms, table)


def test_isolated_damaged_atoms_are_their_own_fragments(lammps, tmp_path):
    """A damaged slab three layers thick: its outer layers join the intact
    sides, its middle layer has no intact atom within the link distance
    (h = 1.3 DX < 2 DX), so each of its atoms is a fragment of its own."""
    atoms, table, log = run(lammps, tmp_path, "iso", scene(["0 20 0 10 0 10"], damaged="9 12 0 10 0 10"))
    assert np.sum(atoms["f_dmg[1]"] == 1.0) == 300
    assert len(table) == 2 + 100
    check_accounting(atoms, table)
    assert np.sum(table[:, 1] == 1) == 100


def test_catalogue_independent_of_ranks(lammps, tmp_path):
    """Three blocks, one cut by a damaged plane, on 1, 2 and 4 ranks. Atoms
    created rank by rank get other IDs, so the atoms are read from a data file
    written on one rank: then the catalogue (ids, counts, masses, centres) and
    the fragment id of every atom are identical."""
    blocks = ["0 10 0 10 0 10", "13 33 0 10 0 10", "36 40 0 10 0 10"]
    d0 = os.path.join(str(tmp_path), "data")
    rc, log = lammps.run(scene(blocks).replace("run 0", "write_data frag.data"), d0)
    assert rc == 0, log[-2000:]
    text = scene(blocks, damaged="20 21 0 10 0 10")
    lines = text.splitlines()
    start = next(k for k, ln in enumerate(lines) if ln.startswith("create_box"))
    stop = next(k for k, ln in enumerate(lines) if ln.startswith("mass"))
    text = "\n".join(lines[:start - 1] + [f"read_data {os.path.join(d0, 'frag.data')}"] + lines[stop + 1:])
    res = {}
    for n in (1, 2, 4):
        atoms, table, _ = run(lammps, tmp_path, f"np{n}", text, nprocs=n)
        check_accounting(atoms, table)
        res[n] = (atoms, table)
    assert len(res[1][1]) == 4
    for n in (2, 4):
        np.testing.assert_array_equal(res[n][0]["c_frag"], res[1][0]["c_frag"])
        np.testing.assert_array_equal(res[n][1][:, :2], res[1][1][:, :2])    # ids and counts: exact
        # masses and centres: the same sums in another order (round-off, ~1e-15)
        np.testing.assert_allclose(res[n][1][:, 2:6], res[1][1][:, 2:6], rtol=1e-13)


BAD = [
    ("link 0", "keyword link must be in (0, 2]"),
    ("link 2.5", "keyword link must be in (0, 2]"),
    ("damage 0", "keyword damage must be in (0, 1]"),
    ("damage 1.5", "keyword damage must be in (0, 1]"),
    ("colour 1", "Unknown compute sph/fragments keyword: colour"),
    ("link", "Illegal compute sph/fragments link"),
]


@pytest.mark.parametrize("args,msg", BAD)
def test_bad_input(lammps, tmp_path, args, msg):
    rc, log = lammps.run(scene(["0 4 0 4 0 4"], link=args), os.path.join(str(tmp_path), "bad"))
    assert rc != 0 and msg in log, log[-1500:]
