"""Bad input gives a LAMMPS error that names the problem, never a crash."""

import pytest

from conftest import block_scene

GOOD = block_scene()


def variant(old, new):
    assert old in GOOD, old
    return GOOD.replace(old, new, 1)


CASES = {
    "units": (variant("units si", "units metal"), r"requires units si, got units metal"),
    "unknown material": (variant("porous_aluminium porous_aluminium", "porous_aluminium unobtainium"),
                         r"material 'unobtainium' not found"),
    "missing file": (variant("pair_coeff * * porous.palpha", "pair_coeff * * nosuchfile.palpha"),
                     r"cannot open material file 'nosuchfile.palpha'"),
    "atom style": (variant("atom_style atomic", "atom_style charge"),
                   r"requires atom_style atomic \(per-type mass\) or sphere \(per-atom mass\), got atom_style charge"),
    "missing fix": (variant("fix integrate all sph/palpha", "") + "run 1\n",
                    r"requires fix sph/palpha"),
    "fix before pair": (GOOD.replace("fix integrate all sph/palpha \n", "").replace(
        "pair_style", "fix integrate all sph/palpha\npair_style"), r"requires pair_style sph/tillotson/palpha to be defined before"),
    "unknown pair keyword": (variant("porosity newton", "porosity newton smoothing 3"),
                             r"Unknown pair_style sph/tillotson/palpha keyword: smoothing"),
    "unknown closure": (variant("porosity newton", "porosity implicit"),
                        r"unknown porosity closure 'implicit' \(allowed: newton, bisection, rate, none\)"),
    "malformed tol": (variant("porosity newton", "porosity newton tol abc"), r"Expected floating point parameter instead of 'abc'"),
    "tol out of range": (variant("porosity newton", "porosity newton tol 0.5"), r"tol must be in \[1e-15, 1e-2\], got 0.5"),
    "missing keyword value": (variant("porosity newton", "porosity newton maxiter"), r"maxiter"),
    "too few materials": (variant("porous_aluminium porous_aluminium", "porous_aluminium"),
                          r"needs one material name per atom type \(2 types\), got 1"),
    "materials not * *": (variant("pair_coeff * * porous.palpha", "pair_coeff 1 2 porous.palpha"),
                          r"materials are set with 'pair_coeff \* \* FILE"),
    "negative h": (GOOD + "pair_coeff 1 2 h -1.0e-4\n", r"pair_coeff h must be a positive length \(m\), got -1.0e-4"),
    # LAMMPS itself stops when a type has no coefficients at all
    "missing h": (variant("pair_coeff * * h", "pair_coeff 1 1 h") + "run 1\n", r"All pair coeffs are not set"),
    "unknown fix keyword": (variant("fix integrate all sph/palpha", "fix integrate all sph/palpha courant 0.3"),
                            r"Unknown fix sph/palpha keyword: courant"),
    "bad cfl": (variant("fix integrate all sph/palpha", "fix integrate all sph/palpha cfl 2"),
                r"cfl must be in \(0, 1\]"),
    "unknown compute keyword": (GOOD + "compute c all sph/palpha/atom temperature\n",
                                r"Unknown compute sph/palpha/atom keyword: temperature"),
    "mass unset": (variant("mass * ", "mass 1 ") + "run 1\n", r"mass of atom type 2 is not set|Not all per-type masses are set"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_error_names_the_problem(lammps, tmp_path, name):
    text, pattern = CASES[name]
    rc, log = lammps.run(text, str(tmp_path))
    assert rc != 0, f"{name}: LAMMPS did not stop\n{log[-1500:]}"
    assert "ERROR" in log, log[-1500:]
    assert "Segmentation" not in log and "signal" not in log.lower(), log[-1500:]
    import re
    assert re.search(pattern, log), f"{name}: expected /{pattern}/ in\n{log[-1500:]}"


def test_failed_solve_is_a_warning(lammps, tmp_path):
    # an unphysical state (omega <= 0: e far below -E0) cannot be solved: the
    # run goes on, the warning names the atom, the compute counts it
    text = GOOD + """
compute sv all sph/palpha/solver
set atom 1 d_palpha_e -1.0e9
thermo_style custom step c_sv[6] c_sv[7]
run 0
"""
    rc, log = lammps.run(text, str(tmp_path))
    assert rc == 0, log[-1500:]
    assert "WARNING: Pair sph/tillotson/palpha: porosity/EOS solve failed for atom 1" in log
