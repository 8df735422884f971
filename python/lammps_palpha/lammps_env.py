"""Make the LAMMPS of the PyPI wheel (tier 1) find the lammps-palpha styles.

Two users:
- the wheel's ``lmp`` console script calls :func:`plugin_dir` through the
  ``lammps.plugins`` entry point and puts the result on LAMMPS_PLUGIN_PATH;
- ``import lammps_palpha`` calls :func:`prepare` so that the Python
  ``lammps`` module works in-process: ``import lammps`` alone would need
  LD_LIBRARY_PATH for PyPI MPICH and a plugin path (doc/python.md).
"""

from __future__ import annotations

import ctypes
import glob
import os

_HERE = os.path.dirname(os.path.abspath(__file__))


def plugin_dir() -> str:
    """Directory holding palphaplugin.so (LAMMPS auto-loads ``*plugin.so`` from it).

    Also points LAMMPS_POTENTIALS at the bundled material files when it is
    unset, so that ``pair_coeff * * porous.palpha ...`` finds them by name.
    """
    os.environ.setdefault("LAMMPS_POTENTIALS", _potentials())
    return os.path.join(_HERE, "plugin")


def plugin_path() -> str:
    """Full path of the plugin library, for ``plugin load``."""
    return os.path.join(plugin_dir(), "palphaplugin.so")


def _potentials() -> str:
    here = os.path.join(_HERE, "potentials")
    if os.path.isdir(here):
        return here
    return os.path.abspath(os.path.join(_HERE, "..", "..", "potentials"))


def _preload_mpich() -> bool:
    """Load PyPI MPICH's libmpi.so.12 globally so that liblammps.so resolves it
    without LD_LIBRARY_PATH (the dynamic loader reads that only at start-up)."""
    try:
        import importlib.metadata as md
        files = md.files("mpich") or []
    except Exception:
        return False
    for f in files:
        if str(f).endswith("libmpi.so.12"):
            try:
                ctypes.CDLL(str(f.locate()), mode=ctypes.RTLD_GLOBAL)
                return True
            except OSError:
                return False
    return False


_prepared = False


def prepare() -> None:
    """Idempotent: MPICH preloaded, plugin dir on LAMMPS_PLUGIN_PATH, potentials on LAMMPS_POTENTIALS."""
    global _prepared
    if _prepared:
        return
    _prepared = True
    d = plugin_dir()
    if glob.glob(os.path.join(d, "*plugin.so")):
        old = os.environ.get("LAMMPS_PLUGIN_PATH", "")
        parts = [p for p in old.split(":") if p]
        if d not in parts:
            os.environ["LAMMPS_PLUGIN_PATH"] = ":".join([d] + parts)
    _preload_mpich()


def lammps(*args, **kwargs):
    """``lammps.lammps(...)`` with the lammps-palpha styles available."""
    prepare()
    import lammps as _lammps
    return _lammps.lammps(*args, **kwargs)
