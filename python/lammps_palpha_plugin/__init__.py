"""Entry point of the ``lammps.plugins`` group (used by the wheel's ``lmp``).

Kept apart from ``lammps_palpha`` on purpose: importing that package also
prepares in-process use (it sets LAMMPS_PLUGIN_PATH itself), and the
``lmp`` launcher would then list the plugin directory twice.
"""

import os

_PKG = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lammps_palpha")


def plugin_dir() -> str:
    """Directory of palphaplugin.so; also sets LAMMPS_POTENTIALS to the bundled
    material files when unset, so ``pair_coeff * * porous.palpha ...`` works."""
    pots = os.path.join(_PKG, "potentials")
    if os.path.isdir(pots):
        os.environ.setdefault("LAMMPS_POTENTIALS", pots)
    return os.path.join(_PKG, "plugin")
