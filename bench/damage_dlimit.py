#!/usr/bin/env python
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
"""What the time-step limit of fix sph/damage (keyword dlimit) changes, and what it costs.

The stretched bar of unittest/lammps/test_damage.py (200 x 4 x 4 atoms of Tillotson basalt with
strength and Weibull flaws, +-150 m/s at its ends) run to 3 us with dlimit none, 0.3, 0.1, 0.03;
reports the mass-weighted mean damage, the number of fully damaged atoms and the number of steps.
Findings: doc/lammps/fix_sph_damage.rst ("Time step").

    python bench/damage_dlimit.py
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "unittest", "lammps"))


def main():
    import pathlib
    import lammps_cost
    import test_damage as scene
    binary, env = lammps_cost.lmp_env()
    print(f"{'dlimit':>8} {'mean D':>8} {'D = 1':>6} {'steps':>6} {'loop s':>7}")
    with tempfile.TemporaryDirectory() as work:
        scene.material(pathlib.Path(work) / "basalt.palpha")
        for dl in ("none", "0.3", "0.1", "0.03"):
            text = scene.bar(damage=f"fix dmg all sph/damage seed 12345 dlimit {dl}") + scene.STRETCH + """
variable t equal time
thermo_style custom step time f_dmg[1] f_dmg[3]
thermo 10000
fix stop all halt 1 v_t >= 3e-6 error continue
run 1000000
print "RESULT $(step) $(f_dmg[1]) $(f_dmg[3])"
"""
            with open(os.path.join(work, "in.bar"), "w") as f:
                f.write(text)
            p = subprocess.run([binary, "-in", "in.bar", "-nocite", "-log", "none"], cwd=work, env=env,
                               capture_output=True, text=True, check=True)
            step, full, mean = re.findall(r"^RESULT (\S+) (\S+) (\S+)", p.stdout, re.M)[-1]
            loop = float(re.search(r"Loop time of (\S+)", p.stdout).group(1))
            print(f"{dl:>8} {float(mean):8.4f} {int(float(full)):6d} {int(step):6d} {loop:7.2f}")


if __name__ == "__main__":
    main()
