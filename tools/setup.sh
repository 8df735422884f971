#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
# Set up everything the physics core, its Python package and its tests need,
# on a fresh Debian machine or an existing one. Idempotent.
#   system (Debian): C++ compiler, CMake, Ninja, GoogleTest, Eigen
#   Python: a virtual environment ($PALPHA_VENV, default <repo>/.venv) with
#           numpy, scipy, matplotlib, pytest, pytest-xdist, mpmath, nanobind,
#           scikit-build-core, the PyPI LAMMPS wheel (tier 1, with MPICH)
#           and this package (pip install .: extension + LAMMPS plugin)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${PALPHA_VENV:-$ROOT/.venv}

missing=()
command -v g++ >/dev/null || missing+=(g++)
command -v cmake >/dev/null || missing+=(cmake)
command -v ninja >/dev/null || missing+=(ninja-build)
[ -f /usr/include/gtest/gtest.h ] || missing+=(libgtest-dev googletest)
[ -f /usr/include/eigen3/Eigen/Dense ] || missing+=(libeigen3-dev)
python3 -c "import venv, ensurepip" 2>/dev/null || missing+=(python3-venv)
# the extension needs Python.h of the interpreter that builds it
python3 -c "import os, sysconfig; raise SystemExit(not os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h')))" \
  || missing+=(python3-dev)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO=sudo
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

if [ ! -x "$VENV/bin/python" ]; then
  echo "setup: creating virtual environment $VENV"
  python3 -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install -q --disable-pip-version-check \
  "numpy>=1.22" "scipy>=1.8" "matplotlib>=3.5" "pytest>=7" "pytest-xdist>=3.5" "mpmath>=1.3" \
  "nanobind>=2.0" "scikit-build-core>=0.10" "lammps[mpi]==2025.7.22.4.0"
# --no-build-isolation: build against the tools above, no second download;
# warnings are errors for the project's own build (a user's pip install is not)
"$VENV/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation \
  --config-settings=cmake.define.PALPHA_WERROR=ON "$ROOT"
echo "setup: lammps_palpha $("$VENV/bin/python" -c 'import lammps_palpha, importlib.metadata as m; print(m.version("lammps-palpha"))') installed in $VENV"
